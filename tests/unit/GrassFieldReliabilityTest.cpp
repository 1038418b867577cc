/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField on stiff and hostile input: huge areas, far coordinates, waves that overflow, cycles, images
 * without pixels, integers and floats in files, setters after realize, and what builds the field. */
#include "EveryProperty.h"
#include "NotifyCapture.h"
#include "SerializerRoundTrip.h"
#include "TestGeometry.h"
#include "UniformSnapshot.h"

#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/TextureBuffer>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <vector>

using osgShaderFX::GrassField;
using osgShaderFX::test::NotifyCapture;
namespace test = osgShaderFX::test;
using osgShaderFX::test::quad;

namespace {

/// How many builds `action` makes, as the fields' INFO log reports them ("GrassField: built N objects").
int buildsDuring(const std::function<void()>& action)
{
    const osg::NotifySeverity level = osg::getNotifyLevel();
    osg::setNotifyLevel(osg::INFO);
    int builds = 0;
    {
        NotifyCapture capture;
        action();
        const std::string& text = capture.text();
        for (std::size_t at = text.find("GrassField: built "); at != std::string::npos;
             at = text.find("GrassField: built ", at + 1))
            ++builds;
    }
    osg::setNotifyLevel(level);
    return builds;
}

osg::ref_ptr<osg::Node> readField(const std::string& body)
{
    return test::readNodeFromString("#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\n"
                                    "osgShaderFX::GrassField {\n  UniqueID 1\n" +
                                        body + "}\n",
                                    "Ascii");
}

} // namespace

TEST_CASE("a disabled field builds nothing", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setEnabled(false);
    osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
        new osgUtil::LineSegmentIntersector(osg::Vec3(1, 1, 10), osg::Vec3(1, 1, -10));
    osgUtil::IntersectionVisitor visitor(ray.get());
    CHECK(buildsDuring([&] { f->accept(visitor); }) == 0);
    CHECK_FALSE(ray->containsIntersections()); // not even the ground quad
    // The count sees a build where there is one.
    f->setEnabled(true);
    CHECK(buildsDuring([&] { f->build(); }) == 1);
}

TEST_CASE("the tile grid costs what the objects cost: a huge area in small tiles builds its few blades",
          "[GrassField][reliability]")
{
    // +-30000 m in tiles of 0.5 m is 1.44e10 cells: an array per cell threw std::bad_alloc, +-5000 m took
    // 3.1 GB. Only the cells that hold objects are tiles.
    for (float half : {5000.0f, 30000.0f, 1e6f})
    {
        INFO(half);
        osg::ref_ptr<GrassField> f = new GrassField;
        f->setAreaMin(osg::Vec2(-half, -half));
        f->setAreaMax(osg::Vec2(half, half));
        f->setTileSize(0.5f);
        f->setCount(6000);
        REQUIRE_NOTHROW(f->build());
        CHECK(f->getNumObjects() == 6000);
        CHECK(f->getNumTiles() <= 6000u);
        CHECK(f->getNumTiles() >= 5900u); // nearly every blade alone in its cell
        // The tiles partition the objects (8 corners each), and each tile is one cell's worth across: the
        // 64-bit cell numbers did not wrap.
        unsigned int objects = 0;
        for (unsigned int t = 0; t < f->getNumTiles(); ++t)
        {
            osg::Geometry* tile = f->getTileGeometry(t);
            const osg::BoundingBox& box = tile->getBoundingBox();
            CHECK(box.xMax() - box.xMin() < 2.0f);
            objects += tile->getPrimitiveSet(0)->getNumIndices() / 8;
        }
        CHECK(objects == 6000u);
    }
}

TEST_CASE("coordinates a float cannot place a blade at are refused: area and ground height beyond 1e6 m",
          "[GrassField][reliability]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    NotifyCapture capture;
    f->setAreaMax(osg::Vec2(1e30f, 10.0f));
    CHECK(f->getAreaMax() == osg::Vec2(10.0f, 10.0f));
    CHECK(capture.contains("GrassField: AreaMax (1e+30, 10) must be finite and within +-1e6 m"));
    f->setAreaMin(osg::Vec2(-10.0f, -2e6f));
    CHECK(f->getAreaMin() == osg::Vec2(-10.0f, -10.0f));
    f->setGroundHeight(1e30f);
    CHECK(f->getGroundHeight() == 0.0f);
    CHECK(capture.contains("GrassField: GroundHeight 1e+30 must be finite and within +-1e6 m"));
    f->setGroundHeight(-1e6f);
    CHECK(f->getGroundHeight() == -1e6f);
    CHECK(std::isfinite(f->getBound().radius()));
}

TEST_CASE("waves whose float arithmetic cannot stay finite are dropped by name", "[GrassField][reliability]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    NotifyCapture capture;
    GrassField::Wave tiny, fast, tall, ok;
    tiny.wavelength = 1e-40f; // 2 pi / 1e-40 is infinite in float
    fast.frequency = 1e30f;
    tall.amplitude = 1e20f;
    f->setWaves({tiny, fast, tall, ok});
    REQUIRE(f->getWaves().size() == 1);
    CHECK(f->getWaves()[0].wavelength == ok.wavelength);
    CHECK(capture.contains("wave 0 (amplitude 0.3, frequency 0.5, wavelength 9.99995e-41, phase 0)"));
    CHECK(capture.contains("wave 1 (amplitude 0.3, frequency 1e+30"));
    CHECK(capture.contains("wave 2 (amplitude 1e+20"));
    for (double phase : f->wavePhases(1e7)) CHECK(std::isfinite(phase));
}

TEST_CASE("a ground node that is the field or holds it is refused, a cycle made later is survived",
          "[GrassField][reliability]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(50);
    NotifyCapture capture;
    f->setGroundNode(f.get());
    CHECK(f->getGroundNode() == nullptr);
    CHECK(capture.contains("GrassField: GroundNode '' is the field itself or holds it"));
    osg::ref_ptr<osg::Group> parent = new osg::Group;
    osg::ref_ptr<osg::Group> grand = new osg::Group;
    grand->setName("grand");
    grand->addChild(parent.get());
    parent->addChild(f.get());
    f->setGroundNode(grand.get());
    CHECK(f->getGroundNode() == nullptr);
    CHECK(capture.contains("GroundNode 'grand' is the field itself or holds it"));

    // Made behind the setter's back: the ground first, the field put under it afterwards.
    osg::ref_ptr<osg::Group> ground = new osg::Group;
    ground->addChild(quad(0.0f, 0.0f, true).get());
    osg::ref_ptr<GrassField> g = new GrassField;
    g->setCount(50);
    g->setGroundNode(ground.get());
    ground->addChild(g.get());
    capture.clear();
    const osg::BoundingSphere bound = ground->getBound(); // recursed until the stack overflowed
    CHECK(bound.valid());
    CHECK(std::isfinite(bound.radius()));
    g->build(); // its rays onto the ground reach the field again: no recursion, no deadlock
    CHECK(g->getNumObjects() == 50);
    osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
        new osgUtil::LineSegmentIntersector(osg::Vec3(1, 1, 10), osg::Vec3(1, 1, -10));
    osgUtil::IntersectionVisitor visitor(ray.get());
    ground->accept(visitor);
    CHECK(ray->containsIntersections());
    // One message for the field, however many bounds, builds and traversals met the cycle.
    std::size_t messages = 0;
    for (std::size_t at = capture.text().find("reached again from below itself"); at != std::string::npos;
         at = capture.text().find("reached again from below itself", at + 1))
        ++messages;
    CHECK(messages == 1);
    ground->removeChild(g.get());
}

TEST_CASE("a field on a ground node is bounded by the ground's box within the area", "[GrassField]")
{
    // A flat 12 m x 12 m ground at z = 0: objects stand on it, within reach (the tallest blade swayed
    // as far as it goes, plus the widest blade) of the rectangle, up to the tallest blade. Its bounding
    // sphere (8.5 m) is as tall as it is wide; a box made from that sphere gave a 16 m radius.
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-6, -6));
    f->setAreaMax(osg::Vec2(6, 6));
    f->setGroundNode(quad(0.0f, 0.0f, true, 6.0f).get());
    const float reach = f->getHeightRange().y() * 0.985f + f->getWidthRange().y();
    const float half = 6.0f + reach, top = f->getHeightRange().y();
    const float expected = 0.5f * std::sqrt(4.0f * half * half + 4.0f * half * half + top * top);
    const osg::BoundingSphere b = f->getBound();
    CHECK(b.radius() == Approx(expected).epsilon(1e-4));
    CHECK(b.center().z() == Approx(top * 0.5f).margin(1e-4));

    SECTION("a ground larger than the area: the area bounds it")
    {
        f->setGroundNode(quad(0.0f, 0.0f, true, 20.0f).get());
        CHECK(f->getBound().radius() == Approx(expected).epsilon(1e-4));
    }
}

TEST_CASE("a grass image without pixels is refused, never read", "[GrassField][reliability]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    NotifyCapture capture;
    osg::ref_ptr<osg::Image> empty = new osg::Image;
    empty->setFileName("empty.png");
    // RGBA8, 64x64, but no data: createCoverageMipmaps read through a null pointer.
    empty->setImage(64, 64, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, nullptr, osg::Image::NO_DELETE);
    f->setGrassImage(empty.get());
    CHECK(f->getGrassImage() == nullptr);
    CHECK(capture.contains("GrassField: GrassImage 'empty.png' has no pixels (64x64, data null)"));
    CHECK(GrassField::createCoverageMipmaps(*empty, 0.5f) == nullptr);
    // An image whose pixels go after it was set: the procedural blades are drawn instead.
    osg::ref_ptr<osg::Image> later = new osg::Image;
    later->allocateImage(64, 64, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    f->setGrassImage(later.get());
    CHECK(f->getGrassImage() == later.get());
    later->setImage(64, 64, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, nullptr, osg::Image::NO_DELETE);
    capture.clear();
    REQUIRE_NOTHROW(f->build());
    CHECK(capture.contains("has no pixels now; drawing the procedural blades"));
}

TEST_CASE("nothing but the cull, build() or an intersection builds: not a plain visitor, a bound or a write",
          "[GrassField][reliability]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-5000.0f, -5000.0f));
    f->setAreaMax(osg::Vec2(5000.0f, 5000.0f));
    f->setDensity(1.0f); // 1e8 wanted, 16.8 million at most: gigabytes when osgconv built it
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(f.get());
    std::string written;
    CHECK(buildsDuring([&] {
              CHECK(std::isfinite(root->getBound().radius()));
              osg::NodeVisitor all(osg::NodeVisitor::TRAVERSE_ALL_CHILDREN);
              root->accept(all);
              written = test::writeNodeOrFail(*root, "Ascii");
          }) == 0);
    CHECK(written.find("osgShaderFX::GrassField") != std::string::npos);
}

TEST_CASE("integers in a file are integers, range-checked: Count and Seed without float casts",
          "[GrassField][serializer][reliability]")
{
    NotifyCapture capture;
    struct Case
    {
        const char* text;
        const char* message;
    };
    for (const Case& c : {Case{"Count 4294967296\n", "property Count: '4294967296' is outside 0..4294967295"},
                          Case{"Count -1\n", "property Count: '-1' is outside 0..4294967295"},
                          Case{"Count 99999999999\n", "property Count: '99999999999' is outside 0..4294967295"},
                          Case{"Count 2.5\n", "property Count: '2.5' is not a valid value"},
                          Case{"Seed -5\n", "property Seed: '-5' is outside 0..4294967295"}})
    {
        INFO(c.text);
        capture.clear();
        osg::ref_ptr<osg::Node> node = readField(c.text);
        auto* f = dynamic_cast<GrassField*>(node.get());
        REQUIRE(f != nullptr);
        INFO(capture.text());
        CHECK(capture.contains(c.message));
        CHECK(f->getCount() == 2000);
        CHECK(f->getSeed() == 1u);
    }
    // A seed above 2^31 was written as a negative int.
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setSeed(3000000000u);
    const std::string text = test::writeNodeOrFail(*f, "Ascii");
    CHECK(text.find("Seed 3000000000") != std::string::npos);
    for (const char* type : {"Ascii", "Binary"})
    {
        osg::ref_ptr<osg::Node> back = test::roundTrip(*f, type);
        auto* r = dynamic_cast<GrassField*>(back.get());
        REQUIRE(r != nullptr);
        CHECK(r->getSeed() == 3000000000u);
    }
    // 16777216 (the limit) reads; one more is refused by the setter, with the right numbers.
    capture.clear();
    osg::ref_ptr<osg::Node> over = readField("Count 16777217\n");
    CHECK(capture.contains("Count 16777217 refused: the limit is 16777216 objects"));
}

TEST_CASE("floats are written with all their digits and read back exactly", "[GrassField][serializer][reliability]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMax(osg::Vec2(10.123456789f, 1.0f / 3.0f));
    f->setWindStrength(0.1f);
    GrassField::Wave w;
    w.wavelength = 7.0f / 3.0f;
    w.phase = 0.1f;
    f->setWaves({w});
    for (const char* type : {"Ascii", "Binary"})
    {
        osg::ref_ptr<osg::Node> back = test::roundTrip(*f, type);
        auto* r = dynamic_cast<GrassField*>(back.get());
        REQUIRE(r != nullptr);
        CHECK(r->getAreaMax() == f->getAreaMax());
        CHECK(r->getWindStrength() == 0.1f);
        REQUIRE(r->getWaves().size() == 1);
        CHECK(r->getWaves()[0].wavelength == 7.0f / 3.0f);
        CHECK(r->getWaves()[0].phase == 0.1f);
    }
}

TEST_CASE("field setters after realize change no STATIC uniform in place", "[GrassField][reliability][threading]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(200);
    auto fieldState = [&f]() -> const osg::StateSet* {
        osg::Geometry* tile = f->getTileGeometry(0); // builds
        return tile && tile->getNumParents() > 0 ? tile->getParent(0)->getStateSet() : nullptr;
    };
    const std::vector<std::pair<const char*, std::function<void(GrassField&)>>> setters = {
        {"setWindStrength", [](GrassField& g) { g.setWindStrength(2.0f); }},
        {"setWindDirection", [](GrassField& g) { g.setWindDirection(osg::Vec2(0.0f, 1.0f)); }},
        {"setColorShift", [](GrassField& g) { g.setColorShift(0.1f); }},
        {"setAlphaCutoff", [](GrassField& g) { g.setAlphaCutoff(0.3f); }},
        {"setFadeRange", [](GrassField& g) { g.setFadeRange(osg::Vec2(5.0f, 9.0f)); }},
        {"setTaylorOrder", [](GrassField& g) { g.setTaylorOrder(9); }},
        {"setWidthRange", [](GrassField& g) { g.setWidthRange(osg::Vec2(0.1f, 0.2f)); }},
    };
    osgShaderFX::test::checkSettersChangeNoStaticUniform<GrassField>(
        *f, [&fieldState](GrassField&) { return fieldState(); }, setters);
}

TEST_CASE("a range so narrow that its step is infinite quantises to its ends, never converts infinity",
          "[GrassField][reliability]")
{
    // Width 0 .. 1e-40 m: the step is 1e-40 / 2047, subnormal, and its inverse infinite. Found by fuzzing
    // (UndefinedBehaviorSanitizer: inf converted to unsigned int); the input replays from
    // tests/fuzz/crashes/plugin/narrow-range-quantise.osgb.
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(64);
    f->setWidthRange(osg::Vec2(0.0f, 1e-40f));
    REQUIRE(f->getWidthRange().y() > 0.0f);
    REQUIRE(f->getNumObjects() == 64);
    for (unsigned int i = 0; i < 64; ++i)
    {
        osg::Vec4 root, size;
        f->getObject(i, root, size);
        CHECK(size.x() >= 0.0f);
        CHECK(size.x() <= 2e-40f); // subnormal steps round: within one step of the end
    }
}
