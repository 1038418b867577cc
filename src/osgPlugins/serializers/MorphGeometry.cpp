/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * .osgt/.osgb wrapper of osgShaderFX::MorphGeometry: the osg::Geometry's own
 * arrays and primitive sets (base class), then the options and the targets
 * as stored displacements, built once (by projectOntoTarget() or by hand)
 * and never rebuilt at load. Targets are re-added through addTarget(), which
 * drops one whose size or values are wrong with a message naming it.
 */
#include "LightsSerializer.h"
#include "PropertySerializers.h"

#include <osgShaderFX/MorphGeometry.h>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>
#include <osgDB/Registry>

#include <cmath>
#include <cstring>

namespace {

using Morph = osgShaderFX::MorphGeometry;
using osgShaderFX::MorphGeometry;
#define SFX_SERIALIZED_CLASS Morph
using namespace osgShaderFX::serializers;

const char* const kOwner = "MorphGeometry";

const Morph& defaults()
{
    return defaultObject<Morph>();
}

// The wrapper is made from the class's table (osgShaderFX/MorphGeometryProperties.h); Period, Targets and
// Lights are written here.
SFX_NAME_ENUMS(OSGSHADERFX_MORPHGEOMETRY_ENUMS)
OSGSHADERFX_MORPHGEOMETRY_PROPERTIES(SFX_PROPERTY_FUNCTIONS)
SFX_LIGHTS(Morph, kOwner)

// Period: a double, but in .osgb of layout 0 (the first release) a float. Builds between the first
// release and version 1 wrote a double without saying so: a float that is no period at all (a double's
// low half, 0 for 7.25 s) is read on as that double, with a warning (Versions.h).
SFX_CHECK_AGAINST_DEFAULT(Morph, Period)

bool readPeriod(osgDB::InputStream& is, Morph& m)
{
    if (!is.isBinary() || is.getFileVersion("osgShaderFX") >= 1)
    {
        double value = 0.0;
        std::string token, why;
        noteRead(is, "Period", 1);
        if (readNumber<double>(is, value, token, why))
        {
            m.setPeriod(value);
            checkTaken(is, value, m.getPeriod(), kOwner, "Period");
        }
        else
            badValue(is, kOwner, "Period", token, why);
        return true;
    }
    float low = 0.0f;
    is >> low;
    if (std::isfinite(low) && low >= Morph::getMinPeriod())
    {
        m.setPeriod(low);
        return true;
    }
    float high = 0.0f;
    is >> high;
    unsigned char bytes[8];
    std::memcpy(bytes, &low, 4);
    std::memcpy(bytes + 4, &high, 4);
    double value = 0.0;
    std::memcpy(&value, bytes, 8);
    OSG_WARN << "osgShaderFX::" << kOwner << ": property Period: a binary file without a version, written "
             << "between the first release and version 1 (a double, " << value << " s); convert it to .osgt with the "
             << "build that wrote it" << std::endl;
    m.setPeriod(value);
    return true;
}

bool writePeriod(osgDB::OutputStream& os, const Morph& m)
{
    if (os.isBinary() && os.getFileVersion("osgShaderFX") < 1)
        os << static_cast<float>(m.getPeriod());
    else
        writeNumber<double>(os, m.getPeriod());
    os << std::endl;
    return true;
}

// Targets N { Target { Name "..." Weight w Displacements <array> Normals TRUE <array> | FALSE } ... }
const unsigned int kMaxTargetsInFile = 1024;

bool checkTargets(const Morph& m)
{
    return m.getNumTargets() > 0;
}

/// A target's array as `is >> array` reads it, the class of what the file named instead in `other`.
osg::ref_ptr<const osg::Vec3Array> readVec3Array(osgDB::InputStream& is, std::string& other)
{
    osg::ref_ptr<osg::Array> array;
    if (is.getFileVersion() >= 112) // OSG writes arrays as objects from version 112 on
        array = readObjectChecked<osg::Array>(is, other);
    else
        is >> array;
    osg::ref_ptr<const osg::Vec3Array> vec3 = dynamic_cast<const osg::Vec3Array*>(array.get());
    if (array.valid() && !vec3.valid()) other = classNameOf(*array);
    return vec3;
}

bool readTargets(osgDB::InputStream& is, Morph& m)
{
    unsigned int count = 0;
    is >> count >> is.BEGIN_BRACKET;
    if (count > kMaxTargetsInFile)
    {
        OSG_WARN << "osgShaderFX::" << kOwner << ": property Targets: " << count << " targets is absurd (at most "
                 << Morph::getMaxNumTargets() << " are used); skipping them" << std::endl;
        is.advanceToCurrentEndBracket();
        return true;
    }
    m.removeTargets();
    for (unsigned int i = 0; i < count; ++i)
    {
        std::string name;
        float weight = 0.0f;
        bool hasNormals = false;
        is >> is.PROPERTY("Target") >> is.BEGIN_BRACKET;
        is >> is.PROPERTY("Name");
        if (!wrappedStringEnds(is))
        {
            OSG_WARN << "osgShaderFX::" << kOwner << ": property Targets: target " << i
                     << "'s name runs to the end of the file (its closing quote is missing); the file is read no"
                     << " further" << std::endl;
            return true;
        }
        is.readWrappedString(name);
        is >> is.PROPERTY("Weight") >> weight;
        is >> is.PROPERTY("Displacements");
        osg::ref_ptr<const osg::Vec3Array> displacements, normals;
        std::string otherDisplacements, otherNormals;
        try
        {
            // OSG's array reader reserves what the file's count says (bad_alloc on an absurd one).
            displacements = readVec3Array(is, otherDisplacements);
            is >> is.PROPERTY("Normals") >> hasNormals;
            if (hasNormals) normals = readVec3Array(is, otherNormals);
        }
        catch (const std::exception& e)
        {
            OSG_WARN << "osgShaderFX::" << kOwner << ": property Targets: target " << i << " could not be read ("
                     << e.what() << "); the rest of the targets are skipped" << std::endl;
            return true;
        }
        is >> is.END_BRACKET;
        if (!displacements.valid())
        {
            OSG_WARN << "osgShaderFX::" << kOwner << ": property Targets: target " << i << " '" << name
                     << "' has no Vec3Array of displacements"
                     << (otherDisplacements.empty() ? std::string() : " (the file names an " + otherDisplacements + ")")
                     << "; dropped" << std::endl;
            continue;
        }
        if (hasNormals && !normals.valid())
        {
            // Dropping only the normals would light the morphed shape with the base's normals, unannounced
            // in the picture: the target goes as a whole, as one with bad displacements does.
            OSG_WARN << "osgShaderFX::" << kOwner << ": property Targets: target " << i << " '" << name
                     << "' says it has normals but holds no Vec3Array of them"
                     << (otherNormals.empty() ? std::string() : " (the file names an " + otherNormals + ")")
                     << "; dropped" << std::endl;
            continue;
        }
        m.addTarget(displacements.get(), normals.get(), Morph::RELATIVE, weight, name);
    }
    is >> is.END_BRACKET;
    return true;
}

bool writeTargets(osgDB::OutputStream& os, const Morph& m)
{
    os << m.getNumTargets() << os.BEGIN_BRACKET << std::endl;
    for (unsigned int i = 0; i < m.getNumTargets(); ++i)
    {
        os << os.PROPERTY("Target") << os.BEGIN_BRACKET << std::endl;
        os << os.PROPERTY("Name");
        os.writeWrappedString(m.getTargetName(i));
        os << std::endl;
        os << os.PROPERTY("Weight");
        writeNumber<float>(os, m.getWeight(i));
        os << std::endl;
        os << os.PROPERTY("Displacements");
        os << static_cast<const osg::Array*>(m.getTargetDisplacements(i));
        const osg::Vec3Array* normals = m.getTargetNormalDisplacements(i);
        os << os.PROPERTY("Normals") << (normals != nullptr);
        if (normals)
            os << static_cast<const osg::Array*>(normals);
        else
            os << std::endl;
        os << os.END_BRACKET << std::endl;
    }
    os << os.END_BRACKET << std::endl;
    return true;
}

// A morph is DYNAMIC (its shape changes with its weights: osgUtil::Optimizer's MERGE_GEOMETRY leaves it alone); a
// binary file written before this always holds UNSPECIFIED, the default of its time, which it reads as DYNAMIC.
struct DynamicByDefault : osgDB::FinishedObjectReadCallback
{
    void objectRead(osgDB::InputStream&, osg::Object& object) override
    {
        if (object.getDataVariance() == osg::Object::UNSPECIFIED) object.setDataVariance(osg::Object::DYNAMIC);
    }
};

} // namespace

REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_MorphGeometry, new osgShaderFX::MorphGeometry,
                               osgShaderFX::MorphGeometry,
                               "osg::Object osg::Node osg::Drawable osg::Geometry osgShaderFX::MorphGeometry")
{
    // In the table's order: the weight range comes before the targets, whose weights it clamps.
    SFX_ADD_PROPERTY_SERIALIZERS(OSGSHADERFX_MORPHGEOMETRY_PROPERTIES)
    wrapper->addFinishedObjectReadCallback(new DynamicByDefault);
}

namespace {

// osg::Node's fields (StateSet, callbacks) in every layout. OSG 3.6.5's own Drawable wrapper adds that associate
// at OSG version 154, and a wrapper takes its associates' ranges when a look-up first loads its library (not
// when it is registered), compared later with its own domain's version (0 or 1 here). Where OSG's Drawable
// wrapper was registered by then (an application that writes its scene with osgDB::writeNodeFile), a morph
// was written and read without osg::Node's fields: its StateSet, with the user's material, was lost. Where it
// was not yet (osgconv, osgviewer, a reader whose file names a morph first), with them, as the files in
// tests/data/layouts/ hold them. Here, once the wrapper above is registered, its ranges are taken (marked
// done, OSG does not take them again) and Node's set to start at layout 0: one layout in every process.
const struct NodeFieldsAlways
{
    NodeFieldsAlways()
    {
        osgDB::ObjectWrapper* wrapper =
            osgDB::Registry::instance()->getObjectWrapperManager()->findWrapper("osgShaderFX::MorphGeometry");
        if (!wrapper) return;
        wrapper->setupAssociatesRevisionsInheritanceIfRequired();
        wrapper->markAssociateAsAdded("osg::Node"); // at the wrapper's version here: 0
    }
} nodeFieldsAlways;

} // namespace
