/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "DrawState.h"

#include <osgUtil/StateGraph>

#include <algorithm>
#include <vector>

namespace osgShaderFX {
namespace detail {

namespace {

// A value a StateSet lower down may replace unless one above set it with OVERRIDE, while a PROTECTED
// one below still wins.
bool replaces(unsigned int current, bool set, unsigned int next)
{
    return !set || !(current & osg::StateAttribute::OVERRIDE) || (next & osg::StateAttribute::PROTECTED);
}

struct ModeSlot
{
    osg::StateAttribute::GLModeValue value = osg::StateAttribute::OFF;
    bool set = false;
    void apply(osg::StateAttribute::GLModeValue next)
    {
        if (next & osg::StateAttribute::INHERIT) return;
        if (replaces(value, set, next)) value = next, set = true;
    }
    bool on() const { return set && (value & osg::StateAttribute::ON); }
};

struct AttributeSlot
{
    const osg::StateAttribute* attribute = nullptr;
    unsigned int value = 0;
    void apply(const osg::StateSet::RefAttributePair* pair)
    {
        if (!pair || (pair->second & osg::StateAttribute::INHERIT)) return;
        if (replaces(value, attribute != nullptr, pair->second)) attribute = pair->first.get(), value = pair->second;
    }
};

} // namespace

osg::StateSet* clipStateFor(const DrawState& drawn)
{
    static const osg::ref_ptr<osg::StateSet> clip = [] {
        osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
        ss->setName("osgShaderFX clip planes");
        ss->setDefine("SFX_CLIP");
        return ss;
    }();
    return drawn.clipPlanes ? clip.get() : nullptr;
}

DrawState currentDrawState(osgUtil::CullVisitor& cv, const osg::StateSet* own)
{
    std::vector<const osg::StateSet*> chain;
    for (const osgUtil::StateGraph* sg = cv.getCurrentStateGraph(); sg; sg = sg->_parent)
        if (sg->getStateSet()) chain.push_back(sg->getStateSet());
    std::reverse(chain.begin(), chain.end()); // the root first
    if (own) chain.push_back(own);

    DrawState state;
    state.shadow = shadowReceivingAt(cv.getNodePath());
    ModeSlot lighting, lights[8], texture2D, fog, texGenS, clipPlanes[6];
    AttributeSlot program, material, lightModel, texture, fogAttribute, texGen, texEnv;
    for (const osg::StateSet* ss : chain)
    {
        // A shadow technique's program is its receiving shader for plain models, not one to compose with:
        // the effects draw with their own and apply its shadows (Shadow.h).
        if (!state.shadow.technique || !isShadowTechniqueState(*ss))
            program.apply(ss->getAttributePair(osg::StateAttribute::PROGRAM));
        lighting.apply(ss->getMode(GL_LIGHTING));
        for (int i = 0; i < 8; ++i) lights[i].apply(ss->getMode(GLenum(GL_LIGHT0 + i)));
        texture2D.apply(ss->getTextureMode(0, GL_TEXTURE_2D));
        fog.apply(ss->getMode(GL_FOG));
        for (int i = 0; i < 6; ++i) clipPlanes[i].apply(ss->getMode(GLenum(GL_CLIP_PLANE0 + i)));
        texGenS.apply(ss->getTextureMode(0, GL_TEXTURE_GEN_S));
        texGen.apply(ss->getTextureAttributePair(0, osg::StateAttribute::TEXGEN));
        texEnv.apply(ss->getTextureAttributePair(0, osg::StateAttribute::TEXENV));
        fogAttribute.apply(ss->getAttributePair(osg::StateAttribute::FOG));
        material.apply(ss->getAttributePair(osg::StateAttribute::MATERIAL));
        lightModel.apply(ss->getAttributePair(osg::StateAttribute::LIGHTMODEL));
        texture.apply(ss->getTextureAttributePair(0, osg::StateAttribute::TEXTURE));
    }
    for (const osg::StateSet* ss : chain) state.textureUnits.add(ss);
    state.program = dynamic_cast<const osg::Program*>(program.attribute);
    state.lighting = lighting.on();
    for (int i = 0; i < 8; ++i)
        if (lights[i].on()) state.lights |= 1u << i;
    state.material = dynamic_cast<const osg::Material*>(material.attribute);
    state.lightModel = dynamic_cast<const osg::LightModel*>(lightModel.attribute);
    state.texture0 = texture.attribute;
    state.texture2D = texture2D.on();
    state.fog = fog.on();
    state.clipPlanes =
        std::any_of(std::begin(clipPlanes), std::end(clipPlanes), [](const ModeSlot& m) { return m.on(); });
    if (texGenS.on()) state.texGen0 = dynamic_cast<const osg::TexGen*>(texGen.attribute);
    state.texEnv0 = dynamic_cast<const osg::TexEnv*>(texEnv.attribute);
    state.fogAttribute = dynamic_cast<const osg::Fog*>(fogAttribute.attribute);
    // The shadow maps' units are set on the technique's StateSet only after this cull: taken all the same.
    for (unsigned int i = 0; i < state.shadow.maps; ++i)
        state.textureUnits.add(state.shadow.unit + i, state.shadow.owner);
    return state;
}

} // namespace detail
} // namespace osgShaderFX
