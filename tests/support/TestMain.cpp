/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Catch2 main shared by the test executables. */
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <osg/Notify>

#include <cstdlib>

int main(int argc, char* argv[])
{
    // A shader override on the developer's OSG_FILE_PATH must not change what
    // the tests see; clear it before osgDB::Registry reads it.
    unsetenv("OSG_FILE_PATH");
    osg::setNotifyLevel(osg::WARN);
    return Catch::Session().run(argc, argv);
}
