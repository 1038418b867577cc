/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The reference scene rendered under OSMesa in both GL modes and probed
 * against a CPU evaluation of the same Lambert model with GLM: rays through
 * pixel centres hit the analytic sphere, whose normal gives N.L. The mesh is a
 * 128x64 UV sphere; its facets are within 3e-4 of the sphere, far below 1/255.
 */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"
#include "TestShaders.h"

#include <offscreen/OffscreenRenderer.h>

#include <catch2/catch.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <osg/Geode>

#include <algorithm>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::PixelFormat;

namespace {

const scenes::DiffuseSphereParameters kSphere;
// From the side, so the probes see both the lit face and the terminator.
const glm::dvec3 kEye(4.0, -3.5, 1.5);
const glm::dvec3 kCenter(0.0, 0.0, 0.0);
const glm::dvec3 kUp(0.0, 0.0, 1.0);
const double kFovy = 30.0;
const int kSize = 160;

glm::dvec3 toGlm(const osg::Vec3& v)
{
    return glm::dvec3(v.x(), v.y(), v.z());
}

offscreen::RenderSettings probeSettings(GLMode mode, PixelFormat format = PixelFormat::RGBA8)
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.glMode = mode;
    settings.pixelFormat = format;
    settings.frameFromBound = false;
    settings.view = {osg::Vec3d(kEye.x, kEye.y, kEye.z), osg::Vec3d(kCenter.x, kCenter.y, kCenter.z),
                     osg::Vec3d(kUp.x, kUp.y, kUp.z)};
    settings.fovy = kFovy;
    return settings;
}

// What the pixel centre (x, y) sees, computed on the CPU: the Lambert colour,
// or nothing when the ray misses. `facing` is N.V at the hit.
struct Expected
{
    bool hit = false;
    glm::dvec3 colour;
    double facing = 0.0;
};

Expected shadePixel(int x, int y)
{
    const glm::dmat4 view = glm::lookAt(kEye, kCenter, kUp);
    const glm::dmat4 projection = glm::perspective(glm::radians(kFovy), 1.0, 0.1, 100.0);
    const glm::dmat4 inverse = glm::inverse(projection * view);
    const glm::dvec2 ndc((x + 0.5) / kSize * 2.0 - 1.0, (y + 0.5) / kSize * 2.0 - 1.0);
    glm::dvec4 farPoint = inverse * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 direction = glm::normalize(glm::dvec3(farPoint) / farPoint.w - kEye);

    const glm::dvec3 c = toGlm(kSphere.center);
    const double r = kSphere.radius;
    const glm::dvec3 oc = kEye - c;
    const double b = glm::dot(oc, direction);
    const double disc = b * b - (glm::dot(oc, oc) - r * r);
    Expected e;
    if (disc <= 0.0) return e;
    const double t = -b - std::sqrt(disc);
    const glm::dvec3 normal = glm::normalize(kEye + t * direction - c);
    const glm::dvec3 light = glm::normalize(toGlm(kSphere.lightDirection));
    const double lambert = std::max(glm::dot(normal, light), 0.0);
    e.hit = true;
    e.facing = -glm::dot(normal, direction);
    e.colour = glm::clamp(toGlm(osg::Vec3(kSphere.ambient.r(), kSphere.ambient.g(), kSphere.ambient.b())) +
                              toGlm(osg::Vec3(kSphere.diffuse.r(), kSphere.diffuse.g(), kSphere.diffuse.b())) * lambert,
                          0.0, 1.0);
    return e;
}

struct ProbePoint
{
    int x, y;
    Expected expected;
};

// Pixels on a 12-pixel grid whose ray meets the sphere well inside its
// silhouette (N.V > 0.35, where a pixel's footprint varies little).
std::vector<ProbePoint> probePoints()
{
    std::vector<ProbePoint> points;
    for (int y = 6; y < kSize; y += 12)
        for (int x = 6; x < kSize; x += 12)
        {
            const Expected e = shadePixel(x, y);
            if (e.hit && e.facing > 0.35) points.push_back({x, y, e});
        }
    return points;
}

using test::renderOrFail;

} // namespace

TEST_CASE("the diffuse sphere matches the CPU Lambert reference in both GL modes", "[render][DiffuseSphere]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO("GL mode " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing"));
    osg::ref_ptr<osg::Node> scene = scenes::createDiffuseSphere(kSphere);
    osg::ref_ptr<osg::Image> image = renderOrFail(scene.get(), probeSettings(mode));

    const std::vector<ProbePoint> points = probePoints();
    REQUIRE(points.size() >= 20);
    int lit = 0, unlit = 0;
    for (const ProbePoint& p : points)
    {
        const osg::Vec4 expected(p.expected.colour.r, p.expected.colour.g, p.expected.colour.b, 1.0f);
        const test::Probe result = test::probe(*image, p.x, p.y, expected);
        INFO("pixel (" << p.x << ", " << p.y << ") expected (" << expected.r() << ", " << expected.g() << ", "
                       << expected.b() << "): " << result.summary());
        CHECK(result.passed);
        (p.expected.colour.r > kSphere.ambient.r() + 0.01 ? lit : unlit)++;
    }
    CHECK(lit >= 5);   // the probes see the lit side ...
    CHECK(unlit >= 3); // ... and the side only the ambient term reaches

    for (const auto& corner : {std::make_pair(0, 0), std::make_pair(kSize - 1, 0), std::make_pair(0, kSize - 1),
                               std::make_pair(kSize - 1, kSize - 1)})
    {
        INFO("corner (" << corner.first << ", " << corner.second << ")");
        REQUIRE_FALSE(shadePixel(corner.first, corner.second).hit);
        CHECK(test::probe(*image, corner.first, corner.second, osg::Vec4(0, 0, 0, 1), 0.0).passed);
    }
}

TEST_CASE("compatibility and aliasing modes render the same sphere", "[render][DiffuseSphere]")
{
    osg::ref_ptr<osg::Node> scene = scenes::createDiffuseSphere(kSphere);
    osg::ref_ptr<osg::Image> compat = renderOrFail(scene.get(), probeSettings(GLMode::Compatibility));
    osg::ref_ptr<osg::Image> aliasing = renderOrFail(scene.get(), probeSettings(GLMode::Aliasing));
    test::Tolerance exact;
    exact.maxDelta = 1.0; // the same program and inputs: at most a rounding step apart
    exact.meanDelta = 0.05;
    exact.maxFractionOver = 0.0;
    const test::Comparison c = test::compareImages(*aliasing, *compat, exact);
    INFO(c.summary());
    CHECK(c.passed);
}

TEST_CASE("the diffuse sphere matches its reviewed golden image", "[render][DiffuseSphere][golden]")
{
    // Default framing (the bound, as osgviewer's home), 128x128, compatibility mode.
    offscreen::RenderSettings settings;
    settings.width = settings.height = 128;
    osg::ref_ptr<osg::Image> image = renderOrFail(scenes::createDiffuseSphere(kSphere).get(), settings);
    std::string report;
    const bool matched = test::matchesGolden(*image, "DiffuseSphere/sphere", test::Tolerance(), report);
    INFO(report);
    CHECK(matched);
}

TEST_CASE("a float render of the sphere is finite and unquantised", "[render][DiffuseSphere][RGBA32F]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    osg::ref_ptr<osg::Image> image =
        renderOrFail(scenes::createDiffuseSphere(kSphere).get(), probeSettings(mode, PixelFormat::RGBA32F));
    REQUIRE(image->getDataType() == GLenum(GL_FLOAT));
    const test::NonFiniteScan scan = test::scanNonFinite(*image);
    CHECK(scan.clean());

    // Without 8-bit rounding the render is within 0.5/255 of the reference.
    for (const ProbePoint& p : probePoints())
    {
        const osg::Vec4 expected(p.expected.colour.r, p.expected.colour.g, p.expected.colour.b, 1.0f);
        const test::Probe result = test::probe(*image, p.x, p.y, expected, 0.5 / 255.0);
        INFO("pixel (" << p.x << ", " << p.y << "): " << result.summary());
        CHECK(result.passed);
    }
}

TEST_CASE("the non-finite scan catches NaN and Inf written by a shader", "[render][RGBA32F]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 1.0f, 32, 16).get());
    osg::StateSet* stateSet = geode->getOrCreateStateSet();
    stateSet->setAttributeAndModes(test::createTestProgram("Passthrough.vert", "NonFinite.frag").get());
    stateSet->addUniform(new osg::Uniform("sfx_zero", 0.0f));

    osg::ref_ptr<osg::Image> image = renderOrFail(geode.get(), probeSettings(mode, PixelFormat::RGBA32F));
    const test::NonFiniteScan scan = test::scanNonFinite(*image);
    // The sphere covers about a quarter of the image; every covered texel holds (NaN, Inf).
    CHECK(scan.nanTexels > kSize * kSize / 8);
    CHECK(scan.infTexels == scan.nanTexels);
    CHECK(test::pixelAt(*image, 0, 0) == osg::Vec4(0, 0, 0, 1)); // the background stays finite
}
