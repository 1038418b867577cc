/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Scene state an OSG user sets above an effect, the rows of README's "Scene state above an effect" that the
 * fog, shadow, TexGen and texture-unit tests do not cover: an osg::ClipNode's plane clips every effect where
 * the test's own plane test says (world points read back from the depth buffer), osg::PolygonMode draws
 * lines from the effects' own programs (a morph's lines as OSG's fixed function draws the model's), an
 * osg::Depth's range maps every effect's depths as d' = near + (far - near) d, an osg::BlendFunc blends an
 * effect's fragments with the background as its formula says, and GL_LIGHTING off draws a morph's colours
 * unlit as fixed function does. Both GL modes.
 */
#include "DiffuseSphere.h"
#include "GrassScene.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/BlendFunc>
#include <osg/ClipNode>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/PolygonMode>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

const char* modeName(GLMode mode)
{
    return mode == GLMode::Compatibility ? "compatibility" : "aliasing";
}

// A lit sphere, as a plain geometry or as a morph at weight 0 of a target that would move it.
osg::ref_ptr<osg::Geode> litSphere(bool morph)
{
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 16, 8);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.9f, 0.5f, 0.3f, 1.0f));
    geode->getOrCreateStateSet()->setAttributeAndModes(material.get());
    if (!morph)
    {
        geode->addDrawable(sphere.get());
        return geode;
    }
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    osg::ref_ptr<osg::Vec3Array> away = new osg::Vec3Array;
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(sphere->getVertexArray()))
        away->push_back(p * 1.6f + osg::Vec3(0.4f, 0, 0));
    REQUIRE(m->addTarget(away.get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f) == 0);
    m->addLight(test::osgViewerHeadlight().get(), true); // aliasing mode has no gl_LightSource
    geode->addDrawable(m.get());
    return geode;
}

// The three effects, each as a test scene of its own, and where to look at it from.
struct EffectScene
{
    const char* name;
    std::function<osg::ref_ptr<osg::Node>()> make;
    osg::Vec3d eye;
};

const EffectScene kEffects[] = {
    {"MorphGeometry", [] { return osg::ref_ptr<osg::Node>(litSphere(true)); }, osg::Vec3d(0.5, -4.5, 1.0)},
    {"AnisotropicEffect",
     [] {
         osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
         effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
         effect->addChild(litSphere(false).get());
         return osg::ref_ptr<osg::Node>(effect);
     },
     osg::Vec3d(0.5, -4.5, 1.0)},
    {"GrassField", [] { return osg::ref_ptr<osg::Node>(scenes::createGrassScene(800)); }, osg::Vec3d(0.0, -8.0, 3.0)}};

offscreen::RenderSettings view(GLMode mode, const osg::Vec3d& eye)
{
    return test::viewFrom(mode, eye, 96);
}

using Frame = test::DepthFrame;

Frame render(osg::Node* scene, const offscreen::RenderSettings& s)
{
    return test::renderWithDepth(scene, s);
}

// The world point drawn at pixel (x, y) of `f`, which the caller knows to be drawn.
osg::Vec3d worldAt(const Frame& f, int x, int y)
{
    osg::Vec3d p;
    f.pointAt(x, y, p);
    return p;
}

osg::ref_ptr<osg::Group> above(osg::Node* child, const std::function<void(osg::StateSet&)>& set)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    set(*root->getOrCreateStateSet());
    root->addChild(child);
    return root;
}

} // namespace

TEST_CASE("an osg::ClipNode's plane clips every effect where the plane says", "[render][scenestate]")
{
    // The plane x = 0.1 keeps x <= 0.1 (OpenGL keeps a.p >= 0: (-1, 0, 0, 0.1)). Pixels whose point lies
    // well inside stay as they were; where it lies beyond, the clipped frame shows the background or a
    // point (behind) on the kept side. The effect turned by 30 degrees below the clip node: its own space
    // is not the plane's.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (const EffectScene& e : kEffects)
    {
        INFO(e.name << " in " << modeName(mode) << " mode");
        osg::ref_ptr<osg::MatrixTransform> node = new osg::MatrixTransform(
            osg::Matrix::rotate(osg::DegreesToRadians(30.0), 0, 0, 1) * osg::Matrix::translate(0.1, 0.0, 0.0));
        node->addChild(e.make().get());
        const Frame whole = render(node.get(), view(mode, e.eye));
        osg::ref_ptr<osg::ClipNode> clip = new osg::ClipNode;
        clip->addClipPlane(new osg::ClipPlane(0, osg::Plane(-1.0, 0.0, 0.0, 0.1)));
        clip->addChild(node.get());
        const Frame clipped = render(clip.get(), view(mode, e.eye));
        int kept = 0, keptChanged = 0, beyond = 0, beyondDrawn = 0;
        for (int y = 0; y < whole.color->t(); ++y)
            for (int x = 0; x < whole.color->s(); ++x)
            {
                if (clipped.drawn(x, y) && worldAt(clipped, x, y).x() > 0.1 + 0.02) ++beyondDrawn;
                if (!whole.drawn(x, y)) continue;
                const double px = worldAt(whole, x, y).x();
                if (px < 0.1 - 0.05)
                {
                    ++kept;
                    const osg::Vec4 d = test::pixelAt(*clipped.color, x, y) - test::pixelAt(*whole.color, x, y);
                    if (std::max({std::fabs(d.r()), std::fabs(d.g()), std::fabs(d.b())}) > 1.5f / 255.0f) ++keptChanged;
                }
                else if (px > 0.1 + 0.05)
                    ++beyond;
            }
        INFO(kept << " pixels on the kept side (" << keptChanged << " changed), " << beyond << " beyond the plane; "
                  << beyondDrawn << " pixels of the clipped frame drawn beyond it");
        CHECK(kept > 300);
        CHECK(beyond > 300);
        CHECK(keptChanged <= kept / 100); // grass blades standing across the plane may change a few
        CHECK(beyondDrawn == 0);
    }
}

TEST_CASE("osg::PolygonMode LINE draws each effect's lines: a morph's as fixed function draws the model's",
          "[render][scenestate]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const auto lines = [](osg::StateSet& ss) {
        ss.setAttributeAndModes(new osg::PolygonMode(osg::PolygonMode::FRONT_AND_BACK, osg::PolygonMode::LINE));
    };
    for (const EffectScene& e : kEffects)
    {
        INFO(e.name << " in " << modeName(mode) << " mode");
        osg::ref_ptr<osg::Node> node = e.make();
        const Frame filled = render(node.get(), view(mode, e.eye));
        const Frame outlined = render(above(node.get(), lines).get(), view(mode, e.eye));
        int fill = 0, line = 0, lineOutside = 0;
        for (int y = 0; y < filled.color->t(); ++y)
            for (int x = 0; x < filled.color->s(); ++x)
            {
                fill += filled.drawn(x, y);
                line += outlined.drawn(x, y);
                // A line's pixel lies where the filled shape is, give or take a pixel at its silhouette.
                if (outlined.drawn(x, y) && !filled.drawn(x, y) && !(x > 0 && filled.drawn(x - 1, y)) &&
                    !(x + 1 < filled.color->s() && filled.drawn(x + 1, y)) && !(y > 0 && filled.drawn(x, y - 1)) &&
                    !(y + 1 < filled.color->t() && filled.drawn(x, y + 1)))
                    ++lineOutside;
            }
        INFO(fill << " pixels filled, " << line << " drawn as lines (" << lineOutside << " away from the shape)");
        CHECK(fill > 500);
        CHECK(line > fill / 20);
        CHECK(line < fill * 3 / 4);
        CHECK(lineOutside == 0);
    }
    SECTION("a morph at weight 0 draws the lines OSG draws for the model")
    {
        INFO(modeName(mode) << " mode");
        const osg::Vec3d eye = kEffects[0].eye;
        const Frame reference = render(above(litSphere(false).get(), lines).get(), view(GLMode::Compatibility, eye));
        const Frame morphed = render(above(litSphere(true).get(), lines).get(), view(mode, eye));
        int covered = 0;
        const double mean = test::coveredMeanDifference(*morphed.color, *reference.color, covered);
        INFO("mean difference " << mean << "/255 over " << covered << " pixels");
        CHECK(covered > 300);
        CHECK(mean <= 3.0);
    }
}

TEST_CASE("an osg::Depth's range above maps every effect's depths", "[render][scenestate]")
{
    // glDepthRange(0.25, 0.75): a fragment at depth d lands at 0.25 + 0.5 d, whatever program drew it.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (const EffectScene& e : kEffects)
    {
        INFO(e.name << " in " << modeName(mode) << " mode");
        osg::ref_ptr<osg::Node> node = e.make();
        const Frame plain = render(node.get(), view(mode, e.eye));
        const Frame ranged = render(
            above(node.get(), [](osg::StateSet& ss) { ss.setAttribute(new osg::Depth(osg::Depth::LESS, 0.25, 0.75)); })
                .get(),
            view(mode, e.eye));
        int drawn = 0, off = 0;
        for (int y = 0; y < plain.color->t(); ++y)
            for (int x = 0; x < plain.color->s(); ++x)
            {
                if (!plain.drawn(x, y)) continue;
                ++drawn;
                if (std::fabs(ranged.depthAt(x, y) - (0.25f + 0.5f * plain.depthAt(x, y))) > 1e-5f) ++off;
            }
        INFO(off << " of " << drawn << " pixels off the mapped depth");
        CHECK(drawn > 500);
        CHECK(off == 0);
    }
}

TEST_CASE("an osg::BlendFunc above blends an effect's translucent fragments by its formula", "[render][scenestate]")
{
    // GL_BLEND with (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over a grey background: a fragment of colour C and
    // alpha a lands as a C + (1 - a) B. The unblended frame (no BlendFunc) gives C; a is what the effect
    // writes (a morph's material alpha, an AnisotropicEffect's DiffuseColor alpha times Opacity). A
    // GrassField blends by its own Transparency property and is not in this table.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const osg::Vec4 background(0.3f, 0.4f, 0.5f, 1.0f);
    struct Case
    {
        const char* name;
        std::function<osg::ref_ptr<osg::Node>()> make;
        float alpha;
    };
    const Case cases[] = {{"MorphGeometry",
                           [] {
                               osg::ref_ptr<osg::Geode> g = litSphere(true);
                               osg::ref_ptr<osg::Material> m = new osg::Material;
                               m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.9f, 0.5f, 0.3f, 0.4f));
                               g->getOrCreateStateSet()->setAttributeAndModes(m.get());
                               return osg::ref_ptr<osg::Node>(g);
                           },
                           0.4f},
                          {"AnisotropicEffect",
                           [] {
                               osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
                               effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
                               effect->setOpacity(0.6f);
                               effect->addChild(litSphere(false).get());
                               return osg::ref_ptr<osg::Node>(effect);
                           },
                           0.6f}};
    for (const Case& c : cases)
    {
        INFO(c.name << " in " << modeName(mode) << " mode");
        osg::ref_ptr<osg::Node> node = c.make();
        offscreen::RenderSettings s = view(mode, kEffects[0].eye);
        s.clearColor = background;
        // Front faces only: a closed sphere's back faces would blend under them in draw order.
        const auto front = [](osg::StateSet& ss) { ss.setMode(GL_CULL_FACE, osg::StateAttribute::ON); };
        const Frame opaque = render(above(node.get(), front).get(), s);
        const Frame blended =
            render(above(node.get(),
                         [&front](osg::StateSet& ss) {
                             front(ss);
                             ss.setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
                         })
                       .get(),
                   s);
        int drawn = 0;
        double sum = 0.0, largest = 0.0;
        for (int y = 0; y < opaque.color->t(); ++y)
            for (int x = 0; x < opaque.color->s(); ++x)
            {
                if (!opaque.drawn(x, y)) continue;
                ++drawn;
                const osg::Vec4 u = test::pixelAt(*opaque.color, x, y), v = test::pixelAt(*blended.color, x, y);
                for (int k = 0; k < 3; ++k)
                {
                    const double expected = c.alpha * u[k] + (1.0 - c.alpha) * background[k];
                    const double diff = std::fabs(double(v[k]) - expected) * 255.0;
                    sum += diff;
                    largest = std::max(largest, diff);
                }
            }
        const double mean = drawn ? sum / (3.0 * drawn) : 255.0;
        INFO("against the blend: mean " << mean << "/255, largest " << largest << "/255 over " << drawn << " pixels");
        CHECK(drawn > 500);
        CHECK(mean <= 1.0);
        CHECK(largest <= 2.0); // the opaque frame is rounded to 8 bits before the test blends it
    }
}

TEST_CASE("GL_LIGHTING off draws a morph's per-vertex colours as fixed function draws the model's",
          "[render][scenestate][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    const auto coloured = [](bool morph) {
        osg::ref_ptr<osg::Geode> g = litSphere(morph);
        osg::Geometry* geometry = g->getDrawable(0)->asGeometry();
        osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
        for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(geometry->getVertexArray()))
            colours->push_back(osg::Vec4(0.5f + 0.5f * p.x(), 0.5f + 0.5f * p.y(), 0.5f + 0.5f * p.z(), 1.0f));
        geometry->setColorArray(colours.get(), osg::Array::BIND_PER_VERTEX);
        g->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
        return g;
    };
    const osg::Vec3d eye = kEffects[0].eye;
    const Frame reference = render(coloured(false).get(), view(GLMode::Compatibility, eye));
    const Frame morphed = render(coloured(true).get(), view(mode, eye));
    int covered = 0;
    const double mean = test::coveredMeanDifference(*morphed.color, *reference.color, covered);
    INFO("mean difference " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 2000);
    CHECK(mean <= 3.0);
    // Drawn by the morph's program (fixed function would match too, had it failed): at weight 1 it grows.
    osg::ref_ptr<osg::Geode> grown = coloured(true);
    static_cast<MorphGeometry*>(grown->getDrawable(0))->setWeight(0, 1.0f);
    int grownCovered = 0;
    test::coveredMeanDifference(*render(grown.get(), view(mode, eye)).color, *reference.color, grownCovered);
    CHECK(grownCovered > covered + 1000);
    // Unlit: the lit sphere differs.
    CHECK(test::coveredMeanDifference(*render(litSphere(false).get(), view(GLMode::Compatibility, eye)).color,
                                      *reference.color, covered) > 10.0);
}
