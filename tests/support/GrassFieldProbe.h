/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's probe mode read back, for the render tests and the benchmark (no Catch). */
#ifndef OSGSHADERFX_TESTS_GRASSFIELDPROBE_H
#define OSGSHADERFX_TESTS_GRASSFIELDPROBE_H 1

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <string>
#include <vector>

namespace osgShaderFX {
namespace test {

/// What GrassField's probe mode draws for each object: its root and top vertex's offsets from the
/// stored root, read back from an RGBA32F target (NaN where an object was not drawn).
struct GrassProbe
{
    std::vector<osg::Vec3> root, top;
};

/// Renders `field` at `time` in probe mode (restored afterwards). Returns false, with the renderer's
/// error in `error`, when no image came back.
bool probeGrass(GrassField& field, double time, offscreen::GLMode mode, GrassProbe& probe, std::string& error);

/// The largest distance of a probed top from the CPU reference in double (GrassField::topOffset
/// of bendAngle), as a fraction of each object's height; infinite where one is not finite.
double worstTopError(GrassField& field, const GrassProbe& probe, double time);

} // namespace test
} // namespace osgShaderFX

#endif
