/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: the scene's fog in the effects' own shaders (shaders/Fog.glsl), as fixed function applies it:
 * an effect pushes, over its own state, the StateSet this gives for the state it is drawn in. Nothing
 * without GL_FOG on: no define, no uniform, no cost. With it, SFX_FOG says the mode (1 LINEAR, 2 EXP,
 * 3 EXP2), SFX_FOG_COORDINATE the osg::Fog's FOG_COORDINATE source, SFX_FOG_RADIAL its radial distance; in
 * compatibility mode the shaders read gl_Fog (the osg::Fog OSG applied), in a context with vertex attribute aliasing,
 * where GLSL has no gl_Fog, SFX_FOG_UNIFORMS and the osg::Fog's colour, start, end and density as sfx_fogColor and
 * sfx_fogParams, copied from the osg::Fog found in the state (OpenGL's defaults where GL_FOG is on without
 * one). Not installed.
 */
#ifndef OSGSHADERFX_FOG_H
#define OSGSHADERFX_FOG_H 1

#include "DrawState.h"

#include <osg/StateSet>

#include <map>
#include <string>

namespace osgShaderFX {
namespace detail {

class FogStates
{
public:
    /// The StateSet for drawing under `drawn`, or null without GL_FOG; made once per fog (mode, source and,
    /// with `aliasing`, the values), at most 16 kept (an animated fog makes a new one per value). Not
    /// thread-safe: called under the effect's own lock.
    osg::StateSet* stateFor(const DrawState& drawn, bool aliasing);
    /// The states made (for resize and release of GL objects).
    template <class F> void forEach(F f) const
    {
        for (const auto& s : _states) f(s.second.get());
    }

private:
    std::map<std::string, osg::ref_ptr<osg::StateSet>> _states;
};

} // namespace detail
} // namespace osgShaderFX

#endif
