/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Files the tests write and read back. */
#ifndef OSGSHADERFX_TESTS_TESTFILES_H
#define OSGSHADERFX_TESTS_TESTFILES_H 1

#include <string>

namespace osgShaderFX {
namespace test {

/// <build>/tests/output/<name>, made if missing.
std::string outputDir(const std::string& name);

/// The whole file, bytes as they are; empty where it cannot be read.
std::string readText(const std::string& path);

} // namespace test
} // namespace osgShaderFX

#endif
