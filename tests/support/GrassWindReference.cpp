/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassWindReference.h"

#include <algorithm>
#include <cmath>

namespace osgShaderFX {
namespace test {

namespace {

const double kTwoPi = 6.283185307179586476925;

} // namespace

GrassWindReference::GrassWindReference(const GrassField& field)
    : _waves(field.getWaves()), _strength(field.getWindStrength())
{
    const double x = field.getWindDirection().x(), y = field.getWindDirection().y();
    const double length = std::hypot(x, y);
    _dx = x / length, _dy = y / length;
}

double GrassWindReference::phase(std::size_t k, double t) const
{
    return kTwoPi * double(_waves[k].frequency) * t + double(_waves[k].phase);
}

double GrassWindReference::sway(double x, double y, double t) const
{
    const double along = _dx * x + _dy * y;
    double sum = 0.0;
    for (std::size_t k = 0; k < _waves.size(); ++k)
        sum += double(_waves[k].amplitude) * std::sin(phase(k, t) - kTwoPi / double(_waves[k].wavelength) * along);
    return std::clamp(_strength * sum, -maxSway(), maxSway());
}

osg::Vec3d GrassWindReference::topOffset(double height, double x, double y, double t) const
{
    const double s = sway(x, y, t);
    return osg::Vec3d(_dx * s, _dy * s, std::sqrt(1.0 - s * s)) * height;
}

double GrassWindReference::reach() const
{
    double sum = 0.0;
    for (const GrassField::Wave& w : _waves) sum += std::fabs(double(w.amplitude));
    return sum * _strength;
}

double GrassWindReference::sine(GrassField::SineMethod method, int order, double x)
{
    if (method == GrassField::NATIVE_SINE) return std::sin(x);
    if (method == GrassField::TAYLOR)
    {
        // x - x^3/3! + x^5/5! - ... up to x^order/order!, each term from the factorial itself.
        double sum = 0.0, factorial = 1.0;
        for (int n = 1; n <= order; n += 2)
        {
            if (n > 1) factorial *= double((n - 1) * n);
            sum += ((n / 2) % 2 ? -1.0 : 1.0) * std::pow(x, n) / factorial;
        }
        return sum;
    }
    const double pi = kTwoPi / 2.0, x2 = x * x;
    return x * (pi * pi - x2) * (0.101253748130879 - 0.00653072690477553 * x2 + 0.000145281186131652 * x2 * x2);
}

double GrassWindReference::sineError(GrassField::SineMethod method, int order)
{
    if (method == GrassField::NATIVE_SINE) return 1e-6;
    double worst = 0.0;
    for (int i = 0; i <= 4000; ++i)
    {
        const double x = -kTwoPi / 2.0 + kTwoPi * i / 4000.0;
        worst = std::max(worst, std::fabs(sine(method, order, x) - std::sin(x)));
    }
    return worst;
}

} // namespace test
} // namespace osgShaderFX
