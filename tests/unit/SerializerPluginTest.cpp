/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/Version.h>

#include <catch2/catch.hpp>

#include <osgDB/DynamicLibrary>
#include <osgDB/FileUtils>
#include <osgDB/Registry>

#include <string>

TEST_CASE("OSG finds the serializer plugin by the name it tries for class osgShaderFX::X", "[SerializerPlugin]")
{
    // ctest points OSG_LIBRARY_PATH at <build>/lib, as the README tells users to.
    const std::string name = std::string("osgPlugins-") + osgGetVersion() + "/osgdb_serializers_osgshaderfx.so";
    const std::string path = osgDB::findLibraryFile(name);
    INFO("looked for " << name);
    REQUIRE_FALSE(path.empty());

    osgDB::Registry* registry = osgDB::Registry::instance();
    REQUIRE(registry->loadLibrary(path) != osgDB::Registry::NOT_LOADED);
    osgDB::DynamicLibrary* library = registry->getLibrary(path);
    REQUIRE(library != nullptr);

    using VersionFunction = const char* (*)();
    auto version = reinterpret_cast<VersionFunction>(library->getProcAddress("osgdb_serializers_osgshaderfx_version"));
    REQUIRE(version != nullptr);
    CHECK(std::string(version()) == osgShaderFX::getVersion());
    // What USE_SERIALIZER_WRAPPER_LIBRARY(osgshaderfx) references, as OSG's own wrapper libraries have it.
    CHECK(library->getProcAddress("wrapper_serializer_library_osgshaderfx") != nullptr);
}
