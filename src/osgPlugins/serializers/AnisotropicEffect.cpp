/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * .osgt/.osgb wrapper of osgShaderFX::AnisotropicEffect. Every value goes
 * through the class's public setters, which validate it (range, NaN) and
 * warn naming the property; tokens that are no value at all are caught here.
 * Nothing derived (table, program, state) is written: it is rebuilt from
 * these properties on the first cull.
 */
#include "LightsSerializer.h"
#include "PropertySerializers.h"

#include <osgShaderFX/AnisotropicEffect.h>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

namespace {

using Effect = osgShaderFX::AnisotropicEffect;
using osgShaderFX::AnisotropicEffect;
#define SFX_SERIALIZED_CLASS Effect
using namespace osgShaderFX::serializers;

const char* const kOwner = "AnisotropicEffect";

const Effect& defaults()
{
    return defaultObject<Effect>();
}

// The wrapper is made from the class's table (osgShaderFX/AnisotropicEffectProperties.h).
SFX_NAME_ENUMS(OSGSHADERFX_ANISOTROPICEFFECT_ENUMS)
OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(SFX_PROPERTY_FUNCTIONS)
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
    SFX_ADD_PROPERTY_SERIALIZERS(OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES)
    // The children come before the effect's own properties (osg::Group's wrapper is read first): their
    // tangents are prepared once the whole effect is read, under the file's TangentSource.
    wrapper->addFinishedObjectReadCallback(new PrepareTangents);
}
