/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * .osgt/.osgb wrapper of osgShaderFX::AnisotropicEffect. Every value goes
 * through the class's public setters, which validate it (range, NaN) and
 * warn naming the property; tokens that are no value at all are caught here.
 * Nothing derived (table, program, state) is written: it is rebuilt from
 * these properties on the first cull.
 */
#include "LightsSerializer.h"
#include "StrictValues.h"
#include "Versions.h"

#include <osgShaderFX/AnisotropicEffect.h>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

namespace {

using Effect = osgShaderFX::AnisotropicEffect;
using namespace osgShaderFX::serializers;

const char* const kOwner = "AnisotropicEffect";

const Effect& defaults()
{
    return defaultObject<Effect>();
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

SFX_STRICT_ENUM(Effect, Evaluation, kEvaluations)
SFX_STRICT_ENUM(Effect, TableIndexing, kIndexings)
SFX_STRICT_NUMBER(Effect, TableResolution, int)
SFX_STRICT_ENUM(Effect, TableFilter, kFilters)
SFX_STRICT_IMAGE(Effect, LookupImage, "the table is generated instead")
SFX_STRICT_ENUM(Effect, TangentSource, kTangentSources)
SFX_STRICT_NUMBER(Effect, TangentAttributeIndex, int)
SFX_STRICT_IMAGE(Effect, TangentMap, "procedural tangents are used instead")
SFX_STRICT_VEC(Effect, ProceduralAxis, osg::Vec3f, 3)
SFX_STRICT_VEC(Effect, ProceduralCenter, osg::Vec3f, 3)
SFX_STRICT_VEC(Effect, AmbientColor, osg::Vec4f, 4)
SFX_STRICT_VEC(Effect, DiffuseColor, osg::Vec4f, 4)
SFX_STRICT_VEC(Effect, SpecularColor, osg::Vec4f, 4)
SFX_STRICT_NUMBER(Effect, Exponent, float)
SFX_STRICT_IMAGE(Effect, DiffuseMap, "the diffuse colour is used alone")
SFX_STRICT_IMAGE(Effect, SpecularMap, "the specular colour is used alone")
SFX_STRICT_NUMBER(Effect, FirstTextureUnit, int)

const std::vector<std::pair<const char*, Effect::MaterialSource>> kMaterialSources = {
    {"EFFECT_MATERIAL", Effect::EFFECT_MATERIAL}, {"CHILD_MATERIAL", Effect::CHILD_MATERIAL}};

SFX_STRICT_ENUM(Effect, Enabled, kBools)
SFX_STRICT_ENUM(Effect, UseChildTexture, kBools)
SFX_STRICT_ENUM(Effect, MaterialSource, kMaterialSources)
SFX_LIGHTS(Effect, kOwner)

struct PrepareTangents : osgDB::FinishedObjectReadCallback
{
    void objectRead(osgDB::InputStream&, osg::Object& object) override
    {
        static_cast<Effect&>(object).prepareTangents();
    }
};

} // namespace

REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_AnisotropicEffect, new osgShaderFX::AnisotropicEffect,
                               osgShaderFX::AnisotropicEffect,
                               "osg::Object osg::Node osg::Group osgShaderFX::AnisotropicEffect")
{
    // Version 0 of the osgShaderFX domain (Versions.h): the first release's properties, unscoped.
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
    SFX_ADD_VERSION_0_ASCII_SERIALIZER(Enabled);
    SFX_ADD_VERSION_0_ASCII_SERIALIZER(UseChildTexture);
    SFX_ADD_VERSION_0_ASCII_SERIALIZER(MaterialSource);
    {
        UPDATE_TO_VERSION_SCOPED(1)
        ADD_USER_SERIALIZER(Enabled);
        ADD_USER_SERIALIZER(UseChildTexture);
        ADD_USER_SERIALIZER(MaterialSource);
    }
    // The children come before the effect's own properties (osg::Group's wrapper is read first): their
    // tangents are prepared once the whole effect is read, under the file's TangentSource.
    wrapper->addFinishedObjectReadCallback(new PrepareTangents);
}
