/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * AnisotropicEffect under OSMesa, probed against a double-precision CPU
 * evaluation of the strand model with GLM (rays through pixel centres hit the
 * analytic sphere; tangents circle the z axis in closed form), in every
 * evaluation mode and both GL modes; stability on extreme inputs in RGBA32F.
 */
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
#include <osg/LightSource>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osgDB/ReadFile>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <limits>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::PixelFormat;
using Effect = AnisotropicEffect;

namespace {

const int kSize = 160;
const double kFovy = 30.0;
const glm::dvec3 kEye(3.2, -4.4, 1.8);
const glm::dvec3 kLightDirection = glm::normalize(glm::dvec3(-0.5, -0.7, 0.5)); // towards the light
const test::DirectionalLight kLight = test::referenceLight(kLightDirection);
const osg::Vec4 kLightDiffuse(kLight.diffuse.r, kLight.diffuse.g, kLight.diffuse.b, 1.0f);
const osg::Vec4 kLightSpecular(kLight.specular.r, kLight.specular.g, kLight.specular.b, 1.0f);

glm::dvec3 rgb(const osg::Vec4& c)
{
    return glm::dvec3(c.r(), c.g(), c.b());
}

using TestScene = test::ReferenceScene;

TestScene makeScene(Effect::Evaluation evaluation, osg::Geometry* geometry = nullptr,
                    const glm::dvec3& lightDirection = kLightDirection)
{
    return test::createReferenceScene(evaluation, geometry, test::referenceLight(lightDirection));
}

offscreen::RenderSettings probeSettings(GLMode mode, PixelFormat format = PixelFormat::RGBA8)
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.glMode = mode;
    settings.pixelFormat = format;
    settings.headlight = false;
    settings.frameFromBound = false;
    settings.view = {osg::Vec3d(kEye.x, kEye.y, kEye.z), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)};
    settings.fovy = kFovy;
    return settings;
}

using test::renderOrFail;

const test::PinholeView kView{kEye, glm::dvec3(0.0), glm::dvec3(0, 0, 1), kFovy, kSize, kSize};

struct ModeCase
{
    Effect::Evaluation evaluation;
    const char* name;
    double tolerance;  // in 8-bit steps
    bool throughTable; // the reference includes the table's sampling
    const char* why;
};

// The tolerances, and what they are made of (n = 32, 128x64 sphere, 256^2 tables):
const ModeCase kModes[] = {
    {Effect::ANALYTIC, "ANALYTIC", 3.0, false, "the formula itself: rounding only"},
    // Angle table, bilinear: |error| <= h^2 n / 4 with h = pi/255, i.e. 1.2e-3,
    // times k_s I_s = 0.9: 0.3/255 on top of the probe rule.
    {Effect::LOOKUP_TEXTURE, "LOOKUP_TEXTURE", 3.3, false, "3/255 plus the angle table's 0.3/255 bound"},
    // Per vertex: L.N and N.H are interpolated across facets of 2.8 degrees
    // (error <= (pi/64)^2 / 8 = 3e-4 in N.H, times d(N.H^32) <= 32: 0.01, 2.5/255),
    // and the dot-product table adds h^2/8 n(n-1) = 7.6e-3 (1.9/255); the
    // reference includes the table, so 3 + 2.5 = 5.5/255 is the bound.
    {Effect::PER_VERTEX, "PER_VERTEX", 5.5, true, "3/255 plus 2.5/255 from interpolating N.H per vertex"},
};

} // namespace

TEST_CASE("AnisotropicEffect matches the CPU strand reference in every mode and both GL modes",
          "[render][AnisotropicEffect]")
{
    const ModeCase mode = GENERATE(kModes[0], kModes[1], kModes[2]);
    const GLMode glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(mode.name << " in " << (glMode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode; tolerance "
                   << mode.tolerance << "/255: " << mode.why);
    TestScene scene = makeScene(mode.evaluation);
    osg::ref_ptr<osg::Image> image = renderOrFail(scene.root.get(), probeSettings(glMode));

    int probes = 0, highlights = 0;
    double worst = 0.0;
    for (int y = 4; y < kSize; y += 8)
        for (int x = 4; x < kSize; x += 8)
        {
            const test::SphereHit h = test::castToUnitSphere(kView, x, y);
            // Well inside the silhouette, away from the poles where the tangent turns fast.
            if (!h.hit || h.facing <= 0.35 || h.aroundAxis < 0.2) continue;
            const glm::dvec3 e =
                glm::clamp(test::anisotropicReference(*scene.effect, h, kLight, mode.throughTable), 0.0, 1.0);
            const test::Probe p = test::probe(*image, x, y, osg::Vec4(e.r, e.g, e.b, 1.0f), mode.tolerance / 255.0);
            worst = std::max(worst, p.maxDelta);
            INFO("pixel (" << x << ", " << y << ") expected (" << e.r << ", " << e.g << ", " << e.b
                           << "): " << p.summary());
            CHECK(p.passed);
            ++probes;
            if (e.g > 0.4) ++highlights;
        }
    INFO("worst probe off by " << worst * 255.0 << "/255");
    if (std::getenv("OSGSHADERFX_REPORT"))
        WARN(mode.name << ": " << probes << " probes, worst " << worst * 255.0 << "/255");
    CHECK(probes >= 40);
    CHECK(highlights >= 3); // some probes sit in the highlight, where errors are largest
}

TEST_CASE("several lights sum as in the formula in both GL modes", "[render][AnisotropicEffect]")
{
    const GLMode glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    TestScene scene = makeScene(Effect::ANALYTIC);
    // A second light, number 3, from the other side, dimmer.
    const test::DirectionalLight second{glm::normalize(glm::dvec3(0.8, -0.3, -0.4)), glm::dvec3(0.3, 0.4, 0.6),
                                        glm::dvec3(0.5, 0.5, 0.5)};
    osg::Light* light = test::addDirectionalLight(*scene.root, 3, second);
    scene.effect->addLight(light);
    osg::ref_ptr<osg::Image> image = renderOrFail(scene.root.get(), probeSettings(glMode));

    int probes = 0;
    for (int y = 4; y < kSize; y += 8)
        for (int x = 4; x < kSize; x += 8)
        {
            const test::SphereHit h = test::castToUnitSphere(kView, x, y);
            if (!h.hit || h.facing <= 0.35 || h.aroundAxis < 0.2) continue;
            // Each light's contribution is the one-light colour less the ambient term.
            const glm::dvec3 ambient = rgb(scene.effect->getAmbientColor());
            const glm::dvec3 e = glm::clamp(test::anisotropicReference(*scene.effect, h, kLight, false) +
                                                test::anisotropicReference(*scene.effect, h, second, false) - ambient,
                                            0.0, 1.0);
            const test::Probe p = test::probe(*image, x, y, osg::Vec4(e.r, e.g, e.b, 1.0f));
            INFO("pixel (" << x << ", " << y << "): " << p.summary());
            CHECK(p.passed);
            ++probes;
        }
    CHECK(probes >= 40);
}

TEST_CASE("Opacity scales the fragments' alpha: DiffuseColor's alpha times Opacity on every pixel drawn",
          "[render][AnisotropicEffect]")
{
    const GLMode glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO((glMode == GLMode::Compatibility ? "compatibility" : "aliasing"));
    TestScene scene = makeScene(Effect::ANALYTIC);
    osg::Vec4 diffuse = scene.effect->getDiffuseColor();
    diffuse.a() = 0.8f;
    scene.effect->setDiffuseColor(diffuse);
    scene.effect->setOpacity(0.5f);
    osg::ref_ptr<osg::Image> image = renderOrFail(scene.root.get(), probeSettings(glMode));
    // No blending: the framebuffer keeps the fragments' alpha, 0.8 x 0.5 (the background's stays 1).
    const double expected = 0.8 * 0.5 * 255.0;
    int drawn = 0, off = 0;
    for (int y = 0; y < image->t(); ++y)
        for (int x = 0; x < image->s(); ++x)
        {
            if (!test::castToUnitSphere(kView, x, y).hit) continue;
            ++drawn;
            if (std::fabs(test::pixelAt(*image, x, y).a() * 255.0 - expected) > 1.0) ++off;
        }
    INFO(off << " of " << drawn << " pixels of the sphere off " << expected << "/255 by more than 1");
    CHECK(drawn > 500);
    CHECK(off <= drawn / 100); // the silhouette's pixels may miss the sphere by rounding
}

TEST_CASE("the ornaments render the same in compatibility and aliasing modes", "[render][AnisotropicEffect]")
{
    osg::ref_ptr<osg::Group> scene = scenes::createAnisotropicScene();
    offscreen::RenderSettings settings;
    settings.width = 240;
    settings.height = 96;
    osg::ref_ptr<osg::Image> compat = renderOrFail(scene.get(), settings);
    settings.glMode = GLMode::Aliasing;
    osg::ref_ptr<osg::Image> aliasing = renderOrFail(scene.get(), settings);
    test::Tolerance tight;
    tight.maxDelta = 2.0; // gl_LightSource vs the effect's own uniforms: float rounding only
    tight.meanDelta = 0.05;
    const test::Comparison c = test::compareImages(*aliasing, *compat, tight);
    INFO(c.summary());
    CHECK(c.passed);
}

TEST_CASE("the ornament scene matches the reviewed golden", "[render][AnisotropicEffect][golden]")
{
    offscreen::RenderSettings settings;
    settings.width = 300;
    settings.height = 120;
    std::string report;
    osg::ref_ptr<osg::Image> built = renderOrFail(scenes::createAnisotropicScene().get(), settings);
    const bool matched = test::matchesGolden(*built, "AnisotropicEffect/ornaments", test::Tolerance(), report);
    INFO(report);
    CHECK(matched);
}

TEST_CASE("the ornaments' .osgt renders as the scene built in code", "[render][AnisotropicEffect]")
{
    offscreen::RenderSettings settings;
    settings.width = 300;
    settings.height = 120;
    osg::ref_ptr<osg::Image> built = renderOrFail(scenes::createAnisotropicScene().get(), settings);
    // The artist's file: loaded through osgDB and the plugin like osgviewer does.
    osg::ref_ptr<osg::Node> loaded =
        osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/anisotropic.osgt");
    REQUIRE(loaded.valid());
    osg::ref_ptr<osg::Image> fromFile = renderOrFail(loaded.get(), settings);
    const test::Comparison c = test::compareImages(*fromFile, *built, test::Tolerance::identical());
    INFO(c.summary());
    CHECK(c.passed);
}

TEST_CASE("loading and drawing the example files says nothing at OSG's default level", "[render][AnisotropicEffect]")
{
    // Normal operation is information (OSG_INFO): at NOTICE, OSG's default, nothing is printed.
    for (const char* file : {"anisotropic.osgt", "morph.osgt", "grass.osgt", "showcase.osgt"})
    {
        INFO(file);
        test::NotifyCapture capture;
        osg::setNotifyLevel(osg::NOTICE);
        osg::ref_ptr<osg::Node> loaded = osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/" + file);
        offscreen::RenderSettings settings;
        settings.width = settings.height = 64;
        osg::ref_ptr<osg::Image> image = loaded.valid() ? renderOrFail(loaded.get(), settings) : nullptr;
        osg::setNotifyLevel(osg::WARN);
        REQUIRE(loaded.valid());
        INFO("printed: " << capture.text());
        CHECK(capture.text().empty());
    }
}

TEST_CASE("tangents are prepared at the first cull, under the effect's own TangentSource",
          "[render][AnisotropicEffect]")
{
    // A textured child: AUTOMATIC would generate tangents from its texture coordinates and add them
    // to it. Set after the child, as a file's properties are read after its children: no tangents.
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 16, 8);
    osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(sphere->getVertexArray()))
        uv->push_back(osg::Vec2(std::atan2(p.y(), p.x()), p.z()));
    sphere->setTexCoordArray(0, uv.get(), osg::Array::BIND_PER_VERTEX);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(sphere.get());
    osg::ref_ptr<Effect> effect = new Effect;
    effect->addChild(geode.get());
    effect->setTangentSource(Effect::PROCEDURAL);
    offscreen::RenderSettings settings;
    settings.width = settings.height = 32;
    renderOrFail(effect.get(), settings);
    CHECK(sphere->getVertexAttribArray(6) == nullptr);

    // Back to AUTOMATIC: the next cull generates them into the user's geometry, the documented choice.
    effect->setTangentSource(Effect::AUTOMATIC);
    CHECK(sphere->getVertexAttribArray(6) == nullptr); // not yet: at the next cull
    renderOrFail(effect.get(), settings);
    REQUIRE(sphere->getVertexAttribArray(6) != nullptr);
    CHECK(sphere->getVertexAttribArray(6)->getNumElements() == sphere->getVertexArray()->getNumElements());
}

TEST_CASE("two views of one effect in one frame are each correct", "[render][AnisotropicEffect]")
{
    TestScene scene = makeScene(Effect::ANALYTIC);
    offscreen::RenderSettings one = probeSettings(GLMode::Compatibility);
    offscreen::RenderSettings other = one;
    other.view.eye = osg::Vec3d(-4.0, -2.0, -3.0);
    offscreen::RenderSettings both = one;
    both.extraViews = {other.view};

    osg::ref_ptr<osg::Image> left = renderOrFail(scene.root.get(), one);
    osg::ref_ptr<osg::Image> right = renderOrFail(scene.root.get(), other);
    osg::ref_ptr<osg::Image> together = renderOrFail(scene.root.get(), both);
    REQUIRE(together->s() == 2 * kSize);

    osg::ref_ptr<osg::Image> halves[2];
    for (int half = 0; half < 2; ++half)
    {
        halves[half] = new osg::Image;
        halves[half]->allocateImage(kSize, kSize, 1, GL_RGBA, GL_UNSIGNED_BYTE);
        for (int y = 0; y < kSize; ++y)
            std::copy(together->data(half * kSize, y), together->data(half * kSize, y) + 4 * kSize,
                      halves[half]->data(0, y));
    }
    test::Tolerance exact;
    exact.maxDelta = 1.0;
    exact.meanDelta = 0.02;
    exact.maxFractionOver = 0.0;
    CHECK(test::compareImages(*halves[0], *left, exact).passed);
    CHECK(test::compareImages(*halves[1], *right, exact).passed);
    CHECK_FALSE(test::compareImages(*halves[0], *halves[1], test::Tolerance()).passed); // the views differ
}

namespace {

// A sphere geometry whose tangent attribute (slot 6) is given per vertex.
osg::ref_ptr<osg::Geometry> sphereWithTangents(const std::function<osg::Vec3(const osg::Vec3& normal)>& tangent)
{
    osg::ref_ptr<osg::Geometry> g = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    const osg::Vec3Array* normals = static_cast<const osg::Vec3Array*>(g->getNormalArray());
    osg::ref_ptr<osg::Vec3Array> tangents = new osg::Vec3Array;
    for (const osg::Vec3& n : *normals) tangents->push_back(tangent(n));
    g->setVertexAttribArray(6, tangents.get(), osg::Array::BIND_PER_VERTEX);
    g->setTexCoordArray(0, nullptr); // nothing to generate from: the given tangents are used as they are
    return g;
}

struct StabilityCase
{
    const char* name;
    glm::dvec3 light = kLightDirection;
    std::function<void(Effect&)> setup = [](Effect&) {};
    std::function<osg::ref_ptr<osg::Geometry>()> geometry = [] { return osg::ref_ptr<osg::Geometry>(); };
    double scale = 1.0;
    osg::Vec3d eye = osg::Vec3d(0.0, -5.0, 0.0);
};

std::vector<StabilityCase> stabilityCases()
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<StabilityCase> cases;
    auto add = [&](StabilityCase c) { cases.push_back(c); };
    add({"L parallel and antiparallel to T (light along x)", glm::dvec3(1, 0, 0)});
    add({"L perpendicular to every T (light along z)", glm::dvec3(0, 0, 1)});
    add({"V parallel to T at the silhouette", kLightDirection});
    add({"L = -V (light from behind the object)", glm::dvec3(0, 1, 0)});
    add({"L = V (light at the eye)", glm::dvec3(0, -1, 0)});
    add({"light behind the surface", glm::dvec3(0.2, 1, 0.3)});
    add({"grazing light", glm::dvec3(1, 0, 1e-4)});
    {
        StabilityCase c{"grazing view from far away"};
        c.eye = osg::Vec3d(0.0, -1e4, 0.0);
        add(c);
    }
    add({"exponent 0", kLightDirection, [](Effect& e) { e.setExponent(0.0f); }});
    add({"exponent 1", kLightDirection, [](Effect& e) { e.setExponent(1.0f); }});
    add({"exponent 10000", kLightDirection, [](Effect& e) { e.setExponent(10000.0f); }});
    add({"table of 1 texel", kLightDirection, [](Effect& e) { e.setTableResolution(1); }});
    add({"table of 4096 texels", kLightDirection, [](Effect& e) { e.setTableResolution(4096); }});
    add({"dot-product table, nearest", kLightDirection, [](Effect& e) {
             e.setTableIndexing(Effect::DOT_PRODUCT);
             e.setTableFilter(Effect::NEAREST);
         }});
    {
        StabilityCase c{"geometry scaled by 1e-4"};
        c.scale = 1e-4;
        add(c);
        c.name = "geometry scaled by 1e4";
        c.scale = 1e4;
        add(c);
    }
    auto attribute = [](Effect& e) { e.setTangentSource(Effect::TANGENT_ATTRIBUTE); };
    add({"tangent zero", kLightDirection, attribute,
         [] { return sphereWithTangents([](const osg::Vec3&) { return osg::Vec3(); }); }});
    add({"tangent NaN in the array", kLightDirection, attribute, [nan] {
             return sphereWithTangents(
                 [nan](const osg::Vec3& n) { return n.z() > 0.3f ? osg::Vec3(nan, 0, 0) : osg::Vec3(1, 0, 0); });
         }});
    add({"tangent parallel to N", kLightDirection, attribute,
         [] { return sphereWithTangents([](const osg::Vec3& n) { return n; }); }});
    add({"tangent huge", kLightDirection, attribute,
         [] { return sphereWithTangents([](const osg::Vec3&) { return osg::Vec3(1e30f, 1e30f, 0); }); }});
    add({"procedural axis through the visible surface", kLightDirection,
         [](Effect& e) { e.setProceduralAxis(osg::Vec3(0, 1, 0)); }});
    add({"tangent map of zero vectors", kLightDirection, [](Effect& e) {
             e.setTangentSource(Effect::TANGENT_MAP);
             e.setTangentMap(test::flatImage(128, 128, 128, 255).get());
         }});
    add({"black and white maps", kLightDirection, [](Effect& e) {
             e.setDiffuseMap(test::flatImage(255, 0, 255, 255).get());
             e.setSpecularMap(test::flatImage(0, 0, 0, 255).get());
         }});
    add({"eight lights", kLightDirection, [](Effect& e) {
             for (int i = 1; i < 8; ++i)
             {
                 osg::ref_ptr<osg::Light> l = new osg::Light(0); // compatibility mode reads light 0 eight times
                 l->setPosition(osg::Vec4(float(i % 2), -1.0f, float(i % 3) - 1.0f, 0.0f));
                 l->setDiffuse(kLightDiffuse);
                 l->setSpecular(kLightSpecular);
                 e.addLight(l.get());
             }
         }});
    return cases;
}

} // namespace

TEST_CASE("AnisotropicEffect stays finite and in range on stiff and extreme inputs",
          "[render][AnisotropicEffect][RGBA32F]")
{
    const std::vector<StabilityCase> cases = stabilityCases();
    REQUIRE(cases.size() >= 20);
    const Effect::Evaluation evaluation = GENERATE(Effect::ANALYTIC, Effect::LOOKUP_TEXTURE, Effect::PER_VERTEX);
    for (const StabilityCase& c : cases)
    {
        INFO(c.name << ", evaluation " << int(evaluation));
        osg::ref_ptr<osg::Geometry> geometry = c.geometry();
        TestScene scene = makeScene(evaluation, geometry.get(), c.light);
        c.setup(*scene.effect);
        osg::ref_ptr<osg::Node> root = scene.root;
        if (c.scale != 1.0)
        {
            // Scale the sphere, and the light's place with it, by a transform above both.
            osg::ref_ptr<osg::MatrixTransform> t =
                new osg::MatrixTransform(osg::Matrix::scale(c.scale, c.scale, c.scale));
            t->addChild(scene.root.get());
            root = t;
        }
        offscreen::RenderSettings settings;
        settings.width = settings.height = 48;
        settings.pixelFormat = PixelFormat::RGBA32F;
        settings.headlight = false;
        settings.glMode = c.scale == 1.0 ? GLMode::Compatibility : GLMode::Aliasing;
        if (c.scale == 1.0 && c.eye != osg::Vec3d(0, -5, 0))
        {
            settings.frameFromBound = false;
            settings.view = {c.eye, osg::Vec3d(), osg::Vec3d(0, 0, 1)};
            settings.fovy = 0.02; // the sphere still fills the view from 1e4 away
        }
        osg::ref_ptr<osg::Image> image = renderOrFail(root.get(), settings);

        const test::NonFiniteScan scan = test::scanNonFinite(*image);
        INFO("first non-finite texel at (" << scan.firstX << ", " << scan.firstY << ")");
        CHECK(scan.clean());

        // Upper bound: ambient + every light's full diffuse and specular.
        const Effect& e = *scene.effect;
        const double lights = std::max(1u, e.getNumLights());
        glm::dvec3 top = rgb(e.getAmbientColor()) +
                         lights * (rgb(e.getDiffuseColor()) * rgb(kLightDiffuse) + rgb(e.getSpecularColor()));
        double low = 0.0, high = 0.0;
        int covered = 0;
        bool inRange = true;
        for (int y = 0; y < image->t(); ++y)
            for (int x = 0; x < image->s(); ++x)
            {
                const osg::Vec4 p = test::pixelAt(*image, x, y);
                for (int i = 0; i < 3; ++i)
                {
                    low = std::min(low, double(p[i]));
                    high = std::max(high, double(p[i]));
                    inRange = inRange && p[i] >= -1e-5f && p[i] <= top[i] + 1e-4;
                }
                covered += p.r() + p.g() + p.b() > 0.0f;
            }
        INFO("channel range [" << low << ", " << high << "], top (" << top.r << ", " << top.g << ", " << top.b
                               << "), covered " << covered);
        CHECK(inRange);
        CHECK(covered > 48 * 48 / 10); // the object was drawn
        const char* evaluationNames[] = {"ANALYTIC", "LOOKUP_TEXTURE", "PER_VERTEX"};
        test::ReportTable("stability", {"effect", "case", "variant", "largest value", "bound", "non-finite texels"},
                          true)
            .row({"AnisotropicEffect", c.name, evaluationNames[int(evaluation)], test::ReportTable::number(high),
                  test::ReportTable::number(std::max({top.r, top.g, top.b})),
                  std::to_string(scan.nanTexels + scan.infTexels)});
    }
}

TEST_CASE("an effect with every property changed draws the same frame after .osgt and .osgb",
          "[render][AnisotropicEffect][serializer]")
{
    // Values exact in six decimal digits (what .osgt writes), images inline.
    auto image = [](int w, int h, unsigned char seed) {
        osg::ref_ptr<osg::Image> i = new osg::Image;
        i->allocateImage(w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE);
        for (unsigned int k = 0; k < i->getTotalSizeInBytes(); ++k) i->data()[k] = (unsigned char)(seed + 37 * k);
        return i;
    };
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (int variant = 0; variant < 2; ++variant)
    {
        osg::ref_ptr<osg::Group> root = new osg::Group;
        osg::ref_ptr<Effect> e = new Effect;
        e->setEvaluation(variant == 0 ? Effect::LOOKUP_TEXTURE : Effect::PER_VERTEX);
        e->setTableIndexing(Effect::DOT_PRODUCT);
        e->setTableResolution(64);
        e->setTableFilter(Effect::NEAREST);
        if (variant == 1) e->setLookupImage(image(16, 16, 5).get());
        e->setTangentSource(variant == 0 ? Effect::TANGENT_MAP : Effect::PROCEDURAL);
        e->setTangentAttributeIndex(7);
        e->setTangentMap(image(8, 8, 2).get());
        e->setProceduralAxis(osg::Vec3(1, 2, 3));
        e->setProceduralCenter(osg::Vec3(-0.25f, 0.5f, 0.125f));
        e->setAmbientColor(osg::Vec4(0.125f, 0.25f, 0.0625f, 1));
        e->setDiffuseColor(osg::Vec4(0.5f, 0.625f, 0.75f, 0.875f));
        e->setSpecularColor(osg::Vec4(0.875f, 0.75f, 0.5f, 1));
        e->setExponent(12.5f);
        e->setDiffuseMap(image(4, 4, 3).get());
        e->setSpecularMap(image(4, 4, 4).get());
        e->setFirstTextureUnit(9);
        const test::DirectionalLight second{glm::normalize(glm::dvec3(0.8, -0.5, 0.25)), glm::dvec3(0.25, 0.5, 0.75),
                                            glm::dvec3(0.5)};
        e->addLight(test::addDirectionalLight(*root, 2, kLight), false);
        e->addLight(test::addDirectionalLight(*root, 5, second), true);
        // A shape, which files keep as a shape: tessellated alike on reading (a mesh of sines and
        // cosines would come back from .osgt rounded to six digits).
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), 1.0f)));
        e->addChild(geode.get());
        root->addChild(e.get());
        INFO("variant " << variant);
        offscreen::RenderSettings settings = probeSettings(mode);
        settings.width = settings.height = 64;
        test::checkRoundTripsDrawTheSame(*root, settings);
    }
}
