/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/EffectLights.h>

#include "LightList.h"

namespace osgShaderFX {

EffectLights::EffectLights(const char* owner) : _owner(owner), _lights(new detail::LightList) {}

EffectLights::EffectLights(const EffectLights& copy)
    : _owner(copy._owner), _lights(new detail::LightList(*copy._lights))
{}

EffectLights::~EffectLights() {}

void EffectLights::addLight(osg::Light* light, bool eyeSpace)
{
    const bool hadLights = !_lights->empty();
    if (_lights->add(_owner, light, eyeSpace)) lightsChanged(hadLights);
}

void EffectLights::removeLights()
{
    if (_lights->empty()) return;
    _lights->clear();
    lightsChanged(true);
}

unsigned int EffectLights::getNumLights() const
{
    return _lights->size();
}

osg::Light* EffectLights::getLight(unsigned int i) const
{
    return _lights->light(i);
}

bool EffectLights::isLightInEyeSpace(unsigned int i) const
{
    return _lights->eyeSpace(i);
}

} // namespace osgShaderFX
