/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "RenderHelpers.h"
#include "ImageCompare.h"
#include "SerializerRoundTrip.h"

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

void checkRoundTripsDrawTheSame(osg::Node& scene, const offscreen::RenderSettings& settings)
{
    osg::ref_ptr<osg::Image> original = renderOrFail(&scene, settings);
    // Two empty frames are identical too: the scene must be on screen.
    int drawn = 0;
    for (int y = 0; y < original->t(); ++y)
        for (int x = 0; x < original->s(); ++x)
            drawn += (pixelAt(*original, x, y) - settings.clearColor).length2() > 1e-4f;
    INFO(drawn << " of " << original->s() * original->t() << " pixels differ from the clear colour");
    CHECK(drawn > original->s() * original->t() / 20);
    for (const char* fileType : {"Ascii", "Binary"})
    {
        INFO("read back from " << fileType);
        osg::ref_ptr<osg::Node> back = roundTrip(scene, fileType);
        REQUIRE(back.valid());
        osg::ref_ptr<osg::Image> image = renderOrFail(back.get(), settings);
        const Comparison c = compareImages(*image, *original, Tolerance::identical());
        INFO(c.summary());
        CHECK(c.passed);
    }
}

osg::ref_ptr<osg::Light> osgViewerHeadlight()
{
    osg::ref_ptr<osg::Light> headlight = new osg::Light(0);
    headlight->setPosition(osg::Vec4(0, 0, 1, 0));
    headlight->setDiffuse(osg::Vec4(0.8f, 0.8f, 0.8f, 1));
    headlight->setSpecular(osg::Vec4(1, 1, 1, 1));
    headlight->setAmbient(osg::Vec4(0, 0, 0, 1));
    return headlight;
}

offscreen::RenderSettings viewFrom(offscreen::GLMode mode, const osg::Vec3d& eye, unsigned int size)
{
    offscreen::RenderSettings s;
    s.width = s.height = size;
    s.glMode = mode;
    s.frameFromBound = false;
    s.view = {eye, osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)};
    return s;
}

float DepthFrame::depthAt(int x, int y) const
{
    return reinterpret_cast<const float*>(depth->data())[y * depth->s() + x];
}

bool DepthFrame::pointAt(int x, int y, osg::Vec3d& p) const
{
    const float d = depthAt(x, y);
    if (d >= 1.0f) return false;
    const osg::Vec3d ndc(2.0 * (x + 0.5) / depth->s() - 1.0, 2.0 * (y + 0.5) / depth->t() - 1.0, 2.0 * d - 1.0);
    p = ndc * inverseViewProjection;
    return true;
}

DepthFrame renderWithDepth(osg::Node* scene, offscreen::RenderSettings settings)
{
    settings.readDepth = true;
    offscreen::OffscreenRenderer renderer;
    DepthFrame f;
    f.color = renderer.render(scene, settings);
    INFO(renderer.error());
    REQUIRE(f.color.valid());
    REQUIRE(renderer.depth() != nullptr);
    f.depth = new osg::Image(*renderer.depth(), osg::CopyOp::DEEP_COPY_ALL);
    f.projection = renderer.projectionMatrix();
    f.inverseViewProjection = osg::Matrixd::inverse(renderer.viewMatrix() * renderer.projectionMatrix());
    return f;
}

} // namespace test
} // namespace osgShaderFX
