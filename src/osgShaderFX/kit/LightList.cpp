/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "LightList.h"

#include "Validation.h"

#include <osg/Math>

#include <cmath>

namespace osgShaderFX {
namespace detail {

namespace {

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

} // namespace

LightList& LightList::operator=(const LightList& other)
{
    _lights = other._lights;
    return *this;
}

bool LightList::add(const char* owner, osg::Light* light, bool eyeSpace)
{
    const osg::ref_ptr<osg::Light> held(light); // a refused addLight(new osg::Light) is freed
    if (!light)
    {
        osg::notify(osg::WARN) << "osgShaderFX::" << owner << ": addLight(null) ignored" << std::endl;
        return false;
    }
    if (_lights.size() >= getMaxNumLights())
    {
        osg::notify(osg::WARN) << "osgShaderFX::" << owner << ": at most " << getMaxNumLights() << " lights; light "
                               << light->getLightNum() << " ignored" << std::endl;
        return false;
    }
    // gl_LightSource has 8 entries: a light numbered beyond would not compile (a black frame).
    if (light->getLightNum() < 0 || light->getLightNum() >= int(getMaxNumLights()))
    {
        osg::notify(osg::WARN) << "osgShaderFX::" << owner << ": light number " << light->getLightNum()
                               << " is outside 0.." << getMaxNumLights() - 1 << "; the light is ignored" << std::endl;
        return false;
    }
    _lights.push_back({light, eyeSpace});
    return true;
}

std::string LightList::numbers() const
{
    std::string numbers;
    for (unsigned int i = 0; i < count(); ++i)
        numbers += (i ? ", " : "") + std::to_string(i < _lights.size() ? _lights[i].light->getLightNum() : 0);
    return numbers;
}

unsigned int lightPartsOf(const osg::Light& light)
{
    const osg::Vec4& specular = light.getSpecular();
    return (light.getPosition().w() != 0.0f ? 1u : 0u) | (light.getSpotCutoff() < 180.0f ? 2u : 0u) |
           (specular.r() != 0.0f || specular.g() != 0.0f || specular.b() != 0.0f ? 4u : 0u);
}

unsigned int LightList::parts(unsigned int i) const
{
    if (i < _lights.size()) return lightPartsOf(*_lights[i].light);
    static const unsigned int headlight = lightPartsOf(*createHeadlight()); // asked at every cull
    return headlight;
}

void LightList::addUniforms(osg::StateSet& ss)
{
    const int n = int(count());
    _position = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightPosition", n);
    _ambient = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightAmbient", n);
    _diffuse = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightDiffuse", n);
    _specular = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightSpecular", n);
    _attenuation = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightAttenuation", n);
    _spot = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_lightSpot", n);
    _spotExponent = new osg::Uniform(osg::Uniform::FLOAT, "sfx_lightSpotExponent", n);
    _eyeSpace = new osg::Uniform(osg::Uniform::FLOAT, "sfx_lightEyeSpace", n);
    for (osg::Uniform* u : {_position.get(), _ambient.get(), _diffuse.get(), _specular.get(), _attenuation.get(),
                            _spot.get(), _spotExponent.get(), _eyeSpace.get()})
    {
        if (!_lights.empty()) u->setDataVariance(osg::Object::DYNAMIC); // mirrored from the lights every frame
        ss.addUniform(u);
    }
    if (!_lights.empty()) ss.setDataVariance(osg::Object::DYNAMIC);
    update();
}

void LightList::update()
{
    if (!_position) return;
    osg::ref_ptr<osg::Light> headlight = _lights.empty() ? createHeadlight() : nullptr;
    for (unsigned int i = 0; i < _position->getNumElements(); ++i)
    {
        const osg::Light* light = i < _lights.size() ? _lights[i].light.get() : headlight.get();
        _position->setElement(i, light->getPosition());
        _ambient->setElement(i, light->getAmbient());
        _diffuse->setElement(i, light->getDiffuse());
        _specular->setElement(i, light->getSpecular());
        _attenuation->setElement(i, osg::Vec4(light->getConstantAttenuation(), light->getLinearAttenuation(),
                                              light->getQuadraticAttenuation(), 0.0f));
        const float cutoff = light->getSpotCutoff();
        const float cosCutoff = cutoff >= 180.0f ? -1.0f : float(std::cos(osg::DegreesToRadians(double(cutoff))));
        _spot->setElement(i, osg::Vec4(light->getDirection(), cosCutoff));
        _spotExponent->setElement(i, light->getSpotExponent());
        // The headlight is at the eye: eye space.
        _eyeSpace->setElement(i, i < _lights.size() && !_lights[i].eyeSpace ? 0.0f : 1.0f);
    }
}

} // namespace detail
} // namespace osgShaderFX
