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

#include <osg/Texture>

#include <catch2/catch.hpp>

#include <algorithm>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::Threading;

namespace {

// The textures each effect made itself, in the StateSets it pushes (reached only through the effect, so
// released and resized only when the effect forwards OSG's calls to them).
class EffectTextures : public osg::NodeVisitor
{
public:
    EffectTextures() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Group& group) override
    {
        if (AnisotropicEffect* effect = dynamic_cast<AnisotropicEffect*>(&group))
        {
            effects.push_back(effect);
            add(effect->getEffectStateSet());
        }
        traverse(group);
    }
    void apply(osg::Node& node) override
    {
        if (GrassField* field = dynamic_cast<GrassField*>(&node))
            if (field->getNumTiles() > 0)
            {
                add(field->getTileGeometry(0)->getParent(0)->getStateSet());
                textures.push_back(dynamic_cast<const osg::Texture*>(field->getObjectBuffer()));
            }
        traverse(node);
    }
    void apply(osg::Drawable& drawable) override
    {
        if (MorphGeometry* morph = dynamic_cast<MorphGeometry*>(&drawable)) add(morph->getMorphStateSet());
    }
    void add(const osg::StateSet* ss)
    {
        if (!ss) return;
        for (unsigned int unit = 0; unit < ss->getTextureAttributeList().size(); ++unit)
            if (const osg::Texture* t =
                    dynamic_cast<const osg::Texture*>(ss->getTextureAttribute(unit, osg::StateAttribute::TEXTURE)))
                textures.push_back(t);
    }
    std::vector<AnisotropicEffect*> effects;
    std::vector<osg::ref_ptr<const osg::Texture>> textures;
};

// The three effects side by side; everything in it changes from frame to frame. The ornament has a
// diffuse map, a texture of the effect's own.
osg::ref_ptr<osg::Group> animatedScene()
{
    osg::ref_ptr<osg::Group> scene = scenes::createAllEffectsScene(1500);
    EffectTextures found;
    scene->accept(found);
    osg::ref_ptr<osg::Image> map = new osg::Image;
    map->allocateImage(2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    // One colour: the frames stay bit-identical whichever context filters it.
    for (unsigned int i = 0; i < 16; i += 4)
        map->data()[i] = 220, map->data()[i + 1] = 235, map->data()[i + 2] = 255, map->data()[i + 3] = 255;
    for (AnisotropicEffect* effect : found.effects) effect->setDiffuseMap(map.get());
    return scene;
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
                const unsigned int first = states[0]->getContextID(), second = states[1]->getContextID();
                CHECK(first != second);
                if (frame == 0) scene->resizeGLObjectBuffers(8); // room for more contexts, kept working
                if (frame == 1)
                {
                    // The effects' own textures (a table or map, the morph's buffers, the field's objects
                    // and blades): made in both contexts, released in the second only.
                    EffectTextures made;
                    scene->accept(made);
                    CHECK(made.textures.size() >= 5);
                    for (const osg::Texture* t : made.textures)
                        CHECK((t->getTextureObject(first) && t->getTextureObject(second)));
                    scene->releaseGLObjects(states[1]); // context 1 builds everything again
                    for (const osg::Texture* t : made.textures)
                    {
                        INFO(t->className() << " '" << t->getName() << "'");
                        CHECK(t->getTextureObject(first) != nullptr);
                        CHECK(t->getTextureObject(second) == nullptr);
                    }
                }
                if (frame == 2) scene->releaseGLObjects(nullptr); // both do
            };
            osg::ref_ptr<osg::Image> image = test::renderOrFail(scene.get(), s);
            CHECK(calls == 4);
            const test::Comparison c = test::compareImages(*image, *reference, test::Tolerance::identical());
            INFO(c.summary());
            CHECK(c.passed);
        }
    }
}
