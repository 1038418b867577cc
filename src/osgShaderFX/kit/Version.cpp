/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/Version.h>

namespace osgShaderFX {

const char* getVersion()
{
    return OSGSHADERFX_VERSION_STRING;
}

void getVersion(int& major, int& minor, int& patch)
{
    major = OSGSHADERFX_VERSION_MAJOR;
    minor = OSGSHADERFX_VERSION_MINOR;
    patch = OSGSHADERFX_VERSION_PATCH;
}

const char* getLibraryName()
{
    return "osgShaderFX Library";
}

} // namespace osgShaderFX
