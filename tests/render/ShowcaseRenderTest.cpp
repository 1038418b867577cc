/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The showcase (ShowcaseScene.h, examples/data/showcase.osgt): the file is the scene the code builds, and
 * all three effects are on screen in it, from the home view the README's first command renders.
 */
#include "ImageCompare.h"
#include "RenderHelpers.h"
#include "ShowcaseScene.h"

#include <offscreen/OffscreenRenderer.h>

#include <catch2/catch.hpp>

#include <osgDB/ReadFile>

#include <string>

namespace test = osgShaderFX::test;
using osgShaderFX::offscreen::RenderSettings;

namespace {

RenderSettings showcaseView()
{
    RenderSettings settings;
    settings.width = 200;
    settings.height = 150;
    settings.time = 2.0;
    return settings; // framed from the bound, as osgviewer's home view and the README's render
}

} // namespace

TEST_CASE("the showcase file renders as the scene built in code", "[render][Showcase]")
{
    osg::ref_ptr<osg::Node> loaded =
        osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/showcase.osgt");
    REQUIRE(loaded.valid());
    osg::ref_ptr<osg::Image> fromFile = test::renderOrFail(loaded.get(), showcaseView());
    osg::ref_ptr<osg::Image> built =
        test::renderOrFail(osgShaderFX::scenes::createShowcaseScene().get(), showcaseView());
    // The file keeps OSG's 6 significant digits of the terrain's vertices: a blade rooted a few
    // micrometres off may cover a pixel differently (measured: max 26 in one channel, mean 0.001, 0.007%
    // of the pixels).
    test::Tolerance tolerance;
    tolerance.maxDelta = 64.0;
    tolerance.meanDelta = 0.05;
    tolerance.maxFractionOver = 0.001;
    const test::Comparison c = test::compareImages(*fromFile, *built, tolerance);
    INFO(c.summary());
    CHECK(c.passed);
}

TEST_CASE("the showcase shows grass, the gold ornaments and the steel morph", "[render][Showcase]")
{
    osg::ref_ptr<osg::Image> image =
        test::renderOrFail(osgShaderFX::scenes::createShowcaseScene().get(), showcaseView());
    int green = 0, gold = 0, steel = 0;
    for (int y = 0; y < image->t(); ++y)
        for (int x = 0; x < image->s(); ++x)
        {
            const osg::Vec4 c = test::pixelAt(*image, x, y);
            green += c.g() > c.r() + 0.05f && c.g() > c.b() + 0.05f;
            gold += c.r() > 0.3f && c.r() > c.g() && c.g() > c.b() + 0.1f;   // diffuse (0.75, 0.52, 0.12)
            steel += c.b() > c.r() + 0.05f && c.b() > 0.2f && c.g() > c.r(); // diffuse (0.25, 0.32, 0.45)
        }
    const double n = double(image->s()) * image->t();
    INFO("green " << green / n << ", gold " << gold / n << ", steel " << steel / n);
    // Measured at 200 x 150: green 0.126, gold 0.016, steel 0.014.
    CHECK(green / n > 0.08);
    CHECK(gold / n > 0.01);
    CHECK(steel / n > 0.005);
}
