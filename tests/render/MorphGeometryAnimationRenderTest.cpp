/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgAnimation's morphs converted to osgShaderFX's MorphGeometry, under OSMesa: a file written with osgDB
 * from an osgAnimation scene built in code (tests/support/MorphGeometryAnimationScene.h), read back through
 * the .morph pseudo-loader, draws as osgAnimation's own software morph of the same scene draws it by fixed
 * function, at several times of its animation; a RigGeometry's morph source, left to osgAnimation, draws as
 * before the conversion.
 */
#include "ImageCompare.h"
#include "MorphGeometryAnimationScene.h"
#include "RenderHelpers.h"
#include "TestFiles.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/MorphGeometryAnimation.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <string>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

const osg::Vec3d kEye(1.2, -4.6, 1.6);
const unsigned int kSize = 128;

osg::ref_ptr<osg::Image> renderAt(osg::Node* scene, GLMode mode, double t)
{
    offscreen::RenderSettings settings = test::viewFrom(mode, kEye, kSize);
    settings.time = t;
    return test::renderOrFail(scene, settings);
}

void play(osg::Node& root)
{
    auto* manager = dynamic_cast<osgAnimation::BasicAnimationManager*>(root.getUpdateCallback());
    REQUIRE(manager);
    REQUIRE(manager->getAnimationList().size() == 1);
    manager->playAnimation(manager->getAnimationList()[0].get());
}

// `ours` against `reference` over the pixels either covers (more than 2000): a mean difference within
// `limit`/255.
void checkAlike(const osg::Image& ours, const osg::Image& reference, double t, GLMode mode, double limit)
{
    int covered = 0;
    const double mean = test::coveredMeanDifference(ours, reference, covered);
    INFO("t = " << t << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing")
                << " mode: mean difference " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 2000);
    CHECK(mean <= limit);
}

// Not alike by chance: the reference's shape moved by more than 3/255 since the time before.
void checkMoved(const osg::Image& now, const osg::Image& before, double t)
{
    int covered = 0;
    const double moved = test::coveredMeanDifference(now, before, covered);
    INFO("t = " << t << ": the reference moved by " << moved << "/255 since the last time");
    CHECK(moved > 3.0);
}

} // namespace

TEST_CASE("an osgAnimation file read through .morph draws as osgAnimation's own morph of it, as it plays",
          "[render][MorphGeometry][animation]")
{
    const auto method = GENERATE(osgAnimation::MorphGeometry::NORMALIZED, osgAnimation::MorphGeometry::RELATIVE);
    const std::string file = test::outputDir("animation") + "/render-morph-" +
                             (method == osgAnimation::MorphGeometry::RELATIVE ? "relative" : "normalized") + ".osgt";
    REQUIRE(osgDB::writeNodeFile(*test::animationMorphScene(method).root, file));
    osg::ref_ptr<osg::Image> previous;
    for (double t : {0.3, 0.9, 1.6, 2.7})
    {
        // osgAnimation's software morph, drawn by fixed function.
        osg::ref_ptr<osg::Image> reference =
            renderAt(test::animationMorphScene(method).root.get(), GLMode::Compatibility, t);
        if (previous) checkMoved(*reference, *previous, t);
        previous = reference;
        for (GLMode mode : {GLMode::Compatibility, GLMode::Aliasing})
        {
            osg::ref_ptr<osg::Node> converted = osgDB::readRefNodeFile(file + ".morph");
            REQUIRE(converted);
            play(*converted);
            checkAlike(*renderAt(converted.get(), mode, t), *reference, t, mode, 3.0);
        }
    }
}

TEST_CASE("a RigGeometry whose source is an osgAnimation morph draws as before the conversion",
          "[render][MorphGeometry][animation]")
{
    for (GLMode mode : {GLMode::Compatibility, GLMode::Aliasing})
        for (double t : {0.4, 1.0})
        {
            osg::ref_ptr<osg::Image> before =
                renderAt(test::animationMorphScene(osgAnimation::MorphGeometry::NORMALIZED, true).root.get(), mode, t);
            test::AnimationMorphScene scene = test::animationMorphScene(osgAnimation::MorphGeometry::NORMALIZED, true);
            REQUIRE(convertAnimationMorphs(*scene.root).leftInRigs == 1);
            checkAlike(*renderAt(scene.root.get(), mode, t), *before, t, mode, 0.0);
        }
    // The morph shows through the rig: its two times differ.
    checkMoved(*renderAt(test::animationMorphScene(osgAnimation::MorphGeometry::NORMALIZED, true).root.get(),
                         GLMode::Compatibility, 1.0),
               *renderAt(test::animationMorphScene(osgAnimation::MorphGeometry::NORMALIZED, true).root.get(),
                         GLMode::Compatibility, 0.4),
               1.0);
}

TEST_CASE("osgAnimation's channels drive a MorphGeometry built by hand as the keys say, in both GL modes",
          "[render][MorphGeometry][animation]")
{
    // One RELATIVE target, "lift", driven through osgShaderFX::UpdateMorph by a channel named after it (keys
    // 0 at 0 s, 1 at 4 s, linear), against the same sphere with p0 + (t / 4) d computed here, drawn plainly.
    osg::ref_ptr<osg::Geometry> sphere = test::animationSphere(24, 48);
    const auto& base = *static_cast<const osg::Vec3Array*>(sphere->getVertexArray());
    osg::ref_ptr<osg::Vec3Array> lift = new osg::Vec3Array;
    for (const osg::Vec3& p : base) lift->push_back(osg::Vec3(0.4f * p.x(), 0.0f, 0.6f + 0.3f * p.z()));
    auto scene = [&]() {
        osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
        REQUIRE(m->addTarget(lift.get(), nullptr, MorphGeometry::RELATIVE, 0.0f, "lift") == 0);
        m->setWeightMode(MorphGeometry::ANIMATED);
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(m.get());
        osg::ref_ptr<UpdateMorph> update = new UpdateMorph("hand");
        update->addTarget("hand");
        geode->addUpdateCallback(update.get());
        osg::ref_ptr<osgAnimation::Animation> animation = new osgAnimation::Animation;
        animation->addChannel(test::floatChannel("lift", "hand", {{0, 0.0f}, {4, 1.0f}}));
        return test::playedUnder(geode.get(), animation.get());
    };
    osg::ref_ptr<osg::Image> previous;
    for (double t : {0.5, 1.5, 3.0})
    {
        osg::ref_ptr<osg::Geometry> plain = new osg::Geometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
        osg::ref_ptr<osg::Vec3Array> moved = new osg::Vec3Array;
        for (std::size_t v = 0; v < base.size(); ++v) moved->push_back(base[v] + (*lift)[v] * float(t / 4.0));
        plain->setVertexArray(moved.get());
        osg::ref_ptr<osg::Geode> plainGeode = new osg::Geode;
        plainGeode->addDrawable(plain.get());
        osg::ref_ptr<osg::Image> reference = renderAt(plainGeode.get(), GLMode::Compatibility, t);
        if (previous) checkMoved(*reference, *previous, t);
        previous = reference;
        for (GLMode mode : {GLMode::Compatibility, GLMode::Aliasing})
        {
            osg::ref_ptr<osg::Group> root = scene();
            checkAlike(*renderAt(root.get(), mode, t), *reference, t, mode, 3.0);
        }
    }
}
