/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_TESTS_RENDERHELPERS_H
#define OSGSHADERFX_TESTS_RENDERHELPERS_H 1

#include <offscreen/OffscreenRenderer.h>

#include <osg/Light>

namespace osgShaderFX {
namespace test {

/// Renders `scene`; fails the current test (REQUIRE) with the renderer's error when no image comes back.
osg::ref_ptr<osg::Image> renderOrFail(osg::Node* scene, const offscreen::RenderSettings& settings);

/// Writes `scene` to .osgt and to .osgb, reads each back and renders it beside the original: the frames
/// must be identical (CHECK), so that nothing a file keeps is lost or changed on the way.
void checkRoundTripsDrawTheSame(osg::Node& scene, const offscreen::RenderSettings& settings);

/// osgViewer's headlight as osg::View::setLightingMode(HEADLIGHT) makes it (light 0, eye-space (0, 0, 1, 0),
/// diffuse 0.8, specular 1, no ambient): what a lit class is given to read in aliasing mode, with eyeSpace.
osg::ref_ptr<osg::Light> osgViewerHeadlight();

/// A square view of `size` pixels in `mode` from `eye` towards the origin, z up (not framed from the bound).
offscreen::RenderSettings viewFrom(offscreen::GLMode mode, const osg::Vec3d& eye, unsigned int size);

/// A frame with its depth buffer and matrices: where a pixel's drawn point is, for tests that check a frame
/// against geometry they know (fog by distance, shadows by a ray cast, clip planes, depth ranges).
struct DepthFrame
{
    osg::ref_ptr<osg::Image> color;
    osg::ref_ptr<osg::Image> depth;     ///< GL_FLOAT, one per pixel, 1 where nothing was drawn
    osg::Matrixd projection;            ///< OffscreenRenderer::projectionMatrix() (for offscreen::eyeDepth)
    osg::Matrixd inverseViewProjection; ///< window space (after the viewport) back to world space
    float depthAt(int x, int y) const;
    bool drawn(int x, int y) const { return depthAt(x, y) < 1.0f; }
    /// The world point drawn at pixel (x, y); false for the background.
    bool pointAt(int x, int y, osg::Vec3d& p) const;
};

/// Renders `scene` with its depth read back (settings.readDepth is set here); fails the current test
/// (REQUIRE) when no frame or no depth comes back.
DepthFrame renderWithDepth(osg::Node* scene, offscreen::RenderSettings settings);

} // namespace test
} // namespace osgShaderFX

#endif
