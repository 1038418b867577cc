/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * SHA-256 (FIPS 180-4) of a file or a byte string, as lowercase hex: what tests/golden/VERSIONS.md lists. */
#ifndef OSGSHADERFX_TESTS_SHA256_H
#define OSGSHADERFX_TESTS_SHA256_H 1

#include <string>

namespace osgShaderFX {
namespace test {

std::string sha256(const std::string& bytes);
/// The hash of a file's bytes; empty when it cannot be read.
std::string sha256OfFile(const std::string& path);

} // namespace test
} // namespace osgShaderFX

#endif
