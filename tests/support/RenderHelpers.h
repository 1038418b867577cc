/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_TESTS_RENDERHELPERS_H
#define OSGSHADERFX_TESTS_RENDERHELPERS_H 1

#include <offscreen/OffscreenRenderer.h>

namespace osgShaderFX {
namespace test {

/// Renders `scene`; fails the current test (REQUIRE) with the renderer's error when no image comes back.
osg::ref_ptr<osg::Image> renderOrFail(osg::Node* scene, const offscreen::RenderSettings& settings);

} // namespace test
} // namespace osgShaderFX

#endif
