/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <catch2/catch.hpp>

#include <osgDB/DynamicLibrary>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ObjectWrapper>
#include <osgDB/Registry>

#include <cstdlib>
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
