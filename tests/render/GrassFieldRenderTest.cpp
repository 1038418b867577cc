/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField under OSMesa. The probe mode draws each object's root and top
 * vertex as points at known pixels of an RGBA32F target, carrying their
 * offset from the stored root: compared with the CPU reference in double
 * for each sine method, within that method's stated error.
 */
#include "GrassFieldProbe.h"
#include "GrassScene.h"
#include "GrassWindReference.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osgDB/ReadFile>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::PixelFormat;

namespace {

test::GrassProbe probeField(GrassField& field, double time, GLMode mode = GLMode::Compatibility)
{
    test::GrassProbe p;
    std::string error;
    const bool rendered = test::probeGrass(field, time, mode, p, error);
    INFO("probe render: " << error);
    REQUIRE(rendered);
    REQUIRE(p.offset.size() == field.getNumObjects());
    return p;
}

osg::ref_ptr<GrassField> smallField()
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(800);
    f->setAreaMin(osg::Vec2(-30, -20));
    f->setAreaMax(osg::Vec2(40, 25));
    f->setWindStrength(1.5f);
    return f;
}

// The largest error of a sine method on [-pi, pi], as each method's own theory bounds it (not as the
// library computes it): GLSL's float sin, a few ulp (8 ulp of 1, 2^-20); the Taylor polynomial of odd
// order n, its Lagrange remainder pi^(n+2) / (n+2)!; the polynomial forced to zero at +-pi, the error
// GrassField.h states for it, 4.0e-4.
double sineBound(GrassField::SineMethod method, int order)
{
    switch (method)
    {
    case GrassField::NATIVE_SINE:
        return std::ldexp(1.0, -20);
    case GrassField::TAYLOR:
    {
        double bound = 1.0;
        for (int k = 1; k <= order + 2; ++k) bound *= osg::PI / k;
        return bound;
    }
    case GrassField::POLYNOMIAL:
    default:
        return 4.0e-4;
    }
}

// How far a top may be from the wind in double, as a fraction of the blade's height. Each wave's sine
// is off by the method's error plus the float rounding of its argument, which the shader forms as the
// wrapped phase minus 2 pi / wavelength times d . p and wraps again: four roundings of at most
// 2^-24 (pi + 2 pi / wavelength |d . p|). Summed over the waves with their amplitudes and the strength,
// that is the sway's error ds; the top, (s, sqrt(1 - s^2)) times the height, moves by at most
// ds / sqrt(1 - s^2) with s the largest sway the field reaches (+ ds).
double topTolerance(GrassField& field)
{
    double along = 0.0;
    for (unsigned int i = 0; i < field.getNumObjects(); ++i)
    {
        osg::Vec4 root, size;
        field.getObject(i, root, size);
        along = std::max(along, double(std::fabs(root.x()) + std::fabs(root.y())));
    }
    const test::GrassWindReference wind(field);
    double swayError = 0.0;
    for (const GrassField::Wave& w : field.getWaves())
    {
        const double argument = 4.0 * std::ldexp(1.0, -24) * (osg::PI + 2.0 * osg::PI / w.wavelength * along);
        swayError += std::fabs(w.amplitude) * (sineBound(field.getSineMethod(), field.getTaylorOrder()) + argument);
    }
    swayError *= field.getWindStrength();
    const double s = std::min(test::GrassWindReference::maxSway(), wind.reach() + swayError);
    return swayError / std::sqrt(1.0 - s * s) + 1e-6;
}

// An object's tint from its index, as GrassField documents it: Fibonacci hashing, the top 24 bits of
// the index times 2^32 / golden ratio (0x9E3779B1), over 2^24.
double documentedTint(unsigned int index)
{
    return double((std::uint32_t(index) * 0x9E3779B1u) >> 8) / 16777216.0;
}

// Checks every probed object of `field` at `time`: its root stays, its top follows the wind reference,
// the corners are where the two quads put them (the first along (cos r, sin r), the second turned by
// 90 degrees, half a width either side), and its brightness is 0.85 + 0.3 tint.
void checkProbe(GrassField& field, const test::GrassProbe& p, double time, double tolerance)
{
    const test::GrassWindReference wind(field);
    double worstRoot = 0.0, worstTop = 0.0, worstCorner = 0.0, worstBrightness = 0.0;
    for (unsigned int i = 0; i < p.offset.size(); ++i)
    {
        osg::Vec4 root, size;
        field.getObject(i, root, size);
        const double c = root.w(), s = size.w(), width = size.x(), height = size.y();
        const osg::Vec3d top = wind.topOffset(height, root.x(), root.y(), time);
        const osg::Vec3d cornerA = osg::Vec3d(c, s, 0.0) * (-0.5 * width);
        const osg::Vec3d cornerB = osg::Vec3d(-s, c, 0.0) * (0.5 * width) + top;
        auto off = [](const osg::Vec3& got, const osg::Vec3d& expected, double scale) {
            const double d = (osg::Vec3d(got) - expected).length() / scale;
            return std::isfinite(d) ? d : 1e30;
        };
        worstRoot = std::max(worstRoot, off(p.root(i), osg::Vec3d(), 1.0));
        worstTop = std::max(worstTop, off(p.top(i), top, height));
        worstCorner =
            std::max({worstCorner, off(p.offset[i][2], cornerA, height), off(p.offset[i][3], cornerB, height)});
        const double b = std::fabs(p.brightness[i] - (0.85 + 0.3 * documentedTint(i)));
        worstBrightness = std::max(worstBrightness, std::isfinite(b) ? b : 1e30);
    }
    INFO("t = " << time << " s: root moved " << worstRoot << ", top off by " << worstTop << " and corners by "
                << worstCorner << " of the height (bound " << tolerance << "), brightness off by " << worstBrightness);
    CHECK(worstRoot == 0.0);
    CHECK(worstTop <= tolerance);
    // The corners add the rotation, quantised in the record, computed here in double: float rounding only.
    CHECK(worstCorner <= tolerance + 1e-5);
    CHECK(worstBrightness <= 1e-6);
}

} // namespace

TEST_CASE("roots stay, tops and corners follow the documented wind and shape, per sine method", "[render][GrassField]")
{
    const GrassField::SineMethod method = GENERATE(GrassField::NATIVE_SINE, GrassField::TAYLOR, GrassField::POLYNOMIAL);
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    osg::ref_ptr<GrassField> field = smallField();
    field->setSineMethod(method);
    const double tolerance = topTolerance(*field);
    INFO("method " << int(method) << ", mode " << int(mode));
    // Times not exact in float among them: a phase wrapped in float loses 0.3 s at 1e7 s.
    for (double t : {0.0, 0.8, 3.3, 123456.7, 1e7 + 0.3}) checkProbe(*field, probeField(*field, t, mode), t, tolerance);
}

TEST_CASE("at wind strength 4 the sway stops at the documented 0.985, within the field's bound", "[render][GrassField]")
{
    osg::ref_ptr<GrassField> field = smallField();
    field->setWindStrength(4.0f);
    field->setGroundHeight(-2.5f);
    const double tolerance = topTolerance(*field);
    const test::GrassWindReference wind(*field);
    const osg::BoundingSphere bound = field->getBound();
    for (double t : {0.4, 2.1})
    {
        const test::GrassProbe p = probeField(*field, t);
        checkProbe(*field, p, t, tolerance);
        unsigned int clamped = 0, outside = 0;
        for (unsigned int i = 0; i < p.offset.size(); ++i)
        {
            osg::Vec4 root, size;
            field->getObject(i, root, size);
            clamped += std::fabs(wind.sway(root.x(), root.y(), t)) == test::GrassWindReference::maxSway();
            // The bound holds every probed point of every blade.
            for (const osg::Vec3& offset : p.offset[i])
                outside +=
                    (osg::Vec3(root.x(), root.y(), root.z()) + offset - bound.center()).length() > bound.radius();
        }
        INFO("t = " << t << ": " << clamped << " of " << p.offset.size() << " objects at the clamp, " << outside
                    << " points outside the bound");
        CHECK(clamped > p.offset.size() / 10);
        CHECK(outside == 0);
    }
}

namespace {

// Counts the draws of each tile: a tile that is culled is never drawn.
class CountingDraw : public osg::Drawable::DrawCallback
{
public:
    explicit CountingDraw(std::atomic<int>& counter) : _counter(counter) {}
    void drawImplementation(osg::RenderInfo& info, const osg::Drawable* drawable) const override
    {
        ++_counter;
        drawable->drawImplementation(info);
    }

private:
    std::atomic<int>& _counter;
};

} // namespace

TEST_CASE("a camera that sees one corner draws only the tiles it sees", "[render][GrassField]")
{
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setCount(4000);
    field->setTileSize(5.0f); // 20 m x 20 m: 4 x 4 tiles
    REQUIRE(field->getNumTiles() == 16);
    std::atomic<int> draws{0};
    for (unsigned int t = 0; t < field->getNumTiles(); ++t)
        field->getTileGeometry(t)->setDrawCallback(new CountingDraw(draws));

    offscreen::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.warmupFrames = 0;
    settings.frameFromBound = false;
    // Straight down onto the corner tile (x, y in [5, 10]) from 3 m up with a 30 degree view:
    // the view's footprint is 1.6 m across, well inside that tile and its grown bound.
    settings.view = {osg::Vec3d(7.5, 7.5, 3.0), osg::Vec3d(7.5, 7.5, 0.0), osg::Vec3d(0, 1, 0)};
    test::renderOrFail(field.get(), settings);
    INFO("tiles drawn in one frame: " << draws.load());
    CHECK(draws.load() == 1);

    draws = 0;
    settings.frameFromBound = true; // the whole field
    test::renderOrFail(field.get(), settings);
    CHECK(draws.load() == 16);
}

TEST_CASE("a blended object is drawn once", "[render][GrassField]")
{
    // Nothing else may be drawn over a lone object: blended at alpha 0.5 over black, one layer gives
    // 0.5 c, a second one over it 0.75 c. (That each drawable draws 8 vertices per object of its own,
    // not the shared template's length, the unit tests count.)
    osg::ref_ptr<osg::Image> halfWhite = new osg::Image;
    halfWhite->allocateImage(4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    std::fill(halfWhite->data(), halfWhite->data() + halfWhite->getTotalSizeInBytes(), 255);
    for (unsigned int i = 0; i < 16; ++i) halfWhite->data()[4 * i + 3] = 128;
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setCount(1);
    field->setAreaMin(osg::Vec2(-0.01f, -0.01f));
    field->setAreaMax(osg::Vec2(0.01f, 0.01f));
    field->setWidthRange(osg::Vec2(1.0f, 1.0f));
    field->setHeightRange(osg::Vec2(1.0f, 1.0f));
    field->setRandomRotation(false); // quads in the xz and yz planes
    field->setWindStrength(0.0f);
    field->setColorShift(0.0f);
    field->setGroundMode(GrassField::GROUND_OFF);
    field->setGrassImage(halfWhite.get());
    field->setTransparency(GrassField::SORTED_BLEND);
    REQUIRE(field->getNumObjects() == 1);
    osg::Vec4 root, size;
    field->getObject(0, root, size);

    // Facing the xz quad; the yz quad is edge-on (its plane holds the eye).
    offscreen::RenderSettings settings;
    settings.width = settings.height = 48;
    settings.frameFromBound = false;
    settings.headlight = false;
    settings.view = {osg::Vec3d(root.x(), root.y() - 4.0, 0.5), osg::Vec3d(root.x(), root.y(), 0.5),
                     osg::Vec3d(0, 0, 1)};
    osg::ref_ptr<osg::Image> image = test::renderOrFail(field.get(), settings);
    const float expected = float((128.0 / 255.0) * (0.85 + 0.3 * documentedTint(0)));
    int covered = 0, wrong = 0;
    float brightest = 0.0f;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x)
        {
            const float r = test::pixelAt(*image, x, y).r();
            if (r < 1.0f / 255.0f) continue;
            ++covered;
            brightest = std::max(brightest, r);
            wrong += std::fabs(r - expected) > 2.0f / 255.0f;
        }
    INFO("covered " << covered << ", off by more than 2/255: " << wrong << ", brightest " << brightest * 255.0f
                    << " against " << expected * 255.0f << " (/255)");
    CHECK(covered > 300); // the 1 m quad at 4 m with a 30 degree view: about 500 pixels
    CHECK(wrong == 0);
}

TEST_CASE("a far field keeps its grass: coverage-preserving mipmaps", "[render][GrassField]")
{
    // 250 m away a pixel spans about 1 m and a blade less than half of it: the blade texture is read
    // from its smallest mipmap levels, where box-filtered alpha falls below the cut-off everywhere.
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setCount(20000);
    field->setAreaMin(osg::Vec2(-18, -18));
    field->setAreaMax(osg::Vec2(18, 18));
    field->setGroundMode(GrassField::GROUND_OFF);
    field->setWindStrength(0.0f);
    offscreen::RenderSettings settings;
    settings.width = settings.height = 128;
    settings.frameFromBound = false;
    const double e = osg::DegreesToRadians(30.0);
    settings.view = {osg::Vec3d(0, -250 * std::cos(e), 250 * std::sin(e)), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)};
    osg::ref_ptr<osg::Image> image = test::renderOrFail(field.get(), settings);
    // The area's footprint on screen, from the camera alone (shoelace over its projected corners).
    const osg::Matrixd toWindow = osg::Matrixd::lookAt(settings.view.eye, settings.view.center, settings.view.up) *
                                  osg::Matrixd::perspective(settings.fovy, 1.0, 1.0, 1000.0) *
                                  osg::Matrixd::translate(1, 1, 1) * osg::Matrixd::scale(64, 64, 0.5);
    std::vector<osg::Vec3d> corners;
    for (const osg::Vec2d& c : {osg::Vec2d(-18, -18), osg::Vec2d(18, -18), osg::Vec2d(18, 18), osg::Vec2d(-18, 18)})
        corners.push_back(osg::Vec3d(c.x(), c.y(), 0.0) * toWindow);
    double footprint = 0.0;
    for (std::size_t i = 0; i < 4; ++i)
        footprint += corners[i].x() * corners[(i + 1) % 4].y() - corners[(i + 1) % 4].x() * corners[i].y();
    footprint = std::fabs(footprint) / 2.0;
    int grass = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) grass += test::pixelAt(*image, x, y).g() > 0.1f;
    INFO("grass pixels " << grass << " of a " << footprint << "-pixel footprint");
    CHECK(footprint > 100.0);
    CHECK(grass >= 0.3 * footprint);
    CHECK(grass <= 1.1 * footprint + 30); // and nowhere else
}

TEST_CASE("grass and ground depth-test correctly against an opaque object", "[render][GrassField]")
{
    osg::ref_ptr<GrassField> field = scenes::createGrassScene(20000);
    field->setWindStrength(0.0f);
    osg::ref_ptr<osg::Geode> post = new osg::Geode;
    // A red post, 0.4 m square and 2 m tall, standing in the grass.
    post->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(0, 0, 1.0f), 0.4f, 0.4f, 2.0f)));
    osg::ref_ptr<osg::Material> red = new osg::Material;
    red->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(1, 0, 0, 1));
    red->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.3f, 0, 0, 1));
    post->getOrCreateStateSet()->setAttributeAndModes(red.get());
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(field.get());
    root->addChild(post.get());

    offscreen::RenderSettings settings;
    settings.width = settings.height = 96;
    settings.frameFromBound = false;
    settings.fovy = 20.0;
    settings.view = {osg::Vec3d(0, -6, 1.4), osg::Vec3d(0, 0, 1.0), osg::Vec3d(0, 0, 1)};
    osg::ref_ptr<osg::Image> image = test::renderOrFail(root.get(), settings);
    auto isRed = [](const osg::Vec4& c) { return c.r() > 0.3f && c.g() < 0.15f && c.b() < 0.15f; };
    auto isGreen = [](const osg::Vec4& c) { return c.g() > c.r() && c.g() > 0.2f; };

    // High on the post, above every blade: red, though grass behind it is drawn too.
    int redHigh = 0, greenLowOnPost = 0;
    for (int x = 44; x <= 51; ++x)
    {
        redHigh += isRed(test::pixelAt(*image, x, 80));
        // Low on the post, blades in front of it cover parts of it.
        greenLowOnPost += isGreen(test::pixelAt(*image, x, 4));
    }
    INFO("red pixels high on the post " << redHigh << ", grass pixels low on it " << greenLowOnPost);
    CHECK(redHigh == 8);
    CHECK(greenLowOnPost >= 1);
    CHECK(isGreen(test::pixelAt(*image, 10, 20))); // the field itself
}

namespace {

offscreen::RenderSettings exampleView()
{
    offscreen::RenderSettings settings;
    settings.width = 200;
    settings.height = 150;
    settings.time = 2.0;
    settings.frameFromBound = false;
    settings.view = {osg::Vec3d(0, -14, 5), osg::Vec3d(0, 0, 0.4), osg::Vec3d(0, 0, 1)};
    return settings;
}

} // namespace

TEST_CASE("the grass example matches its golden", "[render][GrassField][golden]")
{
    osg::ref_ptr<osg::Image> built = test::renderOrFail(scenes::createGrassScene().get(), exampleView());
    std::string report;
    const bool matched = test::matchesGolden(*built, "GrassField/field", test::Tolerance(), report);
    INFO(report);
    CHECK(matched);
}

TEST_CASE("the grass example renders alike from its .osgt and in both GL modes", "[render][GrassField]")
{
    offscreen::RenderSettings settings = exampleView();
    osg::ref_ptr<osg::Image> built = test::renderOrFail(scenes::createGrassScene().get(), settings);
    // The file is the example field under a tilt for osgviewer's home view: the same field drawn
    // under the same transform.
    osg::ref_ptr<osg::Node> loaded = osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/grass.osgt");
    REQUIRE(loaded.valid());
    osg::ref_ptr<osg::MatrixTransform> tilt = dynamic_cast<osg::MatrixTransform*>(loaded.get());
    REQUIRE(tilt.valid());
    REQUIRE(tilt->getNumChildren() == 1);
    REQUIRE(dynamic_cast<GrassField*>(tilt->getChild(0)) != nullptr);
    osg::ref_ptr<osg::MatrixTransform> builtTilted = new osg::MatrixTransform(tilt->getMatrix());
    builtTilted->addChild(scenes::createGrassScene().get());
    osg::ref_ptr<osg::Image> fromFile = test::renderOrFail(loaded.get(), settings);
    osg::ref_ptr<osg::Image> builtUnderTilt = test::renderOrFail(builtTilted.get(), settings);
    CHECK(test::compareImages(*fromFile, *builtUnderTilt, test::Tolerance::identical()).passed);
    settings.glMode = GLMode::Aliasing;
    osg::ref_ptr<osg::Image> aliasing = test::renderOrFail(scenes::createGrassScene().get(), settings);
    test::Tolerance tight;
    tight.maxDelta = 2.0;
    tight.meanDelta = 0.05;
    CHECK(test::compareImages(*aliasing, *built, tight).passed);
}

TEST_CASE("the grass file is seen as a field from osgviewer's home position", "[render][GrassField]")
{
    // osgviewer's home position looks along +y from the bound's centre: an untilted z-up field is
    // edge-on there, a strip a few pixels high: 1.7% of the frame green, measured; the tilted file 16%.
    auto greenShare = [](const osg::Image& image) {
        int green = 0;
        for (int y = 0; y < image.t(); ++y)
            for (int x = 0; x < image.s(); ++x)
            {
                const osg::Vec4 c = test::pixelAt(image, x, y);
                green += c.g() > c.r() + 0.05f && c.g() > c.b() + 0.05f;
            }
        return double(green) / (image.s() * image.t());
    };
    offscreen::RenderSettings settings;
    settings.width = settings.height = 128;
    settings.time = 2.0;
    osg::ref_ptr<osg::Node> loaded = osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/grass.osgt");
    REQUIRE(loaded.valid());
    const double share = greenShare(*test::renderOrFail(loaded.get(), settings));
    const double edgeOn = greenShare(*test::renderOrFail(scenes::createGrassScene().get(), settings));
    INFO("green share from the home position: file " << share << ", untilted field " << edgeOn);
    CHECK(edgeOn < 0.05);
    CHECK(share > 0.12);
}

TEST_CASE("far grass fades or thins out", "[render][GrassField]")
{
    auto render = [](GrassField& field) {
        offscreen::RenderSettings settings;
        settings.width = 128;
        settings.height = 64;
        settings.frameFromBound = false;
        settings.fovy = 40.0;
        settings.headlight = false;
        settings.view = {osg::Vec3d(0, -12, 5), osg::Vec3d(0, 3, 0), osg::Vec3d(0, 0, 1)};
        return test::renderOrFail(&field, settings);
    };
    // The camera looks down the field: grass beyond 14 m is gone when faded.
    auto covered = [](const osg::Image& image) {
        int count = 0;
        for (int y = 0; y < image.t(); ++y)
            for (int x = 0; x < image.s(); ++x)
            {
                const osg::Vec4 c = test::pixelAt(image, x, y);
                count += c.g() > c.r() && c.g() > 0.1f;
            }
        return count;
    };
    osg::ref_ptr<GrassField> field = scenes::createGrassScene(8000);
    field->setGroundMode(GrassField::GROUND_OFF);
    field->setWindStrength(0.0f);
    const int all = covered(*render(*field));
    field->setFadeRange(osg::Vec2(6.0f, 14.0f));
    osg::ref_ptr<osg::Image> fadedImage = render(*field);
    const int faded = covered(*fadedImage);
    field->setThinning(true);
    osg::ref_ptr<osg::Image> thinnedImage = render(*field);
    const int thinned = covered(*thinnedImage);
    INFO("grass pixels: all " << all << ", faded " << faded << ", thinned " << thinned);
    CHECK(faded < all * 3 / 4);
    CHECK(thinned < all * 3 / 4);
    CHECK(thinned > all / 5); // the near grass stays
    // Thinning drops whole objects instead of fading them: not the faded frame again.
    CHECK_FALSE(test::compareImages(*thinnedImage, *fadedImage, test::Tolerance::identical()).passed);
}

namespace {

// One blade, 1 m wide and tall, not rotated, alone at the origin, with a flat texture: quad 0 spans x,
// quad 1 (edge-on to a camera on the -y side) spans y. Seen from `distance` m along -y at half height.
struct LoneBlade
{
    osg::ref_ptr<GrassField> field;
    osg::Vec3d root, eye;
};

LoneBlade loneBlade(const osg::Vec4ub& texel, double distance)
{
    osg::ref_ptr<osg::Image> flat = new osg::Image;
    flat->allocateImage(4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (unsigned int i = 0; i < 16; ++i) std::copy(texel.ptr(), texel.ptr() + 4, flat->data() + 4 * i);
    LoneBlade b;
    b.field = new GrassField;
    GrassField& f = *b.field;
    f.setCount(1);
    f.setAreaMin(osg::Vec2(-0.01f, -0.01f));
    f.setAreaMax(osg::Vec2(0.01f, 0.01f));
    f.setWidthRange(osg::Vec2(1.0f, 1.0f));
    f.setHeightRange(osg::Vec2(1.0f, 1.0f));
    f.setRandomRotation(false);
    f.setGroundMode(GrassField::GROUND_OFF);
    f.setGrassImage(flat.get());
    REQUIRE(f.getNumObjects() == 1);
    osg::Vec4 root, size;
    f.getObject(0, root, size);
    b.root = osg::Vec3d(root.x(), root.y(), root.z());
    b.eye = b.root + osg::Vec3d(0.0, -distance, 0.5);
    return b;
}

offscreen::RenderSettings bladeView(const LoneBlade& b)
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = 96;
    settings.frameFromBound = false;
    settings.headlight = false;
    settings.fovy = 40.0;
    settings.view = {b.eye, b.root + osg::Vec3d(0, 0, 0.5), osg::Vec3d(0, 0, 1)};
    return settings;
}

// Where the ray through pixel (x, y) meets quad 0 of a blade whose top is at `top` from its root:
// false unless well inside it (2 cm from its edges) and clear of the edge-on quad 1 (6 cm).
bool onFirstQuad(const offscreen::RenderSettings& settings, const LoneBlade& b, const osg::Vec3d& top, int x, int y,
                 double& heightFraction)
{
    const osg::Matrixd view = osg::Matrixd::lookAt(settings.view.eye, settings.view.center, settings.view.up);
    const osg::Matrixd projection = osg::Matrixd::perspective(settings.fovy, 1.0, 0.1, 100.0);
    const osg::Matrixd inverse = osg::Matrixd::inverse(view * projection);
    const osg::Vec3d far =
        osg::Vec3d((x + 0.5) / settings.width * 2 - 1, (y + 0.5) / settings.height * 2 - 1, 1) * inverse;
    osg::Vec3d d = far - b.eye;
    d.normalize();
    const osg::Vec3d normal = osg::Vec3d(1, 0, 0) ^ top; // quad 0 spans x and the top
    const double lambda = ((b.root - b.eye) * normal) / (d * normal);
    const osg::Vec3d q = b.eye + d * lambda - b.root;
    heightFraction = (q * top) / top.length2();
    return std::fabs(q.x()) < 0.5 - 0.02 && std::fabs(q.x()) > 0.06 && heightFraction > 0.02 && heightFraction < 0.98;
}

} // namespace

TEST_CASE("a blade's colour: its texture times its brightness, turned towards straw by its bend",
          "[render][GrassField]")
{
    // Alpha 0.4 over a cut-off of 0.3: drawn only if the field's cut-off is the one used.
    LoneBlade b = loneBlade(osg::Vec4ub(90, 200, 60, 102), 3.0);
    GrassField& f = *b.field;
    f.setAlphaCutoff(0.3f);
    f.setColorShift(0.8f);
    f.setWindDirection(osg::Vec2(0, 1));
    f.setWindStrength(1.0f);
    GrassField::Wave still; // frequency 0: the same sway at every time
    still.amplitude = 0.6f, still.frequency = 0.0f, still.wavelength = 100.0f, still.phase = -1.2f;
    f.setWaves({still});
    const test::GrassWindReference wind(f);
    const double sway = wind.sway(b.root.x(), b.root.y(), 0.0);
    REQUIRE(sway < -0.5); // bent towards the camera: the shift must use the sway's size, not its sign
    const osg::Vec3d top = wind.topOffset(1.0, b.root.x(), b.root.y(), 0.0);
    const offscreen::RenderSettings settings = bladeView(b);
    osg::ref_ptr<osg::Image> image = test::renderOrFail(&f, settings);

    const double brightness = 0.85 + 0.3 * documentedTint(0);
    const osg::Vec3d base = osg::Vec3d(90, 200, 60) / 255.0 * brightness;
    // GrassField.frag: mix towards (g 0.95, g 0.85, b 0.4) by ColorShift times the sway at that height.
    const osg::Vec3d straw(base.y() * 0.95, base.y() * 0.85, base.z() * 0.4);
    int probes = 0;
    for (int y = 0; y < 96; y += 3)
        for (int x = 0; x < 96; x += 3)
        {
            double fraction = 0.0;
            if (!onFirstQuad(settings, b, top, x, y, fraction)) continue;
            const double shift = 0.8 * fraction * std::fabs(sway);
            const osg::Vec3d e = base + (straw - base) * shift;
            const test::Probe p = test::probe(*image, x, y, osg::Vec4(e.x(), e.y(), e.z(), 1.0f));
            INFO("pixel (" << x << ", " << y << ") at height fraction " << fraction << ": " << p.summary());
            CHECK(p.passed);
            ++probes;
        }
    CHECK(probes > 100);
}

TEST_CASE("far grass fades by the documented smoothstep of its root's distance, or is thinned whole",
          "[render][GrassField]")
{
    LoneBlade b = loneBlade(osg::Vec4ub(255, 255, 255, 255), 4.0);
    GrassField& f = *b.field;
    f.setWindStrength(0.0f);
    f.setColorShift(0.0f);
    const osg::Vec3d top(0, 0, 1);
    const double distance = (b.eye - b.root).length(), brightness = 0.85 + 0.3 * documentedTint(0);
    auto smoothstep = [](double e0, double e1, double x) {
        const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
        return t * t * (3 - 2 * t);
    };
    struct Case
    {
        const char* name;
        osg::Vec2 range;
        bool thinning;
        double expected; // the lit pixels' value
    };
    const double faded = 1.0 - smoothstep(3.0, 6.0, distance);
    const Case cases[] = {
        {"fading, blended over black: the colour times the fade", osg::Vec2(3, 6), false, brightness * faded},
        {"thinning within the range: this object (tint 0) stays whole", osg::Vec2(3, 6), true, brightness},
        {"thinning past the range: gone", osg::Vec2(1, 3), true, 0.0},
    };
    for (const Case& c : cases)
    {
        INFO(c.name << ": root at " << distance << " m, fade " << faded);
        f.setFadeRange(c.range);
        f.setThinning(c.thinning);
        f.setTransparency(c.thinning ? GrassField::ALPHA_TEST : GrassField::SORTED_BLEND);
        const offscreen::RenderSettings settings = bladeView(b);
        osg::ref_ptr<osg::Image> image = test::renderOrFail(&f, settings);
        int probes = 0;
        for (int y = 0; y < 96; y += 3)
            for (int x = 0; x < 96; x += 3)
            {
                double fraction = 0.0;
                if (!onFirstQuad(settings, b, top, x, y, fraction)) continue;
                const float e = float(c.expected);
                const test::Probe p = test::probe(*image, x, y, osg::Vec4(e, e, e, 1.0f));
                INFO("pixel (" << x << ", " << y << "): " << p.summary());
                CHECK(p.passed);
                ++probes;
            }
        CHECK(probes > 100);
    }
}

TEST_CASE("a field with every property changed draws the same frame after .osgt and .osgb",
          "[render][GrassField][serializer]")
{
    // Values exact in six decimal digits (what .osgt writes), the image inline, a ground model of its own.
    osg::ref_ptr<osg::Image> blades = new osg::Image;
    blades->allocateImage(8, 16, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 8; ++x)
        {
            unsigned char* p = blades->data(x, y);
            p[0] = 60, p[1] = (unsigned char)(120 + 8 * y), p[2] = 40, p[3] = (x + y) % 3 ? 255 : 0;
        }
    osg::ref_ptr<osg::Geometry> slope = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
    for (const osg::Vec3& c :
         {osg::Vec3(-4, -5, 0), osg::Vec3(6, -5, 0), osg::Vec3(6, 7, 1.5f), osg::Vec3(-4, 7, 1.5f)})
        corners->push_back(c);
    slope->setVertexArray(corners.get());
    slope->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
    osg::ref_ptr<osg::Geode> ground = new osg::Geode;
    ground->addDrawable(slope.get());

    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-3, -4));
    f->setAreaMax(osg::Vec2(5, 6));
    f->setGroundHeight(0.25f);
    f->setGroundNode(ground.get());
    f->setCount(600);
    f->setDensity(1.5f);
    f->setSeed(77);
    f->setWidthRange(osg::Vec2(0.25f, 0.5f));
    f->setHeightRange(osg::Vec2(0.5f, 1.5f));
    f->setRandomRotation(false);
    f->setGroundMode(GrassField::GROUND_ON);
    f->setGrassImage(blades.get());
    f->setColorShift(0.25f);
    f->setWindDirection(osg::Vec2(0.5f, 1));
    f->setWindStrength(2.0f);
    GrassField::Wave w, v;
    w.amplitude = 0.25f, w.frequency = 0.75f, w.wavelength = 3.5f, w.phase = 0.5f;
    v.amplitude = -0.125f, v.frequency = 1.5f, v.wavelength = 1.25f, v.phase = -2.25f;
    f->setWaves({w, v});
    f->setSineMethod(GrassField::TAYLOR);
    f->setTaylorOrder(9);
    f->setTransparency(GrassField::ALPHA_TO_COVERAGE);
    f->setAlphaCutoff(0.375f);
    f->setFadeRange(osg::Vec2(10, 20));
    f->setThinning(true);
    f->setTileSize(4.0f);
    offscreen::RenderSettings settings;
    settings.width = settings.height = 96;
    settings.time = 1.5;
    settings.glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    settings.frameFromBound = false;
    settings.view = {osg::Vec3d(1, -12, 6), osg::Vec3d(1, 1, 0.5), osg::Vec3d(0, 0, 1)};
    test::checkRoundTripsDrawTheSame(*f, settings);
}
