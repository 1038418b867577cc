/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "RenderHelpers.h"

#include <catch2/catch.hpp>

namespace osgShaderFX {
namespace test {

osg::ref_ptr<osg::Image> renderOrFail(osg::Node* scene, const offscreen::RenderSettings& settings)
{
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(scene, settings);
    INFO(renderer.error());
    REQUIRE(image.valid());
    return image;
}

} // namespace test
} // namespace osgShaderFX
