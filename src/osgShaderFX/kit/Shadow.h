/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: shadows received from an osgShadow::ShadowedScene above an effect, in the effects' own shaders
 * (shaders/Shadow.glsl), as OSG's receiving state draws a plain model there. The technique's StateSet
 * (shadow map, TexGen planes, uniforms) is only filled in after the receiving scene is culled, so the cull
 * of an effect finds the technique on the node path instead and says, in defines, how its frame will
 * arrive: SFX_SHADOW 1 a ViewDependentShadowMap without shaders (fixed function modulates the colour by
 * the comparison), 2 one with its fragment shader (mix of the scene's ambient and emission and the lit
 * colour by the comparison), 3 a ShadowMap (its ambient bias); SFX_SHADOW_UNIT0 (and SFX_SHADOW_UNIT1 for
 * a second map) the units whose eye-linear TexGen planes give the map's coordinates, in both GL modes
 * (OSG's GL2 build applies TexGen through glTexGen). A node under the technique's own shadow camera
 * (the cast traversal) receives nothing. Not installed.
 */
#ifndef OSGSHADERFX_SHADOW_H
#define OSGSHADERFX_SHADOW_H 1

#include <osg/NodeVisitor>
#include <osg/StateSet>

#include <map>
#include <string>

namespace osgShaderFX {
namespace detail {

struct DrawState;

/// How a node at the end of a node path receives shadows.
struct ShadowReceiving
{
    int technique = 0;                  ///< SFX_SHADOW: 0 none, 1, 2 or 3 (above)
    unsigned int unit = 0;              ///< the first shadow map's unit
    unsigned int maps = 0;              ///< maps read (1 or 2)
    const osg::Object* owner = nullptr; ///< the technique, named in messages
};

/// What `path` (a cull visitor's node path, the effect last) receives; a ShadowedScene whose technique
/// is none of the three gives one message per technique and nothing.
ShadowReceiving shadowReceivingAt(const osg::NodePath& path);

/// Whether `ss` is a shadow technique's receiving StateSet (it holds the technique's shadow map sampler:
/// ViewDependentShadowMap's shadowTexture0, ShadowMap's osgShadow_shadowTexture). ViewDependentShadowMap
/// fills its StateSet in after the cull, so it is seen from the second frame on.
bool isShadowTechniqueState(const osg::StateSet& ss);

class ShadowStates
{
public:
    /// The StateSet for drawing under `drawn`, or null where it receives no shadow; made once per kind of
    /// shadow (and, with `aliasing`, per scene colour of the material and light model drawn with), at most
    /// 16 kept. Not thread-safe: called under the effect's own lock.
    osg::StateSet* stateFor(const DrawState& drawn, bool aliasing);

private:
    std::map<std::string, osg::ref_ptr<osg::StateSet>> _states;
};

} // namespace detail
} // namespace osgShaderFX

#endif
