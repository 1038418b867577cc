/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The Lights property of every class that takes lights with addLight(light, eyeSpace):
 *   Lights N { Light { osg::Light } EyeSpace TRUE|FALSE ... }
 * An absurd count is skipped with a message; an entry that is no osg::Light is skipped alone.
 */
#ifndef OSGSHADERFX_SERIALIZERS_LIGHTSSERIALIZER_H
#define OSGSHADERFX_SERIALIZERS_LIGHTSSERIALIZER_H 1

#include "StrictValues.h"

#include <osg/Light>
#include <osg/Notify>
#include <osgDB/InputStream>
#include <osgDB/OutputStream>

namespace osgShaderFX {
namespace serializers {

/// More lights than any file needs (8 are used): the count of a damaged file.
const unsigned int kMaxLightsInFile = 64;

template <class T> bool readLightList(osgDB::InputStream& is, T& o, const char* owner)
{
    unsigned int count = 0;
    is >> count >> is.BEGIN_BRACKET;
    if (count > kMaxLightsInFile)
    {
        OSG_WARN << "osgShaderFX::" << owner << ": property Lights: " << count << " lights is absurd (at most 8 are "
                 << "used); skipping them" << std::endl;
        is.advanceToCurrentEndBracket();
        return true;
    }
    o.removeLights();
    for (unsigned int i = 0; i < count; ++i)
    {
        bool eyeSpace = false;
        is >> is.PROPERTY("Light");
        std::string other;
        osg::ref_ptr<osg::Light> light = readObjectChecked<osg::Light>(is, other);
        is >> is.PROPERTY("EyeSpace") >> eyeSpace;
        if (light.valid())
            o.addLight(light.get(), eyeSpace);
        else
            OSG_WARN << "osgShaderFX::" << owner << ": property Lights: entry " << i << " is "
                     << (other.empty() ? std::string("not") : "an " + other + ", not") << " an osg::Light; skipped"
                     << std::endl;
    }
    is >> is.END_BRACKET;
    return true;
}

template <class T> bool writeLightList(osgDB::OutputStream& os, const T& o)
{
    os << o.getNumLights() << os.BEGIN_BRACKET << std::endl;
    for (unsigned int i = 0; i < o.getNumLights(); ++i)
    {
        os << os.PROPERTY("Light");
        os.writeObject(o.getLight(i));
        os << os.PROPERTY("EyeSpace") << o.isLightInEyeSpace(i) << std::endl;
    }
    os << os.END_BRACKET << std::endl;
    return true;
}

} // namespace serializers
} // namespace osgShaderFX

/// checkLights, readLights and writeLights for class CLASS, messages naming OWNER.
#define SFX_LIGHTS(CLASS, OWNER)                                                                                       \
    bool checkLights(const CLASS& o)                                                                                   \
    {                                                                                                                  \
        return o.getNumLights() > 0;                                                                                   \
    }                                                                                                                  \
    bool readLights(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        return osgShaderFX::serializers::readLightList(is, o, OWNER);                                                  \
    }                                                                                                                  \
    bool writeLights(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        return osgShaderFX::serializers::writeLightList(os, o);                                                        \
    }

#endif
