/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The osgShaderFX domain's file layouts (src/osgPlugins/serializers/Versions.h, README "File versions"):
 * tests/data/layouts/ keeps one scene written in each earlier layout by the build of that layout
 * (tests/data/layouts/README.md says how), and each file is read here to the object it meant. The
 * expected objects are this file's: the every-property objects of tests/support, with what a layout
 * lacks set back to the class's documented defaults.
 */
#include "EveryProperty.h"
#include "NotifyCapture.h"
#include "PropertyTable.h"
#include "SerializerRoundTrip.h"
#include "TestFiles.h"

#include "DiffuseSphere.h"

#include <osgShaderFX/Version.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace osgShaderFX;

namespace {

const std::string kLayouts = std::string(OSGSHADERFX_SOURCE_DIR) + "/tests/data/layouts/";

std::string outputDir()
{
    return test::outputDir("layouts");
}

using test::readText;

/// One object of each class, every property away from its default: what the layout files hold.
osg::ref_ptr<osg::Group> everyClass(bool laterProperties)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<AnisotropicEffect> effect = test::anisotropicEffectWithEveryProperty();
    osg::ref_ptr<osg::Geode> morphs = new osg::Geode;
    osg::ref_ptr<MorphGeometry> morph = test::morphGeometryWithEveryProperty();
    morphs->addDrawable(morph.get());
    osg::ref_ptr<GrassField> field = test::grassFieldWithEveryProperty(nullptr);
    if (!laterProperties)
    {
        // What version 1 added, at the defaults the classes document (the effect's, from its table).
        test::resetAfterLayout<AnisotropicEffect>(*effect, 0);
        morph->setEnabled(true);
        morph->removeLights();
        test::resetAfterLayout<MorphGeometry>(*morph, 0, "TargetPrecision");
        field->setEnabled(true);
        test::resetAfterLayout<GrassField>(*field, 0);
        field->setObstacles({});
    }
    root->addChild(effect.get());
    root->addChild(morphs.get());
    root->addChild(field.get());
    return root;
}

osg::ref_ptr<osgDB::Options> withDomains(const std::string& domains)
{
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options;
    options->setPluginStringData("CustomDomains", domains);
    return options;
}

/// What osg::notify printed while the every-property scene was written to `path` with `options`.
std::string writtenSays(const std::string& path, const osgDB::Options& options)
{
    test::NotifyCapture capture;
    REQUIRE(osgDB::writeNodeFile(*everyClass(true), path, &options));
    return capture.text();
}

struct Layout
{
    const char* file;
    const char* type;     ///< "Ascii" or "Binary"
    bool laterProperties; ///< read with what version 1 added
    const char* why;
    std::vector<std::string> notYet = {};      ///< AnisotropicEffect's layout-1 properties its writer did not have
    std::vector<std::string> morphNotYet = {}; ///< MorphGeometry's likewise
    std::vector<std::string> grassNotYet = {}; ///< GrassField's likewise
};

const Layout kLayoutFiles[] = {
    {"v0-first-release.osgt", "Ascii", false, "the first release: no later properties to read"},
    {"v0-first-release.osgb", "Binary", false, "the first release, by position"},
    {"v0-before-versions.osgt",
     "Ascii",
     true,
     "the later properties unscoped in version 0, found by name",
     {"Opacity", "Model", "HairPrimaryShift", "HairSecondaryShift", "HairSecondaryExponent", "HairSecondaryTint",
      "HairShiftMap", "HairNoise", "Metallic", "Roughness", "AnisotropyStrength", "AnisotropyRotation",
      "AnisotropyTexture", "DielectricF0", "WardRoughnessX", "WardRoughnessY"},
     {"TargetPrecision"},
     {"Obstacles", "YieldRecovery", "Paging", "MemoryBudget", "PageRange", "PageSize", "DensityImage", "SlopeLimit",
      "LodDistance"}},
    {"v0-before-versions.osgb", "Binary", false,
     "version 0 by position is the first release: the later properties, written after it, are skipped"},
    {"v1.osgt", "Ascii", true, "this layout"},
    {"v1.osgb", "Binary", true, "this layout, by position"},
};

} // namespace

TEST_CASE("a file of each layout reads to the object it meant", "[SerializerVersions]")
{
    REQUIRE(test::writeNodeOrFail(*everyClass(true), "Ascii") != test::writeNodeOrFail(*everyClass(false), "Ascii"));
    for (const Layout& layout : kLayoutFiles)
    {
        INFO(layout.file << ": " << layout.why);
        osg::ref_ptr<osg::Node> node = osgDB::readRefNodeFile(kLayouts + layout.file);
        REQUIRE(node.valid());
        // Written again in this layout, and compared as text with what the layout meant: without what layout 1
        // gained after the file was written.
        osg::ref_ptr<osg::Group> meant = everyClass(layout.laterProperties);
        for (const std::string& name : layout.notYet)
            test::resetAfterLayout<AnisotropicEffect>(*meant->getChild(0), 0, name);
        for (const std::string& name : layout.morphNotYet)
            test::resetAfterLayout<MorphGeometry>(*meant->getChild(1)->asGroup()->getChild(0), 0, name);
        for (const std::string& name : layout.grassNotYet)
        {
            auto& field = static_cast<GrassField&>(*meant->getChild(2));
            test::resetAfterLayout<GrassField>(field, 0, name);
            if (name == "Obstacles") field.setObstacles({});
        }
        CHECK(test::writeNodeOrFail(*node, "Ascii") == test::writeNodeOrFail(*meant, "Ascii"));
    }
}

TEST_CASE("the layout files are what their names say", "[SerializerVersions]")
{
    for (const Layout& layout : kLayoutFiles)
    {
        INFO(layout.file);
        const std::string text = readText(kLayouts + layout.file);
        REQUIRE_FALSE(text.empty());
        const bool v1 = std::string(layout.file).rfind("v1", 0) == 0;
        if (std::string(layout.type) == "Ascii")
        {
            CHECK((text.find("#CustomDomain osgShaderFX 1") != std::string::npos) == v1);
            CHECK((text.find("#CustomDomain osgShaderFX") != std::string::npos) == v1);
            // Only the first release lacks the later properties by name.
            CHECK((text.find("UseChildTexture FALSE") != std::string::npos) == layout.laterProperties);
        }
    }
}

TEST_CASE("files written through osgDB say their layout and keep every property, .osgt and .osgb",
          "[SerializerVersions]")
{
    const std::string meant = test::writeNodeOrFail(*everyClass(true), "Ascii");
    for (const char* extension : {"osgt", "osgb"})
    {
        INFO(extension);
        const std::string path = outputDir() + "/written." + extension;
        REQUIRE(osgDB::writeNodeFile(*everyClass(true), path));
        if (std::string(extension) == "osgt")
            CHECK(readText(path).find("#CustomDomain osgShaderFX " + std::to_string(OSGSHADERFX_SERIALIZER_VERSION)) !=
                  std::string::npos);
        osg::ref_ptr<osg::Node> back = osgDB::readRefNodeFile(path);
        REQUIRE(back.valid());
        CHECK(test::writeNodeOrFail(*back, "Ascii") == meant);
    }
    SECTION("a writer that names version 0 gets the first release's layout, and says nothing")
    {
        const std::string path = outputDir() + "/written-v0.osgb";
        osg::ref_ptr<osgDB::Options> v0 = withDomains("osgShaderFX:0");
        CHECK(writtenSays(path, *v0).find("another domain") == std::string::npos); // asked for: nothing to tell
        test::NotifyCapture capture;
        osg::ref_ptr<osg::Node> back = osgDB::readRefNodeFile(path);
        REQUIRE(back.valid());
        // The morph's Period as the first release wrote it (a float), not the double of the builds after it.
        CHECK_FALSE(capture.contains("property Period"));
        CHECK(test::writeNodeOrFail(*back, "Ascii") == test::writeNodeOrFail(*everyClass(false), "Ascii"));
    }
    SECTION("a writer that names another domain keeps it, and our objects are written in layout 0")
    {
        // OSG 3.6.5 reads one "name:N" only (FileVersion.cpp): two would corrupt both.
        const std::string path = outputDir() + "/written-other-domain.osgt";
        osg::ref_ptr<osgDB::Options> other = withDomains("someoneElse:3");
        CHECK(writtenSays(path, *other).find("name another domain") != std::string::npos);
        const std::string text = readText(path);
        CHECK(text.find("#CustomDomain someoneElse 3") != std::string::npos);
        CHECK(text.find("#CustomDomain osgShaderFX") == std::string::npos);
        osg::ref_ptr<osg::Node> back = osgDB::readRefNodeFile(path);
        REQUIRE(back.valid());
        CHECK(test::writeNodeOrFail(*back, "Ascii") == meant); // .osgt: found by name all the same
        CHECK(other->getPluginStringData("CustomDomains") == "someoneElse:3");
    }
}

TEST_CASE("an effect read from a file prepares its children's tangents under the file's TangentSource",
          "[SerializerVersions][AnisotropicEffect]")
{
    // The children are read before TangentSource (osg::Group's wrapper comes first): prepared when the
    // whole effect is read, before any cull, with the value in the file.
    for (AnisotropicEffect::TangentSource source : {AnisotropicEffect::AUTOMATIC, AnisotropicEffect::PROCEDURAL})
    {
        osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
        effect->setTangentSource(source);
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 1.0f, 12, 6).get());
        effect->addChild(geode.get());
        osg::ref_ptr<osg::Node> read = test::roundTrip(*effect, "Ascii");
        auto* back = dynamic_cast<AnisotropicEffect*>(read.get());
        REQUIRE(back != nullptr);
        REQUIRE(back->getNumChildren() == 1);
        const osg::Geometry* sphere = back->getChild(0)->asGeode()->getDrawable(0)->asGeometry();
        REQUIRE(sphere != nullptr);
        INFO("TangentSource " << int(source));
        const osg::Array* tangents = sphere->getVertexAttribArray(back->getTangentAttributeIndex());
        CHECK((tangents != nullptr) == (source == AnisotropicEffect::AUTOMATIC));
        if (tangents) CHECK(tangents->getNumElements() == sphere->getVertexArray()->getNumElements());
    }
}

// Writes the scene the layout files are made from (tests/data/layouts/README.md):
//   ./osgShaderFXUnitTests "[.layouts]"   ->   <build>/tests/output/layouts/source.osgt
TEST_CASE("write the layout files' source scene", "[.layouts]")
{
    const std::string path = outputDir() + "/source.osgt";
    std::ofstream out(path, std::ios::binary);
    out << test::writeNodeOrFail(*everyClass(true), "Ascii");
    std::cout << path << "\n";
}
