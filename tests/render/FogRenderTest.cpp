/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The scene's osg::Fog in every effect (the kit's fog module, src/osgShaderFX/kit/Fog.h), as fixed function
 * applies it: a morph at weight 0 against OSG's own render of the model under the same fog (LINEAR, EXP,
 * EXP2, the fog coordinate from depth and from the geometry's FOG_COORDINATE array), and an
 * AnisotropicEffect and a GrassField against the blend the test computes per pixel from their unfogged
 * frame, the pixel's depth (read back) and the fog's formula (OpenGL 2.1, section 3.10). Both GL modes.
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

#include <osg/Fog>
#include <osg/Geode>
#include <osg/Material>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

const osg::Vec4 kFogColor(0.55f, 0.65f, 0.8f, 1.0f);

const char* modeName(GLMode mode)
{
    return mode == GLMode::Compatibility ? "compatibility" : "aliasing";
}

struct FogCase
{
    const char* name;
    osg::Fog::Mode mode;
    float start, end, density;
};

// At the scenes' distances (4 to 9 m) each leaves between a fifth and four fifths of the colour.
const FogCase kFogs[] = {{"LINEAR", osg::Fog::LINEAR, 2.5f, 10.0f, 0.0f},
                         {"EXP", osg::Fog::EXP, 0.0f, 1.0f, 0.12f},
                         {"EXP2", osg::Fog::EXP2, 0.0f, 1.0f, 0.16f}};

osg::ref_ptr<osg::Fog> makeFog(const FogCase& c)
{
    osg::ref_ptr<osg::Fog> fog = new osg::Fog;
    fog->setMode(c.mode);
    fog->setStart(c.start);
    fog->setEnd(c.end);
    fog->setDensity(c.density);
    fog->setColor(kFogColor);
    return fog;
}

// The fog factor, from the formula (not from the shader): what remains of the colour at distance d.
double fogFactor(const FogCase& c, double d)
{
    double f = 1.0;
    if (c.mode == osg::Fog::LINEAR) f = (c.end - d) / (c.end - c.start);
    if (c.mode == osg::Fog::EXP) f = std::exp(-c.density * d);
    if (c.mode == osg::Fog::EXP2) f = std::exp(-(c.density * d) * (c.density * d));
    return std::clamp(f, 0.0, 1.0);
}

osg::ref_ptr<osg::Group> under(osg::Node* child, osg::Fog* fog)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    if (fog) root->getOrCreateStateSet()->setAttributeAndModes(fog, osg::StateAttribute::ON);
    root->addChild(child);
    return root;
}

offscreen::RenderSettings view(GLMode mode, const osg::Vec3d& eye)
{
    return test::viewFrom(mode, eye, 96);
}

using Frame = test::DepthFrame;
using test::renderWithDepth;

// A lit sphere with a material, as a plain geometry or as a morph at weight 0 of a target that would move it.
osg::ref_ptr<osg::Geode> litSphere(bool morph, bool fogCoordinates)
{
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    if (fogCoordinates)
    {
        // Per-vertex fog coordinates unrelated to depth: 3 m to 9 m across the sphere.
        osg::ref_ptr<osg::FloatArray> coords = new osg::FloatArray;
        for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(sphere->getVertexArray()))
            coords->push_back(6.0f + 3.0f * p.x());
        sphere->setFogCoordArray(coords.get(), osg::Array::BIND_PER_VERTEX);
    }
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.9f, 0.5f, 0.3f, 1.0f));
    material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.4f, 0.4f, 0.4f, 1.0f));
    material->setShininess(osg::Material::FRONT_AND_BACK, 20.0f);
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
    // Aliasing mode has no gl_LightSource: the morph is given osgViewer's headlight.
    m->addLight(test::osgViewerHeadlight().get(), true);
    geode->addDrawable(m.get());
    return geode;
}

// The fogged frame against the blend of the unfogged one with the fog colour, per pixel, at the pixel's
// depth: the mean and the largest difference over the pixels drawn, /255.
struct BlendError
{
    double mean = 0.0, largest = 0.0;
    int covered = 0;
};

BlendError againstBlend(const Frame& fogged, const Frame& clear, const FogCase& c)
{
    BlendError e;
    double sum = 0.0;
    const float* depth = reinterpret_cast<const float*>(clear.depth->data());
    for (int y = 0; y < clear.color->t(); ++y)
        for (int x = 0; x < clear.color->s(); ++x)
        {
            const float d = depth[y * clear.color->s() + x];
            const float dFogged = reinterpret_cast<const float*>(fogged.depth->data())[y * clear.color->s() + x];
            if (d >= 1.0f || dFogged != d) continue; // the background, or an edge drawn otherwise
            const double f = fogFactor(c, offscreen::eyeDepth(d, clear.projection));
            const osg::Vec4 u = test::pixelAt(*clear.color, x, y), v = test::pixelAt(*fogged.color, x, y);
            for (int k = 0; k < 3; ++k)
            {
                const double expected = f * u[k] + (1.0 - f) * kFogColor[k];
                const double diff = std::fabs(double(v[k]) - expected) * 255.0;
                sum += diff;
                e.largest = std::max(e.largest, diff);
            }
            ++e.covered;
        }
    e.mean = e.covered ? sum / (3.0 * e.covered) : 255.0;
    return e;
}

} // namespace

TEST_CASE("a morph at weight 0 under each fog draws as OSG's fixed function draws the model",
          "[render][fog][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (const FogCase& c : kFogs)
        for (bool coordinates : {false, true})
        {
            if (coordinates && c.mode != osg::Fog::LINEAR) continue;
            INFO(c.name << (coordinates ? " from FOG_COORDINATE" : " from depth") << " in " << modeName(mode)
                        << " mode");
            osg::ref_ptr<osg::Fog> fog = makeFog(c);
            if (coordinates) fog->setFogCoordinateSource(osg::Fog::FOG_COORDINATE);
            const osg::Vec3d eye(3.0, -4.5, 2.0);
            // Fixed function draws in compatibility mode only: the reference for both.
            osg::ref_ptr<osg::Image> reference = test::renderOrFail(
                under(litSphere(false, coordinates).get(), fog.get()).get(), view(GLMode::Compatibility, eye));
            osg::ref_ptr<osg::Image> morphed =
                test::renderOrFail(under(litSphere(true, coordinates).get(), fog.get()).get(), view(mode, eye));
            int covered = 0;
            const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
            INFO("mean difference " << mean << "/255 over " << covered << " pixels");
            CHECK(covered > 2000);
            CHECK(mean <= 3.0);
            // Drawn by the morph's program (fixed function would match too, had it failed): at weight 1 it grows.
            osg::ref_ptr<osg::Geode> grown = litSphere(true, coordinates);
            static_cast<MorphGeometry*>(grown->getDrawable(0))->setWeight(0, 1.0f);
            int grownCovered = 0;
            test::coveredMeanDifference(*test::renderOrFail(under(grown.get(), fog.get()).get(), view(mode, eye)),
                                        *reference, grownCovered);
            CHECK(grownCovered > covered + 1000);
            // Not by chance: the fog changes the frame.
            osg::ref_ptr<osg::Image> clear = test::renderOrFail(
                under(litSphere(false, coordinates).get(), nullptr).get(), view(GLMode::Compatibility, eye));
            CHECK(test::coveredMeanDifference(*clear, *reference, covered) > 15.0);
        }
}

TEST_CASE("an AnisotropicEffect and a GrassField are fogged by the fog's formula at each pixel's depth",
          "[render][fog]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    struct Scene
    {
        const char* name;
        std::function<osg::ref_ptr<osg::Node>()> make;
        osg::Vec3d eye;
    };
    // A sphere under an effect with procedural tangents; the other models through the same fog module (GGX
    // and HAIR read the normal as well; GGX part dielectric, so its diffuse shows).
    const auto sphereUnder = [](AnisotropicEffect::Model model) {
        return [model] {
            osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
            effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
            effect->setModel(model);
            if (model == AnisotropicEffect::GGX) effect->setMetallic(0.2f);
            osg::ref_ptr<osg::Geode> geode = new osg::Geode;
            geode->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24).get());
            effect->addChild(geode.get());
            return osg::ref_ptr<osg::Node>(effect);
        };
    };
    const osg::Vec3d sphereEye(3.0, -4.5, 2.0);
    const Scene scenes[] = {{"AnisotropicEffect", sphereUnder(AnisotropicEffect::STRAND), sphereEye},
                            {"AnisotropicEffect, Model GGX", sphereUnder(AnisotropicEffect::GGX), sphereEye},
                            {"AnisotropicEffect, Model HAIR", sphereUnder(AnisotropicEffect::HAIR), sphereEye},
                            {"GrassField", [] { return osg::ref_ptr<osg::Node>(scenes::createGrassScene(800)); },
                             osg::Vec3d(0.0, -8.0, 3.0)}};
    for (const Scene& s : scenes)
        for (const FogCase& c : kFogs)
        {
            INFO(s.name << " under " << c.name << " fog in " << modeName(mode) << " mode");
            osg::ref_ptr<osg::Node> node = s.make();
            const Frame clear = renderWithDepth(under(node.get(), nullptr).get(), view(mode, s.eye));
            const Frame fogged = renderWithDepth(under(node.get(), makeFog(c).get()).get(), view(mode, s.eye));
            const BlendError e = againstBlend(fogged, clear, c);
            INFO("against the blend: mean " << e.mean << "/255, largest " << e.largest << "/255 over " << e.covered
                                            << " pixels");
            CHECK(e.covered > 1500);
            // The unfogged frame is rounded to 8 bits before the test blends it: half a step each way.
            CHECK(e.mean <= 1.0);
            CHECK(e.largest <= 2.5);
            int covered = 0;
            CHECK(test::coveredMeanDifference(*fogged.color, *clear.color, covered) > 15.0);
        }
}

TEST_CASE("an osg::Fog with GL_FOG off changes nothing in any effect", "[render][fog]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    osg::ref_ptr<osg::Fog> fog = makeFog(kFogs[0]);
    osg::ref_ptr<osg::Group> scene = new osg::Group;
    scene->addChild(litSphere(true, false).get());
    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->addChild(litSphere(false, false).get());
    scene->addChild(effect.get());
    scene->addChild(scenes::createGrassScene(300).get());
    const osg::Vec3d eye(0.0, -9.0, 3.0);
    osg::ref_ptr<osg::Image> without = test::renderOrFail(scene.get(), view(mode, eye));
    osg::ref_ptr<osg::Group> off = new osg::Group;
    off->getOrCreateStateSet()->setAttributeAndModes(fog.get(), osg::StateAttribute::OFF);
    off->addChild(scene.get());
    osg::ref_ptr<osg::Image> withFogOff = test::renderOrFail(off.get(), view(mode, eye));
    CHECK(test::compareImages(*withFogOff, *without, test::Tolerance::identical()).passed);
}
