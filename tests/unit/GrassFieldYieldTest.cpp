/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's obstacles without a GL context: the program variant and the update traversal only with them,
 * their paths' samples and weights against the rule GrassField.h states, the tiles' bounds and near state,
 * and the example's rolling ball. The bend itself is probed on the GPU (render/GrassFieldYieldRenderTest.cpp).
 */
#include "GrassScene.h"

#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/FrameStamp>
#include <osg/MatrixTransform>
#include <osgUtil/UpdateVisitor>

#include <algorithm>
#include <cmath>

using namespace osgShaderFX;

namespace {

// One update traversal of `field` at simulation time t, as a viewer's.
void updateAt(GrassField& field, double t)
{
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    stamp->setSimulationTime(t);
    osgUtil::UpdateVisitor update;
    update.setFrameStamp(stamp.get());
    field.accept(update);
}

GrassField::Obstacle sphereAt(float x)
{
    GrassField::Obstacle o;
    o.start = o.end = osg::Vec3(x, 0.0f, 0.5f);
    o.radius = 0.4f;
    return o;
}

} // namespace

TEST_CASE("obstacles: a program variant only with them, moved without a rebuild, their paths as documented",
          "[GrassField][yield]")
{
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setCount(200);
    field->setWindStrength(0.0f);
    field->build();
    const osg::StateSet* still = field->getTileGeometry(0)->getParent(0)->getStateSet();
    CHECK(still->getDefinePair("SFX_GRASS_OBSTACLES") == nullptr);
    CHECK(field->getNumChildrenRequiringUpdateTraversal() == 0); // still and nothing to yield to: no per-frame work

    field->setYieldRecovery(1.0f);
    field->setObstacles({sphereAt(0.0f), sphereAt(3.0f), sphereAt(-3.0f)});
    CHECK(field->getNumChildrenRequiringUpdateTraversal() == 1);
    field->build();
    const osg::StateSet* ss = field->getTileGeometry(0)->getParent(0)->getStateSet();
    REQUIRE(ss->getDefinePair("SFX_GRASS_OBSTACLES") != nullptr);
    CHECK(ss->getDefinePair("SFX_GRASS_OBSTACLES")->first == "3");
    CHECK(ss->getDefinePair("SFX_GRASS_TRAIL")->first == std::to_string(GrassField::getTrailLength()));

    // Moving one changes the uniforms at the next update, never the state.
    double times[] = {0.0, 0.1, 0.2, 0.3, 0.45, 0.6};
    for (double t : times)
    {
        field->setObstacle(0, sphereAt(float(t)));
        updateAt(*field, t);
    }
    field->build();
    CHECK(field->getTileGeometry(0)->getParent(0)->getStateSet() == ss);
    osg::Vec4 start;
    REQUIRE(ss->getUniform("sfx_grassObstacles")->getElement(0, start));
    CHECK(start == osg::Vec4(0.6f, 0.0f, 0.5f, 0.4f));

    // The documented samples: every 1/8 s since the last (0, 0.2, 0.45 of the times above: 0.1 and 0.3 come
    // too soon), newest first, weights 1 - age / recovery; past them the last again at weight 0.
    const double sampled[] = {0.6, 0.45, 0.2, 0.0};
    const osg::Uniform* trails = ss->getUniform("sfx_grassTrails");
    for (unsigned int j = 0; j < GrassField::getTrailLength(); ++j)
    {
        osg::Vec4 s;
        REQUIRE(trails->getElement(j, s));
        const double at = sampled[std::min(j, 3u)];
        INFO("sample " << j);
        CHECK(s.x() == Approx(at));
        CHECK(s.w() == Approx(j < 4 ? 1.0 - (0.6 - at) / 1.0 : 0.0).margin(1e-6));
    }
    // Time run backwards (a new viewer) starts the path afresh: one sample, where the obstacle is.
    updateAt(*field, 0.05);
    osg::Vec4 first, second;
    REQUIRE(trails->getElement(0, first));
    REQUIRE(trails->getElement(1, second));
    CHECK(first == osg::Vec4(0.6f, 0.0f, 0.5f, 1.0f));
    CHECK(second.w() == 0.0f);

    // Only the tiles an obstacle reaches draw with its work (SFX_GRASS_NEAR): the tile under obstacle 0 (at
    // x = 0.6) does, a tile further than every obstacle's reach (radius 0.4 + the tallest blade 0.7 + its path
    // 0.6 long) from every obstacle does not.
    int near = 0, far = 0;
    for (unsigned int t = 0; t < field->getNumTiles(); ++t)
    {
        osg::Geometry* tile = field->getTileGeometry(t);
        const osg::BoundingBox box = tile->getBoundingBox();
        const bool drawsNear = tile->getStateSet()->getDefinePair("SFX_GRASS_NEAR") != nullptr;
        double closest = 1e30;
        for (const osg::Vec3& c : {osg::Vec3(0.6f, 0, 0.5f), osg::Vec3(3, 0, 0.5f), osg::Vec3(-3, 0, 0.5f)})
        {
            const osg::Vec3 p(std::clamp(c.x(), box.xMin(), box.xMax()), std::clamp(c.y(), box.yMin(), box.yMax()),
                              std::clamp(c.z(), box.zMin(), box.zMax()));
            closest = std::min(closest, double((p - c).length()));
        }
        INFO("tile " << t << ", " << closest << " m from the nearest obstacle");
        if (closest == 0.0) CHECK(drawsNear);
        if (closest > 0.4 + 0.7 + 0.6 + 0.01) CHECK_FALSE(drawsNear);
        (drawsNear ? near : far) += 1;
    }
    CHECK(near > 0);
    CHECK(far > 0);

    // A pushed top reaches 0.985 of the height sideways, wind or none: each tile's culling bound holds that.
    for (unsigned int t = 0; t < field->getNumTiles(); ++t)
    {
        osg::Geometry* tile = field->getTileGeometry(t);
        int first = 0;
        tile->getStateSet()->getUniform("sfx_grassFirstObject")->get(first);
        const osg::BoundingBox box = tile->getBoundingBox();
        const unsigned int count = tile->getPrimitiveSet(0)->getNumIndices() / 8;
        for (unsigned int i = unsigned(first); i < unsigned(first) + count; ++i)
        {
            osg::Vec4 root, size;
            field->getObject(i, root, size);
            const float reach = 0.985f * size.y() - 1e-4f;
            INFO("object " << i << " of tile " << t);
            CHECK(box.xMin() <= root.x() - reach);
            CHECK(box.xMax() >= root.x() + reach);
            CHECK(box.yMin() <= root.y() - reach);
            CHECK(box.yMax() >= root.y() + reach);
        }
    }

    // No obstacles again: no variant, and back to no per-frame work.
    field->setObstacles({});
    field->build();
    CHECK(field->getTileGeometry(0)->getParent(0)->getStateSet()->getDefinePair("SFX_GRASS_OBSTACLES") == nullptr);
    CHECK(field->getNumChildrenRequiringUpdateTraversal() == 0);
}

TEST_CASE("the example's rolling ball keeps the field's obstacle where it draws the ball", "[GrassField][yield]")
{
    osg::ref_ptr<GrassField> field = osgShaderFX::scenes::createGrassScene(500);
    osg::ref_ptr<osg::MatrixTransform> ball = osgShaderFX::scenes::createRollingBall(*field, 0.6f);
    REQUIRE(field->getObstacles().size() == 1);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(field.get());
    root->addChild(ball.get());
    for (double t : {0.0, 1.5, 7.25})
    {
        osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
        stamp->setSimulationTime(t);
        osgUtil::UpdateVisitor update;
        update.setFrameStamp(stamp.get());
        root->accept(update);
        // On the circle of 6 m about the field's centre, resting on its ground, once round in 12 s.
        const double angle = 2.0 * 3.14159265358979323846 * t / 12.0;
        const osg::Vec3 expected(float(6.0 * std::cos(angle)), float(6.0 * std::sin(angle)), 0.6f);
        INFO("t = " << t);
        CHECK((field->getObstacles()[0].start - expected).length() < 1e-5f);
        CHECK(field->getObstacles()[0].end == field->getObstacles()[0].start);
        CHECK((ball->getMatrix().getTrans() - osg::Vec3d(expected)).length() < 1e-5);
    }
}
