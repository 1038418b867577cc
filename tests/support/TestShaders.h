/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_TESTS_TESTSHADERS_H
#define OSGSHADERFX_TESTS_TESTSHADERS_H 1

#include <osg/Program>
#include <osg/ref_ptr>

#include <string>

namespace osgShaderFX {
namespace test {

/// Source of a test shader in shaders/tests/, embedded at build time.
const char* findTestShader(const std::string& fileName);

/// A program from shaders/tests/<vertex> and shaders/tests/<fragment>, loaded
/// through osgShaderFX::loadShader() like the effects' own.
osg::ref_ptr<osg::Program> createTestProgram(const std::string& vertex, const std::string& fragment);

} // namespace test
} // namespace osgShaderFX

#endif
