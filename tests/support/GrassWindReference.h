/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's wind as its header documents it, in double, from the field's public parameters only:
 *
 *     s   = clamp(strength * sum_k a_k sin(2 pi f_k t + phase_k - 2 pi / wavelength_k (d . p)), -0.985, 0.985)
 *     top = (d s, sqrt(1 - s^2)) h
 *
 * with d the normalised wind direction, p an object's root and h its height. The phase is taken whole
 * (not wrapped) and its sine left to std::sin, so nothing here shares code with the field's wrapped
 * phases (GrassField::wavePhases), which it checks. The sine methods the shader may use instead are
 * transcribed from GrassField.h's formulas (the polynomial's coefficients from GrassField.vert) for the
 * tests' error bounds and the benchmark's error column.
 */
#ifndef OSGSHADERFX_TESTS_GRASSWINDREFERENCE_H
#define OSGSHADERFX_TESTS_GRASSWINDREFERENCE_H 1

#include <osgShaderFX/GrassField.h>

#include <osg/Vec3d>

#include <vector>

namespace osgShaderFX {
namespace test {

class GrassWindReference
{
public:
    explicit GrassWindReference(const GrassField& field);

    /// The documented clamp of the sway.
    static double maxSway() { return 0.985; }

    /// 2 pi f_k t + phase_k, not wrapped.
    double phase(std::size_t wave, double t) const;
    /// The sway s of an object rooted at (x, y) (0 in a still field).
    double sway(double x, double y, double t) const;
    /// The top's offset from the root for a blade of height h rooted at (x, y).
    osg::Vec3d topOffset(double height, double x, double y, double t) const;
    /// The sum of the waves' |amplitude| times the strength: the largest unclamped sway.
    double reach() const;

    /// The sine of `method` at x in [-pi, pi], as GrassField.h states it, in double.
    static double sine(GrassField::SineMethod method, int taylorOrder, double x);
    /// The largest |sine(method, order, x) - sin(x)| over 4001 points of [-pi, pi] (1e-6 for the native
    /// sine: float's on a wrapped argument).
    static double sineError(GrassField::SineMethod method, int taylorOrder);

private:
    std::vector<GrassField::Wave> _waves;
    double _strength;
    double _dx, _dy;
};

} // namespace test
} // namespace osgShaderFX

#endif
