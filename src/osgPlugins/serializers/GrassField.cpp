/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * .osgt/.osgb wrapper of osgShaderFX::GrassField: the parameters and the
 * seed only. The field itself is rebuilt from them at load, never stored
 * blade by blade; the ground model, when there is one, is written as an
 * object of its own.
 */
#include "PropertySerializers.h"

#include <osgShaderFX/GrassField.h>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

namespace {

using Field = osgShaderFX::GrassField;
using osgShaderFX::GrassField;
#define SFX_SERIALIZED_CLASS Field
using namespace osgShaderFX::serializers;

const char* const kOwner = "GrassField";

const Field& defaults()
{
    return defaultObject<Field>();
}

// The wrapper is made from the class's table (osgShaderFX/GrassFieldProperties.h); GroundNode, Waves and Obstacles are
// written here.
SFX_NAME_ENUMS(OSGSHADERFX_GRASSFIELD_ENUMS)
OSGSHADERFX_GRASSFIELD_PROPERTIES(SFX_PROPERTY_FUNCTIONS)

bool checkGroundNode(const Field& f)
{
    return f.getGroundNode() != nullptr;
}

bool readGroundNode(osgDB::InputStream& is, Field& f)
{
    is >> is.BEGIN_BRACKET;
    std::string other;
    osg::ref_ptr<osg::Node> node = readObjectChecked<osg::Node>(is, other);
    is >> is.END_BRACKET;
    if (node.valid())
        f.setGroundNode(node.get());
    else
        OSG_WARN << "osgShaderFX::" << kOwner << ": property GroundNode: "
                 << (other.empty() ? std::string("not a node") : "the file names an " + other + " here, not a node")
                 << "; the field uses its rectangle" << std::endl;
    return true;
}

bool writeGroundNode(osgDB::OutputStream& os, const Field& f)
{
    os << os.BEGIN_BRACKET << std::endl;
    os.writeObject(f.getGroundNode());
    os << os.END_BRACKET << std::endl;
    return true;
}

// Waves N { amplitude frequency wavelength phase ... }
bool checkWaves(const Field& f)
{
    const std::vector<Field::Wave>&a = f.getWaves(), &b = defaults().getWaves();
    if (a.size() != b.size()) return true;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].amplitude != b[i].amplitude || a[i].frequency != b[i].frequency ||
            a[i].wavelength != b[i].wavelength || a[i].phase != b[i].phase)
            return true;
    return false;
}

bool readWaves(osgDB::InputStream& is, Field& f)
{
    unsigned int count = 0;
    is >> count >> is.BEGIN_BRACKET;
    if (count > 64)
    {
        OSG_WARN << "osgShaderFX::" << kOwner << ": property Waves: " << count << " waves is absurd (8 are used); "
                 << "keeping the default waves" << std::endl;
        is.advanceToCurrentEndBracket();
        return true;
    }
    std::vector<Field::Wave> waves(count);
    bool ok = true;
    for (Field::Wave& w : waves)
    {
        float values[4] = {0, 0, 0, 0};
        ok = readFloats<4>(is, values, kOwner, "Waves") && ok;
        w.amplitude = values[0], w.frequency = values[1], w.wavelength = values[2], w.phase = values[3];
    }
    is >> is.END_BRACKET;
    if (ok) f.setWaves(waves); // the setter drops (and names) a wave with bad values
    return true;
}

bool writeWaves(osgDB::OutputStream& os, const Field& f)
{
    const std::vector<Field::Wave>& waves = f.getWaves();
    os << static_cast<unsigned int>(waves.size()) << os.BEGIN_BRACKET << std::endl;
    for (const Field::Wave& w : waves)
    {
        for (float v : {w.amplitude, w.frequency, w.wavelength, w.phase}) writeNumber<float>(os, v);
        os << std::endl;
    }
    os << os.END_BRACKET << std::endl;
    return true;
}

// Obstacles N { start.x start.y start.z end.x end.y end.z radius ... }
bool checkObstacles(const Field& f)
{
    return !f.getObstacles().empty();
}

bool readObstacles(osgDB::InputStream& is, Field& f)
{
    unsigned int count = 0;
    is >> count >> is.BEGIN_BRACKET;
    if (count > 1024)
    {
        OSG_WARN << "osgShaderFX::" << kOwner << ": property Obstacles: " << count
                 << " obstacles is absurd (16 are used); keeping none" << std::endl;
        is.advanceToCurrentEndBracket();
        return true;
    }
    std::vector<Field::Obstacle> obstacles(count);
    bool ok = true;
    for (Field::Obstacle& o : obstacles)
    {
        float values[7] = {0, 0, 0, 0, 0, 0, 0};
        ok = readFloats<7>(is, values, kOwner, "Obstacles") && ok;
        o.start.set(values[0], values[1], values[2]);
        o.end.set(values[3], values[4], values[5]);
        o.radius = values[6];
    }
    is >> is.END_BRACKET;
    if (ok) f.setObstacles(obstacles); // the setter drops (and names) an obstacle with bad values
    return true;
}

bool writeObstacles(osgDB::OutputStream& os, const Field& f)
{
    const std::vector<Field::Obstacle>& obstacles = f.getObstacles();
    os << static_cast<unsigned int>(obstacles.size()) << os.BEGIN_BRACKET << std::endl;
    for (const Field::Obstacle& o : obstacles)
    {
        for (float v : {o.start.x(), o.start.y(), o.start.z(), o.end.x(), o.end.y(), o.end.z(), o.radius})
            writeNumber<float>(os, v);
        os << std::endl;
    }
    os << os.END_BRACKET << std::endl;
    return true;
}

} // namespace

REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_GrassField, new osgShaderFX::GrassField,
                               osgShaderFX::GrassField, "osg::Object osg::Node osgShaderFX::GrassField")
{
    SFX_ADD_PROPERTY_SERIALIZERS(OSGSHADERFX_GRASSFIELD_PROPERTIES)
}
