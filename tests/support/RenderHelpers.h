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

} // namespace test
} // namespace osgShaderFX

#endif
