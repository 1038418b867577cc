/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * .osgt/.osgb wrapper of osgShaderFX::AnisotropicEffect. Every value goes
 * through the class's public setters, which validate it (range, NaN) and
 * warn naming the property; tokens that are no value at all are caught here.
 * Nothing derived (table, program, state) is written: it is rebuilt from
 * these properties on the first cull.
 */
#include "StrictValues.h"

#include <osgShaderFX/AnisotropicEffect.h>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

namespace {

using Effect = osgShaderFX::AnisotropicEffect;
using namespace osgShaderFX::serializers;

const char* const kOwner = "AnisotropicEffect";

// The constructor is the one place defaults are written down.
osg::ref_ptr<Effect> defaults()
{
    return new Effect;
}

const std::vector<std::pair<const char*, Effect::Evaluation>> kEvaluations = {
    {"ANALYTIC", Effect::ANALYTIC}, {"LOOKUP_TEXTURE", Effect::LOOKUP_TEXTURE}, {"PER_VERTEX", Effect::PER_VERTEX}};
const std::vector<std::pair<const char*, Effect::TableIndexing>> kIndexings = {{"DOT_PRODUCT", Effect::DOT_PRODUCT},
                                                                               {"ANGLE", Effect::ANGLE}};
const std::vector<std::pair<const char*, Effect::TableFilter>> kFilters = {{"LINEAR", Effect::LINEAR},
                                                                           {"NEAREST", Effect::NEAREST}};
const std::vector<std::pair<const char*, Effect::TangentSource>> kTangentSources = {
    {"AUTOMATIC", Effect::AUTOMATIC},
    {"TANGENT_ATTRIBUTE", Effect::TANGENT_ATTRIBUTE},
    {"TANGENT_MAP", Effect::TANGENT_MAP},
    {"PROCEDURAL", Effect::PROCEDURAL}};

#define SFX_ENUM_PROPERTY(PROP, NAMES)                                                                                 \
    bool check##PROP(const Effect& e)                                                                                  \
    {                                                                                                                  \
        return e.get##PROP() != defaults()->get##PROP();                                                               \
    }                                                                                                                  \
    bool read##PROP(osgDB::InputStream& is, Effect& e)                                                                 \
    {                                                                                                                  \
        auto value = e.get##PROP();                                                                                    \
        if (readEnum(is, value, NAMES, kOwner, #PROP)) e.set##PROP(value);                                             \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const Effect& e)                                                         \
    {                                                                                                                  \
        writeEnum(os, e.get##PROP(), NAMES);                                                                           \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

#define SFX_NUMBER_PROPERTY(PROP, TYPE, INTEGER)                                                                       \
    bool check##PROP(const Effect& e)                                                                                  \
    {                                                                                                                  \
        return e.get##PROP() != defaults()->get##PROP();                                                               \
    }                                                                                                                  \
    bool read##PROP(osgDB::InputStream& is, Effect& e)                                                                 \
    {                                                                                                                  \
        double value = 0.0;                                                                                            \
        std::string token;                                                                                             \
        if (readNumber(is, value, INTEGER, token))                                                                     \
            e.set##PROP(static_cast<TYPE>(value));                                                                     \
        else                                                                                                           \
            warnBadValue(kOwner, #PROP, token, "keeping the default");                                                 \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const Effect& e)                                                         \
    {                                                                                                                  \
        writeNumber(os, e.get##PROP(), INTEGER);                                                                       \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

#define SFX_VEC_PROPERTY(PROP, VEC, N)                                                                                 \
    bool check##PROP(const Effect& e)                                                                                  \
    {                                                                                                                  \
        return e.get##PROP() != defaults()->get##PROP();                                                               \
    }                                                                                                                  \
    bool read##PROP(osgDB::InputStream& is, Effect& e)                                                                 \
    {                                                                                                                  \
        VEC value;                                                                                                     \
        if (readFloats<N>(is, value.ptr(), kOwner, #PROP)) e.set##PROP(value);                                         \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const Effect& e)                                                         \
    {                                                                                                                  \
        for (int i = 0; i < N; ++i) os << e.get##PROP()[i];                                                            \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

// Images: written as OSG writes images (file name, or the pixels inline for
// images that have none). One that cannot be read back is reported by name
// of the property and the effect keeps working without it.
#define SFX_IMAGE_PROPERTY(PROP, WITHOUT)                                                                              \
    bool check##PROP(const Effect& e)                                                                                  \
    {                                                                                                                  \
        return e.get##PROP() != nullptr;                                                                               \
    }                                                                                                                  \
    bool read##PROP(osgDB::InputStream& is, Effect& e)                                                                 \
    {                                                                                                                  \
        osg::ref_ptr<osg::Image> image = is.readImage();                                                               \
        if (image.valid() && image->data())                                                                            \
            e.set##PROP(image.get());                                                                                  \
        else                                                                                                           \
            OSG_WARN << "osgShaderFX::" << kOwner << ": property " #PROP ": the image could not be read"               \
                     << (image.valid() ? " ('" + image->getFileName() + "')" : std::string()) << "; " WITHOUT          \
                     << std::endl;                                                                                     \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const Effect& e)                                                         \
    {                                                                                                                  \
        os.writeImage(e.get##PROP());                                                                                  \
        return true;                                                                                                   \
    }

SFX_ENUM_PROPERTY(Evaluation, kEvaluations)
SFX_ENUM_PROPERTY(TableIndexing, kIndexings)
SFX_NUMBER_PROPERTY(TableResolution, int, true)
SFX_ENUM_PROPERTY(TableFilter, kFilters)
SFX_IMAGE_PROPERTY(LookupImage, "the table is generated instead")
SFX_ENUM_PROPERTY(TangentSource, kTangentSources)
SFX_NUMBER_PROPERTY(TangentAttributeIndex, int, true)
SFX_IMAGE_PROPERTY(TangentMap, "procedural tangents are used instead")
SFX_VEC_PROPERTY(ProceduralAxis, osg::Vec3f, 3)
SFX_VEC_PROPERTY(ProceduralCenter, osg::Vec3f, 3)
SFX_VEC_PROPERTY(AmbientColor, osg::Vec4f, 4)
SFX_VEC_PROPERTY(DiffuseColor, osg::Vec4f, 4)
SFX_VEC_PROPERTY(SpecularColor, osg::Vec4f, 4)
SFX_NUMBER_PROPERTY(Exponent, float, false)
SFX_IMAGE_PROPERTY(DiffuseMap, "the diffuse colour is used alone")
SFX_IMAGE_PROPERTY(SpecularMap, "the specular colour is used alone")
SFX_NUMBER_PROPERTY(FirstTextureUnit, int, true)

// Lights { N  Light { osg::Light }  EyeSpace TRUE|FALSE ... }
const unsigned int kMaxLightsInFile = 64;

bool checkLights(const Effect& e)
{
    return e.getNumLights() > 0;
}

bool readLights(osgDB::InputStream& is, Effect& e)
{
    unsigned int count = 0;
    is >> count >> is.BEGIN_BRACKET;
    if (count > kMaxLightsInFile)
    {
        OSG_WARN << "osgShaderFX::" << kOwner << ": property Lights: " << count << " lights is absurd (at most 8 are "
                 << "used); skipping them" << std::endl;
        is.advanceToCurrentEndBracket();
        return true;
    }
    e.removeLights();
    for (unsigned int i = 0; i < count; ++i)
    {
        bool eyeSpace = false;
        is >> is.PROPERTY("Light");
        osg::ref_ptr<osg::Light> light = is.readObjectOfType<osg::Light>();
        is >> is.PROPERTY("EyeSpace") >> eyeSpace;
        if (light.valid())
            e.addLight(light.get(), eyeSpace);
        else
            OSG_WARN << "osgShaderFX::" << kOwner << ": property Lights: entry " << i
                     << " is not an osg::Light; skipped" << std::endl;
    }
    is >> is.END_BRACKET;
    return true;
}

bool writeLights(osgDB::OutputStream& os, const Effect& e)
{
    os << e.getNumLights() << os.BEGIN_BRACKET << std::endl;
    for (unsigned int i = 0; i < e.getNumLights(); ++i)
    {
        os << os.PROPERTY("Light");
        os.writeObject(e.getLight(i));
        os << os.PROPERTY("EyeSpace") << e.isLightInEyeSpace(i) << std::endl;
    }
    os << os.END_BRACKET << std::endl;
    return true;
}

} // namespace

REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_AnisotropicEffect, new osgShaderFX::AnisotropicEffect,
                               osgShaderFX::AnisotropicEffect,
                               "osg::Object osg::Node osg::Group osgShaderFX::AnisotropicEffect")
{
    // Version 0 of the osgShaderFX domain: the first release's properties, unscoped.
    ADD_USER_SERIALIZER(Evaluation);
    ADD_USER_SERIALIZER(TableIndexing);
    ADD_USER_SERIALIZER(TableResolution);
    ADD_USER_SERIALIZER(TableFilter);
    ADD_USER_SERIALIZER(LookupImage);
    ADD_USER_SERIALIZER(TangentSource);
    ADD_USER_SERIALIZER(TangentAttributeIndex);
    ADD_USER_SERIALIZER(TangentMap);
    ADD_USER_SERIALIZER(ProceduralAxis);
    ADD_USER_SERIALIZER(ProceduralCenter);
    ADD_USER_SERIALIZER(AmbientColor);
    ADD_USER_SERIALIZER(DiffuseColor);
    ADD_USER_SERIALIZER(SpecularColor);
    ADD_USER_SERIALIZER(Exponent);
    ADD_USER_SERIALIZER(DiffuseMap);
    ADD_USER_SERIALIZER(SpecularMap);
    ADD_USER_SERIALIZER(FirstTextureUnit);
    ADD_USER_SERIALIZER(Lights);
}
