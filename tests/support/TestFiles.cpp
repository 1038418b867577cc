/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "TestFiles.h"

#include <osgDB/FileUtils>

#include <fstream>
#include <sstream>

namespace osgShaderFX {
namespace test {

std::string outputDir(const std::string& name)
{
    const std::string dir = std::string(OSGSHADERFX_TEST_OUTPUT_DIR) + "/" + name;
    osgDB::makeDirectory(dir);
    return dir;
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace test
} // namespace osgShaderFX
