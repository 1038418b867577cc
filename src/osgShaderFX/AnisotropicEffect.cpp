/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * AnisotropicEffect: its properties, the render state it pushes for its children, its lights. */
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/ShaderLoader.h>

#include "TextureSetup.h"
#include "Validation.h"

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
const int kMaxLights = 8;
const float kMaxExponent = 10000.0f;

// osgViewer's headlight: what compatibility mode reads as light 0 under osgviewer.
osg::ref_ptr<osg::Light> createHeadlight()
{
    osg::ref_ptr<osg::Light> light = new osg::Light(0);
    light->setPosition(osg::Vec4(0.0f, 0.0f, 1.0f, 0.0f));
    light->setAmbient(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    light->setDiffuse(osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
    light->setSpecular(osg::Vec4(1.0f, 1.0f, 1.0f, 1.0f));
    return light;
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

bool finiteColor(const char* property, const osg::Vec4& color)
{
    if (detail::finite(color)) return true;
    detail::refuse(kOwner, property) << "has a non-finite component; keeping the previous colour" << std::endl;
    return false;
}

} // namespace

AnisotropicEffect::AnisotropicEffect()
    : _evaluation(ANALYTIC), _tableIndexing(ANGLE), _tableResolution(256), _tableFilter(LINEAR),
      _tangentSource(AUTOMATIC), _tangentAttributeIndex(6), _proceduralAxis(0.0f, 0.0f, 1.0f),
      _proceduralCenter(0.0f, 0.0f, 0.0f), _ambientColor(0.05f, 0.05f, 0.05f, 1.0f),
      _diffuseColor(0.55f, 0.1f, 0.1f, 1.0f), _specularColor(0.9f, 0.85f, 0.8f, 1.0f), _exponent(32.0f),
      _firstTextureUnit(4)
{}

AnisotropicEffect::AnisotropicEffect(const AnisotropicEffect& copy, const osg::CopyOp& copyop)
    : osg::Group(copy, copyop), _evaluation(copy._evaluation), _tableIndexing(copy._tableIndexing),
      _tableResolution(copy._tableResolution), _tableFilter(copy._tableFilter), _lookupImage(copy._lookupImage),
      _tangentSource(copy._tangentSource), _tangentAttributeIndex(copy._tangentAttributeIndex),
      _tangentMap(copy._tangentMap), _proceduralAxis(copy._proceduralAxis), _proceduralCenter(copy._proceduralCenter),
      _ambientColor(copy._ambientColor), _diffuseColor(copy._diffuseColor), _specularColor(copy._specularColor),
      _exponent(copy._exponent), _diffuseMap(copy._diffuseMap), _specularMap(copy._specularMap),
      _firstTextureUnit(copy._firstTextureUnit), _lights(copy._lights)
{
    // Derived state is rebuilt for the copy on its first cull.
    if (!_lights.empty()) setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + 1);
}

AnisotropicEffect::~AnisotropicEffect() {}

void AnisotropicEffect::setEvaluation(Evaluation evaluation)
{
    if (evaluation < ANALYTIC || evaluation > PER_VERTEX)
    {
        detail::refuse(kOwner, "Evaluation") << int(evaluation) << " is not a mode; using ANALYTIC" << std::endl;
        evaluation = ANALYTIC;
    }
    if (evaluation == _evaluation) return;
    _evaluation = evaluation;
    dirtyProgram();
    dirtyTable();
}

void AnisotropicEffect::setTableIndexing(TableIndexing indexing)
{
    if (indexing != DOT_PRODUCT && indexing != ANGLE)
    {
        detail::refuse(kOwner, "TableIndexing") << int(indexing) << " is unknown; using ANGLE" << std::endl;
        indexing = ANGLE;
    }
    if (indexing == _tableIndexing) return;
    _tableIndexing = indexing;
    dirtyProgram();
    dirtyTable();
}

void AnisotropicEffect::setTableResolution(int resolution)
{
    resolution = detail::inRange(kOwner, "TableResolution", resolution, 1, getMaxTableResolution(), 256);
    if (resolution == _tableResolution) return;
    _tableResolution = resolution;
    dirtyTable();
}

void AnisotropicEffect::setTableFilter(TableFilter filter)
{
    if (filter != LINEAR && filter != NEAREST) filter = LINEAR;
    if (filter == _tableFilter) return;
    _tableFilter = filter;
    dirtyTable();
}

void AnisotropicEffect::setLookupImage(osg::Image* image)
{
    if (image && (image->s() < 1 || image->t() < 1 || !image->data()))
    {
        detail::refuse(kOwner, "LookupImage")
            << "'" << image->getFileName() << "' holds no pixels; generating the table instead" << std::endl;
        image = nullptr;
    }
    if (image == _lookupImage) return;
    _lookupImage = image;
    dirtyTable();
}

void AnisotropicEffect::setTangentSource(TangentSource source)
{
    if (source < AUTOMATIC || source > PROCEDURAL)
    {
        detail::refuse(kOwner, "TangentSource") << int(source) << " is unknown; using AUTOMATIC" << std::endl;
        source = AUTOMATIC;
    }
    if (source == _tangentSource) return;
    _tangentSource = source;
    dirtyProgram();
    if (source == AUTOMATIC) prepareTangents();
}

void AnisotropicEffect::setTangentAttributeIndex(int index)
{
    // Slots free in both OSG modes; the others alias gl_Normal, gl_Color & co.
    if (index != 1 && index != 6 && index != 7)
    {
        detail::refuse(kOwner, "TangentAttributeIndex")
            << index << " is not one of 1, 6, 7 (free in both OSG modes); keeping " << _tangentAttributeIndex
            << std::endl;
        return;
    }
    if (index == _tangentAttributeIndex) return;
    _tangentAttributeIndex = index;
    _program = nullptr;
    dirtyProgram();
    prepareTangents();
}

void AnisotropicEffect::setTangentMap(osg::Image* image)
{
    if (image == _tangentMap) return;
    _tangentMap = image;
    dirtyProgram();
}

void AnisotropicEffect::setProceduralAxis(const osg::Vec3& axis)
{
    if (!detail::finite(axis) || axis.length2() == 0.0f)
    {
        detail::refuse(kOwner, "ProceduralAxis")
            << "must be finite and non-zero; keeping " << _proceduralAxis.x() << " " << _proceduralAxis.y() << " "
            << _proceduralAxis.z() << std::endl;
        return;
    }
    _proceduralAxis = axis;
    dirtyProgram();
}

void AnisotropicEffect::setProceduralCenter(const osg::Vec3& center)
{
    if (!detail::finite(center))
    {
        detail::refuse(kOwner, "ProceduralCenter") << "must be finite; keeping the previous one" << std::endl;
        return;
    }
    _proceduralCenter = center;
    dirtyProgram();
}

void AnisotropicEffect::setAmbientColor(const osg::Vec4& color)
{
    if (!finiteColor("AmbientColor", color)) return;
    _ambientColor = color;
    dirtyProgram();
}

void AnisotropicEffect::setDiffuseColor(const osg::Vec4& color)
{
    if (!finiteColor("DiffuseColor", color)) return;
    _diffuseColor = color;
    dirtyProgram();
}

void AnisotropicEffect::setSpecularColor(const osg::Vec4& color)
{
    if (!finiteColor("SpecularColor", color)) return;
    _specularColor = color;
    dirtyProgram();
}

void AnisotropicEffect::setExponent(float exponent)
{
    exponent = detail::inRange(kOwner, "Exponent", exponent, 0.0f, kMaxExponent, 32.0f);
    if (exponent == _exponent) return;
    _exponent = exponent;
    dirtyProgram();
    if (_evaluation != ANALYTIC) dirtyTable();
}

void AnisotropicEffect::setDiffuseMap(osg::Image* image)
{
    if (image == _diffuseMap) return;
    _diffuseMap = image;
    dirtyProgram();
}

void AnisotropicEffect::setSpecularMap(osg::Image* image)
{
    if (image == _specularMap) return;
    _specularMap = image;
    dirtyProgram();
}

void AnisotropicEffect::setFirstTextureUnit(int unit)
{
    if (unit < 0 || unit > 28)
    {
        detail::refuse(kOwner, "FirstTextureUnit")
            << unit << " is outside 0..28; keeping " << _firstTextureUnit << std::endl;
        return;
    }
    if (unit == _firstTextureUnit) return;
    _firstTextureUnit = unit;
    dirtyProgram();
}

void AnisotropicEffect::addLight(osg::Light* light, bool eyeSpace)
{
    if (!light)
    {
        OSG_WARN << "osgShaderFX::AnisotropicEffect: addLight(null) ignored" << std::endl;
        return;
    }
    if (_lights.size() >= static_cast<std::size_t>(kMaxLights))
    {
        OSG_WARN << "osgShaderFX::AnisotropicEffect: at most " << kMaxLights << " lights; light "
                 << light->getLightNum() << " ignored" << std::endl;
        return;
    }
    if (_lights.empty()) setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + 1);
    _lights.push_back({light, eyeSpace});
    dirtyProgram();
}

void AnisotropicEffect::removeLights()
{
    if (_lights.empty()) return;
    _lights.clear();
    setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() - 1);
    dirtyProgram();
}

osg::Image* AnisotropicEffect::getTable()
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
    if (_evaluation == ANALYTIC) return nullptr;
    if (_tableDirty) rebuildTable();
    return _lookupImage.valid() ? _lookupImage.get() : _generatedTable.get();
}

const osg::StateSet* AnisotropicEffect::getEffectStateSet()
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
    if (_programDirty || _tableDirty || !_compatState) rebuild();
    return _compatState.get();
}

void AnisotropicEffect::rebuildTable()
{
    _tableDirty = false;
    if (_evaluation == ANALYTIC)
    {
        _generatedTable = nullptr;
        _tableTexture = nullptr;
        return;
    }
    osg::Image* table = _lookupImage.get();
    if (!table)
    {
        _generatedTable = createTable(_evaluation, _tableIndexing, _tableResolution, _exponent);
        table = _generatedTable.get();
    }
    _tableTexture = createTexture(table, _tableFilter == NEAREST);
    _programDirty = true; // the texture and its size go into the StateSet
}

void AnisotropicEffect::rebuild()
{
    if (_tableDirty) rebuildTable();
    _programDirty = false;

    if (!_program)
    {
        _program = new osg::Program;
        _program->setName("osgShaderFX::AnisotropicEffect");
        _program->addShader(
            loadShaderFiles(osg::Shader::VERTEX, {"AnisotropicEffect.glsl", "AnisotropicEffect.vert"}).get());
        _program->addShader(
            loadShaderFiles(osg::Shader::FRAGMENT, {"AnisotropicEffect.glsl", "AnisotropicEffect.frag"}).get());
        _program->addBindAttribLocation("sfx_Tangent", static_cast<GLuint>(_tangentAttributeIndex));
    }

    // A new StateSet each time: one a draw thread may still hold is never changed.
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName("osgShaderFX::AnisotropicEffect");
    ss->setAttributeAndModes(_program.get());
    ss->addUniform(new osg::Uniform("sfx_ambient", _ambientColor));
    ss->addUniform(new osg::Uniform("sfx_diffuse", _diffuseColor));
    ss->addUniform(new osg::Uniform("sfx_specular", _specularColor));
    ss->addUniform(new osg::Uniform("sfx_exponent", _exponent));
    ss->addUniform(new osg::Uniform("sfx_proceduralAxis", _proceduralAxis));
    ss->addUniform(new osg::Uniform("sfx_proceduralCenter", _proceduralCenter));

    const int unit = _firstTextureUnit;
    if (_evaluation == LOOKUP_TEXTURE) ss->setDefine("SFX_ANISO_LOOKUP");
    if (_evaluation == PER_VERTEX) ss->setDefine("SFX_ANISO_PER_VERTEX");
    if (_evaluation == LOOKUP_TEXTURE && _tableIndexing == ANGLE) ss->setDefine("SFX_ANISO_ANGLE");
    if (_evaluation != ANALYTIC && _tableTexture.valid())
    {
        ss->setTextureAttribute(unit, _tableTexture.get());
        ss->addUniform(new osg::Uniform("sfx_table", unit));
        ss->addUniform(new osg::Uniform("sfx_tableSize", float(_tableTexture->getImage()->s())));
    }
    if (_diffuseMap.valid())
    {
        ss->setDefine("SFX_ANISO_DIFFUSE_MAP");
        ss->setTextureAttribute(unit + 1, createMapTexture(_diffuseMap.get()).get());
        ss->addUniform(new osg::Uniform("sfx_diffuseMap", unit + 1));
    }
    if (_specularMap.valid())
    {
        ss->setDefine("SFX_ANISO_SPECULAR_MAP");
        ss->setTextureAttribute(unit + 2, createMapTexture(_specularMap.get()).get());
        ss->addUniform(new osg::Uniform("sfx_specularMap", unit + 2));
    }
    if (_tangentSource == TANGENT_MAP && _tangentMap.valid())
    {
        ss->setDefine("SFX_ANISO_TANGENT_MAP");
        ss->setTextureAttribute(unit + 3, createTexture(_tangentMap.get(), false).get());
        ss->addUniform(new osg::Uniform("sfx_tangentMap", unit + 3));
    }
    else if (_tangentSource == PROCEDURAL || _tangentSource == TANGENT_MAP)
    {
        if (_tangentSource == TANGENT_MAP)
            OSG_WARN << "osgShaderFX::AnisotropicEffect: TangentSource TANGENT_MAP without a TangentMap; using "
                        "PROCEDURAL"
                     << std::endl;
        ss->setDefine("SFX_ANISO_TANGENT_PROCEDURAL");
    }

    const int lightCount = std::max(1, static_cast<int>(_lights.size()));
    ss->setDefine("SFX_ANISO_LIGHT_COUNT", std::to_string(lightCount));
    std::string numbers;
    _lightPosition = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightPosition", lightCount);
    _lightDiffuse = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightDiffuse", lightCount);
    _lightSpecular = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightSpecular", lightCount);
    osg::ref_ptr<osg::Uniform> eyeSpace = new osg::Uniform(osg::Uniform::FLOAT, "sfx_lightEyeSpace", lightCount);
    for (int i = 0; i < lightCount; ++i)
    {
        const bool given = i < static_cast<int>(_lights.size());
        numbers += (i ? ", " : "") + std::to_string(given ? _lights[i].light->getLightNum() : 0);
        eyeSpace->setElement(i, given && !_lights[i].eyeSpace ? 0.0f : 1.0f);
    }
    ss->setDefine("SFX_ANISO_LIGHT_NUMBERS", numbers);
    ss->addUniform(eyeSpace.get());
    ss->addUniform(_lightPosition.get());
    ss->addUniform(_lightDiffuse.get());
    ss->addUniform(_lightSpecular.get());
    updateLightUniforms();
    if (!_lights.empty())
    {
        // Mirrored from the given lights every frame.
        ss->setDataVariance(osg::Object::DYNAMIC);
        _lightPosition->setDataVariance(osg::Object::DYNAMIC);
        _lightDiffuse->setDataVariance(osg::Object::DYNAMIC);
        _lightSpecular->setDataVariance(osg::Object::DYNAMIC);
    }
    _compatState = ss;

    osg::ref_ptr<osg::StateSet> aliasing = new osg::StateSet;
    aliasing->setDefine("SFX_ALIASING");
    _aliasingState = aliasing;
}

void AnisotropicEffect::updateLightUniforms()
{
    if (!_lightPosition) return;
    osg::ref_ptr<osg::Light> headlight = _lights.empty() ? createHeadlight() : nullptr;
    const unsigned int count = _lightPosition->getNumElements();
    for (unsigned int i = 0; i < count; ++i)
    {
        const osg::Light* light = i < _lights.size() ? _lights[i].light.get() : headlight.get();
        _lightPosition->setElement(i, light->getPosition());
        _lightDiffuse->setElement(i, light->getDiffuse());
        _lightSpecular->setElement(i, light->getSpecular());
    }
}

void AnisotropicEffect::traverse(osg::NodeVisitor& nv)
{
    if (nv.getVisitorType() == osg::NodeVisitor::UPDATE_VISITOR && !_lights.empty())
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
        updateLightUniforms();
    }

    osgUtil::CullVisitor* cv = nv.asCullVisitor();
    if (!cv)
    {
        osg::Group::traverse(nv);
        return;
    }

    osg::ref_ptr<osg::StateSet> state, aliasing;
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
        if (_programDirty || _tableDirty || !_compatState) rebuild();
        state = _compatState;
        aliasing = _aliasingState;
    }
    // Decided per cull from the context's own State: one effect serves
    // contexts with and without attribute aliasing at once.
    const osg::State* glState = cv->getState();
    const bool useAliasing = glState && glState->getUseVertexAttributeAliasing();
    cv->pushStateSet(state.get());
    if (useAliasing) cv->pushStateSet(aliasing.get());
    osg::Group::traverse(nv);
    if (useAliasing) cv->popStateSet();
    cv->popStateSet();
}

void AnisotropicEffect::resizeGLObjectBuffers(unsigned int maxSize)
{
    osg::Group::resizeGLObjectBuffers(maxSize);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
    if (_compatState.valid()) _compatState->resizeGLObjectBuffers(maxSize);
    if (_program.valid()) _program->resizeGLObjectBuffers(maxSize);
}

void AnisotropicEffect::releaseGLObjects(osg::State* state) const
{
    osg::Group::releaseGLObjects(state);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(const_cast<OpenThreads::Mutex&>(_rebuildMutex));
    if (_compatState.valid()) _compatState->releaseGLObjects(state);
    if (_program.valid()) _program->releaseGLObjects(state);
}

} // namespace osgShaderFX
