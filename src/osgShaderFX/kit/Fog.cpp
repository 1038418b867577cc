/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "Fog.h"

#include <osg/io_utils>

#include <sstream>

namespace osgShaderFX {
namespace detail {

osg::StateSet* FogStates::stateFor(const DrawState& drawn, bool aliasing)
{
    if (!drawn.fog) return nullptr;
    const osg::ref_ptr<const osg::Fog> glDefault = drawn.fogAttribute ? nullptr : new osg::Fog;
    const osg::Fog& fog = drawn.fogAttribute ? *drawn.fogAttribute : *glDefault;
    int mode = 2;
    if (fog.getMode() == osg::Fog::LINEAR) mode = 1;
    if (fog.getMode() == osg::Fog::EXP2) mode = 3;
    const bool coordinate = fog.getFogCoordinateSource() == osg::Fog::FOG_COORDINATE;

    std::ostringstream key;
    const bool radial = !coordinate && fog.getUseRadialFog();
    key << mode << ' ' << coordinate << ' ' << radial << ' ' << aliasing;
    if (aliasing)
        key << ' ' << fog.getColor() << ' ' << fog.getStart() << ' ' << fog.getEnd() << ' ' << fog.getDensity();
    auto found = _states.find(key.str());
    if (found != _states.end()) return found->second.get();
    if (_states.size() >= 16) _states.clear();

    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName("osgShaderFX fog");
    ss->setDefine("SFX_FOG", std::to_string(mode));
    if (coordinate) ss->setDefine("SFX_FOG_COORDINATE");
    if (radial) ss->setDefine("SFX_FOG_RADIAL");
    if (aliasing)
    {
        ss->setDefine("SFX_FOG_UNIFORMS");
        ss->addUniform(new osg::Uniform("sfx_fogColor", fog.getColor()));
        ss->addUniform(new osg::Uniform("sfx_fogParams", osg::Vec3(fog.getStart(), fog.getEnd(), fog.getDensity())));
    }
    _states[key.str()] = ss;
    return ss.get();
}

} // namespace detail
} // namespace osgShaderFX
