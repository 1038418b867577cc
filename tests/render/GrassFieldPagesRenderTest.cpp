/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * A paged GrassField under OSMesa and osgViewer's own DatabasePager: an offline render waits for the pages the
 * frame needs and draws them; the blades the pager built are the page's, from the seed and the index (picked where
 * getPageObjects() puts them), what is not built is not picked; flying across a field of 10 km at 50 m/s the
 * pages held never pass the budget and follow the eye.
 */
#include "GrassScene.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/PagedLOD>
#include <osg/Texture2D>
#include <osgDB/Callbacks>
#include <osgDB/Options>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <OpenThreads/Thread>

#include <algorithm>
#include <cmath>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

osg::ref_ptr<GrassField> terrain(float half = 5000.0f)
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-half, -half));
    f->setAreaMax(osg::Vec2(half, half));
    f->setDensity(50.0f);
    f->setWindStrength(0.0f);
    f->setGroundMode(GrassField::GROUND_OFF); // blades alone on black: what is drawn is the pages'
    return f;
}

offscreen::RenderSettings groundView(unsigned int size)
{
    offscreen::RenderSettings s;
    s.width = s.height = size;
    s.frameFromBound = false;
    s.view = {osg::Vec3d(0.0, 0.0, 1.5), osg::Vec3d(20.0, 0.0, 0.0), osg::Vec3d(0.0, 0.0, 1.0)};
    s.headlight = false;
    s.nearFarRatio = 1e-5;
    return s;
}

double drawnFraction(const osg::Image& image, int rows)
{
    int drawn = 0;
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < image.s(); ++x)
        {
            const osg::Vec4 p = test::pixelAt(image, x, y);
            drawn += osg::Vec3(p.r(), p.g(), p.b()).length2() > 1e-4f;
        }
    return double(drawn) / (rows * image.s());
}

} // namespace

TEST_CASE("an offline render waits for the pager's pages and draws them, an interactive first frame has none",
          "[render][GrassField][pages]")
{
    osg::ref_ptr<GrassField> field = terrain();
    field->setPageRange(40.0f);
    REQUIRE(field->isPaged());
    offscreen::RenderSettings settings = groundView(96);
    settings.warmupFrames = 0;
    settings.pagerTimeLimit = 0.0; // as an interactive frame: nothing waits
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> first = renderer.render(field.get(), settings);
    REQUIRE(first.valid());
    CHECK(drawnFraction(*first, 48) == 0.0); // the pages were only asked for
    CHECK(field->getNumPages() > 0u);

    osg::ref_ptr<GrassField> again = terrain();
    again->setPageRange(40.0f);
    settings.pagerTimeLimit = 60.0;
    osg::ref_ptr<osg::Image> waited = renderer.render(again.get(), settings);
    REQUIRE(waited.valid());
    INFO(renderer.pagerWaitSeconds() << " s, " << renderer.pagerWaitFrames() << " frames");
    CHECK(renderer.pagerFinished());
    CHECK(renderer.pagerWaitFrames() > 0u);
    // Those in view are built; those held behind the eye are asked for only once they are in view.
    CHECK(again->getNumPagesBuilt() >= 4u);
    CHECK(again->getNumPages() <= again->getPageBudget());
    // The lower half looks at the ground from 1.5 m: solid grass.
    CHECK(drawnFraction(*waited, 48) > 0.9);
    std::vector<double> times;
    again->getPageBuildTimes(times);
    CHECK(times.size() >= again->getNumPagesBuilt());
}

TEST_CASE("the pages built are picked where their blades stand, what is not built is not",
          "[render][GrassField][pages]")
{
    osg::ref_ptr<GrassField> field = terrain();
    field->setPageRange(40.0f);
    field->setGroundMode(GrassField::GROUND_ON);
    offscreen::RenderSettings settings = groundView(64);
    test::renderOrFail(field.get(), settings);
    REQUIRE(field->getNumPagesBuilt() > 0u);

    std::vector<osg::Vec4> roots, sizes;
    field->getPageObjects(0, 0, roots, sizes); // the eye's page: built
    REQUIRE(roots.size() > 1000u);
    auto pick = [&](const osg::Vec3& from, const osg::Vec3& to, osg::Vec3& hit) {
        osg::ref_ptr<osgUtil::LineSegmentIntersector> ray = new osgUtil::LineSegmentIntersector(from, to);
        osgUtil::IntersectionVisitor visitor(ray.get());
        field->accept(visitor);
        if (ray->containsIntersections()) hit = ray->getFirstIntersection().getWorldIntersectPoint();
        return ray->containsIntersections();
    };
    // A segment of 4 cm across a blade's root, 0.1 m up, crosses that blade's two quads (at rest, upright) there.
    int onBlades = 0;
    for (std::size_t i = 0; i < roots.size(); i += roots.size() / 50)
    {
        const osg::Vec3 root(roots[i].x(), roots[i].y(), 0.1f);
        osg::Vec3 hit;
        onBlades += pick(root - osg::Vec3(0.02f, 0.0f, 0.0f), root + osg::Vec3(0.02f, 0.0f, 0.0f), hit) &&
                    std::fabs(hit.y() - root.y()) < 1e-4f;
    }
    CHECK(onBlades >= 48);
    // 3 km away nothing was built: no blade there, the ground quad below.
    osg::Vec3 hit;
    CHECK_FALSE(pick(osg::Vec3(2999.98f, 1234.5f, 0.1f), osg::Vec3(3000.02f, 1234.5f, 0.1f), hit));
    REQUIRE(pick(osg::Vec3(3000.0f, 1234.5f, 10.0f), osg::Vec3(3000.0f, 1234.5f, -10.0f), hit));
    CHECK(hit.z() == Approx(0.0f).margin(1e-4));
}

TEST_CASE("flying across 10 km at 50 m/s the pages held keep to the budget and follow the eye",
          "[render][GrassField][pages]")
{
    osg::ref_ptr<GrassField> field = terrain();
    field->setMemoryBudget(16.0f); // 10 pages of 51 200 blades (1.58 MiB each)
    field->setPageSize(32.0f);
    REQUIRE(field->getPageBudget() == 10u);
    const double budget = 16.0 * 1048576.0;
    osg::ref_ptr<osg::MatrixTransform> world = scenes::carryBack(field.get(), 50.0);
    offscreen::RenderSettings settings = groundView(48);
    settings.warmupFrames = 60; // 3 s: 150 m, 2.5 m a frame
    settings.frameInterval = 1.0 / 20.0;
    settings.time = 3.0;
    unsigned int mostPages = 0;
    double mostBytes = 0.0;
    settings.betweenFrames = [&](unsigned int, const std::vector<osg::State*>&) {
        mostPages = std::max(mostPages, field->getNumPages());
        mostBytes = std::max(mostBytes, field->getPagedBytes());
        // The pager's threads work beside the frames: a frame of 25 ms (this one is far quicker) gives them
        // the time an interactive viewer's frames would.
        OpenThreads::Thread::microSleep(25000);
    };
    test::renderOrFail(world.get(), settings);
    INFO("at most " << mostPages << " pages, " << mostBytes / 1048576.0 << " MiB");
    CHECK(mostPages <= 10u);
    CHECK(mostBytes <= budget);
    std::vector<double> times;
    field->getPageBuildTimes(times);
    CHECK(times.size() > 10u); // pages were let go and others built as the eye went
    // The eye is at x = 150 m of the field now: every page built is within the reach of it (a page held stays
    // to 1.1 times the reach), and the nearest are among them.
    std::vector<std::pair<int, int>> built;
    field->getPagesBuilt(built);
    const double reach = field->getPageReach();
    auto distance = [](int ix, int iy) {
        const double dx = std::max({ix * 32.0 - 150.0, 0.0, 150.0 - (ix + 1) * 32.0});
        const double dy = std::max({iy * 32.0, 0.0, -(iy + 1) * 32.0});
        return std::sqrt(dx * dx + dy * dy + 1.5 * 1.5);
    };
    for (const auto& page : built)
    {
        INFO("page " << page.first << " " << page.second);
        CHECK(distance(page.first, page.second) <= reach * 1.1 + 1e-6);
    }
    CHECK(std::find(built.begin(), built.end(), std::make_pair(5, 0)) != built.end()); // ahead of the eye
    CHECK(field->getNumPagesBuilt() > 0u);
}

TEST_CASE("a paged field's blades yield to an obstacle near them, and a texture forced on unit 1 above changes nothing",
          "[render][GrassField][pages]")
{
    offscreen::RenderSettings settings = groundView(96);
    settings.view = {osg::Vec3d(0.0, 0.0, 1.5), osg::Vec3d(5.0, 0.0, 0.0), osg::Vec3d(0.0, 0.0, 1.0)};
    auto frame = [&](float ballX, bool textureAbove) {
        osg::ref_ptr<GrassField> field = terrain();
        field->setPageRange(20.0f);
        GrassField::Obstacle ball;
        ball.start = ball.end = osg::Vec3(ballX, 0.0f, 0.3f);
        ball.radius = 0.6f;
        field->setObstacles({ball});
        osg::ref_ptr<osg::Group> root = new osg::Group;
        root->addChild(field.get());
        if (textureAbove)
        {
            osg::ref_ptr<osg::Image> white = new osg::Image;
            white->allocateImage(1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE);
            std::fill(white->data(), white->data() + 4, 255);
            // OVERRIDE, as a user's state that must win below: the objects' buffer must go to another unit.
            root->getOrCreateStateSet()->setTextureAttributeAndModes(
                1, new osg::Texture2D(white.get()), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
        }
        return test::renderOrFail(root.get(), settings);
    };
    osg::ref_ptr<osg::Image> far = frame(3000.0f, false), near = frame(5.0f, false), under = frame(3000.0f, true);
    const test::Comparison pushed = test::compareImages(*near, *far, test::Tolerance::identical());
    INFO("pushed: " << pushed.summary());
    CHECK(pushed.fractionOver > 0.01);
    CHECK(drawnFraction(*far, 40) > 0.9);
    // The objects' buffer moves to unit 2 under a texture forced on unit 1, and the frame stays the same.
    const test::Comparison moved = test::compareImages(*under, *far, test::Tolerance::identical());
    INFO("under a texture on unit 1: " << moved.summary());
    CHECK(moved.passed);
}

namespace {

// A paged ground: one PagedLOD whose tile, a flat quad at z = 2 over [0, 64] x [0, 32], the pager reads from a
// ReadFileCallback that takes `delay` seconds (a terrain tile from a disc), so the grass's pages asked for in the
// same frame are built before it arrives.
class SlowGroundTile : public osgDB::ReadFileCallback
{
public:
    osgDB::ReaderWriter::ReadResult readNode(const std::string&, const osgDB::Options*) override
    {
        OpenThreads::Thread::microSleep(300000);
        osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        for (const osg::Vec3& p : {osg::Vec3(0, 0, 2), osg::Vec3(64, 0, 2), osg::Vec3(64, 32, 2), osg::Vec3(0, 32, 2)})
            v->push_back(p);
        quad->setVertexArray(v.get());
        quad->setNormalArray(new osg::Vec3Array(1, &osg::Z_AXIS), osg::Array::BIND_OVERALL);
        quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(quad.get());
        return osgDB::ReaderWriter::ReadResult(geode.get());
    }
};

} // namespace

TEST_CASE("on a paged ground the blades appear when their ground does", "[render][GrassField][pages]")
{
    osg::ref_ptr<osg::PagedLOD> ground = new osg::PagedLOD;
    ground->setCenterMode(osg::LOD::USER_DEFINED_CENTER);
    ground->setCenter(osg::Vec3(32.0f, 16.0f, 2.0f));
    ground->setRadius(40.0f);
    ground->setFileName(0, "slow ground tile");
    ground->setRange(0, 0.0f, 1e6f);
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options;
    options->setReadFileCallback(new SlowGroundTile);
    ground->setDatabaseOptions(options.get());

    osg::ref_ptr<GrassField> field = new GrassField;
    field->setAreaMin(osg::Vec2(0, 0));
    field->setAreaMax(osg::Vec2(64, 32));
    field->setDensity(2.0f);
    field->setPaging(GrassField::PAGING_ON);
    field->setWindStrength(0.0f);
    field->setGroundNode(ground.get());
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(ground.get());
    root->addChild(field.get());
    // No tile loaded yet: the bound is the terrain's sphere over the area, not nothing.
    const osg::BoundingSphere bound = field->getBound();
    REQUIRE(bound.valid());
    for (const osg::Vec3& corner : {osg::Vec3(0, 0, 2), osg::Vec3(64, 0, 2), osg::Vec3(64, 32, 2), osg::Vec3(0, 32, 2)})
        CHECK((corner - bound.center()).length() <= bound.radius());

    offscreen::RenderSettings settings = groundView(64);
    settings.view = {osg::Vec3d(32.0, -30.0, 12.0), osg::Vec3d(32.0, 16.0, 2.0), osg::Vec3d(0.0, 0.0, 1.0)};
    settings.warmupFrames = 0;
    offscreen::OffscreenRenderer renderer;
    REQUIRE(renderer.render(root.get(), settings).valid());
    INFO("waited " << renderer.pagerWaitSeconds() << " s");
    CHECK(renderer.pagerFinished());
    REQUIRE(ground->getNumChildren() == 1u); // the tile arrived
    std::vector<double> builds;
    field->getPageBuildTimes(builds);
    CHECK(builds.size() > field->getNumPagesBuilt()); // built before the ground, and again on it

    // Each page's blades stand on the tile now: a segment of 4 cm across a root, 0.1 m above the ground, meets one.
    int onBlades = 0, tried = 0;
    for (int ix : {0, 1})
    {
        std::vector<osg::Vec4> roots, sizes;
        field->getPageObjects(ix, 0, roots, sizes);
        REQUIRE(roots.size() > 1000u);
        for (std::size_t i = 0; i < roots.size(); i += roots.size() / 20, ++tried)
        {
            CHECK(roots[i].z() == Approx(2.0f));
            const osg::Vec3 at(roots[i].x(), roots[i].y(), 2.1f);
            osg::ref_ptr<osgUtil::LineSegmentIntersector> ray = new osgUtil::LineSegmentIntersector(
                at - osg::Vec3(0.02f, 0.0f, 0.0f), at + osg::Vec3(0.02f, 0.0f, 0.0f));
            osgUtil::IntersectionVisitor visitor(ray.get());
            field->accept(visitor);
            onBlades += ray->containsIntersections();
        }
    }
    CHECK(onBlades >= tried - 2);
}
