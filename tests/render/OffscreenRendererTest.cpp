/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"
#include "TestShaders.h"

#include <offscreen/OffscreenRenderer.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/NodeCallback>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

using test::renderOrFail;

offscreen::RenderSettings small()
{
    offscreen::RenderSettings settings;
    settings.width = 96;
    settings.height = 64;
    return settings;
}

} // namespace

TEST_CASE("renders are independent of each other and of the mode used before", "[render][OffscreenRenderer]")
{
    osg::ref_ptr<osg::Node> scene = scenes::createDiffuseSphere();
    offscreen::RenderSettings compat = small(), aliasing = small();
    aliasing.glMode = GLMode::Aliasing;

    osg::ref_ptr<osg::Image> first = renderOrFail(scene.get(), compat);
    osg::ref_ptr<osg::Image> between = renderOrFail(scene.get(), aliasing);
    osg::ref_ptr<osg::Image> again = renderOrFail(scene.get(), compat);
    REQUIRE(first->s() == 96);
    REQUIRE(first->t() == 64);
    const test::Tolerance none = test::Tolerance::identical();
    CHECK(test::compareImages(*again, *first, none).passed);
    CHECK(test::compareImages(*between, *first, test::Tolerance()).passed);
}

TEST_CASE("each frame's simulation time reaches the shaders", "[render][OffscreenRenderer]")
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 1.0f, 32, 16).get());
    geode->getOrCreateStateSet()->setAttributeAndModes(
        test::createTestProgram("Passthrough.vert", "SimulationTime.frag").get());

    offscreen::RenderSettings settings = small();
    settings.glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    settings.time = 3.25;
    settings.warmupFrames = 3;
    osg::ref_ptr<osg::Image> image = renderOrFail(geode.get(), settings);
    // The frame read back is the last one, at t = 3.25: (fract(3.25), fract(0.325)).
    const test::Probe centre = test::probe(*image, 48, 32, osg::Vec4(0.25f, 0.325f, 0.0f, 1.0f));
    INFO(centre.summary());
    CHECK(centre.passed);
}

TEST_CASE("each frame's wall time and CPU time are recorded", "[render][OffscreenRenderer]")
{
    offscreen::RenderSettings settings = small();
    settings.warmupFrames = 4;
    // Each frame's update sleeps 50 ms: wall time the process spends without using the CPU.
    osg::ref_ptr<osg::Group> scene = new osg::Group;
    scene->addChild(scenes::createDiffuseSphere().get());
    struct Sleep : osg::NodeCallback
    {
        void operator()(osg::Node* node, osg::NodeVisitor* nv) override
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            traverse(node, nv);
        }
    };
    scene->setUpdateCallback(new Sleep);
    offscreen::OffscreenRenderer renderer;
    REQUIRE(renderer.render(scene.get(), settings));
    const std::vector<double>& wall = renderer.frameSeconds();
    const std::vector<double>& cpu = renderer.frameCpuSeconds();
    REQUIRE(wall.size() == 5);
    REQUIRE(cpu.size() == 5);
    // The process's threads run on at most every core at once: a frame's CPU time is at most the cores
    // times its wall time (and a clock read once, not a difference, would be the whole run's).
    const double cores = std::max(1u, std::thread::hardware_concurrency());
    double total = 0.0;
    for (std::size_t i = 0; i < cpu.size(); ++i)
    {
        INFO("frame " << i << ": " << wall[i] << " s wall, " << cpu[i] << " s CPU");
        CHECK(std::isfinite(cpu[i]));
        CHECK(cpu[i] >= 0.0);
        CHECK(cpu[i] <= cores * wall[i] + 1e-3);
        CHECK(wall[i] >= 0.05);
        if (i > 0) CHECK(cpu[i] < wall[i] - 0.025); // not the wall time again (the first frame compiles)
        total += cpu[i];
    }
    CHECK(total > 0.0);
}

TEST_CASE("default framing fits the scene's bound in the field of view", "[render][OffscreenRenderer]")
{
    osg::ref_ptr<osg::Node> scene = scenes::createDiffuseSphere();
    offscreen::RenderSettings settings;
    settings.width = settings.height = 200;
    osg::ref_ptr<osg::Image> image = renderOrFail(scene.get(), settings);

    // Closed form: the camera stands R / sin(fovy/2) from the bound's centre
    // (R: the bound's radius); the unit sphere's silhouette then has an
    // angular radius asin(1/d) and spans tan(asin(1/d)) / tan(fovy/2) of half the image.
    const double halfFovy = osg::DegreesToRadians(settings.fovy) / 2.0;
    const double d = scene->getBound().radius() / std::sin(halfFovy);
    const double expectedRadiusPx = 100.0 * std::tan(std::asin(1.0 / d)) / std::tan(halfFovy);

    int covered = 0;
    for (int x = 0; x < 200; ++x)
    {
        const osg::Vec4 c = test::pixelAt(*image, x, 100);
        if (c.r() + c.g() + c.b() > 3.0f / 255.0f) ++covered;
    }
    INFO("covered " << covered << " pixels of the middle row, expected " << 2.0 * expectedRadiusPx);
    CHECK(std::fabs(covered - 2.0 * expectedRadiusPx) <= 2.0);
}

TEST_CASE("bad render requests give an error, not an image", "[render][OffscreenRenderer]")
{
    offscreen::OffscreenRenderer renderer;
    offscreen::RenderSettings settings = small();
    CHECK_FALSE(renderer.render(nullptr, settings).valid());
    CHECK(renderer.error() == "no scene to render");

    settings.width = 0;
    CHECK_FALSE(renderer.render(scenes::createDiffuseSphere().get(), settings).valid());
    CHECK(renderer.error().find("image size 0x64") != std::string::npos);

    settings.width = 100000;
    CHECK_FALSE(renderer.render(scenes::createDiffuseSphere().get(), settings).valid());
}
