/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The lighting models' double references (tests/support/AnisotropicModelsReference.h) against what the
 * papers prove of them: GGX's distribution normalised, its directional albedo at most 1 (white furnace) by two
 * quadratures written here, reciprocity, strength 0 as isotropic GGX; Ward's peak value and albedo; hair's
 * lobes peaking where the shifted tangent says. And the effect's own side of the models: the program holds the
 * chosen model only, its uniforms and map, and bad values get one message.
 */
#include "AnisotropicModelsReference.h"
#include "NotifyCapture.h"

#include <osgShaderFX/AnisotropicEffect.h>

#include <catch2/catch.hpp>

#include <osg/Texture2D>

#include <algorithm>
#include <cmath>
#include <random>

using namespace osgShaderFX;
using Effect = AnisotropicEffect;

namespace {

const double kPi = 3.14159265358979323846;

const test::Frame kFrame{glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};

glm::dvec3 spherical(double theta, double phi)
{
    return glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

// Directional albedo of the Fresnel-free GGX lobe, integral of f (n.l) over l, by brute force over a
// (theta, phi) grid of l: good where the lobe is wider than the grid.
double albedoOverLights(const glm::dvec3& v, double ax, double ay, int n)
{
    double sum = 0.0;
    const double dTheta = (kPi / 2) / n, dPhi = (2 * kPi) / (2 * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 2 * n; ++j)
        {
            const double theta = (i + 0.5) * dTheta, phi = (j + 0.5) * dPhi;
            const glm::dvec3 l = spherical(theta, phi);
            sum += test::ggxSpecularBrdf(kFrame, l, v, ax, ay) * l.z * std::sin(theta) * dTheta * dPhi;
        }
    return sum;
}

// The same integral over half vectors in the GGX slope space, where D (n.h) dw_h is uniform in
// (q, phi) = (s / (1 + s), phi), s = (x / ax)^2 + (y / ay)^2 for the slopes x, y: exact for any roughness.
// With l = reflect(v, h), dw_l = 4 (v.h) dw_h, so albedo = E[ G2 (v.h) / ((n.v)(n.h)) ] over l above n.
double albedoOverSlopes(const glm::dvec3& v, double ax, double ay, int n)
{
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
            const double q = (i + 0.5) / n, phi = (j + 0.5) * 2 * kPi / n;
            const double r = std::sqrt(q / (1 - q));
            const double x = ax * r * std::cos(phi), y = ay * r * std::sin(phi);
            const glm::dvec3 h = glm::normalize(glm::dvec3(-x, -y, 1.0));
            const double vh = glm::dot(v, h);
            if (vh <= 0) continue;
            const glm::dvec3 l = 2 * vh * h - v;
            if (l.z <= 0) continue;
            const double g2 = 1.0 / (1.0 + test::ggxLambda(kFrame, l, ax, ay) + test::ggxLambda(kFrame, v, ax, ay));
            sum += g2 * vh / (v.z * h.z);
        }
    return sum / (double(n) * n);
}

// The messages in a capture: one line each.
int messages(const test::NotifyCapture& capture)
{
    return int(std::count(capture.text().begin(), capture.text().end(), '\n'));
}

} // namespace

TEST_CASE("GGX's distribution integrates to 1 over projected half vectors", "[AnisotropicEffect][models]")
{
    for (const auto& a : {glm::dvec2(0.3, 0.3), glm::dvec2(0.2, 0.6), glm::dvec2(1.0, 0.25)})
    {
        const int n = 600;
        double sum = 0.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < 2 * n; ++j)
            {
                const double theta = (i + 0.5) * (kPi / 2) / n, phi = (j + 0.5) * kPi / n;
                const glm::dvec3 h = spherical(theta, phi);
                sum += test::ggxDistribution(kFrame, h, a.x, a.y) * h.z * std::sin(theta) * (kPi / 2 / n) * (kPi / n);
            }
        INFO("ax " << a.x << ", ay " << a.y);
        CHECK(sum == Approx(1.0).epsilon(2e-3));
    }
    // The peak: 1 / (pi ax ay).
    CHECK(test::ggxDistribution(kFrame, kFrame.n, 0.1, 0.4) == Approx(1.0 / (kPi * 0.1 * 0.4)).epsilon(1e-12));
}

TEST_CASE("white furnace: GGX's directional albedo is at most 1 at every angle, roughness and strength",
          "[AnisotropicEffect][models]")
{
    double worst = 0.0;
    for (double roughness : {1e-4, 0.05, 0.2, 0.5, 0.8, 1.0})
        for (double strength : {0.0, 0.5, 1.0})
            for (double thetaV : {0.0, 30.0, 60.0, 80.0, 89.0})
                for (double phiV : {0.0, 50.0})
                {
                    double at, ab;
                    test::gltfAnisotropicAlphas(roughness, strength, at, ab);
                    const glm::dvec3 v = spherical(thetaV * kPi / 180, phiV * kPi / 180);
                    const double slopes = albedoOverSlopes(v, at, ab, 400);
                    INFO("roughness " << roughness << ", strength " << strength << ", view " << thetaV << "/" << phiV
                                      << ": albedo " << slopes);
                    CHECK(slopes <= 1.0 + 1e-3);
                    CHECK(slopes > 0.3); // the lobe is there: multiple scattering loses at most 0.6 (alpha 1, grazing)
                    worst = std::max(worst, slopes);
                    // Where the lobe is wide enough for a grid over the lights, the two quadratures agree.
                    if (std::min(at, ab) >= 0.2 && thetaV <= 60.0)
                        CHECK(albedoOverLights(v, at, ab, 300) == Approx(slopes).epsilon(5e-3));
                }
    // Smooth and seen from above, nothing is lost: the albedo is 1.
    double at, ab;
    test::gltfAnisotropicAlphas(0.05, 0.0, at, ab);
    CHECK(albedoOverSlopes(glm::dvec3(0, 0, 1), at, ab, 400) == Approx(1.0).epsilon(1e-3));
    WARN("largest GGX directional albedo " << worst);
}

TEST_CASE("GGX and Ward are reciprocal: f(l, v) = f(v, l)", "[AnisotropicEffect][models]")
{
    std::mt19937 random(27);
    std::uniform_real_distribution<double> angle(0.0, 1.0);
    for (int i = 0; i < 200; ++i)
    {
        const glm::dvec3 l = spherical(std::acos(angle(random) * 0.99 + 0.01), 2 * kPi * angle(random));
        const glm::dvec3 v = spherical(std::acos(angle(random) * 0.99 + 0.01), 2 * kPi * angle(random));
        const double ax = 0.05 + angle(random), ay = 0.05 + angle(random);
        INFO("l " << l.x << " " << l.y << " " << l.z << ", v " << v.x << " " << v.y << " " << v.z);
        CHECK(test::ggxSpecularBrdf(kFrame, l, v, ax, ay) ==
              Approx(test::ggxSpecularBrdf(kFrame, v, l, ax, ay)).epsilon(1e-12));
        CHECK(test::wardSpecularBrdf(kFrame, l, v, ax, ay) ==
              Approx(test::wardSpecularBrdf(kFrame, v, l, ax, ay)).epsilon(1e-12).margin(1e-300));
    }
}

TEST_CASE("GGX at strength 0 is isotropic GGX, whatever the direction", "[AnisotropicEffect][models]")
{
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i)
    {
        const glm::dvec3 l = spherical(std::acos(u(random) * 0.98 + 0.02), 2 * kPi * u(random));
        const glm::dvec3 v = spherical(std::acos(u(random) * 0.98 + 0.02), 2 * kPi * u(random));
        const double roughness = 0.05 + 0.95 * u(random);
        double at, ab;
        test::gltfAnisotropicAlphas(roughness, 0.0, at, ab);
        REQUIRE(at == ab);
        const glm::dvec3 along =
            test::gltfAnisotropyDirection(kFrame, glm::dvec2(u(random) - 0.5, u(random) - 0.5), 10 * u(random), 0.0);
        const test::Frame turned = test::frameOf(kFrame.n, along);
        CHECK(test::ggxSpecularBrdf(turned, l, v, at, ab) ==
              Approx(test::isotropicGgxSpecularBrdf(kFrame.n, l, v, roughness * roughness)).epsilon(1e-9));
    }
    // And strength 1 stretches it fully along the direction: alpha_t = 1 whatever the roughness.
    double at, ab;
    test::gltfAnisotropicAlphas(0.3, 1.0, at, ab);
    CHECK(at == 1.0);
    CHECK(ab == Approx(0.09));
}

TEST_CASE("a negative strength is the positive one a quarter turn on", "[AnisotropicEffect][models]")
{
    const glm::dvec3 minus = test::gltfAnisotropyDirection(kFrame, glm::dvec2(1, 0), 0.3, -0.5);
    const glm::dvec3 turned = test::gltfAnisotropyDirection(kFrame, glm::dvec2(1, 0), 0.3 + kPi / 2, 0.5);
    CHECK(glm::length(minus - turned) < 1e-12);
    // Counter-clockwise about n: from t towards b.
    const glm::dvec3 quarter = test::gltfAnisotropyDirection(kFrame, glm::dvec2(1, 0), kPi / 2, 0.5);
    CHECK(glm::length(quarter - kFrame.b) < 1e-12);
}

TEST_CASE("Ward's lobe: its peak value and its albedo near 1 for small roughness", "[AnisotropicEffect][models]")
{
    // At l = v = n: 1 / (4 pi ax ay).
    CHECK(test::wardSpecularBrdf(kFrame, kFrame.n, kFrame.n, 0.1, 0.3) ==
          Approx(1.0 / (4 * kPi * 0.1 * 0.3)).epsilon(1e-12));
    // Ward (1992) normalises the lobe for small roughness: the albedo at normal incidence tends to 1.
    for (double a : {0.02, 0.05})
    {
        const int n = 1200;
        double sum = 0.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
            {
                const double theta = (i + 0.5) * (kPi / 2) / n, phi = (j + 0.5) * 2 * kPi / n;
                const glm::dvec3 l = spherical(theta, phi);
                sum += test::wardSpecularBrdf(kFrame, l, kFrame.n, a, 2 * a) * l.z * std::sin(theta) * ((kPi / 2) / n) *
                       (2 * kPi / n);
            }
        INFO("alpha " << a << ": albedo " << sum);
        CHECK(sum == Approx(1.0).epsilon(0.02));
    }
}

TEST_CASE("hair's lobes peak where the shifted tangent predicts", "[AnisotropicEffect][models]")
{
    // Light and view in the (t, n) plane: the lobe is 1 where h is perpendicular to t' = (t + s n) / |..|,
    // that is h along n - s t, and falls off either side.
    const glm::dvec3 l = glm::normalize(glm::dvec3(0.6, 0.0, 0.8));
    for (double shift : {-0.3, 0.0, 0.15, 0.5})
    {
        const glm::dvec3 hStar = glm::normalize(kFrame.n - shift * kFrame.t);
        const glm::dvec3 vStar = 2 * glm::dot(l, hStar) * hStar - l;
        const double predicted = std::atan2(vStar.x, vStar.z);
        double best = -1.0, bestAngle = 0.0;
        for (int i = -9000; i <= 9000; ++i)
        {
            const double a = i * (kPi / 2) / 9000;
            const glm::dvec3 v(std::sin(a), 0.0, std::cos(a));
            const double lobe = test::hairLobe(kFrame, shift, glm::normalize(l + v), 80.0);
            if (lobe > best) best = lobe, bestAngle = a;
        }
        INFO("shift " << shift << ": peak at " << bestAngle << ", predicted " << predicted);
        CHECK(bestAngle == Approx(predicted).margin(2e-4));
        CHECK(best == Approx(1.0).epsilon(1e-6));
    }
    // The fade: towards the root (t'.h = -1) the lobe is 0; across (t'.h = 0) it is not faded.
    CHECK(test::hairLobe(kFrame, 0.0, -kFrame.t, 0.0) == Approx(0.0).margin(1e-12));
    CHECK(test::hairLobe(kFrame, 0.0, kFrame.n, 0.0) == Approx(1.0));
}

TEST_CASE("the program holds the chosen model only, with its uniforms and map", "[AnisotropicEffect][models]")
{
    struct Case
    {
        Effect::Model model;
        const char* define;
        const char* uniform;
    };
    const Case cases[] = {{Effect::HAIR, "SFX_ANISO_HAIR", "sfx_hair"},
                          {Effect::GGX, "SFX_ANISO_GGX", "sfx_ggx"},
                          {Effect::WARD, "SFX_ANISO_WARD", "sfx_ward"}};
    const char* defines[] = {"SFX_ANISO_HAIR", "SFX_ANISO_GGX", "SFX_ANISO_WARD"};
    const char* uniforms[] = {"sfx_hair", "sfx_ggx", "sfx_ward"};
    for (const Case& c : cases)
    {
        osg::ref_ptr<Effect> e = new Effect;
        e->setModel(c.model);
        e->setEvaluation(Effect::LOOKUP_TEXTURE);
        osg::ref_ptr<osg::Image> map = new osg::Image;
        map->allocateImage(2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE);
        e->setHairShiftMap(map.get());
        e->setAnisotropyTexture(map.get());
        const osg::NotifySeverity level = osg::getNotifyLevel();
        osg::setNotifyLevel(osg::NOTICE);
        test::NotifyCapture capture;
        const osg::StateSet* ss = e->getEffectStateSet();
        osg::setNotifyLevel(level);
        INFO(c.define);
        for (int i = 0; i < 3; ++i)
        {
            CHECK((ss->getDefinePair(defines[i]) != nullptr) == (std::string(defines[i]) == c.define));
            CHECK((ss->getUniform(uniforms[i]) != nullptr) == (std::string(uniforms[i]) == c.uniform));
        }
        // The strand tables are not made for another model: the evaluation falls back, saying so.
        CHECK(ss->getDefinePair("SFX_ANISO_LOOKUP") == nullptr);
        CHECK(e->getTable() == nullptr);
        CHECK(capture.contains("tables the STRAND model only"));
        const bool hasMap = c.model != Effect::WARD;
        CHECK((ss->getDefinePair("SFX_ANISO_MODEL_MAP") != nullptr) == hasMap);
        CHECK((ss->getUniform("sfx_modelMap") != nullptr) == hasMap);
    }
    // The strands keep no model define, and the rotation reaches the shader as its cosine and sine.
    osg::ref_ptr<Effect> e = new Effect;
    CHECK(e->getEffectStateSet()->getDefinePair("SFX_ANISO_HAIR") == nullptr);
    e->setModel(Effect::GGX);
    e->setAnisotropyRotation(0.5f);
    osg::Vec2 rotation;
    REQUIRE(e->getEffectStateSet()->getUniform("sfx_ggxRotation")->get(rotation));
    CHECK(rotation.x() == Approx(std::cos(0.5)));
    CHECK(rotation.y() == Approx(std::sin(0.5)));
}

TEST_CASE("the models' bad values: one message each and a safe value", "[AnisotropicEffect][models]")
{
    osg::ref_ptr<Effect> e = new Effect;
    {
        test::NotifyCapture capture;
        e->setModel(Effect::Model(11));
        CHECK(e->getModel() == Effect::STRAND);
        CHECK(messages(capture) == 1);
    }
    {
        test::NotifyCapture capture;
        e->setRoughness(std::nanf(""));
        CHECK(e->getRoughness() == Approx(0.4f));
        e->setAnisotropyStrength(-3.0f);
        CHECK(e->getAnisotropyStrength() == -1.0f);
        e->setWardRoughnessX(0.0f);
        CHECK(e->getWardRoughnessX() == Approx(0.0001f));
        CHECK(messages(capture) == 3);
    }
}
