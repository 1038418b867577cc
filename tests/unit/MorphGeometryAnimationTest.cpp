/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgAnimation's morphs on osgShaderFX's MorphGeometry (MorphGeometryAnimation.h): the conversion's mapping,
 * osgShaderFX::UpdateMorph driving weights from osgAnimation's channels, files written with osgDB and read
 * back through the converter and the .morph pseudo-loader, and the bad files. Expected values come from the
 * test scene's closed forms (the sphere's coordinates scaled, the channels' keys) and from osgAnimation's
 * own software morph of the same scene, never from the converted morph.
 */
#include "MorphGeometryAnimationScene.h"
#include "NotifyCapture.h"
#include "TestFiles.h"

#include <osgShaderFX/MorphGeometryAnimation.h>

#include <catch2/catch.hpp>

#include <osg/FrameStamp>
#include <osgAnimation/RigGeometry>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>
#include <osgUtil/UpdateVisitor>

#include <cmath>
#include <limits>
#include <string>

using osgShaderFX::MorphGeometry;
using osgShaderFX::test::AnimationMorphScene;
using osgShaderFX::test::animationMorphScene;
using osgShaderFX::test::keyedWeight;
using osgShaderFX::test::NotifyCapture;

namespace {

const auto NORMALIZED = osgAnimation::MorphGeometry::NORMALIZED;
const auto RELATIVE = osgAnimation::MorphGeometry::RELATIVE;

void updateAt(osg::Node& root, double t)
{
    static unsigned int frame = 0;
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    stamp->setFrameNumber(++frame);
    stamp->setSimulationTime(t);
    stamp->setReferenceTime(t);
    osgUtil::UpdateVisitor update;
    update.setFrameStamp(stamp.get());
    update.setTraversalNumber(frame);
    root.accept(update);
}

int occurrences(const std::string& text, const std::string& part)
{
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

// The single osgShaderFX morph drawn under `node`, or null.
MorphGeometry* ourMorph(osg::Node& node)
{
    struct Find : osg::NodeVisitor
    {
        Find() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Drawable& d) override
        {
            if (auto* m = dynamic_cast<MorphGeometry*>(&d)) found = m;
        }
        MorphGeometry* found = nullptr;
    } find;
    node.accept(find);
    return find.found;
}

osg::Geode* geodeOf(osg::Node& node)
{
    struct Find : osg::NodeVisitor
    {
        Find() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Geode& g) override { found = &g; }
        osg::Geode* found = nullptr;
    } find;
    node.accept(find);
    return find.found;
}

// The scene's shapes in closed form: the unit sphere's vertex v scaled per target.
osg::Vec3 sphereVertex(unsigned int v)
{
    const unsigned int rings = 24, segments = 48;
    const unsigned int r = v / (segments + 1), s = v % (segments + 1);
    const double theta = osg::PI * r / rings, phi = 2.0 * osg::PI * s / segments;
    return osg::Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

osg::Vec3 expectedBlend(unsigned int v, double w0, double w1)
{
    const osg::Vec3 p = sphereVertex(v);
    return p + osg::Vec3(0.6f * p.x() * w0, 0.0f, -0.55f * p.z() * w1);
}

} // namespace

TEST_CASE("a converted osgAnimation morph has its targets, names, weights and normals, from either method",
          "[unit][MorphGeometry][animation]")
{
    const auto method = GENERATE(NORMALIZED, RELATIVE);
    INFO((method == NORMALIZED ? "NORMALIZED" : "RELATIVE"));
    AnimationMorphScene scene = animationMorphScene(method);
    scene.morph->setWeight(0, 0.3f);
    scene.morph->setWeight(1, 0.5f);
    // osgAnimation's software morph has run: the drawn arrays hold the morphed shape, the sources the base.
    scene.morph->transformSoftwareMethod();
    REQUIRE(scene.morph->getVertexSource());

    osgShaderFX::MorphConversionReport report;
    osg::ref_ptr<MorphGeometry> m = osgShaderFX::convertAnimationMorph(*scene.morph, &report);
    REQUIRE(m);
    CHECK(report.converted == 1);
    CHECK(report.placeholderTargets == 0);
    REQUIRE(m->getNumTargets() == 2);
    CHECK(m->getTargetName(0) == "stretch");
    CHECK(m->getTargetName(1) == "squash");
    CHECK(m->getWeight(0) == Approx(0.3f));
    CHECK(m->getWeight(1) == Approx(0.5f));
    CHECK(m->getWeightMode() == MorphGeometry::STATIC);
    CHECK(m->getMorphNormals());
    CHECK(m->getName() == "sphere");
    CHECK(m->getStateSet() == scene.morph->getStateSet());
    CHECK(dynamic_cast<osgAnimation::UpdateMorphGeometry*>(m->getUpdateCallback()) == nullptr);
    CHECK(m->getNumPrimitiveSets() == 1);

    const auto& base = *static_cast<const osg::Vec3Array*>(m->getVertexArray());
    const auto& normals = *static_cast<const osg::Vec3Array*>(m->getNormalArray());
    const auto& d0 = *m->getTargetDisplacements(0);
    const auto& d1 = *m->getTargetDisplacements(1);
    const auto& n0 = *m->getTargetNormalDisplacements(0);
    REQUIRE(base.size() == 25u * 49u);
    double worst = 0.0;
    for (unsigned int v = 0; v < base.size(); ++v)
    {
        const osg::Vec3 p = sphereVertex(v);
        worst = std::max(worst, double((base[v] - p).length()));
        worst = std::max(worst, double((normals[v] - p).length()));
        worst = std::max(worst, double((d0[v] - osg::Vec3(0.6f * p.x(), 0, 0)).length()));
        worst = std::max(worst, double((d1[v] - osg::Vec3(0, 0, -0.55f * p.z())).length()));
        osg::Vec3 ellipsoid(p.x() / 1.6f, p.y(), p.z());
        ellipsoid.normalize();
        worst = std::max(worst, double((n0[v] - (ellipsoid - p)).length()));
        worst = std::max(worst, double((m->blendedPosition(v, {0.3f, 0.5f}) - expectedBlend(v, 0.3, 0.5)).length()));
    }
    INFO("largest difference from the closed form " << worst);
    CHECK(worst < 1e-5);
}

TEST_CASE("after convertAnimationMorphs the animation manager's channels drive the new weights",
          "[unit][MorphGeometry][animation]")
{
    const auto method = GENERATE(NORMALIZED, RELATIVE);
    AnimationMorphScene scene = animationMorphScene(method);
    // osgAnimation's own morph of an identical scene, beside it.
    AnimationMorphScene theirs = animationMorphScene(method);
    // Already playing: the manager has linked its channels to osgAnimation's callback.
    updateAt(*scene.root, 0.1);
    REQUIRE(scene.morph->getMorphTarget(0).getWeight() == Approx(0.1));
    const osgShaderFX::MorphConversionReport report = osgShaderFX::convertAnimationMorphs(*scene.root);
    CHECK(report.converted == 1);
    CHECK(report.callbacks == 1);
    CHECK(report.managers == 1);
    CHECK(report.leftInRigs == 0);
    MorphGeometry* m = ourMorph(*scene.root);
    REQUIRE(m);
    CHECK(m->getWeightMode() == MorphGeometry::ANIMATED);
    CHECK(dynamic_cast<osgShaderFX::UpdateMorph*>(scene.geode->getUpdateCallback()));
    CHECK(scene.geode->getNumChildren() == 1);

    for (double t : {0.25, 0.8, 1.5, 3.3, 1e4 + 0.6})
    {
        INFO("t = " << t);
        updateAt(*scene.root, t);
        updateAt(*theirs.root, t);
        CHECK(m->getWeight(0) == Approx(keyedWeight(0, t)).margin(1e-5));
        CHECK(m->getWeight(1) == Approx(keyedWeight(1, t)).margin(1e-5));
        const std::vector<float> weights = m->effectiveWeights(t);
        const auto& software = *static_cast<const osg::Vec3Array*>(theirs.morph->getVertexArray());
        double worst = 0.0, closed = 0.0;
        for (unsigned int v = 0; v < software.size(); ++v)
        {
            worst = std::max(worst, double((m->blendedPosition(v, weights) - software[v]).length()));
            closed = std::max(
                closed, double((m->blendedPosition(v, weights) - expectedBlend(v, keyedWeight(0, t), keyedWeight(1, t)))
                                   .length()));
        }
        INFO("against osgAnimation's software morph " << worst << ", against the closed form " << closed);
        CHECK(worst < 1e-4);
        CHECK(closed < 1e-4);
    }
}

TEST_CASE("osgShaderFX::UpdateMorph drives a MorphGeometry by target index and by target name",
          "[unit][MorphGeometry][animation]")
{
    osg::ref_ptr<osg::Geometry> sphere = osgShaderFX::test::animationSphere(4, 8);
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    const auto& base = *static_cast<const osg::Vec3Array*>(sphere->getVertexArray());
    osg::ref_ptr<osg::Vec3Array> up = new osg::Vec3Array(base.size());
    for (osg::Vec3& d : *up) d.set(0, 0, 1);
    REQUIRE(m->addTarget(up.get(), nullptr, MorphGeometry::RELATIVE, 0.0f, "up") == 0);
    REQUIRE(m->addTarget(up.get(), nullptr, MorphGeometry::RELATIVE, 0.0f, "down") == 1);
    m->setWeightMode(MorphGeometry::ANIMATED);

    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(m.get());
    osg::ref_ptr<osgShaderFX::UpdateMorph> update = new osgShaderFX::UpdateMorph("cb");
    update->addTarget("cb");
    geode->addUpdateCallback(update.get());
    osg::ref_ptr<osgAnimation::Animation> animation = new osgAnimation::Animation;
    auto* byIndex = osgShaderFX::test::floatChannel("0", "cb", {{0, 0.0f}, {4, 1.0f}});
    auto* byName = osgShaderFX::test::floatChannel("down", "cb", {{0, 1.0f}, {4, 0.2f}});
    animation->addChannel(byIndex);
    animation->addChannel(byName);
    osg::ref_ptr<osg::Group> root = osgShaderFX::test::playedUnder(geode.get(), animation.get());

    for (double t : {0.0, 1.0, 3.0})
    {
        updateAt(*root, t);
        CHECK(m->getWeight(0) == Approx(t / 4.0).margin(1e-6));
        CHECK(m->getWeight(1) == Approx(1.0 - 0.8 * t / 4.0).margin(1e-6));
    }
    CHECK(update->getNumNamedChannels() == 1);

    // Who owns the weights: a STATIC morph keeps the ones set, and says so once.
    m->setWeightMode(MorphGeometry::STATIC);
    m->setWeight(0, 0.125f);
    NotifyCapture capture;
    for (int i = 0; i < 5; ++i) updateAt(*root, 3.5);
    CHECK(m->getWeight(0) == 0.125f);
    CHECK(occurrences(capture.text(), "is not ANIMATED") == 1);
}

TEST_CASE("bad osgAnimation morphs and channels get one message each and draw the base shape",
          "[unit][MorphGeometry][animation][bad-input]")
{
    SECTION("a target of another length")
    {
        AnimationMorphScene scene = animationMorphScene(NORMALIZED);
        osg::Geometry* stretch = scene.morph->getMorphTarget(0).getGeometry();
        auto* shorter = new osg::Vec3Array(*static_cast<osg::Vec3Array*>(stretch->getVertexArray()));
        shorter->resize(shorter->size() - 7);
        stretch->setVertexArray(shorter);
        NotifyCapture capture;
        const osgShaderFX::MorphConversionReport report = osgShaderFX::convertAnimationMorphs(*scene.root);
        CHECK(occurrences(capture.text(), "vertices for") == 1);
        CHECK(report.placeholderTargets == 1);
        MorphGeometry* m = ourMorph(*scene.root);
        REQUIRE(m);
        REQUIRE(m->getNumTargets() == 2); // in its place: channel 1 still drives "squash"
        CHECK(m->getTargetName(0) == "stretch");
        updateAt(*scene.root, 1.0); // channel 0 at 1: the broken target fully on
        CHECK(m->getWeight(0) == Approx(1.0));
        const std::vector<float> weights = m->effectiveWeights(1.0);
        double worst = 0.0;
        for (unsigned int v = 0; v < 25u * 49u; ++v)
            worst = std::max(
                worst, double((m->blendedPosition(v, weights) - expectedBlend(v, 0.0, keyedWeight(1, 1.0))).length()));
        CHECK(worst < 1e-5);
    }
    SECTION("a target with NaN coordinates")
    {
        AnimationMorphScene scene = animationMorphScene(NORMALIZED);
        auto& positions = *static_cast<osg::Vec3Array*>(scene.morph->getMorphTarget(1).getGeometry()->getVertexArray());
        positions[3].z() = std::numeric_limits<float>::quiet_NaN();
        NotifyCapture capture;
        const osgShaderFX::MorphConversionReport report = osgShaderFX::convertAnimationMorphs(*scene.root);
        CHECK(occurrences(capture.text(), "NaN") == 1);
        CHECK(report.placeholderTargets == 1);
        MorphGeometry* m = ourMorph(*scene.root);
        REQUIRE(m);
        REQUIRE(m->getNumTargets() == 2);
        for (unsigned int v = 0; v < 25u * 49u; ++v)
            REQUIRE((m->blendedPosition(v, {0.0f, 1.0f}) - sphereVertex(v)).length() < 1e-6);
    }
    SECTION("channels naming no target, by index and by name")
    {
        AnimationMorphScene scene = animationMorphScene(NORMALIZED);
        for (const char* name : {"2", "wobble"})
        {
            scene.animation->addChannel(osgShaderFX::test::floatChannel(name, "MorphCallback", {{0, 1.0f}, {2, 1.0f}}));
        }
        osgShaderFX::convertAnimationMorphs(*scene.root);
        NotifyCapture capture;
        for (int i = 0; i < 10; ++i) updateAt(*scene.root, 0.1 * i);
        CHECK(occurrences(capture.text(), "channel '2' names no target") == 1);
        CHECK(occurrences(capture.text(), "channel 'wobble' names no target") == 1);
        CHECK(occurrences(capture.text(), "osgShaderFX") == 2);
        MorphGeometry* m = ourMorph(*scene.root);
        REQUIRE(m);
        CHECK(m->getWeight(0) == Approx(keyedWeight(0, 0.9)).margin(1e-5));
    }
    SECTION("NaN keys")
    {
        AnimationMorphScene scene = animationMorphScene(NORMALIZED);
        for (auto& key : osgShaderFX::test::channelKeys(scene, 0))
            key.setValue(std::numeric_limits<float>::quiet_NaN());
        osgShaderFX::convertAnimationMorphs(*scene.root);
        NotifyCapture capture;
        for (int i = 0; i < 10; ++i) updateAt(*scene.root, 0.1 * i);
        CHECK(occurrences(capture.text(), "channel '0' gives") == 1);
        CHECK(occurrences(capture.text(), "osgShaderFX") == 1);
        MorphGeometry* m = ourMorph(*scene.root);
        REQUIRE(m);
        CHECK(m->getWeight(0) == 0.0f);
        CHECK(m->getWeight(1) == Approx(keyedWeight(1, 0.9)).margin(1e-5));
    }
    SECTION("negative channel values are skipped, as osgAnimation skips them")
    {
        AnimationMorphScene scene = animationMorphScene(NORMALIZED);
        for (auto& key : osgShaderFX::test::channelKeys(scene, 1)) key.setValue(-0.5f);
        osgShaderFX::convertAnimationMorphs(*scene.root);
        MorphGeometry* m = ourMorph(*scene.root);
        REQUIRE(m);
        m->setWeight(1, 0.25f);
        updateAt(*scene.root, 0.5);
        CHECK(m->getWeight(1) == 0.25f);
        CHECK(m->getWeight(0) == Approx(0.5));
    }
    SECTION("more targets than a MorphGeometry takes")
    {
        AnimationMorphScene scene = animationMorphScene(NORMALIZED);
        while (scene.morph->getMorphTargetList().size() <= MorphGeometry::getMaxNumTargets())
            scene.morph->addMorphTarget(scene.morph->getMorphTarget(0).getGeometry(), 0.0f);
        NotifyCapture capture;
        const osgShaderFX::MorphConversionReport report = osgShaderFX::convertAnimationMorphs(*scene.root);
        CHECK(occurrences(capture.text(), "left to osgAnimation") == 1);
        CHECK(report.refused == 1);
        CHECK(report.converted == 0);
        CHECK(scene.geode->getChild(0) == scene.morph.get());
        CHECK(!dynamic_cast<osgShaderFX::UpdateMorph*>(scene.geode->getUpdateCallback()));
    }
}

TEST_CASE("a RigGeometry's morph source is left to osgAnimation, whose channels still drive it",
          "[unit][MorphGeometry][animation]")
{
    AnimationMorphScene scene = animationMorphScene(NORMALIZED, true);
    NotifyCapture capture;
    // Said as a notice (nothing is wrong with the file).
    const osg::NotifySeverity level = osg::getNotifyLevel();
    osg::setNotifyLevel(osg::NOTICE);
    const osgShaderFX::MorphConversionReport report = osgShaderFX::convertAnimationMorphs(*scene.root);
    osg::setNotifyLevel(level);
    CHECK(report.leftInRigs == 1);
    CHECK(report.converted == 0);
    CHECK(report.callbacks == 0);
    CHECK(occurrences(capture.text(), "RigGeometry's source") == 1);
    auto* rig = dynamic_cast<osgAnimation::RigGeometry*>(scene.geode->getChild(0));
    REQUIRE(rig);
    CHECK(rig->getSourceGeometry() == scene.morph.get());
    updateAt(*scene.root, 0.5);
    updateAt(*scene.root, 0.5);
    CHECK(scene.morph->getMorphTarget(0).getWeight() == Approx(keyedWeight(0, 0.5)).margin(1e-5));
}

TEST_CASE("an osgAnimation file read through the .morph pseudo-loader, and the converted scene written again, "
          "keep playing",
          "[unit][MorphGeometry][animation][files]")
{
    const std::string dir = osgShaderFX::test::outputDir("animation");
    const std::string ext = GENERATE(std::string("osgt"), std::string("osgb"));
    INFO(ext);
    AnimationMorphScene scene = animationMorphScene(RELATIVE);
    const std::string file = dir + "/morph-scene." + ext;
    REQUIRE(osgDB::writeNodeFile(*scene.root, file));

    // Read as it is: osgAnimation's own classes, as the file holds them.
    osg::ref_ptr<osg::Node> plain = osgDB::readRefNodeFile(file);
    REQUIRE(plain);
    REQUIRE(geodeOf(*plain));
    CHECK(dynamic_cast<osgAnimation::MorphGeometry*>(geodeOf(*plain)->getChild(0)));

    osg::ref_ptr<osg::Node> converted = osgDB::readRefNodeFile(file + ".morph");
    REQUIRE(converted);
    // A file keeps the animations, not which of them play: the application starts them, as osganimationviewer does.
    auto play = [](osg::Node& root) {
        auto* manager = dynamic_cast<osgAnimation::BasicAnimationManager*>(root.getUpdateCallback());
        REQUIRE(manager);
        REQUIRE(manager->getAnimationList().size() == 1);
        manager->playAnimation(manager->getAnimationList()[0].get());
    };
    play(*converted);
    MorphGeometry* m = ourMorph(*converted);
    REQUIRE(m);
    CHECK(m->getWeightMode() == MorphGeometry::ANIMATED);
    CHECK(m->getNumTargets() == 2);
    CHECK(dynamic_cast<osgShaderFX::UpdateMorph*>(geodeOf(*converted)->getUpdateCallback()));
    for (double t : {0.4, 1.7})
    {
        updateAt(*converted, t);
        CHECK(m->getWeight(0) == Approx(keyedWeight(0, t)).margin(1e-5));
        CHECK(m->getWeight(1) == Approx(keyedWeight(1, t)).margin(1e-5));
    }

    // Play=NAME starts it (for osgviewer, which starts no animation).
    osg::ref_ptr<osgDB::Options> playing = new osgDB::Options("Play=breathe");
    osg::ref_ptr<osg::Node> played = osgDB::readRefNodeFile(file + ".morph", playing.get());
    REQUIRE(played);
    REQUIRE(ourMorph(*played));
    updateAt(*played, 0.7);
    CHECK(ourMorph(*played)->getWeight(0) == Approx(keyedWeight(0, 0.7)).margin(1e-5));
    NotifyCapture capture;
    playing->setOptionString("Play=jump");
    CHECK(!osgDB::readRefNodeFile(file + ".morph", playing.get()));
    CHECK(capture.contains("has no animation named 'jump'; nothing loaded"));

    // The converted scene as a file of its own (what osgconv MODEL.morph OUT writes): our classes come back.
    const std::string again = dir + "/morph-scene-converted." + ext;
    REQUIRE(osgDB::writeNodeFile(*converted, again));
    osg::ref_ptr<osg::Node> back = osgDB::readRefNodeFile(again);
    REQUIRE(back);
    play(*back);
    MorphGeometry* mb = ourMorph(*back);
    REQUIRE(mb);
    CHECK(mb->getWeightMode() == MorphGeometry::ANIMATED);
    CHECK(mb->getTargetName(1) == "squash");
    auto* callback = dynamic_cast<osgShaderFX::UpdateMorph*>(geodeOf(*back)->getUpdateCallback());
    REQUIRE(callback);
    CHECK(callback->getName() == "MorphCallback");
    REQUIRE(callback->getNumTarget() == 1);
    for (double t : {0.4, 1.7})
    {
        updateAt(*back, t);
        CHECK(mb->getWeight(0) == Approx(keyedWeight(0, t)).margin(1e-5));
        CHECK(mb->getWeight(1) == Approx(keyedWeight(1, t)).margin(1e-5));
    }
}

TEST_CASE("the .morph pseudo-loader without Target on a model without osgAnimation morphs loads nothing, with one "
          "message",
          "[unit][MorphGeometry][animation][bad-input]")
{
    const std::string file = osgShaderFX::test::outputDir("animation") + "/plain-sphere.osgt";
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(osgShaderFX::test::animationSphere(4, 8).get());
    REQUIRE(osgDB::writeNodeFile(*geode, file));
    NotifyCapture capture;
    CHECK(!osgDB::readRefNodeFile(file + ".morph"));
    // Ours, and osgDB's repeat of the read's message.
    CHECK(capture.contains("has no osgAnimation::MorphGeometry that could be converted; nothing loaded"));
    capture.clear();
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options("Weight=0.5");
    CHECK(!osgDB::readRefNodeFile(file + ".morph", options.get()));
    CHECK(capture.contains("option Weight is for a Target=FILE, and none is given; nothing loaded"));
}
