/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's vertex stage read back, for the render tests and the benchmark (no Catch). A geometry
 * of points, N per object, each holding a point of the grass template (across -0.5..0.5, quad 0 or 1,
 * height fraction 0 or 1, as GrassField.vert reads sfx_Vertex), is drawn with the field's own state
 * and the SFX_GRASS_DEBUG_PROBE define: point i lands at pixel i of an RGBA32F target, carrying where
 * the shader put that template point (its offset from the object's stored root) and the blade's
 * brightness. The field itself is kept in the scene for its update traversal (the wind), not drawn.
 */
#ifndef OSGSHADERFX_TESTS_GRASSFIELDPROBE_H
#define OSGSHADERFX_TESTS_GRASSFIELDPROBE_H 1

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <string>
#include <vector>

namespace osgShaderFX {
namespace test {

struct GrassProbe
{
    /// The template points probed, the same for every object.
    std::vector<osg::Vec3> points;
    /// offset[i][j]: where template point j of object i went, from the stored root (NaN: not drawn).
    std::vector<std::vector<osg::Vec3>> offset;
    /// The brightness the vertex stage gave object i (0.85 + 0.3 tint).
    std::vector<float> brightness;

    /// Template points: the root (0, 0, 0), the top (0, 0, 1), the first quad's lower left corner
    /// (-0.5, 0, 0) and the second quad's upper right corner (0.5, 1, 1).
    static std::vector<osg::Vec3> rootTopAndCorners();
    const osg::Vec3& root(unsigned int i) const { return offset[i][0]; }
    const osg::Vec3& top(unsigned int i) const { return offset[i][1]; }
};

/// Renders `field` at `time` with the probe (the field is built first, and not changed). Returns
/// false, with the renderer's error in `error`, when no image came back.
/// `frames` frames run before it, `interval` seconds apart (the field's update traversal sees each).
bool probeGrass(GrassField& field, double time, offscreen::GLMode mode, GrassProbe& probe, std::string& error,
                const std::vector<osg::Vec3>& points = GrassProbe::rootTopAndCorners(), unsigned int frames = 1,
                double interval = 1.0 / 60.0);

/// The largest distance of a probed top from the wind reference (GrassWindReference, in double), as a
/// fraction of each object's height; infinite where one is not finite.
double worstTopError(GrassField& field, const GrassProbe& probe, double time);

} // namespace test
} // namespace osgShaderFX

#endif
