/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/ShaderLoader.h>

#include <osg/Notify>
#include <osgDB/ReadFile>

namespace osgShaderFX {
namespace detail {
// Generated at build time from shaders/ by osgshaderfx_embed_shaders().
const char* findLibraryShader(const std::string& fileName);
} // namespace detail

const char* getShaderOverrideFolder()
{
    return "shaders/osgShaderFX/";
}

const char* getGlslVersionLine()
{
    // 3.30 compatibility keeps gl_FragColor, gl_LightSource and the gl_ vertex
    // attributes that OSG's compatibility mode feeds, and still has
    // gl_InstanceID, texelFetch and samplerBuffer for instanced effects.
    return "#version 330 compatibility";
}

const char* findEmbeddedShader(const std::string& fileName)
{
    return detail::findLibraryShader(fileName);
}

std::string composeShaderSource(osg::Shader::Type type, const std::string& body)
{
    std::string versionLine = getGlslVersionLine();
    std::string rest = body;
    int bodyFirstLine = 1;
    if (body.compare(0, 8, "#version") == 0)
    {
        std::string::size_type eol = body.find('\n');
        versionLine = body.substr(0, eol);
        rest = eol == std::string::npos ? std::string() : body.substr(eol + 1);
        bodyFirstLine = 2;
    }

    std::string source = versionLine + "\n";
    if (const char* common = findEmbeddedShader("ShaderLoader.glsl")) source += common;
    if (type == osg::Shader::VERTEX)
    {
        if (const char* vertex = findEmbeddedShader("ShaderLoader.vert")) source += vertex;
    }
    source += "#line " + std::to_string(bodyFirstLine) + "\n";
    source += rest;
    return source;
}

osg::ref_ptr<osg::Shader> loadShader(osg::Shader::Type type, const std::string& fileName, const char* embeddedSource)
{
    const char* fallback = embeddedSource ? embeddedSource : findEmbeddedShader(fileName);
    const std::string path = getShaderOverrideFolder() + fileName;

    osg::ref_ptr<osg::Shader> shader;
    if (fallback)
    {
        shader = osgDB::readRefShaderFileWithFallback(type, path, fallback);
    }
    else
    {
        shader = osgDB::readRefShaderFile(type, path);
    }
    if (!shader || shader->getShaderSource().empty())
    {
        OSG_WARN << "osgShaderFX: shader '" << fileName << "' is neither embedded nor found as " << path
                 << " on OSG_FILE_PATH" << std::endl;
        return nullptr;
    }
    if (!fallback || shader->getShaderSource() != fallback)
    {
        OSG_NOTICE << "osgShaderFX: using " << path << " from OSG_FILE_PATH instead of the embedded copy" << std::endl;
    }

    shader->setName(fileName);
    shader->setShaderSource(composeShaderSource(type, shader->getShaderSource()));
    return shader;
}

} // namespace osgShaderFX
