/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/Version.h>

#include <catch2/catch.hpp>

#include <string>

TEST_CASE("the loaded library reports the version CMake's project() declares", "[Version]")
{
    // OSGSHADERFX_TEST_PROJECT_VERSION comes from the test's own CMake line,
    // not from the generated header.
    CHECK(std::string(osgShaderFX::getVersion()) == OSGSHADERFX_TEST_PROJECT_VERSION);
    int major = -1, minor = -1, patch = -1;
    osgShaderFX::getVersion(major, minor, patch);
    CHECK(std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch) ==
          OSGSHADERFX_TEST_PROJECT_VERSION);
    CHECK(std::string(osgShaderFX::getLibraryName()) == "osgShaderFX Library");
}
