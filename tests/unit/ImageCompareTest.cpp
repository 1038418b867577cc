/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "ImageCompare.h"

#include <catch2/catch.hpp>

#include <osgDB/FileUtils>

#include <cmath>
#include <cstdlib>
#include <limits>

using namespace osgShaderFX::test;

namespace {

osg::ref_ptr<osg::Image> solid(int w, int h, unsigned char r, unsigned char g, unsigned char b)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            unsigned char* p = image->data(x, y);
            p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
        }
    return image;
}

osg::ref_ptr<osg::Image> solidFloat(int w, int h, float value)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(w, h, 1, GL_RGBA, GL_FLOAT);
    float* p = reinterpret_cast<float*>(image->data());
    for (int i = 0; i < w * h * 4; ++i) p[i] = value;
    return image;
}

// Clears OSGSHADERFX_UPDATE_GOLDEN while a test runs, so a developer's
// update run cannot overwrite a golden with a test's deliberately wrong image.
class NoGoldenUpdate
{
public:
    NoGoldenUpdate()
    {
        const char* value = std::getenv("OSGSHADERFX_UPDATE_GOLDEN");
        if (value) _saved = value, _had = true;
        unsetenv("OSGSHADERFX_UPDATE_GOLDEN");
    }
    ~NoGoldenUpdate()
    {
        if (_had) setenv("OSGSHADERFX_UPDATE_GOLDEN", _saved.c_str(), 1);
    }

private:
    std::string _saved;
    bool _had = false;
};

} // namespace

TEST_CASE("identical images compare equal", "[ImageCompare]")
{
    const Comparison c = compareImages(*solid(16, 8, 10, 20, 30), *solid(16, 8, 10, 20, 30), Tolerance());
    CHECK(c.passed);
    CHECK(c.maxDelta[0] == 0.0);
    CHECK(c.meanDelta == 0.0);
    CHECK(c.fractionOver == 0.0);
}

TEST_CASE("the comparator rejects a wrong image", "[ImageCompare]")
{
    osg::ref_ptr<osg::Image> expected = solid(32, 32, 100, 100, 100);

    SECTION("a different colour everywhere")
    {
        const Comparison c = compareImages(*solid(32, 32, 140, 100, 100), *expected, Tolerance());
        CHECK_FALSE(c.passed);
        CHECK(c.maxDelta[0] == Approx(40.0));
        CHECK(c.maxDelta[1] == 0.0);
        CHECK(c.meanDelta == Approx(40.0 / 3.0));
        CHECK(c.fractionOver == 1.0);
    }
    SECTION("one pixel far off fails on the maximum alone")
    {
        osg::ref_ptr<osg::Image> actual = solid(32, 32, 100, 100, 100);
        actual->data(5, 7)[2] = 120;
        const Comparison c = compareImages(*actual, *expected, Tolerance());
        CHECK_FALSE(c.passed);
        CHECK(c.maxDelta[2] == Approx(20.0));
        CHECK(c.fractionOver == Approx(1.0 / 1024.0));
    }
    SECTION("a few pixels slightly over the threshold fail on their fraction")
    {
        osg::ref_ptr<osg::Image> actual = solid(32, 32, 100, 100, 100);
        for (int x = 0; x < 3; ++x) actual->data(x, 0)[0] = 106; // 3 of 1024 pixels > 5, each within max 8
        const Comparison c = compareImages(*actual, *expected, Tolerance());
        CHECK_FALSE(c.passed);
        CHECK(c.fractionOver == Approx(3.0 / 1024.0));
    }
    SECTION("a size mismatch")
    {
        CHECK_FALSE(compareImages(*solid(32, 16, 100, 100, 100), *expected, Tolerance()).passed);
    }
    SECTION("NaN in a float render never passes")
    {
        osg::ref_ptr<osg::Image> actual = solidFloat(32, 32, 100.0f / 255.0f);
        reinterpret_cast<float*>(actual->data(3, 3))[1] = std::numeric_limits<float>::quiet_NaN();
        CHECK_FALSE(compareImages(*actual, *expected, Tolerance()).passed);
    }
}

TEST_CASE("differences inside the tolerance pass", "[ImageCompare]")
{
    const Comparison c = compareImages(*solid(32, 32, 101, 100, 100), *solid(32, 32, 100, 100, 100), Tolerance());
    CHECK(c.passed);
    CHECK(c.maxDelta[0] == Approx(1.0));
    CHECK(c.meanDelta == Approx(1.0 / 3.0));

    // Off by one in two channels everywhere: mean 2/3 is over the default 0.5.
    const Comparison two = compareImages(*solid(32, 32, 101, 99, 100), *solid(32, 32, 100, 100, 100), Tolerance());
    CHECK_FALSE(two.passed);
    Tolerance loose;
    loose.meanDelta = 1.0;
    CHECK(compareImages(*solid(32, 32, 101, 99, 100), *solid(32, 32, 100, 100, 100), loose).passed);
}

TEST_CASE("a failed golden check writes actual, expected and diff images", "[ImageCompare]")
{
    NoGoldenUpdate guard;
    std::string report;
    // The reviewed sphere golden against a black image: must fail.
    const bool matched = matchesGolden(*solid(128, 128, 0, 0, 0), "DiffuseSphere/sphere", Tolerance(), report);
    INFO(report);
    CHECK_FALSE(matched);
    const std::string folder = outputFolder("DiffuseSphere/sphere");
    CHECK(osgDB::fileExists(folder + "/actual.png"));
    CHECK(osgDB::fileExists(folder + "/expected.png"));
    CHECK(osgDB::fileExists(folder + "/diff.png"));

    SECTION("a golden that does not exist fails too, keeping the actual image for review")
    {
        CHECK_FALSE(matchesGolden(*solid(8, 8, 1, 2, 3), "Missing/never_reviewed", Tolerance(), report));
        CHECK(osgDB::fileExists(outputFolder("Missing/never_reviewed") + "/actual.png"));
    }
}

TEST_CASE("probe compares a pixel or the mean of a region within 3/255 by default", "[ImageCompare]")
{
    osg::ref_ptr<osg::Image> image = solid(8, 8, 51, 102, 153);
    CHECK(probe(*image, 4, 4, osg::Vec4(0.2f, 0.4f, 0.6f, 1.0f)).passed);
    CHECK(probe(*image, 4, 4, osg::Vec4(0.2f + 2.9f / 255.0f, 0.4f, 0.6f, 1.0f)).passed);
    CHECK_FALSE(probe(*image, 4, 4, osg::Vec4(0.2f + 3.5f / 255.0f, 0.4f, 0.6f, 1.0f)).passed);

    image->data(4, 4)[0] = 51 + 9; // the region's mean moves by 1/255
    CHECK_FALSE(probe(*image, 4, 4, osg::Vec4(0.2f, 0.4f, 0.6f, 1.0f)).passed);
    const Probe region = probe(*image, 4, 4, osg::Vec4(0.2f, 0.4f, 0.6f, 1.0f), 3.0 / 255.0, 1);
    CHECK(region.passed);
    CHECK(region.maxDelta == Approx(1.0 / 255.0).margin(1e-6));
    CHECK_FALSE(probe(*image, 100, 100, osg::Vec4()).passed); // outside the image
}

TEST_CASE("the non-finite scan finds every NaN and Inf texel", "[ImageCompare]")
{
    osg::ref_ptr<osg::Image> image = solidFloat(16, 16, 0.5f);
    CHECK(scanNonFinite(*image).clean());

    reinterpret_cast<float*>(image->data(2, 3))[0] = std::numeric_limits<float>::quiet_NaN();
    reinterpret_cast<float*>(image->data(9, 9))[3] = std::numeric_limits<float>::infinity();
    reinterpret_cast<float*>(image->data(10, 9))[1] = -std::numeric_limits<float>::infinity();
    const NonFiniteScan scan = scanNonFinite(*image);
    CHECK_FALSE(scan.clean());
    CHECK(scan.nanTexels == 1);
    CHECK(scan.infTexels == 2);
    CHECK(scan.firstX == 2);
    CHECK(scan.firstY == 3);
}
