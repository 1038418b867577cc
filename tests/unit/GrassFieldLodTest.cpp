/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's distance LOD without a GL context: with LodDistance L each tile is an osg::LOD whose level l, from
 * L 2^(l-1) (level 0 from 0) to the next level's start (the last to any distance), draws the tile's first
 * count / 2^l objects, 2^l times as wide (sfx_grassWiden); the levels share the tile's own state, swapped alike
 * when an obstacle comes near; without it the tiles are drawn as ever. The frames are in
 * render/GrassFieldLodRenderTest.cpp.
 */
#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/FrameStamp>
#include <osg/LOD>
#include <osgUtil/UpdateVisitor>

#include <limits>

using namespace osgShaderFX;

namespace {

int drawnObjects(const osg::Geometry& g)
{
    return static_cast<const osg::DrawArrays*>(g.getPrimitiveSet(0))->getCount() / 8;
}

float widen(const osg::Node& level)
{
    float w = 0.0f;
    const osg::Uniform* u = level.getStateSet() ? level.getStateSet()->getUniform("sfx_grassWiden") : nullptr;
    if (u) u->get(w);
    return w;
}

} // namespace

TEST_CASE("with LodDistance each tile's far levels draw half the blades per doubling, twice as wide",
          "[unit][GrassField][lod]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setCount(20000); // 20 m x 20 m in tiles of 8 m: runs of up to 4096 objects
    f->setWindStrength(0.0f);
    f->setLodDistance(10.0f);
    REQUIRE(f->getNumTiles() > 0u);
    const float inf = std::numeric_limits<float>::max();
    for (unsigned int i = 0; i < f->getNumTiles(); ++i)
    {
        osg::Geometry* tile = f->getTileGeometry(i);
        const int count = drawnObjects(*tile);
        REQUIRE(tile->getNumParents() == 1u);
        osg::Node* level0 = tile->getParent(0);
        REQUIRE(level0->getNumParents() == 1u);
        osg::LOD* lod = dynamic_cast<osg::LOD*>(level0->getParent(0));
        REQUIRE(lod != nullptr);
        INFO("tile " << i << " of " << count << " objects");
        REQUIRE(lod->getNumChildren() == 4u); // every run here holds 8 objects or more
        const float starts[] = {0.0f, 10.0f, 20.0f, 40.0f}, ends[] = {10.0f, 20.0f, 40.0f, inf};
        for (unsigned int l = 0; l < 4; ++l)
        {
            CHECK(lod->getMinRange(l) == starts[l]);
            CHECK(lod->getMaxRange(l) == ends[l]);
            const osg::Geode* level = lod->getChild(l)->asGeode();
            REQUIRE(level != nullptr);
            const osg::Geometry* g = level->getDrawable(0)->asGeometry();
            CHECK(drawnObjects(*g) == (count >> l));
            CHECK(widen(*level) == float(1u << l));
            CHECK(g->getStateSet() == tile->getStateSet()); // the run's first object, its near state
            CHECK(g->getVertexArray() == tile->getVertexArray());
            CHECK(g->getBoundingBox().xMin() == tile->getBoundingBox().xMin());
        }
    }
    const osg::StateSet* shared = f->getTileGeometry(0)->getParent(0)->getParent(0)->getParent(0)->getStateSet();
    REQUIRE(shared != nullptr);
    CHECK(shared->getDefinePair("SFX_GRASS_LOD") != nullptr);

    // An obstacle near: the tile's levels take the near state with it.
    GrassField::Obstacle ball;
    ball.start = ball.end = osg::Vec3(0.0f, 0.0f, 0.5f);
    ball.radius = 0.5f;
    f->setObstacles({ball});
    f->build();
    osgUtil::UpdateVisitor update;
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    stamp->setSimulationTime(1.0);
    update.setFrameStamp(stamp.get());
    f->accept(update);
    unsigned int near = 0;
    for (unsigned int i = 0; i < f->getNumTiles(); ++i)
    {
        osg::Geometry* tile = f->getTileGeometry(i);
        near += tile->getStateSet()->getDefinePair("SFX_GRASS_NEAR") != nullptr;
        osg::LOD* lod = static_cast<osg::LOD*>(tile->getParent(0)->getParent(0));
        for (unsigned int l = 1; l < lod->getNumChildren(); ++l)
            CHECK(lod->getChild(l)->asGeode()->getDrawable(0)->getStateSet() == tile->getStateSet());
    }
    CHECK(near > 0u);
    CHECK(near < f->getNumTiles());

    // Without LodDistance: the tiles in one Geode, no define.
    f->setLodDistance(0.0f);
    f->build();
    CHECK(f->getTileGeometry(0)->getParent(0)->getParent(0) != nullptr);
    CHECK(dynamic_cast<osg::LOD*>(f->getTileGeometry(0)->getParent(0)->getParent(0)) == nullptr);
    CHECK(f->getTileGeometry(0)->getParent(0)->getStateSet()->getDefinePair("SFX_GRASS_LOD") == nullptr);
}

TEST_CASE("a run of few objects keeps only the levels that draw fewer", "[unit][GrassField][lod]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(0, 0));
    f->setAreaMax(osg::Vec2(1, 1));
    f->setCount(3); // one tile of 3 objects: levels of 3 and 1 (3 >> 1 = 1; 3 >> 2 would be 0, drawn as 1)
    f->setLodDistance(5.0f);
    REQUIRE(f->getNumTiles() == 1u);
    osg::LOD* lod = dynamic_cast<osg::LOD*>(f->getTileGeometry(0)->getParent(0)->getParent(0));
    REQUIRE(lod != nullptr);
    REQUIRE(lod->getNumChildren() == 2u);
    CHECK(drawnObjects(*lod->getChild(1)->asGeode()->getDrawable(0)->asGeometry()) == 1);
    CHECK(lod->getMaxRange(1) == std::numeric_limits<float>::max());
    CHECK(widen(*lod->getChild(1)) == 2.0f);
}
