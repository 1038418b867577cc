/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField under OSMesa. The probe mode draws each object's root and top
 * vertex as points at known pixels of an RGBA32F target, carrying their
 * offset from the stored root: compared with the CPU reference in double
 * for each sine method, within that method's stated error.
 */
#include "GrassFieldProbe.h"
#include "GrassScene.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Material>
#include <osg/ShapeDrawable>
#include <osgDB/ReadFile>

#include <algorithm>
#include <atomic>
#include <cmath>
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

} // namespace

TEST_CASE("roots never move, tops follow the CPU wind within each sine method's error", "[render][GrassField]")
{
    const GrassField::SineMethod method = GENERATE(GrassField::NATIVE_SINE, GrassField::TAYLOR, GrassField::POLYNOMIAL);
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    osg::ref_ptr<GrassField> field = smallField();
    field->setSineMethod(method);
    double amplitudes = 0.0;
    for (const GrassField::Wave& w : field->getWaves()) amplitudes += std::fabs(w.amplitude);
    // A sine off by e moves the sway s (the bend's sine) by at most ds = e * sum|a| * strength; the top,
    // (s, sqrt(1 - s^2)) times the height, moves by ds / sqrt(1 - s^2) of it, s at most sum|a| * strength
    // (+ ds); plus float rounding of the spatial phase over a 70 m field (about 1e-5 rad).
    const double swayError =
        GrassField::sineMethodError(method, field->getTaylorOrder()) * amplitudes * field->getWindStrength();
    const double maxSway = std::min(0.985, amplitudes * field->getWindStrength() + swayError);
    const double bendError = swayError / std::sqrt(1.0 - maxSway * maxSway) + 2e-5;
    for (double t : {0.0, 0.8, 3.3})
    {
        const test::GrassProbe p = probeField(*field, t, mode);
        const double worstTop = test::worstTopError(*field, p, t);
        double worstRoot = 0.0, worstLength = 0.0;
        for (unsigned int i = 0; i < p.root.size(); ++i)
        {
            osg::Vec4 root, size;
            field->getObject(i, root, size);
            const double rootMoved = p.root[i].length();
            worstRoot = std::max(worstRoot, std::isfinite(rootMoved) ? rootMoved : 1e30);
            const double length = std::fabs(p.top[i].length() - size.y());
            worstLength = std::max(worstLength, std::isfinite(length) ? length : 1e30);
        }
        INFO("method " << int(method) << ", t = " << t << ": root moved " << worstRoot << ", top off by " << worstTop
                       << " of the height (bound " << bendError << "), |top| - height " << worstLength);
        CHECK(worstRoot == 0.0);
        CHECK(worstTop <= bendError);
        CHECK(worstLength < 1e-5);
    }
}

TEST_CASE("the field at t and at t + 1e7 s is the same within 1e-5", "[render][GrassField]")
{
    osg::ref_ptr<GrassField> field = smallField();
    for (double t : {0.5, 2.25})
    {
        const test::GrassProbe now = probeField(*field, t), later = probeField(*field, t + 1e7);
        double worst = 0.0;
        for (std::size_t i = 0; i < now.top.size(); ++i)
            worst = std::max(worst, double((now.top[i] - later.top[i]).length()));
        INFO("t = " << t << ": worst difference " << worst);
        CHECK(worst < 1e-5);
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
    const float expected = (128.0f / 255.0f) * (0.85f + 0.3f * size.z());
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
    osg::ref_ptr<GrassField> field = examples::createGrassScene(20000);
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

TEST_CASE("the grass example matches its golden, its .osgt renders the same", "[render][GrassField][golden]")
{
    offscreen::RenderSettings settings;
    settings.width = 200;
    settings.height = 150;
    settings.time = 2.0;
    settings.frameFromBound = false;
    settings.view = {osg::Vec3d(0, -14, 5), osg::Vec3d(0, 0, 0.4), osg::Vec3d(0, 0, 1)};
    osg::ref_ptr<osg::Image> built = test::renderOrFail(examples::createGrassScene().get(), settings);
    std::string report;
    const bool matched = test::matchesGolden(*built, "GrassField/field", test::Tolerance(), report);
    INFO(report);
    CHECK(matched);
    osg::ref_ptr<osg::Node> loaded = osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/grass.osgt");
    REQUIRE(loaded.valid());
    osg::ref_ptr<osg::Image> fromFile = test::renderOrFail(loaded.get(), settings);
    const test::Tolerance none = test::Tolerance::identical();
    CHECK(test::compareImages(*fromFile, *built, none).passed);
    settings.glMode = GLMode::Aliasing;
    osg::ref_ptr<osg::Image> aliasing = test::renderOrFail(examples::createGrassScene().get(), settings);
    test::Tolerance tight;
    tight.maxDelta = 2.0;
    tight.meanDelta = 0.05;
    CHECK(test::compareImages(*aliasing, *built, tight).passed);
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
    osg::ref_ptr<GrassField> field = examples::createGrassScene(8000);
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
