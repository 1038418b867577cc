/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "ImageCompare.h"

#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace osgShaderFX {
namespace test {

namespace {

bool updateGoldens()
{
    const char* value = std::getenv("OSGSHADERFX_UPDATE_GOLDEN");
    return value && std::string(value) == "1";
}

std::string goldenPath(const std::string& name)
{
    return std::string(OSGSHADERFX_GOLDEN_DIR) + "/" + name + ".png";
}

// An 8-bit RGB copy for writing PNGs a person can look at.
osg::ref_ptr<osg::Image> toRGB8(const osg::Image& image)
{
    osg::ref_ptr<osg::Image> rgb = new osg::Image;
    rgb->allocateImage(image.s(), image.t(), 1, GL_RGB, GL_UNSIGNED_BYTE);
    for (int y = 0; y < image.t(); ++y)
    {
        for (int x = 0; x < image.s(); ++x)
        {
            const osg::Vec4 c = pixelAt(image, x, y);
            unsigned char* out = rgb->data(x, y);
            for (int i = 0; i < 3; ++i)
                out[i] = static_cast<unsigned char>(std::lround(std::clamp(double(c[i]), 0.0, 1.0) * 255.0));
        }
    }
    return rgb;
}

} // namespace

osg::Vec4 pixelAt(const osg::Image& image, int x, int y)
{
    const unsigned int components = osg::Image::computeNumComponents(image.getPixelFormat());
    osg::Vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
    const unsigned int n = std::min(components, 4u);
    if (image.getDataType() == GL_FLOAT)
    {
        const float* p = reinterpret_cast<const float*>(image.data(x, y));
        for (unsigned int i = 0; i < n; ++i) c[i] = p[i];
    }
    else
    {
        const unsigned char* p = image.data(x, y);
        for (unsigned int i = 0; i < n; ++i) c[i] = p[i] / 255.0f;
    }
    if (components == 1) c.g() = c.b() = c.r(); // luminance
    return c;
}

std::string Comparison::summary() const
{
    if (!sameSize) return "image sizes differ";
    char line[160];
    std::snprintf(line, sizeof(line), "max R/G/B %.0f/%.0f/%.0f, mean %.3f, %.3f%% of pixels over threshold",
                  maxDelta[0], maxDelta[1], maxDelta[2], meanDelta, fractionOver * 100.0);
    return line;
}

Comparison compareImages(const osg::Image& actual, const osg::Image& expected, const Tolerance& tolerance)
{
    Comparison result;
    result.sameSize = actual.s() == expected.s() && actual.t() == expected.t() && actual.s() > 0 && actual.t() > 0;
    if (!result.sameSize) return result;

    double sum = 0.0;
    unsigned long over = 0;
    for (int y = 0; y < actual.t(); ++y)
    {
        for (int x = 0; x < actual.s(); ++x)
        {
            const osg::Vec4 a = pixelAt(actual, x, y), e = pixelAt(expected, x, y);
            double worst = 0.0;
            for (int i = 0; i < 3; ++i)
            {
                const double d = std::fabs(double(a[i]) - double(e[i])) * 255.0;
                const double delta = std::isfinite(d) ? d : 255.0; // NaN never passes
                result.maxDelta[i] = std::max(result.maxDelta[i], delta);
                worst = std::max(worst, delta);
                sum += delta;
            }
            if (worst > tolerance.pixelThreshold) ++over;
        }
    }
    const double pixels = double(actual.s()) * actual.t();
    result.meanDelta = sum / (pixels * 3.0);
    result.fractionOver = over / pixels;
    const double maxAll = std::max({result.maxDelta[0], result.maxDelta[1], result.maxDelta[2]});
    result.passed = maxAll <= tolerance.maxDelta && result.meanDelta <= tolerance.meanDelta &&
                    result.fractionOver <= tolerance.maxFractionOver;
    return result;
}

double coveredMeanDifference(const osg::Image& a, const osg::Image& b, int& covered)
{
    double sum = 0.0;
    covered = 0;
    for (int y = 0; y < std::min(a.t(), b.t()); ++y)
        for (int x = 0; x < std::min(a.s(), b.s()); ++x)
        {
            const osg::Vec4 p = pixelAt(a, x, y), q = pixelAt(b, x, y);
            if (p.r() + p.g() + p.b() + q.r() + q.g() + q.b() == 0.0f) continue;
            ++covered;
            for (int c = 0; c < 3; ++c) sum += std::fabs(double(p[c]) - double(q[c])) * 255.0;
        }
    return covered ? sum / (3.0 * covered) : 255.0;
}

osg::ref_ptr<osg::Image> differenceImage(const osg::Image& actual, const osg::Image& expected)
{
    const int w = std::min(actual.s(), expected.s()), h = std::min(actual.t(), expected.t());
    osg::ref_ptr<osg::Image> diff = new osg::Image;
    diff->allocateImage(std::max(w, 1), std::max(h, 1), 1, GL_RGB, GL_UNSIGNED_BYTE);
    std::fill(diff->data(), diff->data() + diff->getTotalSizeInBytes(), 0);
    for (int y = 0; y < h; ++y)
    {
        for (int x = 0; x < w; ++x)
        {
            const osg::Vec4 a = pixelAt(actual, x, y), e = pixelAt(expected, x, y);
            unsigned char* out = diff->data(x, y);
            for (int i = 0; i < 3; ++i)
            {
                // x8: a difference of 1/255 shows as 8/255, 32/255 saturates.
                const double d = std::fabs(double(a[i]) - double(e[i])) * 255.0 * 8.0;
                out[i] = static_cast<unsigned char>(std::isfinite(d) ? std::min(d, 255.0) : 255.0);
            }
        }
    }
    return diff;
}

std::string outputFolder(const std::string& name)
{
    return std::string(OSGSHADERFX_TEST_OUTPUT_DIR) + "/" + name;
}

bool matchesGolden(const osg::Image& actual, const std::string& name, const Tolerance& tolerance, std::string& report)
{
    const std::string path = goldenPath(name);
    if (updateGoldens())
    {
        osgDB::makeDirectoryForFile(path);
        if (!osgDB::writeImageFile(*toRGB8(actual), path))
        {
            report = "could not write golden " + path;
            return false;
        }
        report = "golden " + path + " rewritten (OSGSHADERFX_UPDATE_GOLDEN=1)";
        return true;
    }

    const std::string folder = outputFolder(name);
    osg::ref_ptr<osg::Image> expected = osgDB::fileExists(path) ? osgDB::readRefImageFile(path) : nullptr;
    if (!expected)
    {
        osgDB::makeDirectoryForFile(folder + "/actual.png");
        osgDB::writeImageFile(*toRGB8(actual), folder + "/actual.png");
        report = "no golden " + path + " (actual.png written to " + folder +
                 "; review it and rerun with OSGSHADERFX_UPDATE_GOLDEN=1)";
        return false;
    }

    const Comparison comparison = compareImages(actual, *expected, tolerance);
    report = name + ": " + comparison.summary();
    if (comparison.passed) return true;

    osgDB::makeDirectoryForFile(folder + "/actual.png");
    osgDB::writeImageFile(*toRGB8(actual), folder + "/actual.png");
    osgDB::writeImageFile(*toRGB8(*expected), folder + "/expected.png");
    osgDB::writeImageFile(*differenceImage(actual, *expected), folder + "/diff.png");
    report += " (actual.png, expected.png, diff.png in " + folder + ")";
    return false;
}

std::string Probe::summary() const
{
    char line[160];
    std::snprintf(line, sizeof(line), "got (%.4f, %.4f, %.4f, %.4f), off by %.2f/255", actual.r(), actual.g(),
                  actual.b(), actual.a(), maxDelta * 255.0);
    return line;
}

Probe probe(const osg::Image& image, int x, int y, const osg::Vec4& expected, double tolerance, int halfSize,
            bool withAlpha)
{
    Probe result;
    osg::Vec4 sum;
    int count = 0;
    for (int j = y - halfSize; j <= y + halfSize; ++j)
    {
        for (int i = x - halfSize; i <= x + halfSize; ++i)
        {
            if (i < 0 || j < 0 || i >= image.s() || j >= image.t()) continue;
            sum += pixelAt(image, i, j);
            ++count;
        }
    }
    if (count == 0)
    {
        result.maxDelta = 1.0;
        return result;
    }
    result.actual = sum / float(count);
    const int channels = withAlpha ? 4 : 3;
    for (int c = 0; c < channels; ++c)
    {
        const double d = std::fabs(double(result.actual[c]) - double(expected[c]));
        result.maxDelta = std::max(result.maxDelta, std::isfinite(d) ? d : 1.0);
    }
    result.passed = result.maxDelta <= tolerance;
    return result;
}

NonFiniteScan scanNonFinite(const osg::Image& floatImage)
{
    NonFiniteScan scan;
    if (floatImage.getDataType() != GL_FLOAT) return scan;
    const unsigned int components = osg::Image::computeNumComponents(floatImage.getPixelFormat());
    for (int y = 0; y < floatImage.t(); ++y)
    {
        for (int x = 0; x < floatImage.s(); ++x)
        {
            const float* p = reinterpret_cast<const float*>(floatImage.data(x, y));
            bool nan = false, inf = false;
            for (unsigned int c = 0; c < components; ++c)
            {
                nan = nan || std::isnan(p[c]);
                inf = inf || std::isinf(p[c]);
            }
            if (nan) ++scan.nanTexels;
            if (inf) ++scan.infTexels;
            if ((nan || inf) && scan.firstX < 0) scan.firstX = x, scan.firstY = y;
        }
    }
    return scan;
}

} // namespace test
} // namespace osgShaderFX
