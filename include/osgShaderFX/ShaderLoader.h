/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_SHADERLOADER_H
#define OSGSHADERFX_SHADERLOADER_H 1

#include <osgShaderFX/Export.h>

#include <osg/Shader>
#include <osg/ref_ptr>

#include <string>
#include <vector>

namespace osgShaderFX {

/// Folder, relative to a directory on OSG_FILE_PATH, where a file overrides an
/// embedded shader: "shaders/osgShaderFX/". Dropping an edited
/// `AnisotropicEffect.frag` there changes the effect without a rebuild.
OSGSHADERFX_EXPORT const char* getShaderOverrideFolder();

/// The GLSL `#version` line every osgShaderFX shader is compiled with:
/// "#version 330 compatibility". OSG's Debian build leaves $OSG_GLSL_VERSION
/// empty (GLSL 1.10), so the loader writes its own.
OSGSHADERFX_EXPORT const char* getGlslVersionLine();

/// Source of a shader embedded in libosgShaderFX at build time, by file name
/// ("AnisotropicEffect.frag"), or nullptr when the library has none of that name.
OSGSHADERFX_EXPORT const char* findEmbeddedShader(const std::string& fileName);

/// Puts together what the GPU compiles: the #version line, then the
/// osgShaderFX prelude for the stage (shaders/ShaderLoader.glsl, and for
/// vertex shaders shaders/ShaderLoader.vert), then `body` starting at `#line 1`,
/// so compiler messages give the line numbers of the body file.
///
/// The prelude defines `sfx_Vertex`, `sfx_Normal`, `sfx_Color`,
/// `sfx_MultiTexCoord0..7`, `sfx_ModelViewMatrix`, `sfx_ProjectionMatrix`,
/// `sfx_ModelViewProjectionMatrix` and `sfx_NormalMatrix` in terms of the `gl_`
/// built-ins. With vertex attribute aliasing or modelview/projection uniforms
/// on (osg::State), OSG rewrites those `gl_` names into its `osg_` attributes
/// and uniforms, so a body written with the `sfx_` names works in both modes.
/// Bodies therefore never name a `gl_` vertex attribute or matrix themselves,
/// and fragment bodies never use `gl_Color` (OSG 3.6.5 rewrites every stage).
///
/// A body whose first line is its own `#version` keeps it; the prelude then
/// follows that line.
OSGSHADERFX_EXPORT std::string composeShaderSource(osg::Shader::Type type, const std::string& body);

/// Loads a shader for an effect: a file `getShaderOverrideFolder() + fileName`
/// found on OSG_FILE_PATH wins (osgDB::readRefShaderFileWithFallback); else
/// `embeddedSource`, or when that is null the library's own embedded copy.
/// The result has its source composed by composeShaderSource() and is named
/// `fileName`. Returns null, with a warning through osg::notify, when neither
/// a file nor an embedded source exists.
OSGSHADERFX_EXPORT osg::ref_ptr<osg::Shader> loadShader(osg::Shader::Type type, const std::string& fileName,
                                                        const char* embeddedSource = nullptr);

/// Like loadShader(), for a shader made of several files of the library
/// (shared declarations first, then the stage's own), each overridable on
/// OSG_FILE_PATH; file i starts at `#line 1 i`. Named "a.glsl+b.frag".
OSGSHADERFX_EXPORT osg::ref_ptr<osg::Shader> loadShaderFiles(osg::Shader::Type type,
                                                             const std::vector<std::string>& fileNames);

/// A shader of the user's own that calls the library's GLSL modules: the #version line and prelude
/// (composeShaderSource()), each of `modules` (files of the library such as "MorphGeometry.glsl",
/// overridable as for loadShaderFiles()), then `body`, which may use the prelude's `sfx_` names and the
/// modules' functions. Named `name`. Returns null, with a warning, when a module is unknown.
///
/// The morph module makes a user's program draw MorphGeometry morphed: call `sfx_morph(vertex, normal)`
/// on the vertex before using it; the geometries set the module's defines and uniforms themselves, and
/// under no MorphGeometry the call does nothing (tested in tests/render/CompositionRenderTest.cpp):
/// @code
/// const char* body =
///     "out vec3 normal;\n"
///     "void main()\n"
///     "{\n"
///     "    vec4 vertex = sfx_Vertex;\n"
///     "    vec3 n = sfx_Normal;\n"
///     "    sfx_morph(vertex, n);\n"
///     "    normal = sfx_NormalMatrix * n;\n"
///     "    gl_Position = sfx_ModelViewProjectionMatrix * vertex;\n"
///     "}\n";
/// osg::ref_ptr<osg::Program> program = new osg::Program;
/// program->addShader(osgShaderFX::createShader(osg::Shader::VERTEX, "mine.vert", body, {"MorphGeometry.glsl"}));
/// program->addShader(new osg::Shader(osg::Shader::FRAGMENT, myFragmentSource));
/// parent->getOrCreateStateSet()->setAttributeAndModes(program.get()); // above the MorphGeometry
/// @endcode
OSGSHADERFX_EXPORT osg::ref_ptr<osg::Shader> createShader(osg::Shader::Type type, const std::string& name,
                                                          const std::string& body,
                                                          const std::vector<std::string>& modules);

} // namespace osgShaderFX

#endif
