/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * MorphGeometry under OSMesa. Positions are read back exactly: a debug
 * variant draws vertex v as a point at pixel v of an RGBA32F target, carrying
 * its morphed position as colour, and the test compares every vertex with
 * p0 + sum w_i d_i computed in double from the test's own arrays and its own
 * closed-form curve.
 */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "MorphScene.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osgDB/ReadFile>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::PixelFormat;

namespace {

const int kDebugWidth = 32;

struct Fixture
{
    osg::ref_ptr<osg::Vec3Array> base, big, up; // base; target 0 absolute (x2 on x); target 1 relative (+z)
};

Fixture makeArrays(unsigned int segments = 24)
{
    Fixture f;
    osg::ref_ptr<osg::Geometry> sphere = examples::createSphereGeometry(osg::Vec3(), 1.0f, segments, segments / 2);
    f.base = static_cast<osg::Vec3Array*>(sphere->getVertexArray());
    f.big = new osg::Vec3Array;
    f.up = new osg::Vec3Array;
    for (const osg::Vec3& p : *f.base)
    {
        f.big->push_back(osg::Vec3(2.0f * p.x(), p.y(), p.z()));
        f.up->push_back(osg::Vec3(0.1f * p.x(), 0.0f, 0.5f));
    }
    return f;
}

osg::ref_ptr<MorphGeometry> makeMorph(const Fixture& f)
{
    osg::ref_ptr<osg::Geometry> sphere = examples::createSphereGeometry(osg::Vec3(), 1.0f, 24, 12);
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    m->setVertexArray(new osg::Vec3Array(*f.base));
    REQUIRE(m->addTarget(f.big.get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f, "big") == 0);
    REQUIRE(m->addTarget(f.up.get(), nullptr, MorphGeometry::RELATIVE, 0.0f, "up") == 1);
    return m;
}

// The morphed position of every vertex, as the GPU computed it.
std::vector<osg::Vec3> renderPositions(MorphGeometry& morph, GLMode mode, double time)
{
    const unsigned int n = morph.getVertexArray()->getNumElements();
    const int height = int((n + kDebugWidth - 1) / kDebugWidth);
    osg::ref_ptr<MorphGeometry> points = new MorphGeometry(morph);
    points->removePrimitiveSet(0, points->getNumPrimitiveSets());
    points->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, n));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(points.get());
    osg::StateSet* ss = geode->getOrCreateStateSet();
    ss->setDefine("SFX_MORPH_DEBUG_POSITIONS");
    ss->addUniform(new osg::Uniform("sfx_debugSize", kDebugWidth, height));

    offscreen::RenderSettings settings;
    settings.width = kDebugWidth;
    settings.height = unsigned(height);
    settings.pixelFormat = PixelFormat::RGBA32F;
    settings.glMode = mode;
    settings.time = time;
    settings.clearColor = osg::Vec4(std::nanf(""), 0, 0, 0); // a vertex that is not drawn shows up
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(geode.get(), settings);
    INFO(renderer.error());
    REQUIRE(image.valid());
    std::vector<osg::Vec3> out;
    for (unsigned int v = 0; v < n; ++v)
    {
        const osg::Vec4 c = test::pixelAt(*image, int(v % kDebugWidth), int(v / kDebugWidth));
        out.push_back(osg::Vec3(c.r(), c.g(), c.b()));
    }
    return out;
}

double smoothstep(double e0, double e1, double x)
{
    const double t = std::min(std::max((x - e0) / (e1 - e0), 0.0), 1.0);
    return t * t * (3 - 2 * t);
}

// p0 + w0 (big - p0) + w1 up, in double.
double worstError(const Fixture& f, const std::vector<osg::Vec3>& got, double w0, double w1)
{
    double worst = 0.0;
    for (std::size_t v = 0; v < got.size(); ++v)
        for (int c = 0; c < 3; ++c)
        {
            const double p0 = (*f.base)[v][c];
            const double expected = p0 + w0 * (double((*f.big)[v][c]) - p0) + w1 * double((*f.up)[v][c]);
            const double d = std::fabs(double(got[v][c]) - expected);
            worst = std::max(worst, std::isfinite(d) ? d : 1e30);
        }
    return worst;
}

} // namespace

TEST_CASE("morphed positions match the CPU blend at set weights", "[render][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const Fixture f = makeArrays();
    osg::ref_ptr<MorphGeometry> m = makeMorph(f);
    const std::pair<double, double> weights[] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0.25}, {0.125, 0.875}, {1, 1}};
    for (const auto& w : weights)
    {
        m->setWeight(0, float(w.first));
        m->setWeight(1, float(w.second));
        const double worst = worstError(f, renderPositions(*m, mode, 0.0), w.first, w.second);
        INFO("weights " << w.first << ", " << w.second << ": worst " << worst);
        CHECK(worst < 2e-6);
    }
}

TEST_CASE("time-driven morphs follow the curve at its knees, also after 1e7 s", "[render][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const Fixture f = makeArrays();
    osg::ref_ptr<MorphGeometry> m = makeMorph(f);
    m->setWeight(0, 1.0f);
    m->setWeight(1, 0.5f);
    m->setWeightMode(MorphGeometry::TIME_DRIVEN);
    m->setPeriod(4.0);
    for (double t : {0.0, 0.5, 1.0, 2.0, 3.0, 3.75, 1e5 + 1.0, 1e7 + 1.0, 1e7 + 2.0})
    {
        const double phase = std::fmod(t, 4.0) / 4.0;
        const double curve = smoothstep(0, 0.5, phase) - smoothstep(0.5, 1, phase);
        const double worst = worstError(f, renderPositions(*m, mode, t), curve, 0.5 * curve);
        INFO("t = " << t << " s, curve " << curve << ": worst " << worst);
        CHECK(worst < 2e-6);
    }
}

TEST_CASE("a sequence walks the key shapes in order", "[render][MorphGeometry]")
{
    const Fixture f = makeArrays();
    osg::ref_ptr<MorphGeometry> m = makeMorph(f);
    m->setWeightMode(MorphGeometry::SEQUENCE);
    m->setCurve(MorphGeometry::LINEAR_ONE_WAY);
    m->setPeriod(2.0);
    // u = 2 t / period... with two targets u in [0, 2]: t = 0.5 -> u = 0.5 (halfway to target 0), t = 1.5 -> u = 1.5.
    CHECK(worstError(f, renderPositions(*m, GLMode::Compatibility, 0.5), 0.5, 0.0) < 2e-6);
    CHECK(worstError(f, renderPositions(*m, GLMode::Compatibility, 1.5), 0.5, 0.5) < 2e-6);
}

TEST_CASE("the bound reaches the target: a camera framing only the target shape sees it", "[render][MorphGeometry]")
{
    const Fixture f = makeArrays();
    osg::ref_ptr<osg::Geometry> sphere = examples::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    // A long bar along x: its tips at x = +-4, far outside the base sphere's bound.
    osg::ref_ptr<osg::Vec3Array> bar = new osg::Vec3Array;
    for (const osg::Vec3& p : *static_cast<osg::Vec3Array*>(m->getVertexArray()))
        bar->push_back(osg::Vec3(4.0f * p.x(), 0.3f * p.y(), 0.3f * p.z()));
    m->addTarget(bar.get(), nullptr, MorphGeometry::ABSOLUTE, 1.0f);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(m.get());

    offscreen::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.frameFromBound = false;
    // Looking at the tip from close by: the base sphere is wholly outside this view.
    settings.view = {osg::Vec3d(3.6, -1.5, 0.0), osg::Vec3d(3.6, 0.0, 0.0), osg::Vec3d(0, 0, 1)};
    settings.fovy = 20.0;
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(geode.get(), settings);
    REQUIRE(image.valid());
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
        {
            const osg::Vec4 c = test::pixelAt(*image, x, y);
            covered += c.r() + c.g() + c.b() > 0.05f;
        }
    // The bar's cross-section at x = 3.6 has radius 0.3 sqrt(1 - 0.81) = 0.13: at 1.5 away and
    // a 20 degree field of view that is about 0.33 of the image height across.
    INFO("covered " << covered << " pixels");
    CHECK(covered > 200);
    CHECK(m->getBoundingBox().xMax() >= 4.0f - 1e-4f);
}

TEST_CASE("the morph example matches its golden in both GL modes", "[render][MorphGeometry][golden]")
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = 128;
    settings.time = 1.0; // a quarter period: halfway between sphere and box
    osg::ref_ptr<osg::Node> scene = examples::createMorphScene();
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> compat = renderer.render(scene.get(), settings);
    REQUIRE(compat.valid());
    std::string report;
    CHECK(test::matchesGolden(*compat, "MorphGeometry/sphere_to_box", test::Tolerance(), report));
    INFO(report);
    settings.glMode = GLMode::Aliasing;
    osg::ref_ptr<osg::Image> aliasing = renderer.render(scene.get(), settings);
    REQUIRE(aliasing.valid());
    test::Tolerance tight;
    tight.maxDelta = 1.0;
    tight.meanDelta = 0.05;
    CHECK(test::compareImages(*aliasing, *compat, tight).passed);

    osg::ref_ptr<osg::Node> loaded = osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/morph.osgt");
    REQUIRE(loaded.valid());
    settings.glMode = GLMode::Compatibility;
    osg::ref_ptr<osg::Image> fromFile = renderer.render(loaded.get(), settings);
    REQUIRE(fromFile.valid());
    // The file stores floats with 7 digits: a rounding step at most.
    CHECK(test::compareImages(*fromFile, *compat, tight).passed);
}
