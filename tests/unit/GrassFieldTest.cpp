/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "EveryProperty.h"
#include "GrassWindReference.h"
#include "NotifyCapture.h"
#include "SerializerRoundTrip.h"
#include "TestGeometry.h"
#include "UniformSnapshot.h"

#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/TextureBuffer>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <vector>

using osgShaderFX::GrassField;
using osgShaderFX::test::NotifyCapture;
namespace test = osgShaderFX::test;
using osgShaderFX::test::quad;

namespace {

const double kPi = 3.14159265358979323846;

} // namespace

TEST_CASE("placement is deterministic for a seed and stays inside the area", "[GrassField]")
{
    osg::ref_ptr<GrassField> a = new GrassField, b = new GrassField, c = new GrassField;
    for (GrassField* f : {a.get(), b.get(), c.get()})
    {
        f->setCount(500);
        f->setAreaMin(osg::Vec2(2, -3));
        f->setAreaMax(osg::Vec2(12, 4));
        f->setGroundHeight(1.5f);
    }
    c->setSeed(2);
    REQUIRE(a->getNumObjects() == 500);
    bool allSame = true, anyDifferent = false;
    for (unsigned int i = 0; i < 500; ++i)
    {
        osg::Vec4 ra, sa, rb, sb, rc, sc;
        a->getObject(i, ra, sa);
        b->getObject(i, rb, sb);
        c->getObject(i, rc, sc);
        allSame = allSame && ra == rb && sa == sb;
        anyDifferent = anyDifferent || ra != rc;
        CHECK(ra.x() >= 2.0f);
        CHECK(ra.x() <= 12.0f);
        CHECK(ra.y() >= -3.0f);
        CHECK(ra.y() <= 4.0f);
        CHECK(ra.z() == 1.5f);
        CHECK(sa.x() >= 0.3f);
        CHECK(sa.x() <= 0.5f);
        CHECK(sa.y() >= 0.4f);
        CHECK(sa.y() <= 0.7f);
    }
    CHECK(allSame);
    CHECK(anyDifferent);

    // Across machines too: placement is the documented splitmix64 stream (integer arithmetic only),
    // re-implemented here from Vigna's reference, drawn per object as x, y, rotation, width, height, tint.
    // Every stored object must be one of these, once, its shape on the documented grid: the rotation's
    // cosine within half a step of 1022 over [-1, 1], width and height within half of 2047 steps.
    std::uint64_t state = 1ull * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
    auto unit = [&state]() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return float((z ^ (z >> 31)) >> 40) / 16777216.0f;
    };
    struct Drawn
    {
        float rotation, width, height;
        bool found = false;
    };
    std::map<std::pair<float, float>, Drawn> drawn;
    for (int i = 0; i < 500; ++i)
    {
        const float x = 2.0f + (12.0f - 2.0f) * unit(), y = -3.0f + (4.0f - -3.0f) * unit();
        Drawn d;
        d.rotation = 0.0f + (3.14159265358979f - 0.0f) * unit();
        d.width = 0.3f + (0.5f - 0.3f) * unit();
        d.height = 0.4f + (0.7f - 0.4f) * unit();
        unit(); // the tint's draw, kept so that placement stays as it was
        drawn[{x, y}] = d;
    }
    REQUIRE(drawn.size() == 500);
    unsigned int matched = 0;
    for (unsigned int i = 0; i < 500; ++i)
    {
        osg::Vec4 root, size;
        a->getObject(i, root, size);
        auto it = drawn.find({root.x(), root.y()});
        INFO("object " << i << " at " << root.x() << ", " << root.y());
        REQUIRE(it != drawn.end());
        CHECK_FALSE(it->second.found);
        it->second.found = true;
        ++matched;
        CHECK(root.w() == Approx(std::cos(it->second.rotation)).margin(1.0 / 1022.0 + 1e-6));
        CHECK(size.x() == Approx(it->second.width).margin(0.5 * 0.2 / 2047.0 + 1e-6));
        CHECK(size.y() == Approx(it->second.height).margin(0.5 * 0.3 / 2047.0 + 1e-6));
        const double cosineStep = (root.w() + 1.0) * 511.0; // on the grid itself
        CHECK(cosineStep == Approx(std::round(cosineStep)).margin(1e-3));
    }
    CHECK(matched == 500);
}

TEST_CASE("an object's shape is quantised within its ranges, their ends and a still rotation exact", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(2000);
    f->setWidthRange(osg::Vec2(0.25f, 0.25f)); // one width: every object's exactly
    f->setHeightRange(osg::Vec2(0.0f, 1.5f));
    f->setRandomRotation(false);
    float lowest = 10.0f, highest = -10.0f;
    for (unsigned int i = 0; i < f->getNumObjects(); ++i)
    {
        osg::Vec4 r, s;
        f->getObject(i, r, s);
        CHECK(r.w() == 1.0f); // no rotation: cos 1, sin 0, exactly
        CHECK(s.w() == 0.0f);
        CHECK(s.x() == 0.25f);
        CHECK(s.y() >= 0.0f);
        CHECK(s.y() <= 1.5f);
        // On the grid of 2047 steps of the range.
        const float steps = s.y() / (1.5f / 2047.0f);
        CHECK(steps == Approx(std::round(steps)).margin(1e-3));
        lowest = std::min(lowest, s.y()), highest = std::max(highest, s.y());
    }
    CHECK(lowest < 0.01f); // 2000 draws span the range
    CHECK(highest > 1.49f);
    // A rotation of a quarter turn is exact too: cos 0 is step 511 of 1022 (about 12 of 20000
    // random rotations round to it).
    f->setRandomRotation(true);
    f->setCount(20000);
    unsigned int quarter = 0;
    for (unsigned int i = 0; i < f->getNumObjects(); ++i)
    {
        osg::Vec4 r, s;
        f->getObject(i, r, s);
        if (r.w() != 0.0f) continue;
        ++quarter;
        CHECK(s.w() == 1.0f);
    }
    CHECK(quarter > 0);
}

TEST_CASE("objects are binned into tiles, the tiles' bounds hold their objects' reach", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(3000);
    f->setTileSize(8.0f);
    REQUIRE(f->getNumTiles() == 9); // 20 m x 20 m in 8 m tiles: 3 x 3
    unsigned int total = 0;
    for (unsigned int t = 0; t < f->getNumTiles(); ++t)
    {
        osg::Geometry* tile = f->getTileGeometry(t);
        REQUIRE(tile != nullptr);
        const osg::DrawArrays* draw = dynamic_cast<const osg::DrawArrays*>(tile->getPrimitiveSet(0));
        REQUIRE(draw != nullptr);
        // Two quads of 4 vertices per object, from the shared template, not instanced.
        CHECK(draw->getMode() == GL_QUADS);
        CHECK(draw->getNumInstances() == 0);
        CHECK(draw->getFirst() == 0);
        CHECK(draw->getCount() % 8 == 0);
        CHECK(tile->getVertexArray() == f->getTileGeometry(0)->getVertexArray());
        CHECK(tile->getVertexArray()->getNumElements() >= unsigned(draw->getCount()));
        int first = -1;
        REQUIRE(tile->getStateSet()->getUniform("sfx_grassFirstObject") != nullptr);
        tile->getStateSet()->getUniform("sfx_grassFirstObject")->get(first);
        CHECK(first == int(total)); // tiles are runs of the object buffer, in order
        total += unsigned(draw->getCount()) / 8;
        const osg::BoundingBox box = tile->getBoundingBox();
        CHECK(box.zMax() >= 0.7f); // the tallest blade
    }
    CHECK(total == 3000);
    // The objects' buffer, shared by the tiles: one RGBA32UI texel (16 bytes) per object, nothing else.
    const osg::TextureBuffer* buffer = dynamic_cast<const osg::TextureBuffer*>(f->getObjectBuffer());
    REQUIRE(buffer != nullptr);
    CHECK(buffer->getInternalFormat() == GLint(GL_RGBA32UI_EXT));
    CHECK(buffer->getBufferData()->getTotalDataSize() == 16u * 3000u);
    // The template holds the largest tile: 8 vertices of 12 bytes per object of it, shared.
    unsigned int largest = 0;
    for (unsigned int t = 0; t < f->getNumTiles(); ++t)
        largest = std::max(largest, unsigned(f->getTileGeometry(t)->getPrimitiveSet(0)->getNumIndices()) / 8);
    CHECK(f->getTileGeometry(0)->getVertexArray()->getNumElements() == 8 * largest);
    // The derived parts of an object are what the shader derives: a unit rotation, a tint in [0, 1).
    for (unsigned int i = 0; i < 3000; i += 97)
    {
        osg::Vec4 r, s;
        f->getObject(i, r, s);
        CHECK(r.w() * r.w() + s.w() * s.w() == Approx(1.0f).margin(1e-6));
        CHECK(s.w() >= 0.0f); // the rotation is in [0, pi)
        CHECK(s.z() >= 0.0f);
        CHECK(s.z() < 1.0f);
    }
    CHECK(f->getBound().radius() > 14.0f); // the 20 x 20 area's half diagonal
}

TEST_CASE("a dense tile is drawn in parts of at most 4096 objects, the template stays small", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(10000);
    f->setAreaMin(osg::Vec2(0, 0));
    f->setAreaMax(osg::Vec2(2, 2)); // one 8 m tile
    f->setGroundMode(GrassField::GROUND_OFF);
    REQUIRE(f->getNumTiles() == 3); // 4096 + 4096 + 1808
    unsigned int total = 0;
    for (unsigned int t = 0; t < f->getNumTiles(); ++t)
    {
        osg::Geometry* part = f->getTileGeometry(t);
        int first = -1;
        part->getStateSet()->getUniform("sfx_grassFirstObject")->get(first);
        CHECK(first == int(total));
        const unsigned int count = part->getPrimitiveSet(0)->getNumIndices() / 8;
        CHECK(count <= 4096u);
        total += count;
        CHECK(part->getVertexArray()->getNumElements() == 8u * 4096u); // shared, the largest part's
        // Each part's bound holds its objects' roots.
        for (unsigned int i = unsigned(first); i < total; i += 37)
        {
            osg::Vec4 r, size;
            f->getObject(i, r, size);
            CHECK(part->getBoundingBox().contains(osg::Vec3(r.x(), r.y(), r.z())));
        }
    }
    CHECK(total == 10000u);
}

TEST_CASE("coverage mipmaps keep each level's fraction of texels past the cut-off", "[GrassField]")
{
    // Thin vertical blades: 2 of every 7 columns opaque, the rest clear.
    osg::ref_ptr<osg::Image> blades = new osg::Image;
    blades->allocateImage(64, 32, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x)
        {
            unsigned char* p = blades->data(x, y);
            p[0] = 40, p[1] = 160, p[2] = 30, p[3] = x % 7 < 2 ? 255 : 0;
        }
    const double level0 = 2.0 * 9 / 64 + 1.0 / 64; // columns 0,1,7,8,...,56,57,63 of 64
    osg::ref_ptr<osg::Image> mipmapped = GrassField::createCoverageMipmaps(*blades, 0.5f);
    REQUIRE(mipmapped.valid());
    REQUIRE(mipmapped->getNumMipmapLevels() == 7); // 64x32 down to 1x1
    for (unsigned int level = 0; level < 7; ++level)
    {
        const int w = std::max(1, 64 >> level), h = std::max(1, 32 >> level);
        const unsigned char* data = mipmapped->getMipmapData(level);
        int passing = 0;
        std::vector<int> alphas;
        for (int i = 0; i < w * h; ++i)
        {
            passing += data[4 * i + 3] >= 128;
            alphas.push_back(data[4 * i + 3]);
            if (data[4 * i + 3] > 0) CHECK(int(data[4 * i + 1]) == Approx(160).margin(1)); // blade colour, not darkened
        }
        // A scale keeps the texels' order by alpha, so the fractions a level can reach are those of its
        // texels at or above each of its alpha values: it must be the one nearest level 0's, never none.
        std::sort(alphas.begin(), alphas.end());
        double nearest = 1.0; // all pass
        for (std::size_t k = 1; k < alphas.size(); ++k)
            if (alphas[k] != alphas[k - 1] && alphas[k] > 0)
            {
                const double reachable = double(alphas.size() - k) / alphas.size();
                if (std::fabs(reachable - level0) < std::fabs(nearest - level0)) nearest = reachable;
            }
        INFO("level " << level << ": " << passing << " of " << w * h << " pass, level 0 " << level0 << ", nearest "
                      << nearest);
        CHECK(std::fabs(double(passing) / (w * h) - level0) <= std::fabs(nearest - level0) + 1e-9);
        CHECK(passing > 0); // box filtering alone: none pass from level 3 on
    }
    // Only what it can do right: no other format, no non-power-of-two size, no mipmaps already.
    osg::ref_ptr<osg::Image> rgb = new osg::Image;
    rgb->allocateImage(16, 16, 1, GL_RGB, GL_UNSIGNED_BYTE);
    CHECK_FALSE(GrassField::createCoverageMipmaps(*rgb, 0.5f).valid());
    osg::ref_ptr<osg::Image> odd = new osg::Image;
    odd->allocateImage(48, 32, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    CHECK_FALSE(GrassField::createCoverageMipmaps(*odd, 0.5f).valid());
    CHECK_FALSE(GrassField::createCoverageMipmaps(*mipmapped, 0.5f).valid());
    CHECK_FALSE(GrassField::createCoverageMipmaps(*blades, std::nanf("")).valid());
}

TEST_CASE("wave phases are 2 pi f t + phase wrapped to -pi..pi in double, also at 1e7 + 0.3 s", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    GrassField::Wave a, b;
    a.amplitude = 0.3f, a.frequency = 0.7f, a.wavelength = 6.0f, a.phase = 2.5f; // 0.7 Hz: not exact in float
    b.amplitude = 0.1f, b.frequency = 1.25f, b.wavelength = 2.0f, b.phase = -1.0f;
    f->setWaves({a, b});
    const test::GrassWindReference wind(*f);
    for (double t : {0.0, 0.3, 1.7, 5.0, 123456.789, 1e7 + 0.3, 3e7 + 0.05})
    {
        const std::vector<double> phases = f->wavePhases(t);
        REQUIRE(phases.size() == 2);
        for (std::size_t k = 0; k < 2; ++k)
        {
            INFO("t = " << t << ", wave " << k);
            CHECK(phases[k] >= -kPi);
            CHECK(phases[k] < kPi);
            // The same angle as the whole phase written here: equal modulo 2 pi, to double's rounding of
            // 2 pi f t (about 1e-16 of 2e8 at 3e7 s); float would be off by radians.
            CHECK(std::fabs(std::remainder(phases[k] - wind.phase(k, t), 2.0 * kPi)) < 1e-7);
        }
    }
}

TEST_CASE("the sine methods' stated errors hold for their formulas", "[GrassField]")
{
    // The thesis's Taylor polynomial, x - x^3/3! + ... up to x^n/n!, by its recurrence (the reference
    // sums each term from its factorial).
    auto taylor = [](int order, double x) {
        double sum = 0.0, term = x;
        for (int n = 1; n <= order; n += 2)
        {
            sum += term;
            term *= -x * x / double((n + 1) * (n + 2));
        }
        return sum;
    };
    using Wind = test::GrassWindReference;
    double worstPolynomial = 0.0, worstTaylor7 = 0.0;
    for (int i = 0; i <= 20000; ++i)
    {
        const double x = -kPi + 2.0 * kPi * i / 20000.0;
        for (int order : {1, 5, 7, 11, 15})
            CHECK(Wind::sine(GrassField::TAYLOR, order, x) == Approx(taylor(order, x)).margin(1e-12));
        worstPolynomial = std::max(worstPolynomial, std::fabs(Wind::sine(GrassField::POLYNOMIAL, 0, x) - std::sin(x)));
        worstTaylor7 = std::max(worstTaylor7, std::fabs(taylor(7, x) - std::sin(x)));
    }
    // GrassField.h states 4.0e-4 for the polynomial and 0.075 for Taylor's order 7; the Lagrange
    // remainder bounds the latter by pi^9 / 9! = 0.0822, reached at the ends: 0.0752.
    INFO("polynomial " << worstPolynomial << ", Taylor 7 " << worstTaylor7);
    CHECK(worstPolynomial <= 4.05e-4);
    CHECK(worstPolynomial >= 3.95e-4);
    CHECK(worstTaylor7 == Approx(0.075).margin(5e-4));
    CHECK(worstTaylor7 <= std::pow(kPi, 9) / 362880.0);
    CHECK(Wind::sineError(GrassField::POLYNOMIAL, 0) == Approx(worstPolynomial).margin(1e-6));
    CHECK(Wind::sineError(GrassField::TAYLOR, 7) == Approx(worstTaylor7).margin(1e-6));
    // The polynomial is zero at +-pi, so continuous across the wrap.
    CHECK(std::fabs(Wind::sine(GrassField::POLYNOMIAL, 0, kPi)) < 1e-12);
    CHECK(std::fabs(Wind::sine(GrassField::POLYNOMIAL, 0, -kPi)) < 1e-12);
}

TEST_CASE("bad input: messages and safe values, never a crash", "[GrassField]")
{
    NotifyCapture capture;
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(0);
    CHECK(f->getNumObjects() == 0); // an empty field is fine
    CHECK(f->getNumTiles() == 0);

    f->setCount(GrassField::getMaxCount() + 1);
    CHECK(f->getCount() == 0);
    CHECK(capture.contains("refused: the limit is 16777216 objects"));
    CHECK(capture.contains("MiB"));

    f->setWidthRange(osg::Vec2(-1.0f, std::numeric_limits<float>::quiet_NaN()));
    CHECK(f->getWidthRange().x() == 0.0f);
    CHECK(capture.contains("WidthRange"));
    f->setHeightRange(osg::Vec2(0.9f, 0.2f)); // max below min
    CHECK(f->getHeightRange().x() <= f->getHeightRange().y());
    f->setDensity(-3.0f);
    CHECK(f->getDensity() == 0.0f);
    f->setWindStrength(std::numeric_limits<float>::quiet_NaN());
    CHECK(f->getWindStrength() == 1.0f); // NaN takes the default, as every setter a table makes
    CHECK(capture.contains("WindStrength"));
    f->setWindDirection(osg::Vec2());
    CHECK(f->getWindDirection() == osg::Vec2(1.0f, 0.3f));
    GrassField::Wave bad;
    bad.wavelength = -1.0f;
    f->setWaves({bad, GrassField::Wave()});
    CHECK(f->getWaves().size() == 1);
    CHECK(capture.contains("wave 0 (amplitude 0.3, frequency 0.5, wavelength -1, phase 0) needs finite values"));
    f->setTaylorOrder(4);
    CHECK(f->getTaylorOrder() == 5);

    SECTION("density sets the count from the area")
    {
        osg::ref_ptr<GrassField> d = new GrassField;
        d->setDensity(2.5f); // 20 x 20 m
        CHECK(d->getNumObjects() == 1000);
    }
    SECTION("a ground with no upward surface: a message, no blades")
    {
        osg::ref_ptr<GrassField> g = new GrassField;
        g->setGroundNode(quad(0.0f, 0.0f, false).get()); // facing down
        CHECK(g->getNumObjects() == 0);
        CHECK(capture.contains("no upward-facing surface"));
    }
}

TEST_CASE("on a ground model the roots sit on its upward surface", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(300);
    f->setGroundNode(quad(0.0f, 4.0f, true).get()); // z = 0.2 (y + 10) over y in [-10, 10]
    REQUIRE(f->getNumObjects() == 300);
    for (unsigned int i = 0; i < 300; ++i)
    {
        osg::Vec4 root, size;
        f->getObject(i, root, size);
        CHECK(root.z() == Approx(0.2f * (root.y() + 10.0f)).margin(1e-4));
    }
}

TEST_CASE("the ground quad lies at GroundHeight over the area", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-4, -3));
    f->setAreaMax(osg::Vec2(6, 5));
    f->setGroundHeight(1.5f);
    f->setCount(10);
    f->build();
    // Rays straight down, away from the blades' template at the origin: they meet the ground quad
    // inside the area, at its height, and nothing outside it.
    for (const osg::Vec2& at : {osg::Vec2(3, 4), osg::Vec2(-3.5f, -2.5f), osg::Vec2(5.5f, 4.5f), osg::Vec2(8, 0)})
    {
        osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
            new osgUtil::LineSegmentIntersector(osg::Vec3(at, 10.0f), osg::Vec3(at, -10.0f));
        osgUtil::IntersectionVisitor visitor(ray.get());
        f->accept(visitor);
        const bool inside = at.x() >= -4 && at.x() <= 6 && at.y() >= -3 && at.y() <= 5;
        INFO("ray at " << at.x() << ", " << at.y());
        REQUIRE(ray->containsIntersections() == inside);
        if (inside) CHECK(ray->getFirstIntersection().getWorldIntersectPoint().z() == Approx(1.5f));
    }
}

namespace {

// Where the field's blade quads, at rest, cross a ray along +x at (y, z), from the objects' records
// alone: object i's quads are the rectangles root + t (c, s, 0) w + u (0, 0, h) and the same turned by
// 90 degrees, (c, s) -> (-s, c), t in [-1/2, 1/2], u in [0, 1] (the class comment's two crossed quads).
// The x of each crossing, sorted.
std::vector<float> expectedCrossings(GrassField& f, float y, float z, float xMin, float xMax)
{
    std::vector<float> xs;
    for (unsigned int i = 0; i < f.getNumObjects(); ++i)
    {
        osg::Vec4 root, size;
        f.getObject(i, root, size);
        if (z < root.z() || z > root.z() + size.y()) continue;
        const float c = root.w(), s = size.w(), w = size.x();
        for (const osg::Vec2& axis : {osg::Vec2(c, s), osg::Vec2(-s, c)})
        {
            if (std::fabs(axis.y()) < 1e-6f) continue; // along the ray: seen edge on
            const float t = (y - root.y()) / (axis.y() * w);
            const float x = root.x() + t * axis.x() * w;
            if (std::fabs(t) <= 0.5f && x >= xMin && x <= xMax) xs.push_back(x);
        }
    }
    std::sort(xs.begin(), xs.end());
    return xs;
}

struct Hits
{
    std::vector<float> xs; ///< where, sorted
    float widest = 0.0f;   ///< the largest side of a hit drawable's bounding box
};

Hits castAlongX(osg::Node& node, float y, float z, float xMin, float xMax)
{
    osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
        new osgUtil::LineSegmentIntersector(osg::Vec3(xMin, y, z), osg::Vec3(xMax, y, z));
    osgUtil::IntersectionVisitor visitor(ray.get());
    node.accept(visitor);
    Hits hits;
    for (const auto& hit : ray->getIntersections())
    {
        hits.xs.push_back(float(hit.getWorldIntersectPoint().x()));
        const osg::BoundingBox& box = hit.drawable->getBoundingBox();
        hits.widest = std::max({hits.widest, box.xMax() - box.xMin(), box.yMax() - box.yMin()});
    }
    std::sort(hits.xs.begin(), hits.xs.end());
    return hits;
}

// The largest distance between matching crossings, or infinity when their numbers differ.
float worstMismatch(const std::vector<float>& a, const std::vector<float>& b)
{
    if (a.size() != b.size()) return std::numeric_limits<float>::infinity();
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
    return worst;
}

} // namespace

TEST_CASE("picking sees the blades where they stand, never the shared template", "[GrassField]")
{
    // A field away from the origin, where the tiles' shared template lies: a ray through the
    // template's place finds nothing, rays through the field find each blade quad they cross.
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(20, 20));
    f->setAreaMax(osg::Vec2(36, 36));
    f->setCount(3000);
    f->setSeed(5);
    f->setGroundMode(GrassField::GROUND_OFF);
    f->setTileSize(8.0f);

    // Before anything was built or drawn.
    CHECK(castAlongX(*f, 0.0f, 0.3f, -5.0f, 5.0f).xs.empty());
    std::size_t total = 0;
    for (float y : {21.3f, 27.77f, 33.1f})
        for (float z : {0.05f, 0.35f, 0.6f})
        {
            const Hits hits = castAlongX(*f, y, z, 10.0f, 46.0f);
            const std::vector<float> expected = expectedCrossings(*f, y, z, 10.0f, 46.0f);
            INFO("ray at y " << y << ", z " << z << ": " << hits.xs.size() << " hits, " << expected.size()
                             << " expected");
            CHECK(worstMismatch(hits.xs, expected) <= 1e-3f);
            // Found through per-tile bounds: a hit drawable spans one tile (8 m) and a blade's width.
            CHECK(hits.widest <= 8.0f + f->getWidthRange().y() + 1e-3f);
            total += hits.xs.size();
        }
    CHECK(total > 100);

    SECTION("a disabled field is not picked and needs no update")
    {
        f->setEnabled(false);
        CHECK(castAlongX(*f, 27.77f, 0.35f, 10.0f, 46.0f).xs.empty());
        CHECK(f->getNumChildrenRequiringUpdateTraversal() == 0);
        f->setEnabled(true);
        CHECK(worstMismatch(castAlongX(*f, 27.77f, 0.35f, 10.0f, 46.0f).xs,
                            expectedCrossings(*f, 27.77f, 0.35f, 10.0f, 46.0f)) <= 1e-3f);
        CHECK(f->getNumChildrenRequiringUpdateTraversal() == 1);
    }
}

TEST_CASE("rays near a blade's edges reach it: the pick tiles' bounds hold every blade whole", "[GrassField]")
{
    // OSG's intersector skips a drawable whose bound the ray misses: a tile bound short of its outer
    // blades' edges (along either horizontal axis) loses hits there. For each blade, a short ray across
    // each of its quads just inside each side edge, halfway up; where the quad is (the records alone, as
    // expectedCrossings reads them), the ray must find it.
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-6, 3));
    f->setAreaMax(osg::Vec2(10, 19));
    f->setCount(300);
    f->setSeed(11);
    f->setWidthRange(osg::Vec2(0.3f, 0.6f));
    f->setGroundMode(GrassField::GROUND_OFF);
    f->setTileSize(4.0f);
    f->build();
    REQUIRE(f->getNumObjects() == 300);
    int rays = 0, missed = 0;
    for (unsigned int i = 0; i < f->getNumObjects(); ++i)
    {
        osg::Vec4 root, size;
        f->getObject(i, root, size);
        const float c = root.w(), s = size.w(), w = size.x();
        for (const osg::Vec3& axis : {osg::Vec3(c, s, 0), osg::Vec3(-s, c, 0)})
        {
            const osg::Vec3 across(-axis.y(), axis.x(), 0.0f);
            for (float t : {-0.49f, 0.49f})
            {
                const osg::Vec3 at = osg::Vec3(root.x(), root.y(), root.z() + 0.5f * size.y()) + axis * (t * w);
                osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
                    new osgUtil::LineSegmentIntersector(at - across * 0.02f, at + across * 0.02f);
                osgUtil::IntersectionVisitor visitor(ray.get());
                f->accept(visitor);
                bool found = false;
                for (const auto& hit : ray->getIntersections())
                    found = found || (osg::Vec3(hit.getWorldIntersectPoint()) - at).length() <= 1e-3f;
                ++rays;
                if (!found) ++missed;
            }
        }
    }
    INFO(missed << " of " << rays << " rays near blade edges found nothing there");
    CHECK(missed == 0);
    CHECK(rays == 1200);
}

TEST_CASE("a still field does no per-frame work, each feature is a define", "[GrassField]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    CHECK(f->getNumChildrenRequiringUpdateTraversal() == 1);
    f->setWindStrength(0.0f);
    CHECK(f->getNumChildrenRequiringUpdateTraversal() == 0);
    CHECK(f->getUpdateCallback() == nullptr);
    f->setWindStrength(1.0f);
    f->setWaves({});
    CHECK(f->getNumChildrenRequiringUpdateTraversal() == 0);
}

TEST_CASE("every GrassField property survives .osgt and .osgb", "[GrassField][serializer]")
{
    const std::string fileType = GENERATE(std::string("Ascii"), std::string("Binary"));
    INFO(fileType);
    osg::ref_ptr<GrassField> f = osgShaderFX::test::grassFieldWithEveryProperty(quad(0, 1, true).get());
    const osg::Image* blades = f->getGrassImage();
    REQUIRE(blades != nullptr);
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::roundTrip(*f, fileType);
    auto* b = dynamic_cast<GrassField*>(node.get());
    REQUIRE(b != nullptr);
    CHECK_FALSE(b->getEnabled());
    CHECK(b->getAreaMin() == f->getAreaMin());
    CHECK(b->getAreaMax() == f->getAreaMax());
    CHECK(b->getGroundHeight() == 0.25f);
    CHECK(b->getCount() == 123);
    CHECK(b->getDensity() == 0.5f);
    CHECK(b->getSeed() == 77);
    CHECK(b->getWidthRange() == f->getWidthRange());
    CHECK(b->getHeightRange() == f->getHeightRange());
    CHECK_FALSE(b->getRandomRotation());
    CHECK(b->getGroundMode() == GrassField::GROUND_OFF);
    CHECK(b->getColorShift() == 0.25f);
    CHECK(b->getWindDirection() == osg::Vec2(0, 1));
    CHECK(b->getWindStrength() == 2.0f);
    REQUIRE(b->getWaves().size() == 2);
    for (std::size_t k = 0; k < 2; ++k)
    {
        INFO("wave " << k);
        CHECK(b->getWaves()[k].amplitude == f->getWaves()[k].amplitude);
        CHECK(b->getWaves()[k].frequency == f->getWaves()[k].frequency);
        CHECK(b->getWaves()[k].wavelength == f->getWaves()[k].wavelength);
        CHECK(b->getWaves()[k].phase == f->getWaves()[k].phase);
    }
    REQUIRE(b->getGrassImage() != nullptr);
    CHECK(b->getGrassImage()->s() == 8);
    CHECK(b->getGrassImage()->t() == 16);
    REQUIRE(b->getGrassImage()->getTotalSizeInBytes() == blades->getTotalSizeInBytes());
    CHECK(std::equal(blades->data(), blades->data() + blades->getTotalSizeInBytes(), b->getGrassImage()->data()));
    CHECK(b->getSineMethod() == GrassField::TAYLOR);
    CHECK(b->getTaylorOrder() == 9);
    CHECK(b->getTransparency() == GrassField::SORTED_BLEND);
    CHECK(b->getAlphaCutoff() == 0.3f);
    CHECK(b->getFadeRange() == osg::Vec2(10, 20));
    CHECK(b->getThinning());
    CHECK(b->getTileSize() == 4.0f);
    CHECK(b->getGroundNode() != nullptr);
    // Rebuilt from the seed at load: the same objects.
    osg::Vec4 r1, s1, r2, s2;
    f->getObject(5, r1, s1);
    b->getObject(5, r2, s2);
    CHECK(r1 == r2);
}

TEST_CASE("bad GrassField values in a file are reported by property", "[GrassField][serializer]")
{
    NotifyCapture capture;
    const std::string text = "#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\n"
                             "osgShaderFX::GrassField {\n  UniqueID 1\n  Count lots\n  WindStrength nan\n"
                             "  Waves 4000000000 {\n  }\n  SineMethod WOBBLY\n}\n";
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::readNodeFromString(text, "Ascii");
    auto* f = dynamic_cast<GrassField*>(node.get());
    REQUIRE(f != nullptr);
    INFO(capture.text());
    CHECK(capture.contains("property Count: 'lots'"));
    CHECK(f->getCount() == 2000);
    CHECK(capture.contains("WindStrength"));
    CHECK(f->getWindStrength() == 1.0f); // the default
    CHECK(capture.contains("property Waves"));
    CHECK(f->getWaves().size() == 2);
    CHECK(capture.contains("property SineMethod: 'WOBBLY'"));
}
