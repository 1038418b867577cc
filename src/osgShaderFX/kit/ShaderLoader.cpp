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

namespace {

// The body of one shader file: the override on OSG_FILE_PATH, else `fallback`.
bool loadBody(osg::Shader::Type type, const std::string& fileName, const char* fallback, std::string& body)
{
    const std::string path = getShaderOverrideFolder() + fileName;
    osg::ref_ptr<osg::Shader> shader =
        fallback ? osgDB::readRefShaderFileWithFallback(type, path, fallback) : osgDB::readRefShaderFile(type, path);
    if (!shader || shader->getShaderSource().empty())
    {
        OSG_WARN << "osgShaderFX: shader '" << fileName << "' is neither embedded nor found as " << path
                 << " on OSG_FILE_PATH" << std::endl;
        return false;
    }
    if (!fallback || shader->getShaderSource() != fallback)
    {
        OSG_NOTICE << "osgShaderFX: using " << path << " from OSG_FILE_PATH instead of the embedded copy" << std::endl;
    }
    body = shader->getShaderSource();
    return true;
}

} // namespace

osg::ref_ptr<osg::Shader> loadShader(osg::Shader::Type type, const std::string& fileName, const char* embeddedSource)
{
    std::string body;
    if (!loadBody(type, fileName, embeddedSource ? embeddedSource : findEmbeddedShader(fileName), body)) return nullptr;
    osg::ref_ptr<osg::Shader> shader = new osg::Shader(type, composeShaderSource(type, body));
    shader->setName(fileName);
    return shader;
}

osg::ref_ptr<osg::Shader> loadShaderFiles(osg::Shader::Type type, const std::vector<std::string>& fileNames)
{
    std::string body, name;
    for (std::size_t i = 0; i < fileNames.size(); ++i)
    {
        std::string part;
        if (!loadBody(type, fileNames[i], findEmbeddedShader(fileNames[i]), part)) return nullptr;
        // Source-string number i: compiler messages say which file a line is in.
        if (i > 0) body += "\n#line 1 " + std::to_string(i) + "\n";
        body += part;
        name += (i > 0 ? "+" : "") + fileNames[i];
    }
    if (fileNames.empty()) return nullptr;
    osg::ref_ptr<osg::Shader> shader = new osg::Shader(type, composeShaderSource(type, body));
    shader->setName(name);
    return shader;
}

osg::ref_ptr<osg::Shader> createShader(osg::Shader::Type type, const std::string& name, const std::string& body,
                                       const std::vector<std::string>& modules)
{
    std::string source;
    for (std::size_t i = 0; i < modules.size(); ++i)
    {
        std::string part;
        if (!loadBody(type, modules[i], findEmbeddedShader(modules[i]), part)) return nullptr;
        if (i > 0) source += "\n#line 1 " + std::to_string(i) + "\n";
        source += part;
    }
    // The user's body last, as source-string number modules.size(), from its line 1.
    if (!modules.empty()) source += "\n#line 1 " + std::to_string(modules.size()) + "\n";
    source += body;
    osg::ref_ptr<osg::Shader> shader = new osg::Shader(type, composeShaderSource(type, source));
    shader->setName(name);
    return shader;
}

} // namespace osgShaderFX
