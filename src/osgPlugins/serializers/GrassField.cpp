/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * .osgt/.osgb wrapper of osgShaderFX::GrassField: the parameters and the
 * seed only. The field itself is rebuilt from them at load, never stored
 * blade by blade; the ground model, when there is one, is written as an
 * object of its own.
 */
#include "StrictValues.h"
#include "Versions.h"

#include <osgShaderFX/GrassField.h>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

namespace {

using Field = osgShaderFX::GrassField;
using namespace osgShaderFX::serializers;

const char* const kOwner = "GrassField";

const Field& defaults()
{
    return defaultObject<Field>();
}

const std::vector<std::pair<const char*, Field::GroundMode>> kGroundModes = {
    {"GROUND_AUTO", Field::GROUND_AUTO}, {"GROUND_ON", Field::GROUND_ON}, {"GROUND_OFF", Field::GROUND_OFF}};
const std::vector<std::pair<const char*, Field::SineMethod>> kSines = {
    {"NATIVE_SINE", Field::NATIVE_SINE}, {"TAYLOR", Field::TAYLOR}, {"POLYNOMIAL", Field::POLYNOMIAL}};
const std::vector<std::pair<const char*, Field::Transparency>> kTransparencies = {
    {"ALPHA_TEST", Field::ALPHA_TEST},
    {"ALPHA_TO_COVERAGE", Field::ALPHA_TO_COVERAGE},
    {"SORTED_BLEND", Field::SORTED_BLEND}};

SFX_STRICT_VEC(Field, AreaMin, osg::Vec2f, 2)
SFX_STRICT_VEC(Field, AreaMax, osg::Vec2f, 2)
SFX_STRICT_NUMBER(Field, GroundHeight, float)
SFX_STRICT_NUMBER(Field, Count, unsigned int)
SFX_STRICT_NUMBER(Field, Density, float)
SFX_STRICT_NUMBER(Field, Seed, unsigned int)
SFX_STRICT_VEC(Field, WidthRange, osg::Vec2f, 2)
SFX_STRICT_VEC(Field, HeightRange, osg::Vec2f, 2)
SFX_STRICT_ENUM(Field, RandomRotation, kBools)
SFX_STRICT_ENUM(Field, GroundMode, kGroundModes)
SFX_STRICT_IMAGE(Field, GrassImage, "the procedural grass is used instead")
SFX_STRICT_NUMBER(Field, ColorShift, float)
SFX_STRICT_VEC(Field, WindDirection, osg::Vec2f, 2)
SFX_STRICT_NUMBER(Field, WindStrength, float)
SFX_STRICT_ENUM(Field, SineMethod, kSines)
SFX_STRICT_NUMBER(Field, TaylorOrder, int)
SFX_STRICT_ENUM(Field, Transparency, kTransparencies)
SFX_STRICT_NUMBER(Field, AlphaCutoff, float)
SFX_STRICT_VEC(Field, FadeRange, osg::Vec2f, 2)
SFX_STRICT_ENUM(Field, Thinning, kBools)
SFX_STRICT_NUMBER(Field, TileSize, float)
SFX_STRICT_ENUM(Field, Enabled, kBools)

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

} // namespace

REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_GrassField, new osgShaderFX::GrassField,
                               osgShaderFX::GrassField, "osg::Object osg::Node osgShaderFX::GrassField")
{
    // Version 0 of the osgShaderFX domain (Versions.h).
    ADD_USER_SERIALIZER(AreaMin);
    ADD_USER_SERIALIZER(AreaMax);
    ADD_USER_SERIALIZER(GroundHeight);
    ADD_USER_SERIALIZER(GroundNode);
    ADD_USER_SERIALIZER(Count);
    ADD_USER_SERIALIZER(Density);
    ADD_USER_SERIALIZER(Seed);
    ADD_USER_SERIALIZER(WidthRange);
    ADD_USER_SERIALIZER(HeightRange);
    ADD_USER_SERIALIZER(RandomRotation);
    ADD_USER_SERIALIZER(GroundMode);
    ADD_USER_SERIALIZER(GrassImage);
    ADD_USER_SERIALIZER(ColorShift);
    ADD_USER_SERIALIZER(WindDirection);
    ADD_USER_SERIALIZER(WindStrength);
    ADD_USER_SERIALIZER(Waves);
    ADD_USER_SERIALIZER(SineMethod);
    ADD_USER_SERIALIZER(TaylorOrder);
    ADD_USER_SERIALIZER(Transparency);
    ADD_USER_SERIALIZER(AlphaCutoff);
    ADD_USER_SERIALIZER(FadeRange);
    ADD_USER_SERIALIZER(Thinning);
    ADD_USER_SERIALIZER(TileSize);
    SFX_ADD_VERSION_0_ASCII_SERIALIZER(Enabled);
    {
        UPDATE_TO_VERSION_SCOPED(1)
        ADD_USER_SERIALIZER(Enabled);
    }
}
