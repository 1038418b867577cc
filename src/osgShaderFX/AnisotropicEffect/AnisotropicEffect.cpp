/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * AnisotropicEffect: its properties, the render state it pushes for its children, its lights. */
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/ShaderLoader.h>

#include "kit/Cycles.h"
#include "kit/DrawState.h"
#include "kit/FileVersion.h"
#include "kit/FlattenGuard.h"
#include "kit/Fog.h"
#include "kit/GLObjects.h"
#include "kit/LightList.h"
#include "kit/PropertySetters.h"
#include "kit/Shadow.h"
#include "kit/StatePush.h"
#include "kit/TextureSetup.h"
#include "kit/TextureUnits.h"
#include "kit/Validation.h"

#include <osg/Geometry>
#include <osg/Math>
#include <osg/NodeVisitor>
#include <osg/Notify>
#include <osgUtil/CullVisitor>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <cmath>

namespace osgShaderFX {

namespace {

const char* const kOwner = "AnisotropicEffect";

// The stand-in for a child without a texture on unit 0: one white texel, so MODULATE changes nothing.
osg::ref_ptr<osg::Texture2D> createWhiteTexture()
{
    osg::ref_ptr<osg::Image> white = new osg::Image;
    white->allocateImage(1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    std::fill(white->data(), white->data() + 4, 255);
    white->setFileName("AnisotropicEffect white");
    return detail::createTexture2D(white.get(), osg::Texture::REPEAT, osg::Texture::NEAREST, osg::Texture::NEAREST,
                                   false);
}

// The effect's textures: clamped, kept at their own size, linear (or nearest) without mipmaps.
osg::ref_ptr<osg::Texture2D> createTexture(osg::Image* image, bool nearest)
{
    const osg::Texture::FilterMode filter = nearest ? osg::Texture::NEAREST : osg::Texture::LINEAR;
    return detail::createTexture2D(image, osg::Texture::CLAMP_TO_EDGE, filter, filter, false);
}

// The maps: repeated across the texture coordinates.
osg::ref_ptr<osg::Texture2D> createMapTexture(osg::Image* image)
{
    return detail::createTexture2D(image, osg::Texture::REPEAT, osg::Texture::LINEAR, osg::Texture::LINEAR, false);
}

} // namespace

AnisotropicEffect::AnisotropicEffect()
    : EffectLights(kOwner), _childUnits(new detail::TextureUnitUse), _takenUnits(new detail::TextureUnitUse),
      _fog(new detail::FogStates), _shadow(new detail::ShadowStates), _flattenGuard(new detail::FlattenGuard(*this))
{
    detail::recordFileVersionOnWrite();
}

AnisotropicEffect::AnisotropicEffect(const AnisotropicEffect& copy, const osg::CopyOp& copyop)
    : osg::Group(copy, copyop), EffectLights(copy), _properties(copy._properties), _lookupImage(copy._lookupImage),
      _tangentMap(copy._tangentMap), _diffuseMap(copy._diffuseMap), _specularMap(copy._specularMap),
      _hairShiftMap(copy._hairShiftMap), _anisotropyTexture(copy._anisotropyTexture),
      _childUnits(new detail::TextureUnitUse), _takenUnits(new detail::TextureUnitUse), _fog(new detail::FogStates),
      _shadow(new detail::ShadowStates), _flattenGuard(new detail::FlattenGuard(*this))
{
    // Derived state is rebuilt for the copy on its first cull.
    if (getNumLights() > 0) setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + 1);
}

AnisotropicEffect::~AnisotropicEffect() {}

// The value properties' setters, from AnisotropicEffectProperties.h.
#define SFX_PROPERTY_CLASS AnisotropicEffect
OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(SFX_DEFINE_PROPERTY_SETTER)
#undef SFX_PROPERTY_CLASS

void AnisotropicEffect::propertyChanged(unsigned int rebuilds)
{
    if (rebuilds & detail::rebuilds::STATE) dirtyState();
    if (rebuilds & detail::rebuilds::TABLE) dirtyTable();
    if (rebuilds & detail::rebuilds::TANGENTS) _tangentsDirty = true;
}

namespace {

// Takes `image` as the map `property` unless it holds no pixels (it would bind an empty texture): then one
// message and no map, the image freed if the caller made it with new. Returns whether the map changed.
bool takeMap(osg::ref_ptr<osg::Image>& map, osg::Image* image, const char* property, const char* without)
{
    const osg::ref_ptr<osg::Image> held = image;
    if (image && (image->s() < 1 || image->t() < 1 || !image->data()))
    {
        detail::refuse(kOwner, property) << "'" << image->getFileName() << "' holds no pixels; " << without
                                         << std::endl;
        image = nullptr;
    }
    if (image == map) return false;
    map = image;
    return true;
}

} // namespace

void AnisotropicEffect::setLookupImage(osg::Image* image)
{
    if (takeMap(_lookupImage, image, "LookupImage", "generating the table instead")) dirtyTable();
}

void AnisotropicEffect::setTangentAttributeIndex(int index)
{
    // Slots free in both OSG modes; the others alias gl_Normal, gl_Color & co.
    if (index != 1 && index != 6 && index != 7)
    {
        detail::refuse(kOwner, "TangentAttributeIndex")
            << index << " is not one of 1, 6, 7 (free in both OSG modes); keeping " << _properties.TangentAttributeIndex
            << std::endl;
        return;
    }
    if (index == _properties.TangentAttributeIndex) return;
    _properties.TangentAttributeIndex = index;
    _program = nullptr;
    dirtyState();
    _tangentsDirty = true;
}

void AnisotropicEffect::setTangentMap(osg::Image* image)
{
    if (image == _tangentMap) return;
    _tangentMap = image;
    dirtyState();
}

void AnisotropicEffect::setProceduralAxis(const osg::Vec3& axis)
{
    if (!detail::finite(axis) || axis.length2() == 0.0f)
    {
        detail::refuse(kOwner, "ProceduralAxis")
            << "must be finite and non-zero; keeping " << _properties.ProceduralAxis.x() << " "
            << _properties.ProceduralAxis.y() << " " << _properties.ProceduralAxis.z() << std::endl;
        return;
    }
    _properties.ProceduralAxis = axis;
    dirtyState();
}

void AnisotropicEffect::setDiffuseMap(osg::Image* image)
{
    if (image == _diffuseMap) return;
    _diffuseMap = image;
    dirtyState();
}

void AnisotropicEffect::setSpecularMap(osg::Image* image)
{
    if (image == _specularMap) return;
    _specularMap = image;
    dirtyState();
}

void AnisotropicEffect::setHairShiftMap(osg::Image* image)
{
    if (takeMap(_hairShiftMap, image, "HairShiftMap", "no shift or noise is added")) dirtyState();
}

void AnisotropicEffect::setAnisotropyTexture(osg::Image* image)
{
    if (takeMap(_anisotropyTexture, image, "AnisotropyTexture", "the direction is the tangent's")) dirtyState();
}

// The chosen model's own texture: HAIR's shift map or GGX's direction texture.
osg::Image* AnisotropicEffect::modelMap() const
{
    if (_properties.Model == HAIR) return _hairShiftMap.get();
    if (_properties.Model == GGX) return _anisotropyTexture.get();
    return nullptr;
}

void AnisotropicEffect::lightsChanged(bool hadLights)
{
    // The given lights' uniforms are copied in each update traversal.
    const bool hasLights = getNumLights() > 0;
    if (hasLights != hadLights)
        setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + (hasLights ? 1 : -1));
    dirtyState();
}

osg::Image* AnisotropicEffect::getTable()
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
    if (_properties.Evaluation == ANALYTIC || _properties.Model != STRAND) return nullptr;
    if (_tableDirty) rebuildTable();
    return _lookupImage.valid() ? _lookupImage.get() : _generatedTable.get();
}

const osg::StateSet* AnisotropicEffect::getEffectStateSet()
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
    if (_stateDirty || _tableDirty || !_effectState) rebuild();
    return _effectState.get();
}

void AnisotropicEffect::rebuildTable()
{
    _tableDirty = false;
    if (_properties.Evaluation == ANALYTIC || _properties.Model != STRAND)
    {
        _generatedTable = nullptr;
        _tableTexture = nullptr;
        return;
    }
    osg::Image* table = _lookupImage.get();
    if (!table)
    {
        _generatedTable = createTable(_properties.Evaluation, _properties.TableIndexing, _properties.TableResolution,
                                      _properties.Exponent);
        table = _generatedTable.get();
    }
    _tableTexture = createTexture(table, _properties.TableFilter == NEAREST);
    _stateDirty = true; // the texture and its size go into the StateSet
}

std::array<int, 5> AnisotropicEffect::assignUnits() const
{
    // The textures the state holds, in this order: the table, the diffuse, specular and tangent maps, the
    // model's map.
    const bool wanted[5] = {_properties.Evaluation != ANALYTIC && _properties.Model == STRAND, _diffuseMap.valid(),
                            _specularMap.valid(), _properties.TangentSource == TANGENT_MAP && _tangentMap.valid(),
                            modelMap() != nullptr};
    const unsigned int count = unsigned(std::count(wanted, wanted + 5, true));
    std::vector<int> units;
    if (!detail::allocateTextureUnits(*_takenUnits, unsigned(_properties.FirstTextureUnit), count, units))
    {
        if (!_unitsRefused.exchange(true))
            OSG_WARN << "osgShaderFX::AnisotropicEffect '" << getName() << "': needs " << count
                     << " texture units from FirstTextureUnit " << _properties.FirstTextureUnit
                     << " and finds too few free; "
                     << "using " << _properties.FirstTextureUnit
                     << " on, which the lower StateSets override. Taken: " << _takenUnits->describe(1) << std::endl;
        for (unsigned int i = 0; i < count; ++i) units.push_back(_properties.FirstTextureUnit + int(i));
    }
    std::array<int, 5> assigned{{-1, -1, -1, -1, -1}};
    for (unsigned int slot = 0, next = 0; slot < 5; ++slot)
        if (wanted[slot]) assigned[slot] = units[next++];
    return assigned;
}

void AnisotropicEffect::rebuild()
{
    if (_tableDirty) rebuildTable();
    _stateDirty = false;

    if (!_program)
    {
        _program = new osg::Program;
        _program->setName("osgShaderFX::AnisotropicEffect");
        // The morph module first: a MorphGeometry under the effect morphs before it is lit.
        _program->addShader(loadShaderFiles(osg::Shader::VERTEX,
                                            {"MorphGeometry.glsl", "AnisotropicEffect.glsl", "AnisotropicEffect.vert"})
                                .get());
        _program->addShader(
            loadShaderFiles(osg::Shader::FRAGMENT, {"Fog.glsl", "Shadow.glsl", "AnisotropicEffect.glsl",
                                                    "AnisotropicEffectModels.glsl", "AnisotropicEffect.frag"})
                .get());
        _program->addBindAttribLocation("sfx_Tangent", static_cast<GLuint>(_properties.TangentAttributeIndex));
    }

    // A new StateSet each time: one a draw thread may still hold is never changed.
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName("osgShaderFX::AnisotropicEffect");
    ss->setAttributeAndModes(_program.get());
    // The uniforms of the table's rows (sfx_ambient, sfx_exponent, ...).
    OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(SFX_ADD_PROPERTY_UNIFORM)

    _units = assignUnits();
    const bool strand = _properties.Model == STRAND;
    if (!strand && _properties.Evaluation != ANALYTIC)
        OSG_NOTICE << "osgShaderFX::AnisotropicEffect '" << getName() << "': Evaluation "
                   << (_properties.Evaluation == LOOKUP_TEXTURE ? "LOOKUP_TEXTURE" : "PER_VERTEX")
                   << " tables the STRAND model only; this Model is evaluated per fragment (ANALYTIC)" << std::endl;
    if (strand && _properties.Evaluation == LOOKUP_TEXTURE) ss->setDefine("SFX_ANISO_LOOKUP");
    if (strand && _properties.Evaluation == PER_VERTEX) ss->setDefine("SFX_ANISO_PER_VERTEX");
    if (strand && _properties.Evaluation == LOOKUP_TEXTURE && _properties.TableIndexing == ANGLE)
        ss->setDefine("SFX_ANISO_ANGLE");
    addModelState(*ss);
    if (strand && _properties.Evaluation != ANALYTIC && _tableTexture.valid())
    {
        ss->setTextureAttribute(_units[0], _tableTexture.get());
        ss->addUniform(new osg::Uniform("sfx_table", _units[0]));
        ss->addUniform(new osg::Uniform("sfx_tableSize", float(_tableTexture->getImage()->s())));
    }
    if (_diffuseMap.valid())
    {
        ss->setDefine("SFX_ANISO_DIFFUSE_MAP");
        ss->setTextureAttribute(_units[1], createMapTexture(_diffuseMap.get()).get());
        ss->addUniform(new osg::Uniform("sfx_diffuseMap", _units[1]));
    }
    if (_specularMap.valid())
    {
        ss->setDefine("SFX_ANISO_SPECULAR_MAP");
        ss->setTextureAttribute(_units[2], createMapTexture(_specularMap.get()).get());
        ss->addUniform(new osg::Uniform("sfx_specularMap", _units[2]));
    }
    if (_properties.TangentSource == TANGENT_MAP && _tangentMap.valid())
    {
        ss->setDefine("SFX_ANISO_TANGENT_MAP");
        ss->setTextureAttribute(_units[3], createTexture(_tangentMap.get(), false).get());
        ss->addUniform(new osg::Uniform("sfx_tangentMap", _units[3]));
    }
    else if (_properties.TangentSource == PROCEDURAL || _properties.TangentSource == TANGENT_MAP)
    {
        if (_properties.TangentSource == TANGENT_MAP)
            OSG_WARN << "osgShaderFX::AnisotropicEffect: TangentSource TANGENT_MAP without a TangentMap; using "
                        "PROCEDURAL"
                     << std::endl;
        ss->setDefine("SFX_ANISO_TANGENT_PROCEDURAL");
    }

    if (_properties.MaterialSource == CHILD_MATERIAL) ss->setDefine("SFX_ANISO_CHILD_MATERIAL");
    ss->setDefine("SFX_ANISO_LIGHT_COUNT", std::to_string(lightList().count()));
    ss->setDefine("SFX_ANISO_LIGHT_NUMBERS", lightList().numbers());
    // Read in aliasing mode only; mirrored from the given lights every frame (DYNAMIC then).
    lightList().addUniforms(*ss);
    _effectState = ss;

    osg::ref_ptr<osg::StateSet> aliasing = new osg::StateSet;
    aliasing->setDefine("SFX_ALIASING");
    _aliasingState = aliasing;

    // The children's unit 0 sampled: with a white texel under their own texture, for those that have
    // none, or (where a texture on unit 0 is set above the effect) with that one left in place.
    osg::ref_ptr<osg::StateSet> childTexture = new osg::StateSet;
    childTexture->setDefine("SFX_ANISO_CHILD_TEXTURE");
    childTexture->addUniform(new osg::Uniform("sfx_childTexture", 0));
    _textureAboveState = childTexture;
    childTexture = new osg::StateSet(*childTexture, osg::CopyOp::SHALLOW_COPY);
    childTexture->setTextureAttribute(0, createWhiteTexture().get());
    _childTextureState = childTexture;
}

// The chosen model's define, uniforms and map; nothing of the others.
void AnisotropicEffect::addModelState(osg::StateSet& ss) const
{
    const Properties& p = _properties;
    if (p.Model == HAIR)
    {
        ss.setDefine("SFX_ANISO_HAIR");
        ss.addUniform(new osg::Uniform(
            "sfx_hair", osg::Vec4(p.HairPrimaryShift, p.HairSecondaryShift, p.HairSecondaryExponent, p.HairNoise)));
        ss.addUniform(new osg::Uniform("sfx_hairTint", p.HairSecondaryTint));
    }
    else if (p.Model == GGX)
    {
        ss.setDefine("SFX_ANISO_GGX");
        ss.addUniform(
            new osg::Uniform("sfx_ggx", osg::Vec4(p.Metallic, p.Roughness, p.AnisotropyStrength, p.DielectricF0)));
        // The rotation as its cosine and sine, once here rather than per fragment.
        ss.addUniform(new osg::Uniform("sfx_ggxRotation",
                                       osg::Vec2(std::cos(p.AnisotropyRotation), std::sin(p.AnisotropyRotation))));
    }
    else if (p.Model == WARD)
    {
        ss.setDefine("SFX_ANISO_WARD");
        ss.addUniform(new osg::Uniform("sfx_ward", osg::Vec2(p.WardRoughnessX, p.WardRoughnessY)));
    }
    if (osg::Image* map = modelMap())
    {
        ss.setDefine("SFX_ANISO_MODEL_MAP");
        ss.setTextureAttribute(_units[4], createMapTexture(map).get());
        ss.addUniform(new osg::Uniform("sfx_modelMap", _units[4]));
    }
}

osg::BoundingSphere AnisotropicEffect::computeBound() const
{
    const detail::ReentryGuard guard(this);
    if (!guard.reentered()) return osg::Group::computeBound();
    _cycleMet = true; // cut at the next traversal (a bound cannot change the children)
    detail::warnCycleOnce(_cycleReported, kOwner, getName(), "not traversed again there");
    return osg::BoundingSphere();
}

// The children: a child that is the effect or holds it is refused (a cycle); any other change leaves the
// tangents to be prepared again (AnisotropicEffectTangents.cpp).
bool AnisotropicEffect::closesCycle(const osg::Node* child, const char* call) const
{
    if (!child || !detail::isAncestorOrSelf(child, this)) return false;
    OSG_WARN << "osgShaderFX::AnisotropicEffect '" << getName() << "': " << call << "('" << child->getName()
             << "') refused: the node is the effect itself or holds it (a cycle)" << std::endl;
    return true;
}

bool AnisotropicEffect::addChild(osg::Node* child)
{
    if (closesCycle(child, "addChild") || !osg::Group::addChild(child)) return false;
    _tangentsDirty = true;
    return true;
}

bool AnisotropicEffect::insertChild(unsigned int index, osg::Node* child)
{
    if (closesCycle(child, "insertChild") || !osg::Group::insertChild(index, child)) return false;
    _tangentsDirty = true;
    return true;
}

bool AnisotropicEffect::replaceChild(osg::Node* origChild, osg::Node* newChild)
{
    if (closesCycle(newChild, "replaceChild") || !osg::Group::replaceChild(origChild, newChild)) return false;
    _tangentsDirty = true;
    return true;
}

bool AnisotropicEffect::setChild(unsigned int i, osg::Node* node)
{
    if (closesCycle(node, "setChild") || !osg::Group::setChild(i, node)) return false;
    _tangentsDirty = true;
    return true;
}

void AnisotropicEffect::traverse(osg::NodeVisitor& nv)
{
    {
        const detail::ReentryGuard guard(this);
        if (guard.reentered())
        {
            _cycleMet = true;
            return detail::warnCycleOnce(_cycleReported, kOwner, getName(), "not traversed again there");
        }
        traverseChildren(nv);
    }
    // A cycle closed behind the setters' back, after the effect was read (a group of the file, still being
    // read when the effect took it as a child, later holding the effect): the children that lead back here
    // are removed once this traversal is over, or the cycle's references would keep every node in it alive.
    if (!_cycleMet.exchange(false)) return;
    for (unsigned int i = getNumChildren(); i-- > 0;)
        if (detail::reaches(getChild(i), this))
        {
            OSG_WARN << "osgShaderFX::" << kOwner << " '" << getName() << "': child '" << getChild(i)->getName()
                     << "' leads back to the effect; that child is removed" << std::endl;
            osg::Group::removeChildren(i, 1);
        }
}

void AnisotropicEffect::traverseChildren(osg::NodeVisitor& nv)
{
    _flattenGuard->apply(nv);
    if (!_properties.Enabled)
    {
        osg::Group::traverse(nv); // the children as they are
        return;
    }
    if (nv.getVisitorType() == osg::NodeVisitor::UPDATE_VISITOR && getNumLights() > 0)
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
        lightList().update();
    }

    osgUtil::CullVisitor* cv = nv.asCullVisitor();
    if (!cv)
    {
        osg::Group::traverse(nv);
        return;
    }

    osg::ref_ptr<osg::StateSet> state, aliasing, childTexture, textureAbove, fog, shadow;
    const detail::DrawState above = detail::currentDrawState(*cv, nullptr);
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
        // Complete now: a file's properties have all been read, every child added.
        if (_tangentsDirty) prepareTangentsLocked();
        // The units the children's and the state above's textures take: the effect's own avoid them.
        detail::TextureUnitUse taken = *_childUnits;
        taken.add(above.textureUnits);
        if (taken.mask != _takenUnits->mask)
        {
            *_takenUnits = taken;
            if (_effectState.valid() && assignUnits() != _units) dirtyState();
        }
        if (_stateDirty || _tableDirty || !_effectState) rebuild();
        state = _effectState;
        aliasing = _aliasingState;
        childTexture = _childTextureState;
        textureAbove = _textureAboveState;
        fog = _fog->stateFor(above, detail::usesAliasing(*cv));
        shadow = _shadow->stateFor(above, detail::usesAliasing(*cv));
    }
    // The texture on unit 0 the children are drawn with, theirs or one set above: a white texel
    // stands in where there is none. Whether a child has one can change with any StateSet under the
    // effect, unseen, so the fetch is left out only by setUseChildTexture(false).
    const bool texture = _properties.UseChildTexture;
    if (texture && above.texture0) childTexture = textureAbove;
    detail::ScopedStatePush push(*cv);
    push.pushVariant(state.get(), aliasing.get());
    if (texture)
    {
        push.push(childTexture.get());
        // Its coordinates generated, and it combined, as a TexGen and a TexEnv on unit 0 above the effect
        // say; those the children set themselves mark their StateSet (AnisotropicEffectTangents.cpp).
        push.push(detail::texGenStateFor(above));
        push.push(detail::texEnvStateFor(above));
    }
    push.push(fog.get());
    push.push(shadow.get());
    osg::Group::traverse(nv);
}

detail::GLObjectList AnisotropicEffect::glObjects() const
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
    return detail::glObjectList(_effectState.get(), _aliasingState.get(), _childTextureState.get(),
                                _textureAboveState.get(), _program.get());
}

SFX_FORWARD_GL_OBJECTS(AnisotropicEffect, osg::Group)

} // namespace osgShaderFX
