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

} // namespace test
} // namespace osgShaderFX
