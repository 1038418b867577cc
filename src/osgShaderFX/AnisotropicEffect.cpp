/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/ShaderLoader.h>

#include <osg/Geometry>
#include <osg/Math>
#include <osg/NodeVisitor>
#include <osg/Notify>
#include <osgUtil/CullVisitor>
#include <osgUtil/TangentSpaceGenerator>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <cmath>

namespace osgShaderFX {

namespace {

const int kMaxLights = 8;
const int kMaxTableResolution = 4096;
const float kMaxExponent = 10000.0f;

bool finite(const osg::Vec3& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool finite(const osg::Vec4& v)
{
    return finite(osg::Vec3(v.x(), v.y(), v.z())) && std::isfinite(v.w());
}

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

osg::ref_ptr<osg::Texture2D> createTexture(osg::Image* image, bool nearest)
{
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
    texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    const osg::Texture::FilterMode filter = nearest ? osg::Texture::NEAREST : osg::Texture::LINEAR;
    texture->setFilter(osg::Texture::MIN_FILTER, filter);
    texture->setFilter(osg::Texture::MAG_FILTER, filter);
    texture->setResizeNonPowerOfTwoHint(false);
    return texture;
}

// Finds or makes the tangent attribute of every geometry below a node, and
// cleans what it finds: a wrong-sized array is dropped, non-finite entries zeroed.
class TangentVisitor : public osg::NodeVisitor
{
public:
    TangentVisitor(unsigned int index, bool generate)
        : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), _index(index), _generate(generate)
    {}

    void apply(osg::Geometry& geometry) override
    {
        ++geometries;
        bool changed = false;
        const osg::Array* vertices = geometry.getVertexArray();
        const unsigned int count = vertices ? vertices->getNumElements() : 0;
        osg::Array* tangents = geometry.getVertexAttribArray(_index);
        if (tangents && tangents->getNumElements() != count)
        {
            OSG_WARN << "osgShaderFX::AnisotropicEffect: geometry '" << geometry.getName() << "' has "
                     << tangents->getNumElements() << " tangents for " << count << " vertices; ignoring them"
                     << std::endl;
            geometry.setVertexAttribArray(_index, nullptr);
            tangents = nullptr;
            changed = true;
        }
        if (!tangents && _generate && count > 0 && geometry.getTexCoordArray(0) && geometry.getNormalArray())
        {
            osg::ref_ptr<osgUtil::TangentSpaceGenerator> generator = new osgUtil::TangentSpaceGenerator;
            generator->generate(&geometry, 0);
            osg::Vec4Array* generated = generator->getTangentArray();
            if (generated && generated->size() == count)
            {
                geometry.setVertexAttribArray(_index, generated, osg::Array::BIND_PER_VERTEX);
                tangents = generated;
                ++generatedFor;
                changed = true;
            }
        }
        if (tangents)
        {
            ++withTangents;
            changed = zeroNonFinite(geometry, *tangents) > 0 || changed;
        }
        else
            ++without;
        // Only a geometry whose arrays changed needs its GL objects rebuilt.
        if (changed) geometry.dirtyGLObjects();
    }

    unsigned int geometries = 0, withTangents = 0, generatedFor = 0, without = 0;

private:
    template <class A> unsigned int zero(A& array)
    {
        unsigned int bad = 0;
        for (auto& v : array)
            if (!finite(v)) v = typename A::ElementDataType(), ++bad;
        if (bad) array.dirty();
        return bad;
    }

    unsigned int zeroNonFinite(osg::Geometry& geometry, osg::Array& tangents)
    {
        unsigned int bad = 0;
        if (auto* v3 = dynamic_cast<osg::Vec3Array*>(&tangents)) bad = zero(*v3);
        if (auto* v4 = dynamic_cast<osg::Vec4Array*>(&tangents)) bad = zero(*v4);
        if (bad)
            OSG_WARN << "osgShaderFX::AnisotropicEffect: geometry '" << geometry.getName() << "' has " << bad
                     << " non-finite tangents; they fall back to the procedural direction" << std::endl;
        return bad;
    }

    unsigned int _index;
    bool _generate;
};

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
        OSG_WARN << "osgShaderFX::AnisotropicEffect: Evaluation " << int(evaluation) << " is not a mode; using ANALYTIC"
                 << std::endl;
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
        OSG_WARN << "osgShaderFX::AnisotropicEffect: TableIndexing " << int(indexing) << " is unknown; using ANGLE"
                 << std::endl;
        indexing = ANGLE;
    }
    if (indexing == _tableIndexing) return;
    _tableIndexing = indexing;
    dirtyProgram();
    dirtyTable();
}

void AnisotropicEffect::setTableResolution(int resolution)
{
    if (resolution < 1 || resolution > kMaxTableResolution)
    {
        const int safe = std::clamp(resolution, 1, kMaxTableResolution);
        OSG_WARN << "osgShaderFX::AnisotropicEffect: TableResolution " << resolution << " is outside 1.."
                 << kMaxTableResolution << "; using " << safe << std::endl;
        resolution = safe;
    }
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
        OSG_WARN << "osgShaderFX::AnisotropicEffect: LookupImage '" << image->getFileName()
                 << "' holds no pixels; generating the table instead" << std::endl;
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
        OSG_WARN << "osgShaderFX::AnisotropicEffect: TangentSource " << int(source) << " is unknown; using AUTOMATIC"
                 << std::endl;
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
        OSG_WARN << "osgShaderFX::AnisotropicEffect: TangentAttributeIndex " << index
                 << " is not one of 1, 6, 7 (free in both OSG modes); keeping " << _tangentAttributeIndex << std::endl;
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
    if (!finite(axis) || axis.length2() == 0.0f)
    {
        OSG_WARN << "osgShaderFX::AnisotropicEffect: ProceduralAxis must be finite and non-zero; keeping "
                 << _proceduralAxis.x() << " " << _proceduralAxis.y() << " " << _proceduralAxis.z() << std::endl;
        return;
    }
    _proceduralAxis = axis;
    dirtyProgram();
}

void AnisotropicEffect::setProceduralCenter(const osg::Vec3& center)
{
    if (!finite(center))
    {
        OSG_WARN << "osgShaderFX::AnisotropicEffect: ProceduralCenter must be finite; keeping the previous one"
                 << std::endl;
        return;
    }
    _proceduralCenter = center;
    dirtyProgram();
}

#define OSGSHADERFX_COLOR_SETTER(Name, member)                                                                         \
    void AnisotropicEffect::set##Name(const osg::Vec4& color)                                                          \
    {                                                                                                                  \
        if (!finite(color))                                                                                            \
        {                                                                                                              \
            OSG_WARN << "osgShaderFX::AnisotropicEffect: " #Name " has a non-finite component; keeping the previous "  \
                        "colour"                                                                                       \
                     << std::endl;                                                                                     \
            return;                                                                                                    \
        }                                                                                                              \
        member = color;                                                                                                \
        dirtyProgram();                                                                                                \
    }
OSGSHADERFX_COLOR_SETTER(AmbientColor, _ambientColor)
OSGSHADERFX_COLOR_SETTER(DiffuseColor, _diffuseColor)
OSGSHADERFX_COLOR_SETTER(SpecularColor, _specularColor)
#undef OSGSHADERFX_COLOR_SETTER

void AnisotropicEffect::setExponent(float exponent)
{
    if (!std::isfinite(exponent) || exponent < 0.0f || exponent > kMaxExponent)
    {
        const float safe = std::isfinite(exponent) ? std::clamp(exponent, 0.0f, kMaxExponent) : 32.0f;
        OSG_WARN << "osgShaderFX::AnisotropicEffect: Exponent " << exponent << " is outside 0.." << kMaxExponent
                 << "; using " << safe << std::endl;
        exponent = safe;
    }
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
        OSG_WARN << "osgShaderFX::AnisotropicEffect: FirstTextureUnit " << unit << " is outside 0..28; keeping "
                 << _firstTextureUnit << std::endl;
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

void AnisotropicEffect::strandTerms(double lt, double vt, double& diffuse, double& specularBase)
{
    lt = std::clamp(lt, -1.0, 1.0);
    vt = std::clamp(vt, -1.0, 1.0);
    diffuse = std::sqrt(std::max(1.0 - lt * lt, 0.0));
    specularBase = diffuse * std::sqrt(std::max(1.0 - vt * vt, 0.0)) - lt * vt;
}

osg::ref_ptr<osg::Image> AnisotropicEffect::createTable(Evaluation evaluation, TableIndexing indexing, int resolution,
                                                        float exponent)
{
    resolution = std::clamp(resolution, 1, kMaxTableResolution);
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(resolution, resolution, 1, GL_RGBA, GL_FLOAT);
    image->setInternalTextureFormat(GL_RGBA32F_ARB);
    // Texel i holds the exact value at x = i / (resolution - 1): the shader
    // addresses texel centres, so the first and last texels are the ends.
    auto at = [resolution](int i) { return resolution > 1 ? double(i) / (resolution - 1) : 0.5; };
    for (int j = 0; j < resolution; ++j)
    {
        float* row = reinterpret_cast<float*>(image->data(0, j));
        for (int i = 0; i < resolution; ++i)
        {
            double diffuse = 0.0, specular = 0.0;
            if (evaluation == PER_VERTEX)
            {
                diffuse = std::max(2.0 * at(i) - 1.0, 0.0);
                specular = std::pow(std::max(2.0 * at(j) - 1.0, 0.0), double(exponent));
            }
            else
            {
                const double lt = indexing == ANGLE ? std::cos(at(i) * osg::PI) : 2.0 * at(i) - 1.0;
                const double vt = indexing == ANGLE ? std::cos(at(j) * osg::PI) : 2.0 * at(j) - 1.0;
                double base = 0.0;
                strandTerms(lt, vt, diffuse, base);
                specular = std::pow(std::max(base, 0.0), double(exponent));
            }
            row[4 * i + 0] = row[4 * i + 1] = row[4 * i + 2] = float(diffuse);
            row[4 * i + 3] = float(specular);
        }
    }
    image->setFileName("AnisotropicEffect table");
    return image;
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

unsigned int AnisotropicEffect::prepareTangents()
{
    std::vector<osg::Node*> children;
    for (unsigned int i = 0; i < getNumChildren(); ++i) children.push_back(getChild(i));
    return prepareTangentsOf(children);
}

unsigned int AnisotropicEffect::prepareTangentsOf(const std::vector<osg::Node*>& nodes)
{
    const bool generate = _tangentSource == AUTOMATIC;
    TangentVisitor visitor(static_cast<unsigned int>(_tangentAttributeIndex), generate);
    for (osg::Node* node : nodes)
        if (node) node->accept(visitor);
    if (visitor.generatedFor > 0)
        OSG_NOTICE << "osgShaderFX::AnisotropicEffect: generated tangents from texture coordinates for "
                   << visitor.generatedFor << " geometr" << (visitor.generatedFor == 1 ? "y" : "ies") << std::endl;
    if (visitor.without > 0 && (_tangentSource == AUTOMATIC || _tangentSource == TANGENT_ATTRIBUTE))
        OSG_NOTICE << "osgShaderFX::AnisotropicEffect: " << visitor.without << " geometr"
                   << (visitor.without == 1 ? "y has" : "ies have")
                   << " neither tangents nor texture coordinates; they use procedural tangents around the axis ("
                   << _proceduralAxis.x() << ", " << _proceduralAxis.y() << ", " << _proceduralAxis.z() << ")"
                   << std::endl;
    return visitor.geometries;
}

void AnisotropicEffect::prepareNewChild(osg::Node* child)
{
    // Only the new subgraph: the other children were prepared when they came.
    if (child && (_tangentSource == AUTOMATIC || _tangentSource == TANGENT_ATTRIBUTE)) prepareTangentsOf({child});
}

bool AnisotropicEffect::addChild(osg::Node* child)
{
    if (!osg::Group::addChild(child)) return false;
    prepareNewChild(child);
    return true;
}

bool AnisotropicEffect::insertChild(unsigned int index, osg::Node* child)
{
    if (!osg::Group::insertChild(index, child)) return false;
    prepareNewChild(child);
    return true;
}

bool AnisotropicEffect::replaceChild(osg::Node* origChild, osg::Node* newChild)
{
    if (!osg::Group::replaceChild(origChild, newChild)) return false;
    prepareNewChild(newChild);
    return true;
}

bool AnisotropicEffect::setChild(unsigned int i, osg::Node* node)
{
    if (!osg::Group::setChild(i, node)) return false;
    prepareNewChild(node);
    return true;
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
        osg::ref_ptr<osg::Texture2D> texture = createTexture(_diffuseMap.get(), false);
        texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
        texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
        ss->setTextureAttribute(unit + 1, texture.get());
        ss->addUniform(new osg::Uniform("sfx_diffuseMap", unit + 1));
    }
    if (_specularMap.valid())
    {
        ss->setDefine("SFX_ANISO_SPECULAR_MAP");
        osg::ref_ptr<osg::Texture2D> texture = createTexture(_specularMap.get(), false);
        texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
        texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
        ss->setTextureAttribute(unit + 2, texture.get());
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
