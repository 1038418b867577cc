/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * MorphGeometry, the state it is drawn with: its own look where no program above takes it over (fixed
 * function's lighting, colours, texture and its generated coordinates, for the state it is drawn in), and
 * its module's state on the texture units free there. */
#include <osgShaderFX/MorphGeometry.h>

#include "MorphGeometryUnits.h"
#include "kit/DrawState.h"
#include "kit/LightList.h"
#include "kit/TextureUnits.h"

#include <osg/Notify>
#include <osg/io_utils>

#include <sstream>

namespace osgShaderFX {

osg::StateSet* MorphGeometry::lookState(const detail::DrawState& d, bool aliasing)
{
    // Fixed function's defaults where the state has no Material or LightModel (OpenGL 2.1, table 6.8).
    const osg::Material* m = d.material;
    osg::ref_ptr<osg::Material> glDefault = m ? nullptr : new osg::Material;
    if (!m) m = glDefault.get();
    const osg::Vec4 sceneAmbient = d.lightModel ? d.lightModel->getAmbientIntensity() : osg::Vec4(0.2f, 0.2f, 0.2f, 1);
    const bool twoSided = d.lighting && d.lightModel && d.lightModel->getTwoSided();
    const bool localViewer = d.lighting && d.lightModel && d.lightModel->getLocalViewer();
    const bool separateSpecular =
        d.lighting && d.lightModel && d.lightModel->getColorControl() == osg::LightModel::SEPARATE_SPECULAR_COLOR;
    const int colorMode = d.lighting && d.material ? int(d.material->getColorMode()) : int(osg::Material::OFF);
    const bool texture = d.texture0 && d.texture2D;
    // Compatibility mode reads the lights OSG turned on through gl_LightSource; aliasing mode the given.
    std::string numbers;
    unsigned int lights = 0;
    if (aliasing)
        numbers = lightList().numbers(), lights = lightList().count();
    else
        for (int i = 0; i < 8; ++i)
            if (d.lights & (1u << i)) numbers += (lights++ ? ", " : "") + std::to_string(i);
    // Each light's parts (SFX_MORPH_LIGHT_KINDS): those it lacks are left out of the shader. Aliasing mode
    // knows the lights it is given; compatibility mode the ones the cull sees positioned (checked at the
    // draw: one positioned after it would win, and every part is then assumed, from the next frame on).
    // No specular term where no material has a specular colour (osg::Material's and OpenGL's default).
    const auto black = [](const osg::Vec4& c) { return c.r() == 0.0f && c.g() == 0.0f && c.b() == 0.0f; };
    const bool materialSpecular = colorMode == int(osg::Material::SPECULAR) ||
                                  !black(m->getSpecular(osg::Material::FRONT)) ||
                                  (twoSided && !black(m->getSpecular(osg::Material::BACK)));
    std::string kinds;
    std::uint32_t assumed = kNoLightParts;
    const bool known = aliasing || !_lightPartsRefused.load();
    for (unsigned int i = 0, k = 0; d.lighting && i < lights; ++i)
    {
        unsigned int parts = detail::kAllLightParts;
        if (aliasing)
            parts = lightList().parts(i);
        else
        {
            while (!(d.lights & (1u << k))) ++k;
            if (known && d.lightsApplied[k]) parts = detail::lightPartsOf(*d.lightsApplied[k]);
            assumed = (assumed & ~(7u << (3 * k))) | (parts << (3 * k));
            ++k;
        }
        if (!materialSpecular) parts &= ~4u;
        kinds += (i ? ", " : "") + std::to_string(parts);
    }
    _assumedLightParts.store(assumed); // every part in aliasing mode: its lights are the ones given

    std::ostringstream key;
    // The texture coordinates generated under an osg::TexGen on unit 0: its mode as the prelude numbers it.
    const int texGen = texture ? detail::texGenNumber(d.texGen0) : 0;
    // Unit 0's osg::TexEnv as the fragment stage numbers it (MODULATE, the default, needs no define).
    const int texEnv = texture ? detail::texEnvNumber(d.texEnv0) : 1;
    key << d.lighting << ' ' << numbers << ' ' << kinds << ' ' << colorMode << ' ' << twoSided << localViewer
        << separateSpecular << ' ' << texture << ' ' << texGen << ' ' << texEnv << ' ' << aliasing;
    if (aliasing && d.lighting)
        for (osg::Material::Face face : {osg::Material::FRONT, osg::Material::BACK})
            key << ' ' << m->getEmission(face) << m->getAmbient(face) << m->getDiffuse(face) << m->getSpecular(face)
                << m->getShininess(face) << sceneAmbient;
    auto found = _looks.find(key.str());
    if (found != _looks.end()) return found->second.get();
    if (_looks.size() >= 64) _looks.clear(); // a material animated per frame: no unbounded growth

    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName("osgShaderFX::MorphGeometry look");
    ss->setAttributeAndModes(_program.get());
    if (d.lighting)
    {
        ss->setDefine("SFX_MORPH_LIGHTING");
        ss->setDefine("SFX_MORPH_LIGHT_COUNT", std::to_string(lights));
        if (lights > 0) ss->setDefine("SFX_MORPH_LIGHT_NUMBERS", numbers);
        if (lights > 0) ss->setDefine("SFX_MORPH_LIGHT_KINDS", kinds);
    }
    switch (colorMode)
    {
    case osg::Material::AMBIENT:
        ss->setDefine("SFX_MORPH_COLOR_MATERIAL", "1");
        break;
    case osg::Material::DIFFUSE:
        ss->setDefine("SFX_MORPH_COLOR_MATERIAL", "2");
        break;
    case osg::Material::SPECULAR:
        ss->setDefine("SFX_MORPH_COLOR_MATERIAL", "3");
        break;
    case osg::Material::EMISSION:
        ss->setDefine("SFX_MORPH_COLOR_MATERIAL", "4");
        break;
    case osg::Material::AMBIENT_AND_DIFFUSE:
        ss->setDefine("SFX_MORPH_COLOR_MATERIAL", "5");
        break;
    default:
        break;
    }
    if (twoSided) ss->setDefine("SFX_MORPH_TWO_SIDED");
    if (localViewer) ss->setDefine("SFX_MORPH_LOCAL_VIEWER");
    if (separateSpecular) ss->setDefine("SFX_MORPH_SEPARATE_SPECULAR");
    if (texture)
    {
        ss->setDefine("SFX_MORPH_TEXTURE");
        if (texGen) ss->setDefine("SFX_TEXGEN", std::to_string(texGen));
        if (texEnv != 1) ss->setDefine("SFX_MORPH_TEXENV", std::to_string(texEnv));
        ss->addUniform(new osg::Uniform("sfx_morphTexture", 0));
    }
    if (aliasing && d.lighting)
    {
        osg::ref_ptr<osg::Uniform> material = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_material", 8);
        osg::ref_ptr<osg::Uniform> shininess = new osg::Uniform(osg::Uniform::FLOAT, "sfx_materialShininess", 2);
        unsigned int k = 0;
        for (osg::Material::Face face : {osg::Material::FRONT, osg::Material::BACK})
        {
            for (const osg::Vec4& c :
                 {m->getEmission(face), m->getAmbient(face), m->getDiffuse(face), m->getSpecular(face)})
                material->setElement(k++, c);
            shininess->setElement(face == osg::Material::FRONT ? 0 : 1, m->getShininess(face));
        }
        ss->addUniform(material.get());
        ss->addUniform(shininess.get());
        ss->addUniform(new osg::Uniform("sfx_sceneAmbient", sceneAmbient));
    }
    _looks[key.str()] = ss;
    return ss.get();
}

void MorphGeometry::drawImplementation(osg::RenderInfo& renderInfo) const
{
    // The look's shader leaves out the parts of a light that its cull did not see it have: where the light
    // applied now has one of them (positioned after the cull looked), every part is assumed from now on.
    const std::uint32_t assumed = _assumedLightParts.load();
    const osg::State* state = renderInfo.getState();
    for (unsigned int k = 0; assumed != kNoLightParts && state && k < 8; ++k)
    {
        const unsigned int parts = (assumed >> (3 * k)) & 7u;
        if (parts == detail::kAllLightParts) continue;
        const osg::Light* applied =
            dynamic_cast<const osg::Light*>(state->getLastAppliedAttribute(osg::StateAttribute::LIGHT, k));
        if (applied && (detail::lightPartsOf(*applied) & ~parts) && !_lightPartsRefused.exchange(true))
            OSG_INFO << "osgShaderFX::MorphGeometry '" << getName() << "': light " << k << " drawn is not the one "
                     << "its cull saw; lit with every part of a light from the next frame on" << std::endl;
    }
    osg::Geometry::drawImplementation(renderInfo);
}

osg::StateSet* MorphGeometry::moduleFor(const detail::TextureUnitUse& used)
{
    // Units 6 and 7 unless the state above (another effect's maps, the user's textures) or the geometry's
    // own StateSet has a texture there: the lower one would win and the morph read it as displacements.
    const unsigned int needed = _normalBuffer.valid() ? 2u : 1u;
    if (!used.taken(detail::kMorphPositionUnit) && (needed == 1 || !used.taken(detail::kMorphNormalUnit)))
        return _state.get();
    std::vector<int> units;
    if (!detail::allocateTextureUnits(used, detail::kMorphPositionUnit, needed, units))
    {
        if (!_unitsRefused.exchange(true))
            OSG_WARN << "osgShaderFX::MorphGeometry '" << getName() << "': no free texture unit for its "
                     << (needed == 1 ? "displacement buffer" : "two displacement buffers") << "; drawn at its base "
                     << "shape. Taken: " << used.describe(1) << std::endl;
        return nullptr;
    }
    const int key = units[0] * int(detail::kMaxTextureUnits) + (needed == 2 ? units[1] : 0);
    auto found = _unitStates.find(key);
    if (found != _unitStates.end()) return found->second.get();
    OSG_INFO << "osgShaderFX::MorphGeometry '" << getName() << "': displacements on texture unit " << units[0]
             << (needed == 2 ? " and normals on " + std::to_string(units[1]) : std::string()) << ", since "
             << used.describe(detail::kMorphPositionUnit) << std::endl;
    // The module's state with its buffers moved: the same uniforms (the weights shared) and defines.
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet(*_state, osg::CopyOp::SHALLOW_COPY);
    ss->removeTextureAttribute(detail::kMorphPositionUnit, osg::StateAttribute::TEXTURE);
    ss->setTextureAttribute(units[0], _positionBuffer.get());
    ss->addUniform(new osg::Uniform("sfx_morphPositions", units[0]));
    if (needed == 2)
    {
        ss->removeTextureAttribute(detail::kMorphNormalUnit, osg::StateAttribute::TEXTURE);
        ss->setTextureAttribute(units[1], _normalBuffer.get());
        ss->addUniform(new osg::Uniform("sfx_morphNormals", units[1]));
    }
    _unitStates[key] = ss;
    return ss.get();
}

} // namespace osgShaderFX
