/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "DrawState.h"

#include <osgUtil/PositionalStateContainer>
#include <osgUtil/RenderStage>
#include <osgUtil/StateGraph>

#include <algorithm>
#include <array>
#include <string>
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

int texGenNumber(const osg::TexGen* texGen)
{
    if (!texGen) return 0;
    switch (texGen->getMode())
    {
    case osg::TexGen::OBJECT_LINEAR:
        return 1;
    case osg::TexGen::EYE_LINEAR:
        return 2;
    case osg::TexGen::SPHERE_MAP:
        return 3;
    case osg::TexGen::NORMAL_MAP:
        return 4;
    case osg::TexGen::REFLECTION_MAP:
        return 5;
    }
    return 0;
}

int texEnvNumber(const osg::TexEnv* texEnv)
{
    if (!texEnv) return 1;
    switch (texEnv->getMode())
    {
    case osg::TexEnv::REPLACE:
        return 2;
    case osg::TexEnv::DECAL:
        return 3;
    case osg::TexEnv::BLEND:
        return 4;
    case osg::TexEnv::ADD:
        return 5;
    default:
        return 1;
    }
}

namespace {

// The StateSet that defines SFX_TEXGEN (`texEnv` false) or SFX_TEXENV to `number` (1..5), one per number,
// made once.
osg::StateSet* numberState(bool texEnv, int number)
{
    using States = std::array<osg::ref_ptr<osg::StateSet>, 6>;
    static const std::array<States, 2> states = [] {
        std::array<States, 2> made;
        for (int which = 0; which < 2; ++which)
            for (int n = 1; n < 6; ++n)
            {
                made[which][n] = new osg::StateSet;
                made[which][n]->setName(which ? "osgShaderFX TexEnv" : "osgShaderFX TexGen");
                made[which][n]->setDefine(which ? "SFX_TEXENV" : "SFX_TEXGEN", std::to_string(n));
            }
        return made;
    }();
    return states[texEnv][number].get();
}

// Sets `name` on `ss` to `number`, or OFF where `number` is `none`, unless it is so already.
void mark(osg::StateSet& ss, const char* name, int number, int none)
{
    const std::string value = number != none ? std::to_string(number) : std::string();
    const osg::StateAttribute::OverrideValue on = number != none ? osg::StateAttribute::ON : osg::StateAttribute::OFF;
    const osg::StateSet::DefinePair* current = ss.getDefinePair(name);
    if (!current || current->first != value || current->second != on) ss.setDefine(name, value, on);
}

} // namespace

osg::StateSet* texGenStateFor(const DrawState& drawn)
{
    const int number = texGenNumber(drawn.texGen0);
    return number ? numberState(false, number) : nullptr;
}

osg::StateSet* texEnvStateFor(const DrawState& drawn)
{
    const int number = texEnvNumber(drawn.texEnv0);
    return number != 1 ? numberState(true, number) : nullptr;
}

void Unit0Marks::push(osg::StateSet* ss)
{
    Level level = _levels.empty() ? Level() : _levels.back();
    const auto take = [](Slot& slot, const osg::StateSet::RefAttributePair* pair) {
        if (!pair || (pair->second & osg::StateAttribute::INHERIT)) return false;
        if (replaces(slot.value, slot.attribute != nullptr, pair->second))
            slot.attribute = pair->first.get(), slot.value = pair->second;
        return true;
    };
    const osg::StateAttribute::GLModeValue mode =
        ss ? ss->getTextureMode(0, GL_TEXTURE_GEN_S) : osg::StateAttribute::GLModeValue(osg::StateAttribute::INHERIT);
    const bool setsMode = !(mode & osg::StateAttribute::INHERIT);
    if (setsMode && replaces(level.mode, level.modeSet, mode)) level.mode = mode, level.modeSet = true;
    const bool setsTexGen = ss && take(level.texGen, ss->getTextureAttributePair(0, osg::StateAttribute::TEXGEN));
    const bool setsTexEnv = ss && take(level.texEnv, ss->getTextureAttributePair(0, osg::StateAttribute::TEXENV));
    _levels.push_back(level);
    // A TexGen whose GL_TEXTURE_GEN_S is set nowhere on the walk is left to the state above (not seen).
    if ((setsMode || setsTexGen) && level.modeSet)
        mark(*ss, "SFX_TEXGEN",
             (level.mode & osg::StateAttribute::ON)
                 ? texGenNumber(dynamic_cast<const osg::TexGen*>(level.texGen.attribute))
                 : 0,
             0);
    if (setsTexEnv) mark(*ss, "SFX_TEXENV", texEnvNumber(dynamic_cast<const osg::TexEnv*>(level.texEnv.attribute)), 1);
}

void Unit0Marks::pop()
{
    if (!_levels.empty()) _levels.pop_back();
}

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
    AttributeSlot program, material, lightModel, texture, fogAttribute, texGen, texEnv, lightAttributes[8];
    for (const osg::StateSet* ss : chain)
    {
        // A shadow technique's program is its receiving shader for plain models, not one to compose with:
        // the effects draw with their own and apply its shadows (Shadow.h).
        if (!state.shadow.technique || !isShadowTechniqueState(*ss))
            program.apply(ss->getAttributePair(osg::StateAttribute::PROGRAM));
        lighting.apply(ss->getMode(GL_LIGHTING));
        for (int i = 0; i < 8; ++i) lights[i].apply(ss->getMode(GLenum(GL_LIGHT0 + i)));
        for (unsigned int i = 0; i < 8; ++i)
            lightAttributes[i].apply(ss->getAttributePair(osg::StateAttribute::LIGHT, i));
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
    for (int i = 0; i < 8; ++i) state.lightsApplied[i] = dynamic_cast<const osg::Light*>(lightAttributes[i].attribute);
    const osgUtil::RenderStage* stage = cv.getCurrentRenderStage();
    if (const osgUtil::PositionalStateContainer* positioned = stage ? stage->getPositionalStateContainer() : nullptr)
    {
        const osgUtil::PositionalStateContainer::AttrMatrixList& list =
            const_cast<osgUtil::PositionalStateContainer*>(positioned)->getAttrMatrixList();
        for (auto it = list.rbegin(); it != list.rend(); ++it)
        {
            const osg::Light* light = dynamic_cast<const osg::Light*>(it->first.get());
            if (light && light->getLightNum() >= 0 && light->getLightNum() < 8 &&
                !state.lightsApplied[light->getLightNum()])
                state.lightsApplied[light->getLightNum()] = light;
        }
    }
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
