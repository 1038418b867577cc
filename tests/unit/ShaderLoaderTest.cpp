/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/ShaderLoader.h>

#include <catch2/catch.hpp>

#include <osg/State>
#include <osgDB/FileUtils>
#include <osgDB/Registry>

#include <fstream>

using namespace osgShaderFX;

namespace {

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

// Puts a folder first on osgDB's data file path for the life of the object.
class DataPathScope
{
public:
    explicit DataPathScope(const std::string& folder) : _saved(osgDB::Registry::instance()->getDataFilePathList())
    {
        osgDB::FilePathList paths = _saved;
        paths.push_front(folder);
        osgDB::Registry::instance()->setDataFilePathList(paths);
    }
    ~DataPathScope() { osgDB::Registry::instance()->setDataFilePathList(_saved); }

private:
    osgDB::FilePathList _saved;
};

} // namespace

TEST_CASE("the library embeds its prelude files from shaders/", "[ShaderLoader]")
{
    const char* common = findEmbeddedShader("ShaderLoader.glsl");
    const char* vertex = findEmbeddedShader("ShaderLoader.vert");
    REQUIRE(common != nullptr);
    REQUIRE(vertex != nullptr);
    CHECK(contains(common, "vec3 sfx_safeNormalize(vec3 v)"));
    CHECK(contains(vertex, "#define sfx_Vertex gl_Vertex"));
    CHECK(findEmbeddedShader("NoSuchShader.frag") == nullptr);
}

TEST_CASE("composeShaderSource writes the version line, the prelude and a #line for the body", "[ShaderLoader]")
{
    const std::string body = "void main() { gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex; }\n";
    const std::string vertex = composeShaderSource(osg::Shader::VERTEX, body);
    CHECK(vertex.rfind("#version 330 compatibility\n", 0) == 0);
    CHECK(contains(vertex, "#define sfx_ModelViewProjectionMatrix gl_ModelViewProjectionMatrix"));
    CHECK(contains(vertex, "float sfx_safeSqrt(float x)"));
    const std::string tail = "#line 1\n" + body;
    REQUIRE(vertex.size() > tail.size());
    CHECK(vertex.compare(vertex.size() - tail.size(), tail.size(), tail) == 0);

    SECTION("fragment shaders get no gl_ attribute names, which OSG 3.6.5 would rewrite in every stage")
    {
        const std::string fragment = composeShaderSource(osg::Shader::FRAGMENT, "void main() {}\n");
        CHECK(contains(fragment, "sfx_safeNormalize"));
        for (const char* name : {"gl_Vertex", "gl_Normal", "gl_Color", "gl_MultiTexCoord", "gl_ModelViewMatrix"})
        {
            INFO(name);
            CHECK_FALSE(contains(fragment, name));
        }
    }

    SECTION("a body with its own #version keeps it and the prelude follows it")
    {
        const std::string own =
            composeShaderSource(osg::Shader::FRAGMENT, "#version 450 compatibility\nvoid main() {}\n");
        CHECK(own.rfind("#version 450 compatibility\n", 0) == 0);
        CHECK_FALSE(contains(own, "#version 330"));
        CHECK(contains(own, "#line 2\nvoid main() {}\n"));
    }
}

TEST_CASE("one vertex source serves both OSG modes through State's rewrite", "[ShaderLoader]")
{
    const std::string body = "void main() { gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex; }\n";
    const std::string composed = composeShaderSource(osg::Shader::VERTEX, body);

    osg::ref_ptr<osg::State> state = new osg::State;
    state->setUseVertexAttributeAliasing(true);
    state->setUseModelViewAndProjectionUniforms(true);
    std::string aliased = composed;
    REQUIRE(state->convertVertexShaderSourceToOsgBuiltIns(aliased));

    // OSG declares what it renamed right after the #version line, which must stay first.
    CHECK(aliased.rfind("#version 330 compatibility\n", 0) == 0);
    CHECK(contains(aliased, "uniform mat4 osg_ModelViewProjectionMatrix;"));
    CHECK(contains(aliased, "vec4 osg_Vertex;"));
    CHECK(contains(aliased, "#define sfx_Vertex osg_Vertex"));
    CHECK(contains(aliased, "#define sfx_NormalMatrix osg_NormalMatrix"));
    CHECK_FALSE(contains(aliased, "gl_Vertex"));
    CHECK_FALSE(contains(aliased, "gl_ModelViewProjectionMatrix"));
}

TEST_CASE("loadShader uses the embedded fallback and names the shader", "[ShaderLoader]")
{
    const char* source = "void main() { gl_FragColor = vec4(1.0); }\n";
    osg::ref_ptr<osg::Shader> shader = loadShader(osg::Shader::FRAGMENT, "UnitTestFallback.frag", source);
    REQUIRE(shader.valid());
    CHECK(shader->getType() == osg::Shader::FRAGMENT);
    CHECK(shader->getName() == "UnitTestFallback.frag");
    CHECK(shader->getShaderSource() == composeShaderSource(osg::Shader::FRAGMENT, source));
}

TEST_CASE("a file on OSG_FILE_PATH overrides the embedded copy", "[ShaderLoader]")
{
    const std::string root = std::string(OSGSHADERFX_TEST_OUTPUT_DIR) + "/ShaderLoaderOverride";
    const std::string file = root + "/" + getShaderOverrideFolder() + "UnitTestOverride.frag";
    REQUIRE(osgDB::makeDirectoryForFile(file));
    {
        std::ofstream out(file);
        out << "void main() { gl_FragColor = vec4(0.25); } // from the file\n";
    }

    DataPathScope scope(root);
    osg::ref_ptr<osg::Shader> shader =
        loadShader(osg::Shader::FRAGMENT, "UnitTestOverride.frag", "void main() { gl_FragColor = vec4(1.0); }\n");
    REQUIRE(shader.valid());
    CHECK(contains(shader->getShaderSource(), "// from the file"));
    CHECK(contains(shader->getShaderSource(), "sfx_safeNormalize")); // still composed
}

TEST_CASE("loadShader returns null for a shader that exists nowhere", "[ShaderLoader]")
{
    CHECK_FALSE(loadShader(osg::Shader::VERTEX, "NoSuchShader.vert").valid());
}
