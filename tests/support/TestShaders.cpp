/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "TestShaders.h"

#include <osgShaderFX/ShaderLoader.h>

namespace osgShaderFX {
namespace test {

osg::ref_ptr<osg::Program> createTestProgram(const std::string& vertex, const std::string& fragment)
{
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName(vertex + "+" + fragment);
    program->addShader(loadShader(osg::Shader::VERTEX, vertex, findTestShader(vertex)).get());
    program->addShader(loadShader(osg::Shader::FRAGMENT, fragment, findTestShader(fragment)).get());
    return program;
}

} // namespace test
} // namespace osgShaderFX
