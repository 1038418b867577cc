/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_TESTS_RENDERHELPERS_H
#define OSGSHADERFX_TESTS_RENDERHELPERS_H 1

#include <offscreen/OffscreenRenderer.h>

namespace osgShaderFX {
namespace test {

/// Renders `scene`; fails the current test (REQUIRE) with the renderer's error when no image comes back.
osg::ref_ptr<osg::Image> renderOrFail(osg::Node* scene, const offscreen::RenderSettings& settings);

/// Writes `scene` to .osgt and to .osgb, reads each back and renders it beside the original: the frames
/// must be identical (CHECK), so that nothing a file keeps is lost or changed on the way.
void checkRoundTripsDrawTheSame(osg::Node& scene, const offscreen::RenderSettings& settings);

} // namespace test
} // namespace osgShaderFX

#endif
