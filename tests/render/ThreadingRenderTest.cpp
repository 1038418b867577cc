/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The three effects under every osgViewer threading model, as a Viewer and as a CompositeViewer of two
 * views, over animated frames (a time-driven morph, a windy field, a lit ornament): the pixels must be
 * SingleThreaded's, bit for bit. The OSMesa context is made current in whichever thread OSG draws in
 * (offscreen::Threading). And one scene drawn by two OSMesa contexts at once, with its GL objects
 * released and resized between frames: each context's image is the one-context render's.
 */
#include "AllEffectsScene.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::Threading;

namespace {

// The three effects side by side; everything in it changes from frame to frame.
osg::ref_ptr<osg::Group> animatedScene()
{
    return scenes::createAllEffectsScene(1500);
}

offscreen::RenderSettings settings(GLMode mode)
{
    offscreen::RenderSettings s;
    s.width = 96;
    s.height = 72;
    s.glMode = mode;
    s.time = 1.3;       // the morph halfway, the wind blowing
    s.warmupFrames = 4; // five frames, each at its own time
    s.frameInterval = 0.1;
    s.extraViews.push_back({osg::Vec3d(2.0, -6.0, 3.0), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)});
    return s;
}

int litPixels(const osg::Image& image)
{
    int lit = 0;
    for (int y = 0; y < image.t(); ++y)
        for (int x = 0; x < image.s(); ++x)
        {
            const osg::Vec4 p = test::pixelAt(image, x, y);
            if (p.r() + p.g() + p.b() > 0.05f) ++lit;
        }
    return lit;
}

const char* name(Threading t)
{
    switch (t)
    {
    case Threading::CullDrawThreadPerContext:
        return "CullDrawThreadPerContext";
    case Threading::DrawThreadPerContext:
        return "DrawThreadPerContext";
    case Threading::CullThreadPerCameraDrawThreadPerContext:
        return "CullThreadPerCameraDrawThreadPerContext";
    default:
        return "SingleThreaded";
    }
}

} // namespace

TEST_CASE("every threading model, as Viewer and CompositeViewer, draws SingleThreaded's pixels", "[render][threading]")
{
    for (GLMode mode : {GLMode::Compatibility, GLMode::Aliasing})
    {
        INFO((mode == GLMode::Compatibility ? "compatibility" : "aliasing"));
        // The reference: one Viewer, a slave camera for the second view, the context current throughout.
        osg::ref_ptr<osg::Image> reference = test::renderOrFail(animatedScene().get(), settings(mode));
        REQUIRE(litPixels(*reference) > 1000);
        for (bool composite : {false, true})
            for (Threading t : {Threading::SingleThreaded, Threading::CullDrawThreadPerContext,
                                Threading::DrawThreadPerContext, Threading::CullThreadPerCameraDrawThreadPerContext})
            {
                INFO((composite ? "CompositeViewer, " : "Viewer, ") << name(t));
                offscreen::RenderSettings s = settings(mode);
                s.threading = t;
                s.compositeViewer = composite;
                osg::ref_ptr<osg::Image> image = test::renderOrFail(animatedScene().get(), s);
                const test::Comparison c = test::compareImages(*image, *reference, test::Tolerance::identical());
                INFO(c.summary());
                CHECK(c.passed);
            }
    }
}

TEST_CASE("two OSMesa contexts draw one scene, its GL objects released and resized between frames",
          "[render][threading]")
{
    for (GLMode mode : {GLMode::Compatibility, GLMode::Aliasing})
    {
        INFO((mode == GLMode::Compatibility ? "compatibility" : "aliasing"));
        osg::ref_ptr<osg::Image> reference = test::renderOrFail(animatedScene().get(), settings(mode));
        for (bool composite : {false, true})
        {
            INFO((composite ? "CompositeViewer" : "Viewer"));
            // One scene object for both contexts and every frame.
            osg::ref_ptr<osg::Group> scene = animatedScene();
            offscreen::RenderSettings s = settings(mode);
            s.contexts = 2;
            s.compositeViewer = composite;
            unsigned int calls = 0;
            s.betweenFrames = [&](unsigned int frame, const std::vector<osg::State*>& states) {
                ++calls;
                REQUIRE(states.size() == 2);
                CHECK(states[0]->getContextID() != states[1]->getContextID());
                if (frame == 0) scene->resizeGLObjectBuffers(8);    // room for more contexts, kept working
                if (frame == 1) scene->releaseGLObjects(states[1]); // context 1 builds everything again
                if (frame == 2) scene->releaseGLObjects(nullptr);   // both do
            };
            osg::ref_ptr<osg::Image> image = test::renderOrFail(scene.get(), s);
            CHECK(calls == 4);
            const test::Comparison c = test::compareImages(*image, *reference, test::Tolerance::identical());
            INFO(c.summary());
            CHECK(c.passed);
        }
    }
}
