/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * MorphGeometry under intersection visitors: picked where it is drawn, at its current weights (set, or a
 * TIME_DRIVEN morph's at the last frame's time), with or without a KdTree over its base shape; a disabled
 * morph as its base shape.
 */
#include "TestGeometry.h"

#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/FrameStamp>
#include <osg/Geode>
#include <osg/KdTree>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>
#include <osgUtil/UpdateVisitor>

#include <cmath>

using namespace osgShaderFX;
using osgShaderFX::test::scaled;

namespace {

// Whether a ray along +y through (x, z) meets `node`; the y of the first hit in `y`.
bool rayHits(osg::Node& node, float x, float z, float& y)
{
    osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
        new osgUtil::LineSegmentIntersector(osg::Vec3(x, -10.0f, z), osg::Vec3(x, 10.0f, z));
    osgUtil::IntersectionVisitor visitor(ray.get());
    node.accept(visitor);
    if (!ray->containsIntersections()) return false;
    y = float(ray->getFirstIntersection().getWorldIntersectPoint().y());
    return true;
}

} // namespace

TEST_CASE("a morph is picked where it is drawn, at its current weights", "[MorphGeometry]")
{
    // A unit quad in the xz plane at y = 0; its target is the quad moved by (3, 2, 0). At weight w
    // it stands at x in [3w, 1 + 3w], y = 2w.
    // As 8 x 8 quads, enough triangles for a KdTree.
    osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
            for (const osg::Vec2& c : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)})
                corners->push_back(osg::Vec3((i + c.x()) / 8.0f, 0.0f, (j + c.y()) / 8.0f));
    quad->setVertexArray(corners.get());
    quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, int(corners->size())));
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*quad, osg::CopyOp::DEEP_COPY_ARRAYS);
    REQUIRE(m->addTarget(scaled(*corners, 1.0f, osg::Vec3(3, 2, 0)).get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f) ==
            0);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(m.get());
    const bool kdTree = GENERATE(false, true);
    INFO((kdTree ? "with" : "without") << " a KdTree built over the base shape");
    if (kdTree)
    {
        osg::ref_ptr<osg::KdTreeBuilder> builder = new osg::KdTreeBuilder;
        geode->accept(*builder);
        REQUIRE(dynamic_cast<osg::KdTree*>(m->getShape()) != nullptr);
    }

    for (float w : {0.0f, 1.0f, 0.5f, 0.0f})
    {
        INFO("weight " << w);
        m->setWeight(0, w);
        float y = 0.0f;
        CHECK(rayHits(*geode, 0.45f + 3.0f * w, 0.55f, y)); // inside the quad where it is drawn
        CHECK(y == Approx(2.0f * w).margin(1e-5));
        if (w > 0.4f) CHECK_FALSE(rayHits(*geode, 0.45f, 0.55f, y)); // where the base shape was
    }
    SECTION("a TIME_DRIVEN morph is picked at the last frame's time, where that frame drew it")
    {
        // LINEAR_ONE_WAY over a 4 s period: at time t the weight is frac(t / 4), the quad at x in
        // [3 f, 1 + 3 f], y = 2 f.
        m->setWeight(0, 1.0f);
        m->setWeightMode(MorphGeometry::TIME_DRIVEN);
        m->setCurve(MorphGeometry::LINEAR_ONE_WAY);
        m->setPeriod(4.0);
        for (double t : {1.0, 7.0, 2.0})
        {
            const double f = t / 4.0 - std::floor(t / 4.0);
            INFO("time " << t << " s, weight " << f);
            osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
            stamp->setSimulationTime(t);
            osgUtil::UpdateVisitor update;
            update.setFrameStamp(stamp.get());
            geode->accept(update);
            float y = -1.0f;
            CHECK(rayHits(*geode, float(0.45 + 3.0 * f), 0.55f, y));
            CHECK(y == Approx(2.0 * f).margin(1e-5));
            CHECK_FALSE(rayHits(*geode, 0.45f, 0.55f, y)); // not at the base shape, time 0's
        }
    }
    SECTION("a disabled morph is picked as its base shape, which is what it draws")
    {
        m->setWeight(0, 1.0f);
        m->setEnabled(false);
        float y = 1.0f;
        CHECK(rayHits(*geode, 0.45f, 0.55f, y));
        CHECK(y == Approx(0.0f).margin(1e-5));
    }
}
