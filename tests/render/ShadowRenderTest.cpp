/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Shadows received from an osgShadow::ShadowedScene in every effect (the kit's shadow module,
 * src/osgShaderFX/kit/Shadow.h): under a ViewDependentShadowMap without shaders (its default: fixed
 * function modulates by the depth comparison), one with its fragment shader, and a ShadowMap. A plate
 * that only casts (it is not in the receiving mask, so it is never drawn in the frame) hangs between a
 * directional light the test places and a ground; the test casts the ray from each pixel's point (read
 * back from the depth buffer) towards the light and asks whether it meets the plate. A morph at weight 0
 * draws as OSG draws the same ground under each technique; an AnisotropicEffect's and a GrassField's
 * pixels whose ray is blocked are what the technique's formula makes of their lit colour, and those
 * whose ray is free are the frame without the plate. Both GL modes.
 */
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/TexEnv>
#include <osg/Texture2D>
#include <osgShadow/ShadowMap>
#include <osgShadow/ShadowedScene>
#include <osgShadow/ViewDependentShadowMap>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

const unsigned int kReceives = 0x1, kCasts = 0x2;
// Towards the light (world space, directional): the plate's shadow falls 0.75 m towards -x of it.
const osg::Vec3d kTowardsLight = osg::Vec3d(1.0, 0.0, 2.0) / std::sqrt(5.0);
const double kPlateHeight = 1.5;
const double kPlateMin[2] = {0.45, -0.45}, kPlateMax[2] = {1.25, 0.5};
const int kSize = 128;

enum class Technique
{
    VdsmFixedFunction,
    VdsmTwoMaps, ///< fixed function, two maps per light (ShadowSettings::setNumShadowMapsPerLight)
    VdsmShader,
    ShadowMap
};

const char* techniqueName(Technique t)
{
    if (t == Technique::VdsmFixedFunction) return "ViewDependentShadowMap without shaders";
    if (t == Technique::VdsmTwoMaps) return "ViewDependentShadowMap without shaders, two maps";
    if (t == Technique::VdsmShader) return "ViewDependentShadowMap with its shader";
    return "ShadowMap";
}

const char* modeName(GLMode mode)
{
    return mode == GLMode::Compatibility ? "compatibility" : "aliasing";
}

osg::ref_ptr<osg::Light> sunLight()
{
    osg::ref_ptr<osg::Light> light = new osg::Light(0);
    light->setPosition(osg::Vec4(kTowardsLight, 0.0));
    light->setAmbient(osg::Vec4(0, 0, 0, 1));
    light->setDiffuse(osg::Vec4(0.9f, 0.9f, 0.9f, 1));
    light->setSpecular(osg::Vec4(0.8f, 0.8f, 0.8f, 1));
    return light;
}

osg::ref_ptr<osg::Geometry> quad(double z, const double* min, const double* max)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    v->push_back(osg::Vec3(min[0], min[1], z));
    v->push_back(osg::Vec3(max[0], min[1], z));
    v->push_back(osg::Vec3(max[0], max[1], z));
    v->push_back(osg::Vec3(min[0], max[1], z));
    g->setVertexArray(v.get());
    osg::ref_ptr<osg::Vec3Array> n = new osg::Vec3Array(1);
    (*n)[0].set(0, 0, 1);
    g->setNormalArray(n.get(), osg::Array::BIND_OVERALL);
    osg::ref_ptr<osg::Vec2Array> t = new osg::Vec2Array;
    for (const osg::Vec3& p : *v) t->push_back(osg::Vec2(p.x(), p.y()));
    g->setTexCoordArray(0, t.get());
    g->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
    return g;
}

// The ground, 4 m square at z = 0, finely divided (per-vertex lighting of one quad would differ from
// nothing here, but the effects' tangents and the morph's targets want vertices).
osg::ref_ptr<osg::Geometry> ground()
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> n = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> t = new osg::Vec2Array;
    const int cells = 16;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i)
        {
            v->push_back(osg::Vec3(-2.0f + 4.0f * i / cells, -2.0f + 4.0f * j / cells, 0.0f));
            n->push_back(osg::Vec3(0, 0, 1));
            t->push_back(osg::Vec2(float(i) / cells, float(j) / cells));
        }
    g->setVertexArray(v.get());
    g->setNormalArray(n.get(), osg::Array::BIND_PER_VERTEX);
    g->setTexCoordArray(0, t.get());
    osg::ref_ptr<osg::DrawElementsUShort> quads = new osg::DrawElementsUShort(GL_QUADS);
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i)
        {
            const int k = j * (cells + 1) + i;
            quads->push_back(k);
            quads->push_back(k + 1);
            quads->push_back(k + cells + 2);
            quads->push_back(k + cells + 1);
        }
    g->addPrimitiveSet(quads.get());
    return g;
}

osg::ref_ptr<osg::Material> groundMaterial()
{
    osg::ref_ptr<osg::Material> m = new osg::Material;
    m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.6f, 0.6f, 0.6f, 1));
    m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.7f, 0.6f, 0.4f, 1));
    m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.3f, 0.3f, 0.3f, 1));
    m->setShininess(osg::Material::FRONT_AND_BACK, 16.0f);
    m->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(0.1f, 0.05f, 0.0f, 1));
    return m;
}

// `receiver` (given the receiving mask) under a ShadowedScene with the technique, the light and, when
// `plate`, the plate that only casts.
osg::ref_ptr<osg::Node> shadowed(Technique t, osg::Node* receiver, bool plate, osg::Light* light)
{
    osg::ref_ptr<osgShadow::ShadowedScene> scene = new osgShadow::ShadowedScene;
    scene->setReceivesShadowTraversalMask(kReceives);
    scene->setCastsShadowTraversalMask(kCasts);
    if (t == Technique::ShadowMap)
    {
        osg::ref_ptr<osgShadow::ShadowMap> map = new osgShadow::ShadowMap;
        map->setTextureSize(osg::Vec2s(2048, 2048));
        map->setAmbientBias(osg::Vec2(0.3f, 0.7f)); // 0.3 of the colour in shadow
        scene->setShadowTechnique(map.get());
    }
    else
    {
        scene->getShadowSettings()->setShaderHint(t == Technique::VdsmShader
                                                      ? osgShadow::ShadowSettings::PROVIDE_FRAGMENT_SHADER
                                                      : osgShadow::ShadowSettings::NO_SHADERS);
        if (t == Technique::VdsmTwoMaps) scene->getShadowSettings()->setNumShadowMapsPerLight(2);
        scene->setShadowTechnique(new osgShadow::ViewDependentShadowMap);
    }
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setLight(light);
    source->setStateSetModes(*scene->getOrCreateStateSet(), osg::StateAttribute::ON);
    scene->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    scene->addChild(source.get());
    receiver->setNodeMask(kReceives);
    scene->addChild(receiver);
    // ShadowMap fits its light's frustum to what casts: a ground-sized quad that casts nothing (it faces the
    // light, whose front faces the techniques cull when casting) and is never drawn makes it cover the ground.
    osg::ref_ptr<osg::Geode> extent = new osg::Geode;
    const double groundMin[2] = {-2.0, -2.0}, groundMax[2] = {2.0, 2.0};
    extent->addDrawable(quad(-0.05, groundMin, groundMax).get());
    extent->setNodeMask(kCasts);
    scene->addChild(extent.get());
    if (plate)
    {
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        // Both faces: ShadowMap casts back faces only, ViewDependentShadowMap both.
        geode->addDrawable(quad(kPlateHeight, kPlateMin, kPlateMax).get());
        osg::ref_ptr<osg::Geometry> below = quad(kPlateHeight, kPlateMin, kPlateMax);
        static_cast<osg::DrawArrays*>(below->getPrimitiveSet(0))->setMode(GL_POLYGON);
        osg::Vec3Array& v = *static_cast<osg::Vec3Array*>(below->getVertexArray());
        std::swap(v[1], v[3]);
        geode->addDrawable(below.get());
        geode->setNodeMask(kCasts);
        scene->addChild(geode.get());
    }
    return scene;
}

const osg::Vec3d kEye(0.0, -2.6, 3.4);

offscreen::RenderSettings view(GLMode mode)
{
    offscreen::RenderSettings s;
    s.width = s.height = kSize;
    s.glMode = mode;
    s.frameFromBound = false;
    s.view = {kEye, osg::Vec3d(0.1, 0.0, 0.0), osg::Vec3d(0, 0, 1)};
    s.headlight = false;
    s.readDepth = true;
    return s;
}

using Frame = test::DepthFrame;

// After one frame, or (`firstFrame`) the first frame drawn.
Frame render(osg::Node* scene, GLMode mode, bool firstFrame = false)
{
    offscreen::RenderSettings s = view(mode);
    if (firstFrame) s.warmupFrames = 0;
    return test::renderWithDepth(scene, s);
}

enum class Ray
{
    Background,
    Unsure,
    Free,
    Blocked
};

// The test's own ray cast: from the world point drawn at pixel (x, y) towards the light, does it meet the
// plate? Within `margin` of the plate's edge (the shadow map's texels, the pixel's footprint) unsure.
// The world point drawn at pixel (x, y), from the depth read back; false for the background.
bool pointAt(const Frame& f, int x, int y, osg::Vec3d& p)
{
    return f.pointAt(x, y, p);
}

Ray rayAt(const Frame& f, int x, int y, double margin = 0.07)
{
    osg::Vec3d p;
    if (!pointAt(f, x, y, p)) return Ray::Background;
    if (p.z() >= kPlateHeight) return Ray::Free;
    const osg::Vec3d q = p + kTowardsLight * ((kPlateHeight - p.z()) / kTowardsLight.z());
    const double inside =
        std::min({q.x() - kPlateMin[0], kPlateMax[0] - q.x(), q.y() - kPlateMin[1], kPlateMax[1] - q.y()});
    if (inside > margin) return Ray::Blocked;
    if (inside < -margin) return Ray::Free;
    return Ray::Unsure;
}

// The mean difference /255 over the pixels where both frames draw the ground (not the plate ShadowMap
// draws, by its own program in compatibility mode and fixed function in aliasing mode, where OSG's
// program does not compile).
double groundMeanDifference(const Frame& a, const Frame& b, int& covered)
{
    double sum = 0.0;
    covered = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
        {
            osg::Vec3d p, q;
            if (!pointAt(a, x, y, p) || !pointAt(b, x, y, q) || std::fabs(p.z()) > 1e-3 || std::fabs(q.z()) > 1e-3)
                continue;
            const osg::Vec4 u = test::pixelAt(*a.color, x, y), v = test::pixelAt(*b.color, x, y);
            for (int k = 0; k < 3; ++k) sum += std::fabs(double(u[k]) - v[k]) * 255.0;
            ++covered;
        }
    return covered ? sum / (3.0 * covered) : 255.0;
}

struct ShadowCheck
{
    int blocked = 0, free = 0;
    double blockedError = 0.0, freeError = 0.0; ///< the largest difference /255 in each region
    double blockedMean = 0.0;                   ///< the mean difference /255 over blocked pixels
};

// Blocked pixels of `shadowed` against `expected(pixel without the plate, pixel of the unlit frame)`,
// free ones against the frame without the plate.
ShadowCheck check(const Frame& withPlate, const Frame& without, const osg::Image* unlit,
                  const std::function<osg::Vec3(const osg::Vec4& lit, const osg::Vec4& unlit)>& expected)
{
    ShadowCheck c;
    double sum = 0.0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
        {
            const Ray r = rayAt(without, x, y);
            // Where the plate is drawn (ShadowMap draws what casts, whatever the receiving mask), skipped.
            osg::Vec3d p, q;
            if (r == Ray::Background || r == Ray::Unsure || !pointAt(withPlate, x, y, p) ||
                !pointAt(without, x, y, q) || (p - q).length() > 1e-3)
                continue;
            const osg::Vec4 u = test::pixelAt(*without.color, x, y), v = test::pixelAt(*withPlate.color, x, y);
            const osg::Vec4 n = unlit ? test::pixelAt(*unlit, x, y) : osg::Vec4();
            const osg::Vec3 e = r == Ray::Blocked ? expected(u, n) : osg::Vec3(u.x(), u.y(), u.z());
            double largest = 0.0;
            for (int k = 0; k < 3; ++k) largest = std::max(largest, std::fabs(double(v[k]) - e[k]) * 255.0);
            if (r == Ray::Blocked)
            {
                ++c.blocked;
                sum += largest;
                c.blockedError = std::max(c.blockedError, largest);
            }
            else
            {
                ++c.free;
                c.freeError = std::max(c.freeError, largest);
            }
        }
    c.blockedMean = c.blocked ? sum / c.blocked : 255.0;
    return c;
}

// What the technique's receiving state makes of a lit colour in shadow, from OSG's own shaders and fixed
// function: MODULATE by a depth texture (luminance 0), mix(scene colour, lit, 0), lit (0.3 + 0 * 0.7).
osg::Vec3 inShadow(Technique t, const osg::Vec4& lit, const osg::Vec4& unlit)
{
    if (t == Technique::VdsmFixedFunction || t == Technique::VdsmTwoMaps) return osg::Vec3();
    if (t == Technique::VdsmShader) return osg::Vec3(unlit.x(), unlit.y(), unlit.z());
    return osg::Vec3(lit.x(), lit.y(), lit.z()) * 0.3f;
}

const Technique kTechniques[] = {Technique::VdsmFixedFunction, Technique::VdsmTwoMaps, Technique::VdsmShader,
                                 Technique::ShadowMap};

} // namespace

TEST_CASE("a morph at weight 0 receives shadows as OSG's own ground does under each technique",
          "[render][shadow][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (Technique t : kTechniques)
    {
        INFO(techniqueName(t) << " in " << modeName(mode) << " mode");
        auto makeGround = [](bool morph) {
            osg::ref_ptr<osg::Geode> geode = new osg::Geode;
            geode->getOrCreateStateSet()->setAttributeAndModes(groundMaterial().get());
            osg::ref_ptr<osg::Geometry> plain = ground();
            if (!morph)
            {
                geode->addDrawable(plain.get());
                return geode;
            }
            osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*plain, osg::CopyOp::DEEP_COPY_ARRAYS);
            osg::ref_ptr<osg::Vec3Array> raised = new osg::Vec3Array;
            for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(plain->getVertexArray()))
                raised->push_back(p + osg::Vec3(0, 0, 0.8f));
            REQUIRE(m->addTarget(raised.get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f) == 0);
            m->addLight(sunLight().get(), false);
            geode->addDrawable(m.get());
            return geode;
        };
        osg::ref_ptr<osg::Light> light = sunLight();
        const Frame morphed = render(shadowed(t, makeGround(true).get(), true, light.get()).get(), mode);
        // Fixed function and OSG's shaders draw in compatibility mode only: the reference for both. OSG's
        // ViewDependentShadowMap shader does not compile on Mesa (it indexes gl_TexCoord with a uniform),
        // and OSG then draws the ground by fixed function: that technique is checked by its formula only.
        if (t != Technique::VdsmShader)
        {
            const Frame reference =
                render(shadowed(t, makeGround(false).get(), true, light.get()).get(), GLMode::Compatibility);
            int covered = 0;
            const double mean = groundMeanDifference(morphed, reference, covered);
            INFO("mean difference from OSG's render " << mean << "/255 over " << covered << " pixels");
            CHECK(covered > 8000);
            CHECK(mean <= 3.0);
        }
        // The shadow is there, where the ray cast says: OSG's ground without the plate against the morph.
        const Frame clear =
            render(shadowed(t, makeGround(false).get(), false, light.get()).get(), GLMode::Compatibility);
        const ShadowCheck c = check(morphed, clear, nullptr, [&](const osg::Vec4& lit, const osg::Vec4&) {
            // The ground's scene colour, e_cm + a_cm a_cs: osgViewer's light model ambient is 0.1.
            return inShadow(t, lit, osg::Vec4(0.1f + 0.06f, 0.05f + 0.06f, 0.06f, 1));
        });
        INFO("blocked " << c.blocked << " pixels, mean " << c.blockedMean << "/255, largest " << c.blockedError
                        << "/255; free " << c.free << ", largest " << c.freeError << "/255");
        CHECK(c.blocked > 400);
        CHECK(c.free > 4000);
        CHECK(c.blockedMean <= 2.0);
        CHECK(c.freeError <= 2.5);
    }
}

TEST_CASE("an AnisotropicEffect and a GrassField are shadowed where the test's ray to the light is blocked",
          "[render][shadow]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    struct Receiver
    {
        const char* name;
        std::function<osg::ref_ptr<osg::Node>(osg::Light*)> make;
        bool lit; ///< whether the light's share is what shadow removes (else the colour times the scene colour)
        float intensity = 1.0f; ///< the light's diffuse scaled: above 1 the lit colour passes 1 (clamped first)
    };
    const auto anisotropicGround = [](osg::Light* light) {
        osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
        effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
        effect->addLight(light, false);
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(ground().get());
        effect->addChild(geode.get());
        return osg::ref_ptr<osg::Node>(effect);
    };
    // Its child's texture by REPLACE (one texel): lit and in shadow alike the texel, as the frame with a dark
    // light shows, then the technique's formula (the highlight added after).
    const auto replacedGround = [anisotropicGround](osg::Light* light) {
        osg::ref_ptr<osg::Node> effect = anisotropicGround(light);
        osg::ref_ptr<osg::Image> texel = new osg::Image;
        texel->allocateImage(1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE);
        texel->data()[0] = 60, texel->data()[1] = 170, texel->data()[2] = 220, texel->data()[3] = 255;
        osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(texel.get());
        texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
        osg::StateSet* ss = static_cast<osg::Group&>(*effect).getChild(0)->getOrCreateStateSet();
        ss->setTextureAttributeAndModes(0, texture.get());
        ss->setTextureAttribute(0, new osg::TexEnv(osg::TexEnv::REPLACE));
        return effect;
    };
    // The models through the same shadow module: WARD's light share is what shadow removes, as the strands'.
    const auto wardGround = [anisotropicGround](osg::Light* light) {
        osg::ref_ptr<osg::Node> effect = anisotropicGround(light);
        static_cast<AnisotropicEffect&>(*effect).setModel(AnisotropicEffect::WARD);
        return effect;
    };
    const Receiver receivers[] = {{"AnisotropicEffect", anisotropicGround, true},
                                  {"AnisotropicEffect, Model WARD", wardGround, true},
                                  {"AnisotropicEffect, its child's texture by REPLACE", replacedGround, true},
                                  {"AnisotropicEffect, lit past 1", anisotropicGround, true, 4.0f},
                                  {"GrassField",
                                   [](osg::Light*) {
                                       osg::ref_ptr<GrassField> field = new GrassField;
                                       field->setAreaMin(osg::Vec2(-2.0f, -2.0f));
                                       field->setAreaMax(osg::Vec2(2.0f, 2.0f));
                                       field->setCount(900);
                                       field->setHeightRange(osg::Vec2(0.15f, 0.3f));
                                       field->setWidthRange(osg::Vec2(0.1f, 0.2f));
                                       field->setWindStrength(0.0f);
                                       field->setGroundMode(GrassField::GROUND_ON);
                                       return osg::ref_ptr<osg::Node>(field);
                                   },
                                   false}};
    for (const Receiver& r : receivers)
        for (Technique t : kTechniques)
        {
            INFO(r.name << " under " << techniqueName(t) << " in " << modeName(mode) << " mode");
            osg::ref_ptr<osg::Light> light = sunLight();
            const osg::Vec4 d = light->getDiffuse();
            light->setDiffuse(osg::Vec4(d.r() * r.intensity, d.g() * r.intensity, d.b() * r.intensity, 1.0f));
            osg::ref_ptr<osg::Node> node = r.make(light.get());
            const Frame without = render(shadowed(t, node.get(), false, light.get()).get(), mode);
            const Frame withPlate = render(shadowed(t, node.get(), true, light.get()).get(), mode);
            // What the effect draws with no light's share: the same light, dark.
            osg::ref_ptr<osg::Image> unlit;
            if (r.lit)
            {
                osg::ref_ptr<osg::Light> dark = sunLight();
                dark->setDiffuse(osg::Vec4(0, 0, 0, 1));
                dark->setSpecular(osg::Vec4(0, 0, 0, 1));
                osg::ref_ptr<osg::Node> darkNode = r.make(dark.get());
                unlit = render(shadowed(t, darkNode.get(), false, dark.get()).get(), mode).color;
            }
            const ShadowCheck c = check(withPlate, without, unlit.get(), [&](const osg::Vec4& lit, const osg::Vec4& n) {
                // A field has no light's share: in shadow under VDSM's shader, its colour times the scene
                // colour of OpenGL's default material under osgViewer's light model (0.2 * 0.1).
                return inShadow(t, lit, r.lit ? n : lit * 0.02f);
            });
            INFO("blocked " << c.blocked << " pixels, mean " << c.blockedMean << "/255, largest " << c.blockedError
                            << "/255; free " << c.free << ", largest " << c.freeError << "/255");
            CHECK(c.blocked > 400);
            CHECK(c.free > 4000);
            // Each frame is rounded to 8 bits before the test applies the formula to it: a step each way.
            CHECK(c.blockedMean <= 1.5);
            CHECK(c.freeError <= 2.5);
            // Not by chance: the plate changes the frame, which shows the receiver whole (a field's blades
            // stand above its ground), from the first frame on (the technique's StateSet is filled in only
            // after the first cull).
            int covered = 0;
            CHECK(test::coveredMeanDifference(*withPlate.color, *without.color, covered) > 1.0);
            int raised = 0;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x)
                {
                    osg::Vec3d p;
                    if (pointAt(without, x, y, p) && p.z() > 0.02) ++raised;
                }
            INFO(raised << " pixels above the ground");
            CHECK((r.lit ? raised == 0 : raised > 2000));
            const Frame first = render(shadowed(t, node.get(), true, light.get()).get(), mode, true);
            CHECK(test::compareImages(*first.color, *withPlate.color, test::Tolerance::identical()).passed);
        }
}

TEST_CASE("a morph casts the shadow of its current shape and a field of its blades as alpha-tested", "[render][shadow]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (Technique t : {Technique::VdsmFixedFunction, Technique::ShadowMap})
    {
        INFO(techniqueName(t) << " in " << modeName(mode) << " mode");
        osg::ref_ptr<osg::Light> light = sunLight();
        auto groundOnly = [] {
            osg::ref_ptr<osg::Geode> geode = new osg::Geode;
            geode->getOrCreateStateSet()->setAttributeAndModes(groundMaterial().get());
            geode->addDrawable(ground().get());
            return geode;
        };
        auto withCaster = [&](osg::Node* caster) {
            osg::ref_ptr<osg::Node> scene = shadowed(t, groundOnly().get(), false, light.get());
            caster->setNodeMask(kCasts);
            scene->asGroup()->addChild(caster);
            return render(scene.get(), mode);
        };
        // The plate (both faces) as the static caster, and as a morph of a small square far from it.
        auto plate = [&](bool morph, float weight) {
            osg::ref_ptr<osg::Geode> geode = new osg::Geode;
            for (bool up : {true, false})
            {
                osg::ref_ptr<osg::Geometry> face = quad(kPlateHeight, kPlateMin, kPlateMax);
                osg::Vec3Array& v = *static_cast<osg::Vec3Array*>(face->getVertexArray());
                if (!up) std::swap(v[1], v[3]);
                if (!morph)
                {
                    geode->addDrawable(face.get());
                    continue;
                }
                const double smallMin[2] = {-1.8, -1.8}, smallMax[2] = {-1.6, -1.6};
                osg::ref_ptr<osg::Geometry> small = quad(0.3, smallMin, smallMax);
                osg::Vec3Array& s = *static_cast<osg::Vec3Array*>(small->getVertexArray());
                if (!up) std::swap(s[1], s[3]);
                osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*small, osg::CopyOp::DEEP_COPY_ARRAYS);
                REQUIRE(m->addTarget(new osg::Vec3Array(v.begin(), v.end()), nullptr, MorphGeometry::ABSOLUTE,
                                     weight) == 0);
                geode->addDrawable(m.get());
            }
            return geode;
        };
        const Frame byPlate = withCaster(plate(false, 0.0f).get());
        const Frame byMorph = withCaster(plate(true, 1.0f).get());
        const Frame bySmall = withCaster(plate(true, 0.0f).get());
        // The ground is OSG's own, drawn alike in all three: only the shadow on it differs.
        int covered = 0;
        const double same = groundMeanDifference(byMorph, byPlate, covered);
        INFO("the morph at weight 1 against the plate: mean " << same << "/255 over " << covered << " pixels");
        CHECK(covered > 8000);
        // ViewDependentShadowMap fits its map to the casters' bounds, and a morph's covers every shape it
        // reaches: the map's texels fall elsewhere, a few edge pixels differ.
        CHECK(same <= 0.5);
        CHECK(groundMeanDifference(bySmall, byPlate, covered) > 3.0);

        // A field that only casts: its alpha-tested blades shade less ground than their whole cards would.
        auto field = [](float cutoff) {
            osg::ref_ptr<GrassField> f = new GrassField;
            f->setAreaMin(osg::Vec2(-0.6f, -0.6f));
            f->setAreaMax(osg::Vec2(0.6f, 0.6f));
            f->setGroundHeight(1.0f);
            f->setCount(60);
            f->setHeightRange(osg::Vec2(0.3f, 0.4f));
            f->setWidthRange(osg::Vec2(0.2f, 0.3f));
            f->setWindStrength(0.0f);
            f->setGroundMode(GrassField::GROUND_OFF);
            f->setAlphaCutoff(cutoff);
            return f;
        };
        const Frame bare = render(shadowed(t, groundOnly().get(), false, light.get()).get(), mode);
        auto shaded = [&](const Frame& f) {
            int n = 0;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x)
                    if (test::pixelAt(*f.color, x, y).x() < test::pixelAt(*bare.color, x, y).x() - 0.1f) ++n;
            return n;
        };
        const int blades = shaded(withCaster(field(0.5f).get())), cards = shaded(withCaster(field(0.0f).get()));
        INFO("pixels shaded by the blades " << blades << ", by their whole cards " << cards);
        CHECK(blades > 100);
        CHECK(blades < 0.8 * cards);
    }
}
