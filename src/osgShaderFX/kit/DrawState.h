/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: what a drawable (or a node's children) is drawn with at this point of a cull traversal,
 * read from the StateSets the cull visitor has gathered on its way down (the viewer's global state
 * included, as osgUtil::SceneView pushes it) and a drawable's own, with OSG's OVERRIDE and PROTECTED
 * rules. As osgUtil::ShaderGenVisitor reads the state it generates shaders for, but during cull, so
 * that what a parent sets later is seen too. Not installed.
 */
#ifndef OSGSHADERFX_DRAWSTATE_H
#define OSGSHADERFX_DRAWSTATE_H 1

#include "Shadow.h"
#include "TextureUnits.h"

#include <osg/Fog>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/Material>
#include <osg/Program>
#include <osg/StateSet>
#include <osg/TexEnv>
#include <osg/TexGen>
#include <osg/Texture>
#include <osgUtil/CullVisitor>

#include <vector>

namespace osgShaderFX {
namespace detail {

struct DrawState
{
    const osg::Program* program = nullptr; ///< the program in effect, or null (fixed function)
    bool lighting = false;                 ///< GL_LIGHTING
    unsigned int lights = 0;               ///< bit i: GL_LIGHT0 + i on
    /// Light i as OSG will apply it, where the cull can know: the StateSets' own osg::Light of that number,
    /// else the last one positioned in the render stage so far (a LightSource traversed before, the view's
    /// light); null where neither is. One positioned later in the stage would win at the draw.
    const osg::Light* lightsApplied[8] = {};
    const osg::Material* material = nullptr;
    const osg::LightModel* lightModel = nullptr;
    const osg::StateAttribute* texture0 = nullptr; ///< the texture on unit 0, or null
    bool texture2D = false;                        ///< GL_TEXTURE_2D on unit 0
    const osg::TexGen* texGen0 = nullptr;          ///< the osg::TexGen on unit 0 while GL_TEXTURE_GEN_S is on there
    const osg::TexEnv* texEnv0 = nullptr;          ///< the osg::TexEnv on unit 0, or null (MODULATE)
    bool fog = false;                              ///< GL_FOG
    const osg::Fog* fogAttribute = nullptr;        ///< the osg::Fog in effect, or null (OpenGL's defaults)
    bool clipPlanes = false;                       ///< any of GL_CLIP_PLANE0..5 (an osg::ClipNode above)
    TextureUnitUse textureUnits;                   ///< every unit a StateSet of the chain sets a texture on,
                                                   ///< and those a shadow technique above will
    ShadowReceiving shadow;                        ///< the shadows received (Shadow.h)
};

/// The state at the cull visitor's current point, then `own` (a drawable's StateSet, which the visitor
/// pushes after its drawable's accept() asks) on top, or null.
DrawState currentDrawState(osgUtil::CullVisitor& cv, const osg::StateSet* own);

/// The prelude's number for the mode of an osg::TexGen on unit 0 (SFX_TEXGEN, shaders/ShaderLoader.vert:
/// 1 OBJECT_LINEAR, 2 EYE_LINEAR, 3 SPHERE_MAP, 4 NORMAL_MAP, 5 REFLECTION_MAP); 0 for none.
int texGenNumber(const osg::TexGen* texGen);

/// The prelude's number for an osg::TexEnv's mode (sfx_texEnv, shaders/ShaderLoader.glsl: 2 REPLACE, 3 DECAL,
/// 4 BLEND, 5 ADD); 1 for MODULATE, any other mode or none.
int texEnvNumber(const osg::TexEnv* texEnv);

/// For children drawn under drawn's unit-0 osg::TexGen, the StateSet that defines SFX_TEXGEN to its number;
/// else null. Likewise SFX_TEXENV for its osg::TexEnv other than MODULATE. One StateSet per number for
/// every effect, holding nothing but the define.
osg::StateSet* texGenStateFor(const DrawState& drawn);
osg::StateSet* texEnvStateFor(const DrawState& drawn);

/// Unit 0's osg::TexGen and osg::TexEnv along the StateSets below an effect, which its program's cull cannot
/// see (they are pushed after it): a walk of the children pushes each node's StateSet, in order, and pops it
/// after the node's subtree. A StateSet that sets unit 0's GL_TEXTURE_GEN_S or its TexGen gets SFX_TEXGEN,
/// the define the prelude's sfx_texCoord0Of() reads: the number of the TexGen then in effect, or the define
/// switched OFF where generation is (so one set above the effect ends there too); GL_TEXTURE_GEN_S stands
/// for all four coordinates. A StateSet that sets unit 0's TexEnv gets SFX_TEXENV alike (OFF for MODULATE).
/// The walk starts from nothing: a TexGen set below whose GL_TEXTURE_GEN_S is on only above the effect is
/// not seen. A define already as it should be is left alone.
class Unit0Marks
{
public:
    void push(osg::StateSet* ss);
    void pop();

private:
    struct Slot
    {
        const osg::StateAttribute* attribute = nullptr;
        unsigned int value = 0;
    };
    struct Level
    {
        unsigned int mode = 0;
        bool modeSet = false;
        Slot texGen, texEnv;
    };
    std::vector<Level> _levels;
};

/// For a drawable drawn under clip planes, the StateSet that defines SFX_CLIP (its vertex stage then writes
/// gl_ClipVertex, the eye-space position fixed function clips against: the prelude's sfx_clip()); else
/// null. One StateSet for every effect, holding nothing but the define.
osg::StateSet* clipStateFor(const DrawState& drawn);

} // namespace detail
} // namespace osgShaderFX

#endif
