/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * A paged GrassField without a GL context: each page's blades from the seed and its index alone, in any order;
 * the count a page holds against the density times its area (exact without an image: the fraction decides one
 * blade); a density image's bilinear density and a ground's slope limit against closed forms; when the field
 * pages, and how far and how many pages its budget holds, against the documented arithmetic. Pages built by the
 * pager, picking and the budget held while flying are in render/GrassFieldPagesRenderTest.cpp.
 */
#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include "NotifyCapture.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Math>
#include <osg/Shape>
#include <osg/ShapeDrawable>

#include <cmath>
#include <vector>

using namespace osgShaderFX;
using osgShaderFX::test::NotifyCapture;

namespace {

struct Blades
{
    std::vector<osg::Vec4> roots, sizes;
};

Blades pageOf(GrassField& field, int ix, int iy)
{
    Blades b;
    field.getPageObjects(ix, iy, b.roots, b.sizes);
    return b;
}

osg::ref_ptr<GrassField> pagedField(float density, const osg::Vec2& lo, const osg::Vec2& hi, unsigned int seed = 7)
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(lo);
    f->setAreaMax(hi);
    f->setDensity(density);
    f->setSeed(seed);
    f->setPaging(GrassField::PAGING_ON);
    return f;
}

// Page bytes as the budget counts them: 32 per blade, 16 KiB per page (GrassFieldProperties.h).
double budgetBytes(double blades)
{
    return blades * 32.0 + 16384.0;
}

} // namespace

TEST_CASE("a page's blades come from the seed and its index alone, whatever was built before",
          "[unit][GrassField][pages]")
{
    osg::ref_ptr<GrassField> a = pagedField(20.0f, osg::Vec2(-500, -500), osg::Vec2(500, 500));
    osg::ref_ptr<GrassField> b = pagedField(20.0f, osg::Vec2(-500, -500), osg::Vec2(500, 500));
    const Blades first = pageOf(*a, 3, -2);
    pageOf(*b, 0, 0);
    pageOf(*b, 7, 7);
    pageOf(*b, 4, -2);
    const Blades later = pageOf(*b, 3, -2);
    REQUIRE(!first.roots.empty());
    REQUIRE(first.roots.size() == later.roots.size());
    for (std::size_t i = 0; i < first.roots.size(); ++i)
    {
        REQUIRE(first.roots[i] == later.roots[i]);
        REQUIRE(first.sizes[i] == later.sizes[i]);
    }
    CHECK(pageOf(*a, 3, -2).roots == first.roots); // again on the same field

    // Another seed, or the neighbour, is another page.
    osg::ref_ptr<GrassField> c = pagedField(20.0f, osg::Vec2(-500, -500), osg::Vec2(500, 500), 8);
    CHECK(pageOf(*c, 3, -2).roots != first.roots);
    const Blades neighbour = pageOf(*a, 4, -2);
    REQUIRE(!neighbour.roots.empty());
    CHECK(neighbour.roots[0].x() - first.roots[0].x() != Approx(32.0f));
    const Blades above = pageOf(*a, 3, -1);
    REQUIRE(!above.roots.empty());
    CHECK(above.roots[0].y() - first.roots[0].y() != Approx(32.0f));
}

TEST_CASE("a page's fraction of a blade is one blade as often as the fraction says", "[unit][GrassField][pages]")
{
    // 0.2505 per m^2 over a page of 32 m x 32 m is 256.512 blades: 256 or 257, 257 in about 51 % of pages.
    osg::ref_ptr<GrassField> f = pagedField(0.2505f, osg::Vec2(0, 0), osg::Vec2(32, 32 * 400));
    const double expected = double(0.2505f) * 32.0 * 32.0;
    int more = 0;
    for (int iy = 0; iy < 400; ++iy)
    {
        const std::size_t n = pageOf(*f, 0, iy).roots.size();
        REQUIRE(double(n) >= std::floor(expected));
        REQUIRE(double(n) <= std::floor(expected) + 1.0);
        more += double(n) > std::floor(expected);
    }
    // Binomial(400, 0.512): 205 +- 10; 5 sigma either way.
    const double p = expected - std::floor(expected);
    CHECK(std::fabs(more - 400.0 * p) < 5.0 * std::sqrt(400.0 * p * (1.0 - p)));
}

TEST_CASE("a page holds its density times its area, within its square clipped to the area", "[unit][GrassField][pages]")
{
    const float density = 12.5f;
    osg::ref_ptr<GrassField> f = pagedField(density, osg::Vec2(-50.0f, -40.0f), osg::Vec2(50.5f, 40.0f));
    f->setGroundHeight(2.5f);
    struct Case
    {
        int ix, iy;
        double x0, y0, x1, y1;
    };
    // Page size 32 (the default): page 1 is cut at x = 50.5, page -2 at x = -50, row 1 at y = 40.
    for (const Case& c : {Case{0, 0, 0, 0, 32, 32}, Case{1, 0, 32, 0, 50.5, 32}, Case{-2, -1, -50, -32, -32, 0},
                          Case{-1, 1, -32, 32, 0, 40}})
    {
        INFO("page " << c.ix << " " << c.iy);
        const Blades p = pageOf(*f, c.ix, c.iy);
        const double expected = density * (c.x1 - c.x0) * (c.y1 - c.y0);
        CHECK(double(p.roots.size()) >= std::floor(expected));
        CHECK(double(p.roots.size()) <= std::floor(expected) + 1.0);
        for (const osg::Vec4& r : p.roots)
        {
            REQUIRE(r.x() >= c.x0);
            REQUIRE(r.x() <= c.x1);
            REQUIRE(r.y() >= c.y0);
            REQUIRE(r.y() <= c.y1);
            REQUIRE(r.z() == 2.5f);
        }
        for (const osg::Vec4& s : p.sizes)
        {
            REQUIRE(s.x() >= 0.3f - 1e-6f); // the default ranges, 0.3..0.5 and 0.4..0.7 m
            REQUIRE(s.x() <= 0.5f + 1e-6f);
            REQUIRE(s.y() >= 0.4f - 1e-6f);
            REQUIRE(s.y() <= 0.7f + 1e-6f);
        }
    }
    CHECK(pageOf(*f, 2, 0).roots.empty()); // 64..96 is off the area
    CHECK(pageOf(*f, 0, 2).roots.empty());
}

TEST_CASE("a density image scales the density bilinearly between its texel centres, 0 is bare",
          "[unit][GrassField][pages]")
{
    // Two texels over x in [-64, 64]: centres at x = -32 (0) and x = 32 (1); between them the density rises
    // linearly, beyond them it is the edge texel's.
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(2, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE);
    image->data()[0] = 0;
    image->data()[1] = 255;
    const float density = 10.0f;
    osg::ref_ptr<GrassField> f = pagedField(density, osg::Vec2(-64, 0), osg::Vec2(64, 32));
    f->setDensityImage(image.get());
    auto densityAt = [](double x) { return std::clamp((x + 32.0) / 64.0, 0.0, 1.0); };
    CHECK(pageOf(*f, -2, 0).roots.empty()); // x -64..-32: 0
    // x 32..64: 1 everywhere, so every candidate is kept: the count is exact.
    const double full = density * 32.0 * 32.0;
    const std::size_t right = pageOf(*f, 1, 0).roots.size();
    CHECK(double(right) >= std::floor(full));
    CHECK(double(right) <= std::floor(full) + 1.0);
    // x -32..0 and 0..32: the density's mean over the page, each blade kept with it (a binomial count).
    for (int ix : {-1, 0})
    {
        double mean = 0.0;
        for (int k = 0; k < 1000; ++k) mean += densityAt(ix * 32.0 + 32.0 * (k + 0.5) / 1000.0) / 1000.0;
        const Blades p = pageOf(*f, ix, 0);
        const double n = full, expected = n * mean, sigma = std::sqrt(n * mean * (1.0 - mean));
        INFO("page " << ix << ": " << p.roots.size() << " blades, expected " << expected << " +- " << sigma);
        CHECK(std::fabs(double(p.roots.size()) - expected) < 5.0 * sigma + 2.0);
        // Halves of the page: the blades follow the density's slope.
        std::size_t lower = 0;
        for (const osg::Vec4& r : p.roots) lower += r.x() < ix * 32.0f + 16.0f;
        const double lowerMean = (densityAt(ix * 32.0 + 4.0) + densityAt(ix * 32.0 + 12.0)) / 2.0;
        CHECK(std::fabs(double(lower) - n * 0.5 * lowerMean) < 5.0 * std::sqrt(n * 0.5 * lowerMean) + 2.0);
    }

    // The whole field (not paged) follows the image too.
    osg::ref_ptr<GrassField> whole = new GrassField;
    whole->setAreaMin(osg::Vec2(-64, 0));
    whole->setAreaMax(osg::Vec2(64, 32));
    whole->setCount(4000);
    whole->setDensityImage(image.get());
    unsigned int bare = 0, all = whole->getNumObjects();
    for (unsigned int i = 0; i < all; ++i)
    {
        osg::Vec4 r, s;
        whole->getObject(i, r, s);
        bare += r.x() < -32.0f;
    }
    CHECK(bare == 0);
    // Kept with the mean density, 0.25 * 0 + 0.5 * 0.5 + 0.25 * 1 = 0.5, of 4000.
    CHECK(std::fabs(double(all) - 2000.0) < 5.0 * std::sqrt(4000.0 * 0.25));
}

TEST_CASE("on a ground model pages keep the blades where the ground is no steeper than the slope limit",
          "[unit][GrassField][pages]")
{
    // Flat at z = 1 for x < 0, rising at 45 degrees (z = 1 + x) for x >= 0, over y in [0, 32].
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    for (const osg::Vec3& p : {osg::Vec3(-32, 0, 1), osg::Vec3(0, 0, 1), osg::Vec3(0, 32, 1), osg::Vec3(-32, 32, 1),
                               osg::Vec3(0, 0, 1), osg::Vec3(32, 0, 33), osg::Vec3(32, 32, 33), osg::Vec3(0, 32, 1)})
        v->push_back(p);
    g->setVertexArray(v.get());
    g->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 8));
    osg::ref_ptr<osg::Geode> ground = new osg::Geode;
    ground->addDrawable(g.get());
    for (float limit : {30.0f, 60.0f})
    {
        INFO("slope limit " << limit);
        osg::ref_ptr<GrassField> f = pagedField(4.0f, osg::Vec2(-32, 0), osg::Vec2(32, 32));
        f->setGroundNode(ground.get());
        f->setSlopeLimit(limit);
        const Blades flat = pageOf(*f, -1, 0), steep = pageOf(*f, 0, 0);
        CHECK(std::fabs(double(flat.roots.size()) - 4.0 * 32 * 32) <= 1.0);
        for (const osg::Vec4& r : flat.roots) REQUIRE(r.z() == Approx(1.0f).margin(1e-4));
        if (limit < 45.0f)
            CHECK(steep.roots.empty());
        else
        {
            CHECK(std::fabs(double(steep.roots.size()) - 4.0 * 32 * 32) <= 1.0);
            for (const osg::Vec4& r : steep.roots) REQUIRE(r.z() == Approx(1.0f + r.x()).margin(1e-3));
        }
    }
}

TEST_CASE("the field pages past its budget, and its budget and reach are the documented arithmetic",
          "[unit][GrassField][pages]")
{
    SECTION("PAGING_AUTO: a field that fits is built whole, one past the budget or the count limit is paged")
    {
        osg::ref_ptr<GrassField> small = new GrassField;
        small->setDensity(50.0f); // 20 m x 20 m: 20 000 blades, 0.6 MiB
        CHECK_FALSE(small->isPaged());
        CHECK(small->getNumObjects() == 20000u);
        osg::ref_ptr<GrassField> big = new GrassField;
        big->setAreaMin(osg::Vec2(-5000, -5000));
        big->setAreaMax(osg::Vec2(5000, 5000));
        big->setDensity(50.0f);
        CHECK(big->isPaged());
        CHECK(big->getNumObjects() == 0u); // no whole field: its pages hold the blades
        // 10 km x 10 km at 2.5e-6 per m^2: 250 blades, but a field of 256 MiB holds 8.4 million.
        big->setDensity(2.5e-6f);
        CHECK_FALSE(big->isPaged());
        // 40 m x 40 m at 50 per m^2: 80 000 blades, 2.5 MiB: past a budget of 1 MiB, paged unless PAGING_OFF.
        osg::ref_ptr<GrassField> over = new GrassField;
        over->setAreaMin(osg::Vec2(-20, -20));
        over->setAreaMax(osg::Vec2(20, 20));
        over->setDensity(50.0f);
        over->setMemoryBudget(1.0f);
        CHECK(over->isPaged());
        over->setPaging(GrassField::PAGING_OFF);
        CHECK_FALSE(over->isPaged());
        CHECK(over->getNumObjects() == 80000u);
    }
    SECTION("pages and reach from the budget, PageRange and the fade range")
    {
        osg::ref_ptr<GrassField> f = pagedField(50.0f, osg::Vec2(-5000, -5000), osg::Vec2(5000, 5000));
        f->setMemoryBudget(64.0f);
        const unsigned int pages = unsigned(std::floor(64.0 * 1048576.0 / budgetBytes(50.0 * 32 * 32)));
        CHECK(pages == 40u);
        CHECK(f->getPageBudget() == pages);
        CHECK(f->getPageReach() == Approx(32.0 * std::sqrt(pages / osg::PI)));
        f->setPageRange(50.0f);
        CHECK(f->getPageReach() == Approx(50.0));
        {
            NotifyCapture notices;
            f->setPageRange(1000.0f);
            CHECK(f->getPageReach() == Approx(32.0 * std::sqrt(pages / osg::PI) + 32.0));
            CHECK(notices.contains("PageRange 1000 m needs about"));
        }
        f->setFadeRange(osg::Vec2(20.0f, 30.0f));
        CHECK(f->getPageReach() == Approx(30.0));
        // A page at the image's largest density: half the density, twice the pages.
        osg::ref_ptr<osg::Image> half = new osg::Image;
        half->allocateImage(1, 1, 1, GL_LUMINANCE, GL_FLOAT);
        *reinterpret_cast<float*>(half->data()) = 0.5f;
        f->setDensityImage(half.get());
        CHECK(f->getPageBudget() == unsigned(std::floor(64.0 * 1048576.0 / budgetBytes(25.0 * 32 * 32))));
        // A page's own 16 KiB count: 1 MiB at 1 per m^2 holds 21 pages of 1024 blades, not 32.
        osg::ref_ptr<GrassField> sparse = pagedField(1.0f, osg::Vec2(-5000, -5000), osg::Vec2(5000, 5000));
        sparse->setMemoryBudget(1.0f);
        CHECK(sparse->getPageBudget() == 21u);
        // At most 4096 pages however sparse; none for a field of no blades.
        sparse->setMemoryBudget(65536.0f);
        CHECK(sparse->getPageBudget() == 4096u);
        CHECK(sparse->getPageReach() == Approx(32.0 * std::sqrt(4096.0 / osg::PI)));
        sparse->setDensity(0.0f);
        sparse->setCount(0);
        CHECK(sparse->getPageBudget() == 0u);
        // The count over the area where the density is 0 (PAGING_ON).
        osg::ref_ptr<GrassField> counted = pagedField(0.0f, osg::Vec2(0, 0), osg::Vec2(100, 100));
        counted->setCount(20000);
        const Blades p = pageOf(*counted, 0, 0);
        CHECK(std::fabs(double(p.roots.size()) - 2.0 * 32 * 32) <= 1.0);
    }
    SECTION("the bound covers the area, built or not")
    {
        osg::ref_ptr<GrassField> f = pagedField(50.0f, osg::Vec2(-5000, -2000), osg::Vec2(7000, 4000));
        const osg::BoundingSphere bound = f->getBound();
        for (const osg::Vec3& corner : {osg::Vec3(-5000, -2000, 0), osg::Vec3(7000, -2000, 0), osg::Vec3(7000, 4000, 0),
                                        osg::Vec3(-5000, 4000, 0)})
            CHECK((corner - bound.center()).length() <= bound.radius());
        CHECK(f->getNumPages() == 0u); // nothing culled yet
    }
}

TEST_CASE("pages grow on an osg::HeightField at its height", "[unit][GrassField][pages]")
{
    // A height field over [0, 64] x [0, 32] rising as z = 0.25 x + 3: its triangles are the plane itself.
    osg::ref_ptr<osg::HeightField> heights = new osg::HeightField;
    heights->allocate(9, 5);
    heights->setOrigin(osg::Vec3(0.0f, 0.0f, 3.0f));
    heights->setXInterval(8.0f);
    heights->setYInterval(8.0f);
    for (unsigned int r = 0; r < 5; ++r)
        for (unsigned int c = 0; c < 9; ++c) heights->setHeight(c, r, 0.25f * 8.0f * c);
    osg::ref_ptr<osg::Geode> ground = new osg::Geode;
    ground->addDrawable(new osg::ShapeDrawable(heights.get()));
    osg::ref_ptr<GrassField> f = pagedField(2.0f, osg::Vec2(0, 0), osg::Vec2(64, 32));
    f->setGroundNode(ground.get());
    for (int ix : {0, 1})
    {
        const Blades p = pageOf(*f, ix, 0);
        CHECK(std::fabs(double(p.roots.size()) - 2.0 * 32 * 32) <= 1.0); // 14 degrees: under the slope limit
        for (const osg::Vec4& r : p.roots) REQUIRE(r.z() == Approx(0.25f * r.x() + 3.0f).margin(1e-3));
    }
}
