/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The command line every example shares:
 *
 *   EXAMPLE [--offscreen OUT.png] [render options] [example options]
 *
 * Without --offscreen the scene opens in an osgViewer window with the trackball (left button rotates,
 * middle pans, right zooms), the keys of ExampleControls.h for the effects in the scene (h lists them)
 * and an overlay of their settings and the frame time. With it the scene is rendered by OSMesa to OUT.png, no display
 * needed, taking osgshaderfx_render's options (--size, --time, --frames, --aliasing, --eye/--center/--up); a build
 * without the offscreen part (OSGSHADERFX_BUILD_OFFSCREEN=OFF) has the window alone.
 */
#ifndef OSGSHADERFX_EXAMPLES_EXAMPLEMAIN_H
#define OSGSHADERFX_EXAMPLES_EXAMPLEMAIN_H 1

#include <osg/ArgumentParser>
#include <osg/Node>
#include <osg/ref_ptr>

#include <functional>
#include <string>

namespace osgShaderFX {
namespace examples {

/// Builds the example's scene from its own options (read with `arguments`);
/// returns null after printing a message when they are wrong.
using SceneFactory = std::function<osg::ref_ptr<osg::Node>(osg::ArgumentParser& arguments)>;

/// Parses the shared options, builds the scene and shows or renders it.
/// Returns the process exit code.
int runExample(int argc, char** argv, const std::string& description, const SceneFactory& createScene);

} // namespace examples
} // namespace osgShaderFX

#endif
