/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's wind: the waves' phases wrapped in double, handed to the shader each frame. */
#include <osgShaderFX/GrassField.h>

#include <osg/Math>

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
