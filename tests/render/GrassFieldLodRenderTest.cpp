/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's distance LOD under OSMesa: far off, half the blades twice as wide per doubling of the distance
 * keep the grass's coverage. The frame of a field seen from afar with LodDistance against the same field drawn
 * whole: the fraction of pixels drawn, and the difference of 8x8-pixel block means, within the bounds the
 * README states (Distance LOD); near the eye, inside LodDistance, the frames are identical.
 */
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace osgShaderFX;

namespace {

osg::ref_ptr<GrassField> field(float lodDistance)
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-20, -20));
    f->setAreaMax(osg::Vec2(20, 20));
    f->setCount(24000); // 15 per m^2, the benchmark's density
    f->setWindStrength(0.0f);
    f->setGroundMode(GrassField::GROUND_OFF);
    f->setLodDistance(lodDistance);
    return f;
}

double drawn(const osg::Image& image)
{
    int n = 0;
    for (int y = 0; y < image.t(); ++y)
        for (int x = 0; x < image.s(); ++x)
        {
            const unsigned char* p = image.data(x, y);
            n += (p[0] | p[1] | p[2]) != 0;
        }
    return double(n) / (image.s() * image.t());
}

// The mean over 8x8 blocks of the largest channel's |a - b| of the blocks' means, /255.
double blockDifference(const osg::Image& a, const osg::Image& b)
{
    double sum = 0.0;
    int blocks = 0;
    for (int y = 0; y + 8 <= a.t(); y += 8)
        for (int x = 0; x + 8 <= a.s(); x += 8, ++blocks)
        {
            double worst = 0.0;
            for (int c = 0; c < 3; ++c)
            {
                double d = 0.0;
                for (int j = 0; j < 8; ++j)
                    for (int i = 0; i < 8; ++i) d += double(a.data(x + i, y + j)[c]) - b.data(x + i, y + j)[c];
                worst = std::max(worst, std::fabs(d) / 64.0);
            }
            sum += worst;
        }
    return sum / blocks / 255.0;
}

} // namespace

TEST_CASE("far off, fewer and wider blades keep the grass's coverage", "[render][GrassField][lod]")
{
    // 30 degrees above, 110 m from the centre (the tiles 90..130 m away): with LodDistance 40 every tile is past
    // 2 x 40 m and draws a quarter of its blades, 4 times as wide; with 20, past 4 x 20 m, an eighth, 8 times.
    const double e = osg::DegreesToRadians(30.0);
    offscreen::RenderSettings s = test::viewFrom(offscreen::GLMode::Compatibility,
                                                 osg::Vec3d(0.0, -110.0 * std::cos(e), 110.0 * std::sin(e)), 256);
    s.headlight = false;
    osg::ref_ptr<osg::Image> whole = test::renderOrFail(field(0.0f).get(), s);
    for (float lodDistance : {40.0f, 20.0f})
    {
        osg::ref_ptr<osg::Image> far = test::renderOrFail(field(lodDistance).get(), s);
        const double a = drawn(*whole), b = drawn(*far);
        INFO("LodDistance " << lodDistance << ": drawn: whole " << a << ", with LOD " << b << "; 8x8 block difference "
                            << blockDifference(*far, *whole) * 255.0 << "/255");
        REQUIRE(a > 0.05);
        CHECK(std::fabs(b - a) <= 0.1 * a);
        CHECK(blockDifference(*far, *whole) <= 4.0 / 255.0);
        // Not the same frame: the far blades are others, and wider.
        const test::Comparison differs = test::compareImages(*far, *whole, test::Tolerance::identical());
        CHECK(differs.fractionOver > 0.01);
    }

    // Inside LodDistance every blade is drawn as it is whole.
    osg::ref_ptr<osg::Image> near = test::renderOrFail(field(1000.0f).get(), s);
    const test::Comparison same = test::compareImages(*near, *whole, test::Tolerance::identical());
    INFO(same.summary());
    CHECK(same.passed);
}
