/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Test harness: compare renders with goldens, probe pixels against CPU
 * reference values, scan float renders for NaN and Inf.
 */
#ifndef OSGSHADERFX_TESTS_IMAGECOMPARE_H
#define OSGSHADERFX_TESTS_IMAGECOMPARE_H 1

#include <osg/Image>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include <array>
#include <string>

namespace osgShaderFX {
namespace test {

/// Per-channel colour value of any RGBA image (GL_UNSIGNED_BYTE or GL_FLOAT),
/// in [0,1] for 8-bit; pixel (x, y) counts from the bottom left.
osg::Vec4 pixelAt(const osg::Image& image, int x, int y);

/// Golden tolerances, in 8-bit steps (STYLE.md's rule: Filament, three.js,
/// Magnum). Alpha is not compared.
struct Tolerance
{
    double maxDelta = 8.0;          ///< no channel of any pixel further off than this
    double meanDelta = 0.5;         ///< mean over all RGB channel values
    double pixelThreshold = 5.0;    ///< a pixel "differs" when a channel is further off than this
    double maxFractionOver = 0.001; ///< at most this fraction of pixels differs

    /// Bit-identical RGB: for renders that must not differ at all.
    static Tolerance identical() { return {0.0, 0.0, 0.0, 0.0}; }
};

struct Comparison
{
    bool sameSize = false;
    std::array<double, 3> maxDelta{{0.0, 0.0, 0.0}}; ///< per channel R, G, B, 8-bit steps
    double meanDelta = 0.0;
    double fractionOver = 0.0;
    bool passed = false;
    /// One line: "max R/G/B 3/2/4, mean 0.21, 0.02% over 5".
    std::string summary() const;
};

Comparison compareImages(const osg::Image& actual, const osg::Image& expected, const Tolerance& tolerance);

/// The mean per-channel RGB difference, in 8-bit steps, over the pixels that are not black in either
/// image (the background left out, so a small model is not averaged away); `covered` is their number.
/// 255 when there are none.
double coveredMeanDifference(const osg::Image& a, const osg::Image& b, int& covered);

/// |actual - expected| per channel, scaled up so small differences show.
osg::ref_ptr<osg::Image> differenceImage(const osg::Image& actual, const osg::Image& expected);

/// Compares `actual` with tests/golden/<name>.png. On a mismatch (or a
/// missing golden) writes actual.png, expected.png and diff.png into
/// <build>/tests/output/<name>/ and returns false with `report` filled in.
/// With OSGSHADERFX_UPDATE_GOLDEN=1 in the environment the golden is
/// rewritten from `actual` instead, and the check passes.
bool matchesGolden(const osg::Image& actual, const std::string& name, const Tolerance& tolerance, std::string& report);

/// Mean of the (2 * halfSize + 1)^2 pixels around (x, y) compared channel by
/// channel (RGB, and alpha when `withAlpha`) with `expected`.
struct Probe
{
    osg::Vec4 actual;
    double maxDelta = 0.0; ///< in [0,1] units
    bool passed = false;
    std::string summary() const;
};
Probe probe(const osg::Image& image, int x, int y, const osg::Vec4& expected, double tolerance = 3.0 / 255.0,
            int halfSize = 0, bool withAlpha = false);

/// Counts texels with a NaN or infinite channel in a GL_FLOAT image.
struct NonFiniteScan
{
    unsigned int nanTexels = 0;
    unsigned int infTexels = 0;
    int firstX = -1, firstY = -1;
    bool clean() const { return nanTexels == 0 && infTexels == 0; }
};
NonFiniteScan scanNonFinite(const osg::Image& floatImage);

/// Where failure images go: <build>/tests/output/<name>/.
std::string outputFolder(const std::string& name);

} // namespace test
} // namespace osgShaderFX

#endif
