/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * AnisotropicEffect's HAIR, GGX and WARD models under OSMesa, probed against the double references written
 * from the papers (tests/support/AnisotropicModelsReference.h) in both GL modes, with their maps; and the
 * models' stiff cases (roughness 1e-4, strength +-1, grazing, degenerate tangents) in RGBA32F with no
 * non-finite texel.
 */
#include "AnisotropicModelsReference.h"
#include "AnisotropicReference.h"
#include "AnisotropicScene.h"
#include "AnisotropicTestScene.h"
#include "DiffuseSphere.h"
#include "EveryProperty.h"
#include "ImageCompare.h"
#include "NotifyCapture.h"
#include "RenderHelpers.h"
#include "ReportTable.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>

#include <catch2/catch.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <osg/Geode>
#include <osg/Geometry>
#include <osgDB/ReadFile>

#include <algorithm>
#include <cstdlib>
#include <functional>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::PixelFormat;
using Effect = AnisotropicEffect;

namespace {

const int kSize = 160;
const double kFovy = 30.0;
const glm::dvec3 kEye(3.2, -4.4, 1.8);
const glm::dvec3 kLightDirection = glm::normalize(glm::dvec3(-0.5, -0.7, 0.5));
const test::DirectionalLight kLight = test::referenceLight(kLightDirection);
const test::PinholeView kView{kEye, glm::dvec3(0.0), glm::dvec3(0, 0, 1), kFovy, kSize, kSize};

// The normal and tangent the GPU interpolates across the 128x64 sphere's facets (2.8 degrees) differ from
// the analytic sphere's under the same pixel by the facet's sag, (pi / 64)^2 / 8 = 3e-4 of the radius, and
// by normalising a linear blend, of the same order: 2e-3 radians bounds both with room.
const double kFrameError = 2e-3;

offscreen::RenderSettings probeSettings(GLMode mode)
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.glMode = mode;
    settings.headlight = false;
    settings.frameFromBound = false;
    settings.view = {osg::Vec3d(kEye.x, kEye.y, kEye.z), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)};
    settings.fovy = kFovy;
    return settings;
}

glm::dvec3 rotated(const glm::dvec3& w, const glm::dvec3& axis, double angle)
{
    return glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) * glm::dvec4(w, 0.0));
}

struct ModelCase
{
    const char* name;
    std::function<void(Effect&)> setup;
    glm::dvec4 texel = glm::dvec4(-1.0); ///< the flat model map's texel (as the GPU reads it), or none
    std::function<osg::ref_ptr<osg::Image>()> map = [] { return osg::ref_ptr<osg::Image>(); };
};

std::vector<ModelCase> modelCases()
{
    std::vector<ModelCase> cases;
    cases.push_back({"HAIR, its defaults", [](Effect& e) { e.setModel(Effect::HAIR); }});
    {
        ModelCase c{"HAIR with a shift map (R 179: shift +0.2, G 64 masking the secondary lobe)", [](Effect& e) {
                        e.setModel(Effect::HAIR);
                        e.setHairNoise(0.8f);
                        e.setHairPrimaryShift(-0.2f);
                        e.setHairSecondaryShift(0.4f);
                        e.setExponent(60.0f);
                    }};
        c.texel = glm::dvec4(179, 64, 0, 255) / 255.0;
        c.map = [] { return test::flatImage(179, 64, 0, 255); };
        cases.push_back(c);
    }
    cases.push_back({"GGX metal, rotated 0.7", [](Effect& e) {
                         e.setModel(Effect::GGX);
                         e.setAnisotropyRotation(0.7f);
                     }});
    {
        ModelCase c{"GGX dielectric, strength -0.8, a direction texture (30 degrees, B 0.75)", [](Effect& e) {
                        e.setModel(Effect::GGX);
                        e.setMetallic(0.3f);
                        e.setRoughness(0.3f);
                        e.setAnisotropyStrength(-0.8f);
                        e.setDiffuseColor(osg::Vec4(0.2f, 0.5f, 0.8f, 1.0f));
                    }};
        // (cos 30, sin 30) as (x + 1) / 2 in 8 bits: 238, 191.
        c.texel = glm::dvec4(238, 191, 191, 255) / 255.0;
        c.map = [] { return test::flatImage(238, 191, 191, 255); };
        cases.push_back(c);
    }
    cases.push_back({"GGX at strength 0 (isotropic), roughness 0.35, a white metal", [](Effect& e) {
                         e.setModel(Effect::GGX);
                         e.setAnisotropyStrength(0.0f);
                         e.setRoughness(0.35f);
                         e.setDiffuseColor(osg::Vec4(0.9f, 0.9f, 0.9f, 1.0f));
                     }});
    cases.push_back({"WARD, its defaults", [](Effect& e) { e.setModel(Effect::WARD); }});
    cases.push_back({"WARD, wide across and narrow along", [](Effect& e) {
                         e.setModel(Effect::WARD);
                         e.setWardRoughnessX(0.3f);
                         e.setWardRoughnessY(0.08f);
                     }});
    return cases;
}

} // namespace

TEST_CASE("HAIR, GGX and WARD match their double references in both GL modes", "[render][AnisotropicEffect][models]")
{
    const std::vector<ModelCase> cases = modelCases();
    const GLMode glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (const ModelCase& c : cases)
    {
        INFO(c.name << " in " << (glMode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        test::ReferenceScene scene = test::createReferenceScene(Effect::ANALYTIC, nullptr, kLight);
        Effect& e = *scene.effect;
        c.setup(e);
        const bool hasMap = c.texel.x >= 0.0;
        if (hasMap && e.getModel() == Effect::HAIR) e.setHairShiftMap(c.map().get());
        if (hasMap && e.getModel() == Effect::GGX) e.setAnisotropyTexture(c.map().get());
        osg::ref_ptr<osg::Image> image = test::renderOrFail(scene.root.get(), probeSettings(glMode));

        const std::vector<test::ReferenceLight> lights = {test::ReferenceLight::from(kLight)};
        int probes = 0, highlights = 0;
        double worst = 0.0, worstAllowed = 0.0, sumSquares = 0.0;
        for (int y = 4; y < kSize; y += 6)
            for (int x = 4; x < kSize; x += 6)
            {
                const test::SphereHit h = test::castToUnitSphere(kView, x, y);
                if (!h.hit || h.facing <= 0.35 || h.aroundAxis < 0.2) continue;
                test::SurfacePoint s;
                s.p = h.p, s.n = h.n, s.v = h.v, s.tangent = h.t;
                const glm::dvec4* texel = hasMap ? &c.texel : nullptr;
                const glm::dvec3 expected = glm::clamp(glm::dvec3(test::modelReference(e, s, lights, texel)), 0.0, 1.0);
                // The tolerance: 3/255 of rounding, plus how far the reference moves when the normal and
                // the tangent turn by kFrameError, the most the facets can turn them.
                double spread = 0.0;
                const glm::dvec3 b = glm::cross(h.n, h.t);
                for (const glm::dvec3& axis : {h.t, b, h.n})
                    for (double sign : {-1.0, 1.0})
                    {
                        test::SurfacePoint moved = s;
                        moved.n = rotated(h.n, axis, sign * kFrameError);
                        moved.tangent = rotated(h.t, axis, sign * kFrameError);
                        const glm::dvec3 other =
                            glm::clamp(glm::dvec3(test::modelReference(e, moved, lights, texel)), 0.0, 1.0);
                        spread = std::max(spread, glm::length(other - expected));
                    }
                const double allowed = 3.0 / 255.0 + spread;
                const osg::Vec4 got = test::pixelAt(*image, x, y);
                const double off = std::max({std::fabs(got.r() - expected.r), std::fabs(got.g() - expected.g),
                                             std::fabs(got.b() - expected.b)});
                INFO("pixel (" << x << ", " << y << ") expected (" << expected.r << ", " << expected.g << ", "
                               << expected.b << ") got (" << got.r() << ", " << got.g() << ", " << got.b()
                               << "), allowed " << allowed * 255.0 << "/255");
                CHECK(off <= allowed);
                worst = std::max(worst, off);
                worstAllowed = std::max(worstAllowed, allowed);
                sumSquares += off * off;
                ++probes;
                const glm::dvec3 specular = test::modelTerms(e, s, kLightDirection, texel).specular;
                if (std::max({specular.r, specular.g, specular.b}) > 0.15) ++highlights;
            }
        INFO(probes << " probes, " << highlights << " in the highlight, worst " << worst * 255.0 << "/255");
        CHECK(probes >= 100);
        CHECK(highlights >= 5); // the probes reach the highlight, where the models differ most
        if (std::getenv("OSGSHADERFX_REPORT"))
            WARN(c.name << ": worst " << worst * 255.0 << "/255, RMS " << std::sqrt(sumSquares / probes) * 255.0
                        << "/255, largest tolerance " << worstAllowed * 255.0 << "/255");
    }
}

TEST_CASE("every lighting model stays finite on stiff and extreme inputs",
          "[render][AnisotropicEffect][models][RGBA32F]")
{
    struct StiffCase
    {
        const char* name;
        std::function<void(Effect&)> setup;
        glm::dvec3 light = kLightDirection;
        osg::Vec3 axis = osg::Vec3(0, 0, 1);
    };
    const StiffCase cases[] = {
        {"GGX roughness 1e-4", [](Effect& e) { e.setModel(Effect::GGX), e.setRoughness(1e-4f); }},
        {"GGX roughness 0, strength 1",
         [](Effect& e) { e.setModel(Effect::GGX), e.setRoughness(0.0f), e.setAnisotropyStrength(1.0f); }},
        {"GGX strength -1", [](Effect& e) { e.setModel(Effect::GGX), e.setAnisotropyStrength(-1.0f); }},
        {"GGX roughness 1, strength 1",
         [](Effect& e) { e.setModel(Effect::GGX), e.setRoughness(1.0f), e.setAnisotropyStrength(1.0f); }},
        {"GGX grazing light", [](Effect& e) { e.setModel(Effect::GGX), e.setRoughness(0.01f); },
         glm::dvec3(1, 0, 1e-4)},
        {"GGX light at the eye", [](Effect& e) { e.setModel(Effect::GGX), e.setRoughness(1e-4f); },
         glm::dvec3(0, -1, 0)},
        {"GGX a zero direction texel",
         [](Effect& e) {
             e.setModel(Effect::GGX);
             e.setAnisotropyTexture(test::flatImage(128, 128, 255, 255).get());
         }},
        {"GGX tangents along the normal (axis through the view)", [](Effect& e) { e.setModel(Effect::GGX); },
         kLightDirection, osg::Vec3(0, 1, 0)},
        {"WARD roughness 1e-4 both ways",
         [](Effect& e) { e.setModel(Effect::WARD), e.setWardRoughnessX(1e-4f), e.setWardRoughnessY(1e-4f); }},
        {"WARD roughness 1e-4 and 1",
         [](Effect& e) { e.setModel(Effect::WARD), e.setWardRoughnessX(1e-4f), e.setWardRoughnessY(1.0f); }},
        {"WARD grazing light", [](Effect& e) { e.setModel(Effect::WARD); }, glm::dvec3(1, 0, 1e-4)},
        {"WARD light from behind", [](Effect& e) { e.setModel(Effect::WARD); }, glm::dvec3(0, 1, 0)},
        {"WARD tangents along the normal", [](Effect& e) { e.setModel(Effect::WARD); }, kLightDirection,
         osg::Vec3(0, 1, 0)},
        {"HAIR exponents 0 and 10000",
         [](Effect& e) { e.setModel(Effect::HAIR), e.setExponent(0.0f), e.setHairSecondaryExponent(10000.0f); }},
        {"HAIR shifts +-4",
         [](Effect& e) { e.setModel(Effect::HAIR), e.setHairPrimaryShift(4.0f), e.setHairSecondaryShift(-4.0f); }},
        {"HAIR tangents along the normal", [](Effect& e) { e.setModel(Effect::HAIR); }, kLightDirection,
         osg::Vec3(0, 1, 0)},
        {"HAIR light along the tangent", [](Effect& e) { e.setModel(Effect::HAIR); }, glm::dvec3(1, 0, 0)},
    };
    for (const StiffCase& c : cases)
    {
        INFO(c.name);
        test::ReferenceScene scene =
            test::createReferenceScene(Effect::ANALYTIC, nullptr, test::referenceLight(c.light));
        c.setup(*scene.effect);
        scene.effect->setProceduralAxis(c.axis);
        offscreen::RenderSettings settings;
        settings.width = settings.height = 48;
        settings.pixelFormat = PixelFormat::RGBA32F;
        settings.headlight = false;
        osg::ref_ptr<osg::Image> image = test::renderOrFail(scene.root.get(), settings);
        const test::NonFiniteScan scan = test::scanNonFinite(*image);
        INFO("first non-finite texel at (" << scan.firstX << ", " << scan.firstY << ")");
        CHECK(scan.clean());
        double low = 0.0, high = 0.0;
        int covered = 0;
        for (int y = 0; y < image->t(); ++y)
            for (int x = 0; x < image->s(); ++x)
            {
                const osg::Vec4 p = test::pixelAt(*image, x, y);
                for (int i = 0; i < 3; ++i) low = std::min(low, double(p[i])), high = std::max(high, double(p[i]));
                covered += p.r() + p.g() + p.b() > 0.0f;
            }
        INFO("channel range [" << low << ", " << high << "]");
        CHECK(low >= -1e-5); // no negative light
        CHECK(covered > 48 * 48 / 10);
        test::ReportTable("stability", {"effect", "case", "variant", "largest value", "bound", "non-finite texels"},
                          true)
            .row({"AnisotropicEffect", c.name, "ANALYTIC", test::ReportTable::number(high), "finite",
                  std::to_string(scan.nanTexels + scan.infTexels)});
    }
}

TEST_CASE("the brushed disc matches the GGX reference on its circling tangents in both GL modes",
          "[render][AnisotropicEffect][models]")
{
    // The example's disc (radius 1 in the x-z plane, facing -y, tangents circling +y, the anisotropy turned a
    // quarter turn) under one directional light, seen off its axis.
    const GLMode glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO((glMode == GLMode::Compatibility ? "compatibility" : "aliasing"));
    osg::ref_ptr<osg::Group> root = new osg::Group;
    const test::DirectionalLight light{glm::normalize(glm::dvec3(0.3, -1.0, 0.45)), glm::dvec3(0.8), glm::dvec3(1.0)};
    osg::Light* l = test::addDirectionalLight(*root, 0, light);
    osg::ref_ptr<Effect> disc = scenes::createBrushedDisc();
    disc->addLight(l);
    root->addChild(disc.get());
    const glm::dvec3 eye(0.6, -3.6, 0.9);
    offscreen::RenderSettings settings = probeSettings(glMode);
    settings.view = {osg::Vec3d(eye.x, eye.y, eye.z), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)};
    settings.fovy = 40.0;
    osg::ref_ptr<osg::Image> image = test::renderOrFail(root.get(), settings);

    const glm::dmat4 inverse = glm::inverse(glm::perspective(glm::radians(40.0), 1.0, 0.1, 100.0) *
                                            glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0, 0, 1)));
    int probes = 0, bright = 0;
    double worst = 0.0;
    for (int y = 3; y < kSize; y += 5)
        for (int x = 3; x < kSize; x += 5)
        {
            const glm::dvec4 far = inverse * glm::dvec4((x + 0.5) / kSize * 2 - 1, (y + 0.5) / kSize * 2 - 1, 1, 1);
            const glm::dvec3 d = glm::normalize(glm::dvec3(far) / far.w - eye);
            const double along = -eye.y / d.y; // the plane y = 0
            const glm::dvec3 p = eye + along * d;
            const double r = glm::length(p);
            // Off the rim's pixels and the centre, where the circling tangent turns fastest.
            if (r > 0.95 || r < 0.15) continue;
            test::SurfacePoint s;
            s.p = p, s.n = glm::dvec3(0, -1, 0), s.v = -d;
            s.tangent = glm::cross(glm::dvec3(0, 1, 0), p);
            const glm::dvec3 expected =
                glm::clamp(glm::dvec3(test::modelReference(*disc, s, {test::ReferenceLight::from(light)})), 0.0, 1.0);
            const osg::Vec4 got = test::pixelAt(*image, x, y);
            const double off = std::max(
                {std::fabs(got.r() - expected.r), std::fabs(got.g() - expected.g), std::fabs(got.b() - expected.b)});
            INFO("pixel (" << x << ", " << y << ") at r " << r << ": expected " << expected.r << ", got " << got.r());
            CHECK(off <= 3.0 / 255.0);
            worst = std::max(worst, off);
            ++probes;
            bright += expected.r > 0.3;
        }
    INFO(probes << " probes, " << bright << " bright, worst " << worst * 255.0 << "/255");
    CHECK(probes >= 200);
    CHECK(bright >= 10);
}

TEST_CASE("the models' .osgt renders as the scene built in code", "[render][AnisotropicEffect][models]")
{
    osg::ref_ptr<osg::Node> loaded =
        osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/anisotropic-models.osgt");
    REQUIRE(loaded.valid());
    offscreen::RenderSettings settings;
    settings.width = 320, settings.height = 150;
    osg::ref_ptr<osg::Image> fromFile = test::renderOrFail(loaded.get(), settings);
    osg::ref_ptr<osg::Image> built = test::renderOrFail(scenes::createAnisotropicModelsScene().get(), settings);
    const test::Comparison c = test::compareImages(*fromFile, *built, test::Tolerance());
    INFO(c.summary());
    CHECK(c.passed);
    // Both models drew: hair's brown on the left half, the disc's bright highlight on the right.
    int hair = 0, highlight = 0;
    for (int y = 0; y < built->t(); ++y)
        for (int x = 0; x < built->s(); ++x)
        {
            const osg::Vec4 p = test::pixelAt(*built, x, y);
            if (x < built->s() / 2) hair += p.r() > p.g() + 0.05f && p.g() > p.b() && p.r() > 0.15f;
            if (x >= built->s() / 2) highlight += p.r() > 0.8f && p.g() > 0.8f && p.b() > 0.8f;
        }
    INFO("hair pixels " << hair << ", highlight pixels " << highlight);
    CHECK(hair > 300);
    CHECK(highlight > 20);
}

TEST_CASE("every model compiles and draws with every option of the effect in both GL modes",
          "[render][AnisotropicEffect][models]")
{
    const GLMode glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    struct Option
    {
        const char* name;
        std::function<void(Effect&)> setup;
    };
    const Option options[] = {
        {"a tangent map",
         [](Effect& e) {
             e.setTangentSource(Effect::TANGENT_MAP);
             e.setTangentMap(test::flatImage(255, 128, 128, 255).get());
         }},
        {"diffuse and specular maps",
         [](Effect& e) {
             e.setDiffuseMap(test::flatImage(200, 220, 255, 255).get());
             e.setSpecularMap(test::flatImage(0, 0, 0, 128).get());
         }},
        {"the child's material", [](Effect& e) { e.setMaterialSource(Effect::CHILD_MATERIAL); }},
        {"the model's map",
         [](Effect& e) {
             e.setHairShiftMap(test::flatImage(160, 90, 0, 255).get());
             e.setAnisotropyTexture(test::flatImage(200, 128, 255, 255).get());
         }},
        {"three lights",
         [](Effect& e) {
             for (int i = 0; i < 2; ++i)
             {
                 osg::ref_ptr<osg::Light> l = new osg::Light(0);
                 l->setPosition(osg::Vec4(float(i) - 0.5f, -1.0f, 0.3f, 0.0f));
                 l->setDiffuse(osg::Vec4(0.3f, 0.3f, 0.3f, 1.0f));
                 l->setSpecular(osg::Vec4(0.5f, 0.5f, 0.5f, 1.0f));
                 e.addLight(l.get());
             }
         }},
        {"a per-vertex Evaluation (the model per fragment)", [](Effect& e) { e.setEvaluation(Effect::PER_VERTEX); }},
    };
    for (Effect::Model model : {Effect::HAIR, Effect::GGX, Effect::WARD})
        for (const Option& o : options)
        {
            INFO("model " << int(model) << " with " << o.name << " in "
                          << (glMode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
            test::ReferenceScene scene = test::createReferenceScene(Effect::ANALYTIC, nullptr, kLight);
            scene.effect->setModel(model);
            o.setup(*scene.effect);
            offscreen::RenderSettings settings = probeSettings(glMode);
            settings.width = settings.height = 64;
            test::NotifyCapture capture;
            osg::ref_ptr<osg::Image> image = test::renderOrFail(scene.root.get(), settings);
            CHECK_FALSE(capture.contains("glCompileShader"));
            CHECK_FALSE(capture.contains("glLinkProgram"));
            int lit = 0;
            for (int y = 0; y < image->t(); ++y)
                for (int x = 0; x < image->s(); ++x) lit += test::pixelAt(*image, x, y).r() > 0.1f;
            CHECK(lit > 300);
        }
}
