/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "SerializerRoundTrip.h"
#include "TestFiles.h"

#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Material>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <osgDB/DynamicLibrary>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ObjectWrapper>
#include <osgDB/Registry>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

TEST_CASE("OSG finds the serializer plugin by the name it tries for class osgShaderFX::X", "[SerializerPlugin]")
{
    // ctest points OSG_LIBRARY_PATH at <build>/lib, as the README tells users to: the plugin found is
    // this build's, not one installed elsewhere on the search path.
    const char* libraryPath = std::getenv("OSG_LIBRARY_PATH");
    REQUIRE(libraryPath != nullptr);
    const std::string name = std::string("osgPlugins-") + osgGetVersion() + "/osgdb_serializers_osgshaderfx.so";
    const std::string path = osgDB::findLibraryFile(name);
    INFO("looked for " << name << ", found '" << path << "'");
    REQUIRE_FALSE(path.empty());
    CHECK(osgDB::getRealPath(path) == osgDB::getRealPath(osgDB::concatPaths(libraryPath, name)));

    osgDB::Registry* registry = osgDB::Registry::instance();
    REQUIRE(registry->loadLibrary(path) != osgDB::Registry::NOT_LOADED);
    osgDB::DynamicLibrary* library = registry->getLibrary(path);
    REQUIRE(library != nullptr);
    // What USE_SERIALIZER_WRAPPER_LIBRARY(osgshaderfx) references, as OSG's own wrapper libraries have it.
    CHECK(library->getProcAddress("wrapper_serializer_library_osgshaderfx") != nullptr);
    osgDB::ObjectWrapperManager* wrappers = registry->getObjectWrapperManager();
    for (const char* cls : {"osgShaderFX::AnisotropicEffect", "osgShaderFX::GrassField", "osgShaderFX::MorphGeometry"})
    {
        INFO(cls);
        CHECK(wrappers->findWrapper(cls) != nullptr);
    }
}

namespace {

// A Geode holding a morph whose own StateSet has a tan osg::Material.
osg::ref_ptr<osg::Geode> morphWithMaterial(const osg::Vec4& tan)
{
    osg::ref_ptr<osg::Geometry> quad =
        osg::createTexturedQuadGeometry(osg::Vec3(), osg::Vec3(1, 0, 0), osg::Vec3(0, 0, 1));
    osg::ref_ptr<osgShaderFX::MorphGeometry> morph = new osgShaderFX::MorphGeometry(*quad, osg::CopyOp::DEEP_COPY_ALL);
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, tan);
    morph->getOrCreateStateSet()->setAttribute(material.get());
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(morph.get());
    return geode;
}

const osg::Vec4 kTan(0.85f, 0.75f, 0.55f, 1.0f);

} // namespace

TEST_CASE("a morph keeps its own StateSet through every format and layout", "[SerializerPlugin][MorphGeometry]")
{
    // osg::Node's fields (StateSet, callbacks) are written and read for a morph whichever wrapper a process
    // looked up first: before, where OSG's Drawable wrapper came first (an application that writes its scene
    // with osgDB::writeNodeFile), the morph's associate osg::Node took OSG's version 154 and was compared with
    // the osgShaderFX layout (0 or 1): the StateSet, with the user's material, was lost in every file.
    osgDB::ObjectWrapper* wrapper =
        osgDB::Registry::instance()->getObjectWrapperManager()->findWrapper("osgShaderFX::MorphGeometry");
    REQUIRE(wrapper != nullptr);
    int nodeFirst = -1;
    for (const osgDB::ObjectWrapperAssociate& a : wrapper->getAssociates())
        if (a._name == "osg::Node") nodeFirst = a._firstVersion;
    CHECK(nodeFirst == 0);

    const osg::Vec4 tan = kTan;
    osg::ref_ptr<osg::Geode> geode = morphWithMaterial(tan);
    for (const char* type : {"Ascii", "Binary"})
        for (const std::string& domains : {std::string(OSGSHADERFX_CUSTOM_DOMAINS), std::string()})
        {
            INFO(type << (domains.empty() ? ", layout 0" : ", this layout"));
            osg::ref_ptr<osg::Node> back = osgShaderFX::test::readNodeFromString(
                osgShaderFX::test::writeNodeToString(*geode, type, domains), type);
            REQUIRE(back.valid());
            REQUIRE(back->asGeode());
            REQUIRE(back->asGeode()->getNumDrawables() == 1);
            const osg::Drawable* d = back->asGeode()->getDrawable(0);
            REQUIRE(dynamic_cast<const osgShaderFX::MorphGeometry*>(d));
            REQUIRE(d->getStateSet());
            const auto* m =
                dynamic_cast<const osg::Material*>(d->getStateSet()->getAttribute(osg::StateAttribute::MATERIAL));
            REQUIRE(m);
            CHECK(m->getDiffuse(osg::Material::FRONT) == tan);
        }
}

// Run alone in a process of its own by the case below: the morph's wrapper is the first osgShaderFX one looked
// up, after OSG's Drawable wrapper (the Geode's), so its lookup loads the plugin, as in an application.
TEST_CASE("write a morph with a material in a fresh process", "[.morph-first]")
{
    const char* path = std::getenv("OSGSHADERFX_TEST_MORPH_FILE");
    REQUIRE(path != nullptr);
    REQUIRE(osgDB::writeNodeFile(*morphWithMaterial(kTan), path));
}

TEST_CASE("a process whose first osgShaderFX class is a morph writes its StateSet", "[SerializerPlugin][MorphGeometry]")
{
    // Where a lookup of the morph's wrapper loads the plugin, OSG takes the wrapper's associate ranges then,
    // after the plugin's own correction unless the plugin took them first (src/osgPlugins/serializers/
    // MorphGeometry.cpp): this process has loaded the plugin long ago, so a fresh one writes.
    const std::string file = osgShaderFX::test::outputDir("serializer-plugin") + "/morph-first.osgt";
    std::remove(file.c_str());
    const std::string self = osgDB::getRealPath("/proc/self/exe");
    // Leaks are this process's to report (the sanitizer suite): the child's exit status says whether it wrote.
    const std::string command = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" "
                                "OSGSHADERFX_TEST_MORPH_FILE='" +
                                file + "' '" + self + "' '[.morph-first]' > '" + file + ".log' 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream log(file + ".log");
    std::stringstream printed;
    printed << log.rdbuf();
    INFO("the fresh process printed: " << printed.str());
    REQUIRE(status == 0);
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str().find("osg::Material") != std::string::npos);
}
