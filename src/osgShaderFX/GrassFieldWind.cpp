/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's wind: the waves' phases wrapped in double, the sine methods the shader can use, the
 * CPU mirror of a blade's bend, and the phases handed to the shader each frame. */
#include <osgShaderFX/GrassField.h>

#include <osg/Math>

#include <algorithm>
#include <cmath>

namespace osgShaderFX {

std::vector<double> GrassField::wavePhases(double t) const
{
    std::vector<double> phases;
    for (const Wave& w : _waves)
    {
        // 2 pi f t + phase, wrapped in double: the cycles' integer part goes first.
        const double cycles = double(w.frequency) * t;
        const double fraction = cycles - std::floor(cycles);
        double phase = 2.0 * osg::PI * fraction + double(w.phase);
        phase -= 2.0 * osg::PI * std::floor((phase + osg::PI) / (2.0 * osg::PI));
        phases.push_back(phase);
    }
    return phases;
}

double GrassField::methodSine(SineMethod method, int order, double x)
{
    if (method == NATIVE_SINE) return std::sin(x);
    if (method == TAYLOR)
    {
        double term = x, sum = x;
        for (int n = 3; n <= order; n += 2)
        {
            term *= -x * x / double((n - 1) * n);
            sum += term;
        }
        return sum;
    }
    const double x2 = x * x;
    return x * (osg::PI * osg::PI - x2) * (0.101253748130879 + x2 * (-0.00653072690477553 + x2 * 0.000145281186131652));
}

double GrassField::sineMethodError(SineMethod method, int order)
{
    if (method == NATIVE_SINE) return 1e-6; // float sin on the wrapped argument
    double worst = 0.0;
    for (int i = 0; i <= 4000; ++i)
    {
        const double x = -osg::PI + 2.0 * osg::PI * i / 4000.0;
        worst = std::max(worst, std::fabs(methodSine(method, order, x) - std::sin(x)));
    }
    return worst;
}

double GrassField::bendAngle(double x, double y, double t) const
{
    if (_windStrength <= 0.0f || _waves.empty()) return 0.0;
    osg::Vec2d direction(_windDirection.x(), _windDirection.y());
    direction.normalize();
    const double along = direction.x() * x + direction.y() * y;
    const std::vector<double> phases = wavePhases(t);
    double sway = 0.0;
    for (std::size_t k = 0; k < _waves.size(); ++k)
        sway += _waves[k].amplitude * std::sin(phases[k] - 2.0 * osg::PI / _waves[k].wavelength * along);
    return std::asin(std::clamp(sway * _windStrength, -getMaxSway(), getMaxSway()));
}

osg::Vec3d GrassField::topOffset(double height, double angle) const
{
    osg::Vec2d direction(_windDirection.x(), _windDirection.y());
    direction.normalize();
    return osg::Vec3d(direction.x() * std::sin(angle), direction.y() * std::sin(angle), std::cos(angle)) * height;
}

void GrassField::updateWind(double t)
{
    if (!_phases) return;
    const std::vector<double> phases = wavePhases(t);
    for (std::size_t k = 0; k < _waves.size(); ++k)
        _phases->setElement(
            static_cast<unsigned int>(k),
            osg::Vec4(_waves[k].amplitude, float(2.0 * osg::PI / _waves[k].wavelength), float(phases[k]), 0.0f));
}

} // namespace osgShaderFX
