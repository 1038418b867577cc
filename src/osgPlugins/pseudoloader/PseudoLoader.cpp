/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The pseudo-loaders, OSG's .trans/.shadow convention: the last extension names the plugin, the rest is
 * the inner file, options come through osgDB::Options (osgviewer's -O):
 *
 *   MODEL.aniso  the model under an AnisotropicEffect
 *   MODEL.grass  a GrassField on the model's upward-facing surfaces, its area the model's bound, beside it
 *   MODEL.morph  every geometry of the model a MorphGeometry onto the model Target=FILE (projectOntoTarget);
 *                without Target, the model's osgAnimation morphs converted (convertAnimationMorphs), their
 *                animation kept
 *
 * Options are Name=Value words whose names are the serializer's property names and whose values are
 * written as in an .osgt, commas for spaces (DiffuseColor=1,0.5,0,1). They are read by the serializer
 * plugin itself, strictly (StrictValues.h): one vocabulary, one set of checks, for files and options.
 * Words without '=' are handed to the inner file's reader. An unknown option, a bad value or an unreadable
 * inner file gives one message and loads nothing.
 *
 * This one source builds three plugins, osgdb_aniso, osgdb_grass and osgdb_morph (OSG looks a plugin up by
 * its extension); SFX_PSEUDO_EXTENSION says which.
 */
#include "../serializers/StrictValues.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>
#include <osgShaderFX/Version.h>
#ifdef SFX_PSEUDO_CONVERTS_ANIMATION
#    include <osgShaderFX/MorphGeometryAnimation.h>

#    include <osgAnimation/BasicAnimationManager>
#endif

#include <osg/ComputeBoundsVisitor>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/NodeVisitor>
#include <osg/Notify>
#include <osg/Version>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ObjectWrapper>
#include <osgDB/ReadFile>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifndef SFX_PSEUDO_EXTENSION
#    error "SFX_PSEUDO_EXTENSION (aniso, grass or morph) must be defined"
#endif
#define SFX_STRINGIFY2(x) #x
#define SFX_STRINGIFY(x) SFX_STRINGIFY2(x)

namespace {

using namespace osgShaderFX;

struct Option
{
    std::string name;
    std::string value;
};

/// The options of one load: ours (Name=Value) and the words for the inner file's reader.
struct LoadOptions
{
    std::vector<Option> ours;
    std::string inner;
};

/// Properties that are objects or lists in an .osgt: no single word holds them.
const std::set<std::string> kNotAsOptions = {
    "LookupImage", "TangentMap", "DiffuseMap", "SpecularMap", "HairShiftMap", "AnisotropyTexture", "Lights",
    "GrassImage",  "Waves",      "GroundNode", "Targets",     "Obstacles",    "DensityImage"};

osgDB::ReaderWriter::ReadResult failure(const std::string& file, const std::string& why)
{
    const std::string message =
        "osgShaderFX::PseudoLoader ." SFX_STRINGIFY(SFX_PSEUDO_EXTENSION) ": " + file + ": " + why + "; nothing loaded";
    OSG_WARN << message << std::endl;
    return osgDB::ReaderWriter::ReadResult(message);
}

bool splitOptions(const std::string& text, LoadOptions& out, std::string& error)
{
    std::istringstream words(text);
    std::string word;
    std::set<std::string> seen;
    while (words >> word)
    {
        const std::size_t eq = word.find('=');
        if (eq == std::string::npos)
        {
            out.inner += (out.inner.empty() ? "" : " ") + word;
            continue;
        }
        Option o{word.substr(0, eq), word.substr(eq + 1)};
        if (o.name.empty())
        {
            error = "option '" + word + "' has no name";
            return false;
        }
        if (!seen.insert(o.name).second)
        {
            error = "option " + o.name + " is given twice";
            return false;
        }
        // One .osgt token per comma-separated part: nothing that opens a block, a string or a comment.
        if (o.value.empty() || o.value.find_first_of("{}\"#") != std::string::npos || o.value.front() == ',' ||
            o.value.back() == ',' || o.value.find(",,") != std::string::npos)
        {
            error = "option " + o.name + ": '" + o.value + "' is not a valid value";
            return false;
        }
        out.ours.push_back(o);
    }
    return true;
}

std::string joined(const std::vector<std::string>& names)
{
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    return text;
}

/// A `className` object with `options` set, read by the serializer plugin as a one-object .osgt in which
/// the options are properties, in the order the wrapper reads them (OSG drops every property after one out
/// of order). Null, with `error` set, for an unknown option or a bad value.
osg::ref_ptr<osg::Object> readWithProperties(const std::string& className, const std::vector<Option>& options,
                                             std::string& error)
{
    osgDB::ObjectWrapper* wrapper = osgDB::Registry::instance()->getObjectWrapperManager()->findWrapper(className);
    osgDB::ReaderWriter* osgt = osgDB::Registry::instance()->getReaderWriterForExtension("osgt");
    if (!wrapper || !osgt)
    {
        error = "the serializer plugin for " + className +
                " (osgdb_serializers_osgshaderfx) or OSG's osgt plugin "
                "was not found";
        return nullptr;
    }
    std::vector<std::string> names;
    // A property added after the first release is registered for each layout (serializers/Versions.h):
    // its name once, where the wrapper first has it.
    for (const auto& serializer : wrapper->getSerializerList())
        if (serializer.valid() && std::find(names.begin(), names.end(), serializer->getName()) == names.end())
            names.push_back(serializer->getName());
    for (const Option& o : options)
    {
        if (std::find(names.begin(), names.end(), o.name) == names.end())
        {
            error = "unknown option " + o.name + " (" + className + " has " + joined(names) + ")";
            return nullptr;
        }
        if (kNotAsOptions.count(o.name))
        {
            error = "option " + o.name + " is not a single value; set it in an .osgt file";
            return nullptr;
        }
    }
    std::ostringstream text;
    // The header's fields in the order OSG's reader takes them (InputStream::start).
    text << "#Ascii Scene\n#Version " << OPENSCENEGRAPH_SOVERSION << "\n#Generator osgShaderFX pseudo-loader\n"
         << "#CustomDomain osgShaderFX " << OSGSHADERFX_SERIALIZER_VERSION << "\n"
         << className << " {\n  UniqueID 1\n";
    for (const std::string& name : names)
        for (const Option& o : options)
            if (o.name == name)
            {
                std::string value = o.value;
                std::replace(value.begin(), value.end(), ',', ' ');
                text << "  " << o.name << " " << value << "\n";
            }
    text << "}\n";

    serializers::ReadRecord record;
    osg::ref_ptr<osgDB::Options> strict = new osgDB::Options;
    strict->setPluginData(serializers::readRecordKey(), &record);
    std::istringstream in(text.str());
    osgDB::ReaderWriter::ReadResult result = osgt->readObject(in, strict.get());
    strict->removePluginData(serializers::readRecordKey()); // the record lives on this stack only
    if (!result.success() || !result.getObject())
    {
        error = result.message().empty() ? "the options could not be read" : result.message();
        // OSG appends the field path ("At osgShaderFX::X"): the message names the property already.
        const std::size_t at = error.find(" At ");
        if (at != std::string::npos) error.erase(at);
        return nullptr;
    }
    // Every option read, and whole: OSG skips what a property leaves unread (Exponent=1,2) without a word.
    for (const Option& o : options)
    {
        const auto read = record.tokens.find(o.name);
        const std::size_t given = std::count(o.value.begin(), o.value.end(), ',') + 1;
        if (read == record.tokens.end())
        {
            error = "option " + o.name + " was not read";
            return nullptr;
        }
        if (read->second != int(given))
        {
            error = "option " + o.name + ": '" + o.value + "' is " + std::to_string(given) + " value" +
                    (given == 1 ? "" : "s") + ", the property takes " + std::to_string(read->second);
            return nullptr;
        }
    }
    return result.getObject();
}

/// Every osg::Geometry under a node, each once, but the morphs already there.
struct CollectGeometries : osg::NodeVisitor
{
    CollectGeometries() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Drawable& drawable) override
    {
        osg::Geometry* geometry = drawable.asGeometry();
        if (geometry && !dynamic_cast<MorphGeometry*>(geometry) &&
            std::find(found.begin(), found.end(), geometry) == found.end())
            found.push_back(geometry);
    }
    std::vector<osg::ref_ptr<osg::Geometry>> found;
};

bool parseVec3(const std::string& text, osg::Vec3& v)
{
    float x, y, z;
    char end;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &x, &y, &z, &end) != 3) return false;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return false;
    v.set(x, y, z);
    return true;
}

class ReaderWriterShaderFXPseudoLoader : public osgDB::ReaderWriter
{
public:
    ReaderWriterShaderFXPseudoLoader()
    {
        supportsExtension(SFX_STRINGIFY(SFX_PSEUDO_EXTENSION),
                          "osgShaderFX pseudo-loader: MODEL." SFX_STRINGIFY(SFX_PSEUDO_EXTENSION));
        supportsOption("Name=Value", "a property of the effect, by its serializer name (commas for spaces)");
        if (extension() == "morph")
        {
            supportsOption("Target=FILE", "the model to morph onto; without it the model's osgAnimation morphs are "
                                          "converted, their animation kept");
            supportsOption("Center=x,y,z", "where the rays start (default: the centre of the model's bound)");
            supportsOption("Play=NAME", "without Target: start the animation NAME (ALL: every one) of the file's "
                                        "animation managers, which files do not keep playing");
            supportsOption("Weight=w", "the target's weight (default 1; with the default TIME_DRIVEN mode it "
                                       "scales the curve)");
        }
    }

    const char* className() const override { return "osgShaderFX pseudo-loader"; }

    ReadResult readObject(const std::string& file, const osgDB::Options* options) const override
    {
        return readNode(file, options);
    }

    ReadResult readNode(const std::string& file, const osgDB::Options* options) const override
    {
        const std::string ext = osgDB::getLowerCaseFileExtension(file);
        if (!acceptsExtension(ext)) return ReadResult::FILE_NOT_HANDLED;
        const std::string innerName = osgDB::getNameLessExtension(file);
        if (osgDB::getFileExtension(innerName).empty())
            return failure(file, "no model named before ." + ext + " (MODEL.osgt." + ext + ")");

        LoadOptions parsed;
        std::string error;
        if (!splitOptions(options ? options->getOptionString() : std::string(), parsed, error))
            return failure(file, error);
        osg::ref_ptr<osgDB::Options> innerOptions =
            options ? static_cast<osgDB::Options*>(options->clone(osg::CopyOp::SHALLOW_COPY)) : new osgDB::Options;
        innerOptions->setOptionString(parsed.inner);
        osg::ref_ptr<osg::Node> model = osgDB::readRefNodeFile(innerName, innerOptions.get());
        if (!model) return failure(file, "the model '" + innerName + "' could not be read");

        if (ext == "aniso") return wrapInEffect(file, *model, parsed);
        if (ext == "grass") return growGrass(file, *model, parsed);
        return morph(file, innerName, *model, parsed, innerOptions.get());
    }

private:
    static std::string extension() { return SFX_STRINGIFY(SFX_PSEUDO_EXTENSION); }

    static ReadResult wrapInEffect(const std::string& file, osg::Node& model, const LoadOptions& parsed)
    {
        std::string error;
        osg::ref_ptr<osg::Object> object = readWithProperties("osgShaderFX::AnisotropicEffect", parsed.ours, error);
        auto* effect = dynamic_cast<AnisotropicEffect*>(object.get());
        if (!effect) return failure(file, error);
        effect->setName(osgDB::getSimpleFileName(file));
        effect->addChild(&model);
        return effect;
    }

    static ReadResult growGrass(const std::string& file, osg::Node& model, const LoadOptions& parsed)
    {
        std::string error;
        osg::ref_ptr<osg::Object> object = readWithProperties("osgShaderFX::GrassField", parsed.ours, error);
        osg::ref_ptr<GrassField> field = dynamic_cast<GrassField*>(object.get());
        if (!field) return failure(file, error);
        auto given = [&](const char* name) {
            return std::any_of(parsed.ours.begin(), parsed.ours.end(), [&](const Option& o) { return o.name == name; });
        };
        osg::ComputeBoundsVisitor bounds;
        model.accept(bounds);
        const osg::BoundingBox& box = bounds.getBoundingBox();
        if (!box.valid()) return failure(file, "the model '" + osgDB::getNameLessExtension(file) + "' is empty");
        const osg::Vec2 lo(box.xMin(), box.yMin()), hi(box.xMax(), box.yMax());
        if (!given("AreaMin")) field->setAreaMin(lo);
        if (!given("AreaMax")) field->setAreaMax(hi);
        // The setters refuse corners beyond +-1e6 m (with their message).
        if ((!given("AreaMin") && field->getAreaMin() != lo) || (!given("AreaMax") && field->getAreaMax() != hi))
            return failure(file, "the model's extent is outside what a GrassField takes (+-1e6 m)");
        field->setGroundNode(&model);
        field->setName(osgDB::getSimpleFileName(file));
        osg::ref_ptr<osg::Group> scene = new osg::Group;
        scene->setName(osgDB::getSimpleFileName(file));
        scene->addChild(&model);
        scene->addChild(field.get());
        return scene.get();
    }

    static ReadResult morph(const std::string& file, const std::string& innerName, osg::Node& read,
                            const LoadOptions& parsed, const osgDB::Options* innerOptions)
    {
        // A file that is one geometry: a group to hold the morph that replaces it.
        osg::ref_ptr<osg::Group> holder;
        if (read.asDrawable())
        {
            holder = new osg::Group;
            holder->addChild(&read);
        }
        osg::Node& model = holder.valid() ? *holder : read;
        std::vector<Option> properties;
        std::string targetName;
        osg::Vec3 center = model.getBound().center();
        float weight = 1.0f;
        bool modeGiven = false;
        std::string play;
        for (const Option& o : parsed.ours)
        {
            if (o.name == "Target")
                targetName = o.value;
            else if (o.name == "Play")
                play = o.value;
            else if (o.name == "Center")
            {
                if (!parseVec3(o.value, center)) return failure(file, "option Center: '" + o.value + "' is not x,y,z");
            }
            else if (o.name == "Weight")
            {
                char* end = nullptr;
                weight = std::strtof(o.value.c_str(), &end);
                if (end != o.value.c_str() + o.value.size() || !std::isfinite(weight))
                    return failure(file, "option Weight: '" + o.value + "' is not a number");
            }
            else
            {
                modeGiven = modeGiven || o.name == "WeightMode";
                properties.push_back(o);
            }
        }
        std::string error;
        if (targetName.empty())
        {
            for (const Option& o : parsed.ours)
                if (o.name == "Center" || o.name == "Weight")
                    return failure(file, "option " + o.name + " is for a Target=FILE, and none is given");
            osg::ref_ptr<osg::Object> object = readWithProperties("osgShaderFX::MorphGeometry", properties, error);
            osg::ref_ptr<MorphGeometry> settings = dynamic_cast<MorphGeometry*>(object.get());
            if (!settings) return failure(file, error);
            return convert(file, innerName, model, *settings, properties, play);
        }
        if (!play.empty()) return failure(file, "option Play is for a model without Target");
        // The pseudo-loader plays the morph unless told otherwise; the class's default is STATIC.
        if (!modeGiven) properties.push_back({"WeightMode", "TIME_DRIVEN"});

        osg::ref_ptr<osg::Object> object = readWithProperties("osgShaderFX::MorphGeometry", properties, error);
        osg::ref_ptr<MorphGeometry> settings = dynamic_cast<MorphGeometry*>(object.get());
        if (!settings) return failure(file, error);

        // The target as named, else beside the model.
        std::string targetPath = osgDB::findDataFile(targetName, innerOptions);
        if (targetPath.empty())
            targetPath =
                osgDB::findDataFile(osgDB::concatPaths(osgDB::getFilePath(innerName), targetName), innerOptions);
        osg::ref_ptr<osg::Node> target =
            targetPath.empty() ? nullptr : osgDB::readRefNodeFile(targetPath, innerOptions);
        if (!target) return failure(file, "the target '" + targetName + "' could not be read");

        CollectGeometries collect;
        model.accept(collect);
        if (collect.found.empty()) return failure(file, "the model '" + innerName + "' has no geometry to morph");
        unsigned int total = 0;
        for (const auto& g : collect.found)
            if (g->getVertexArray()) total += g->getVertexArray()->getNumElements();
        // Large models take a while: say how far the rays are, every tenth of the way.
        const bool large = total >= 100000;
        unsigned int doneBefore = 0, lastTenth = 0;

        unsigned int morphed = 0;
        for (const auto& geometry : collect.found)
        {
            osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
            MorphTargetReport report;
            auto progress = [&](unsigned int done, unsigned int) {
                const unsigned int tenth = total ? (doneBefore + done) * 10u / total : 10u;
                if (large && tenth > lastTenth)
                {
                    lastTenth = tenth;
                    OSG_NOTICE << "osgShaderFX::PseudoLoader .morph: " << tenth * 10 << "% of " << total << " rays"
                               << std::endl;
                }
                return true;
            };
            const unsigned int vertices = geometry->getVertexArray() ? geometry->getVertexArray()->getNumElements() : 0;
            const bool built = projectOntoTarget(*geometry, *target, center, *positions, *normals, &report, progress);
            doneBefore += vertices;
            if (!built) continue; // projectOntoTarget said why
            osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*geometry, osg::CopyOp::SHALLOW_COPY);
            // Every setting the options gave, from the class's table (its stored rows), and the period.
#define SFX_COPY_SETTING(NAME, KIND, ...) SFX_COPY_SETTING_##KIND(NAME)
#define SFX_COPY_SETTING_VALUE(NAME) m->set##NAME(settings->get##NAME());
#define SFX_COPY_SETTING_ENUM SFX_COPY_SETTING_VALUE
#define SFX_COPY_SETTING_BOOL SFX_COPY_SETTING_VALUE
#define SFX_COPY_SETTING_BOOL_BY_HAND SFX_COPY_SETTING_VALUE
#define SFX_COPY_SETTING_OBJECT(NAME)
            OSGSHADERFX_MORPHGEOMETRY_PROPERTIES(SFX_COPY_SETTING)
            m->setPeriod(settings->getPeriod());
            if (m->addTarget(positions.get(), normals.get(), MorphGeometry::ABSOLUTE, weight,
                             osgDB::getSimpleFileName(targetName)) < 0)
                continue;
            OSG_INFO << "osgShaderFX::PseudoLoader .morph: '" << geometry->getName() << "': " << report.vertices
                     << " rays, " << report.misses << " missed, " << report.seconds << " s" << std::endl;
            // Every parent that holds the geometry holds the morph instead.
            const osg::Node::ParentList parents = geometry->getParents();
            for (osg::Group* parent : parents) parent->replaceChild(geometry.get(), m.get());
            ++morphed;
        }
        if (morphed == 0) return failure(file, "no geometry of '" + innerName + "' could be projected onto the target");
        return &model;
    }

    /// Without Target: the model's osgAnimation morphs become ours, the options given set on each.
    static ReadResult convert(const std::string& file, const std::string& innerName, osg::Node& model,
                              const MorphGeometry& settings, const std::vector<Option>& given, const std::string& play)
    {
#ifdef SFX_PSEUDO_CONVERTS_ANIMATION
        // The animations to start, checked before anything is converted.
        struct Managers : osg::NodeVisitor
        {
            Managers() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
            void apply(osg::Node& node) override
            {
                for (osg::Callback* c = node.getUpdateCallback(); c; c = c->getNestedCallback())
                    if (auto* m = dynamic_cast<osgAnimation::BasicAnimationManager*>(c)) found.push_back(m);
                traverse(node);
            }
            std::vector<osgAnimation::BasicAnimationManager*> found;
        } managers;
        std::vector<std::pair<osgAnimation::BasicAnimationManager*, osgAnimation::Animation*>> toPlay;
        if (!play.empty())
        {
            model.accept(managers);
            for (osgAnimation::BasicAnimationManager* m : managers.found)
                for (const auto& animation : m->getAnimationList())
                    if (play == "ALL" || animation->getName() == play) toPlay.push_back({m, animation.get()});
            if (toPlay.empty())
                return failure(file, "option Play: '" + innerName + "' has no animation " +
                                         (play == "ALL" ? std::string("at all") : "named '" + play + "'"));
        }
        const MorphConversionReport report = convertAnimationMorphs(model);
        if (report.converted == 0)
            return failure(file, "option Target=FILE (the model to morph onto) is missing, and '" + innerName +
                                     "' has no osgAnimation::MorphGeometry that could be converted");
        for (const auto& p : toPlay) p.first->playAnimation(p.second);
        auto isGiven = [&](const char* name) {
            return std::any_of(given.begin(), given.end(), [&](const Option& o) { return o.name == name; });
        };
        struct Morphs : osg::NodeVisitor
        {
            Morphs() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
            void apply(osg::Drawable& drawable) override
            {
                if (auto* m = dynamic_cast<MorphGeometry*>(&drawable)) found.insert(m);
            }
            std::set<MorphGeometry*> found;
        } morphs;
        model.accept(morphs);
        for (MorphGeometry* m : morphs.found)
        {
            // Only the settings the options gave: the rest is the conversion's (WeightMode ANIMATED where a
            // channel drives the morph).
#    define SFX_GIVEN_SETTING(NAME, KIND, ...) SFX_GIVEN_SETTING_##KIND(NAME)
#    define SFX_GIVEN_SETTING_VALUE(NAME)                                                                              \
        if (isGiven(#NAME)) m->set##NAME(settings.get##NAME());
#    define SFX_GIVEN_SETTING_ENUM SFX_GIVEN_SETTING_VALUE
#    define SFX_GIVEN_SETTING_BOOL SFX_GIVEN_SETTING_VALUE
#    define SFX_GIVEN_SETTING_BOOL_BY_HAND SFX_GIVEN_SETTING_VALUE
#    define SFX_GIVEN_SETTING_OBJECT(NAME)
            OSGSHADERFX_MORPHGEOMETRY_PROPERTIES(SFX_GIVEN_SETTING)
            if (isGiven("Period")) m->setPeriod(settings.getPeriod());
        }
        OSG_INFO << "osgShaderFX::PseudoLoader .morph: '" << innerName << "': " << report.converted
                 << " osgAnimation morphs converted, " << report.callbacks << " UpdateMorph callbacks" << std::endl;
        return &model;
#else
        (void)model, (void)settings, (void)given, (void)play;
        return failure(file, "option Target=FILE (the model to morph onto) is missing in '" + innerName + "'");
#endif
    }
};

} // namespace

REGISTER_OSGPLUGIN(SFX_PSEUDO_EXTENSION, ReaderWriterShaderFXPseudoLoader)
