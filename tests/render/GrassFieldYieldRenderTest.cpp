/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's obstacles under OSMesa: a sphere rolled through the field by an update callback, the GPU's blade
 * tops read back with the vertex-stage probe and compared with the documented bend computed in double from the
 * same frame times (tests/support/GrassYieldReference.h); the path's recovery; a capsule with the wind; and the
 * field with obstacles drawn.
 */
#include "GrassFieldProbe.h"
#include "GrassWindReference.h"
#include "GrassYieldReference.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/NodeCallback>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>

using namespace osgShaderFX;
using offscreen::GLMode;
using Field = GrassField;

namespace {

using Motion = std::function<std::vector<Field::Obstacle>(double)>;

// Moves the field's obstacles to where `motion` puts them at each update's simulation time, as a user's
// callback would, before the field's own update.
class MoveObstacles : public osg::NodeCallback
{
public:
    explicit MoveObstacles(Motion motion) : _motion(std::move(motion)) {}
    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        Field* field = static_cast<Field*>(node);
        const std::vector<Field::Obstacle> where = _motion(nv->getFrameStamp()->getSimulationTime());
        for (unsigned int i = 0; i < where.size(); ++i) field->setObstacle(i, where[i]);
        traverse(node, nv);
    }

private:
    Motion _motion;
};

osg::ref_ptr<Field> smallField(unsigned int count)
{
    osg::ref_ptr<Field> f = new Field;
    f->setAreaMin(osg::Vec2(-3.0f, -1.5f));
    f->setAreaMax(osg::Vec2(3.0f, 1.5f));
    f->setCount(count);
    f->setSeed(25);
    f->setHeightRange(osg::Vec2(0.4f, 0.7f));
    f->setWidthRange(osg::Vec2(0.1f, 0.2f));
    f->setWindStrength(0.0f);
    return f;
}

// A sphere of radius 0.5 rolling along x on the ground at 2 m/s, from x = -2.5 at t = 0.
std::vector<Field::Obstacle> rolling(double t)
{
    Field::Obstacle o;
    o.start = o.end = osg::Vec3(float(-2.5 + 2.0 * t), 0.1f, 0.5f);
    o.radius = 0.5f;
    return {o};
}

struct Comparison
{
    int compared = 0, pushed = 0, behind = 0, upright = 0;
    double worst = 0.0; ///< the largest top error, as a fraction of the blade's height
};

// Frames at t_k = time - (frames - k) interval (the probe's), the reference updated at each, then every
// object's top against it. Objects where float rounding may choose another push (two within 1e-4 of each
// other in different directions, within 1e-4) or where the direction away is ill-conditioned are left out.
Comparison compare(Field& field, const Motion& motion, double time, unsigned int frames, double interval, GLMode mode,
                   std::function<osg::Vec2d(const osg::Vec4&, double)> wind = nullptr)
{
    test::GrassYieldReference reference(field);
    for (unsigned int k = 0; k <= frames; ++k)
    {
        const double t = std::max(0.0, time - (frames - k) * interval);
        reference.update(t, motion(t));
    }
    test::GrassProbe probe;
    std::string error;
    field.setUpdateCallback(new MoveObstacles(motion));
    const bool rendered =
        test::probeGrass(field, time, mode, probe, error, test::GrassProbe::rootTopAndCorners(), frames, interval);
    field.setUpdateCallback(nullptr);
    INFO(error);
    REQUIRE(rendered);
    Comparison c;
    const double x = motion(time)[0].start.x();
    for (unsigned int i = 0; i < field.getNumObjects(); ++i)
    {
        osg::Vec4 root, size;
        field.getObject(i, root, size);
        const osg::Vec3d r(root.x(), root.y(), root.z());
        const double h = size.y();
        const test::GrassYieldReference::Push p = reference.push(r, h);
        if (p.strength > 0.0 && (p.rival > p.strength - 1e-4 || p.across < 1e-3)) continue;
        const osg::Vec2d w = wind ? wind(root, time) : osg::Vec2d();
        const osg::Vec3d expected = reference.topOffset(r, h, w);
        const double d = (osg::Vec3d(probe.top(i)) - expected).length() / h;
        c.worst = std::max(c.worst, std::isfinite(d) ? d : 1e30);
        ++c.compared;
        if (p.strength > 0.3) ++c.pushed;
        if (p.strength > 0.3 && root.x() < x - 0.8) ++c.behind; // pushed by the path alone
        if (p.strength == 0.0 && !wind && probe.top(i) == osg::Vec3(0.0f, 0.0f, size.y())) ++c.upright;
    }
    return c;
}

} // namespace

TEST_CASE("a sphere rolled through the field bends the blades as documented, its path recovering",
          "[render][GrassField][yield]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO((mode == GLMode::Compatibility ? "compatibility" : "aliasing"));
    osg::ref_ptr<Field> field = smallField(4000);
    field->setObstacles(rolling(0.0));
    field->setYieldRecovery(1.0f);
    // 1.5 s at 20 frames a second: the sphere from x = -2.5 to 0.5, its path sampled every 1/8 s.
    const Comparison c = compare(*field, rolling, 1.5, 30, 0.05, mode);
    INFO(c.compared << " compared, " << c.pushed << " pushed, " << c.behind << " behind the sphere, " << c.upright
                    << " upright; worst " << c.worst << " of the height");
    if (std::getenv("OSGSHADERFX_REPORT")) WARN("yield: worst top error " << c.worst << " of the height");
    CHECK(c.compared > 3800);
    CHECK(c.worst < 1e-4);
    CHECK(c.pushed > 100);
    CHECK(c.behind > 30);    // still bent where the sphere was, recovering
    CHECK(c.upright > 2000); // untouched blades exactly upright
}

TEST_CASE("after the recovery time the blades the sphere passed stand up again", "[render][GrassField][yield]")
{
    osg::ref_ptr<Field> field = smallField(3000);
    field->setObstacles(rolling(0.0));
    field->setYieldRecovery(0.5f);
    // The sphere leaves the field at t = 3 (x = 3.5): at t = 4 every path sample is older than the recovery.
    const Comparison c = compare(*field, rolling, 4.0, 80, 0.05, GLMode::Compatibility);
    INFO(c.compared << " compared, " << c.pushed << " pushed, " << c.upright << " upright; worst " << c.worst);
    CHECK(c.pushed == 0);
    CHECK(c.upright == c.compared);
    CHECK(c.worst < 1e-6);
}

TEST_CASE("a moving capsule in the wind: the push adds to the wind's bend, clamped", "[render][GrassField][yield]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    osg::ref_ptr<Field> field = smallField(3000);
    field->setWindStrength(1.5f);
    field->setSineMethod(Field::NATIVE_SINE);
    const Motion leg = [](double t) {
        Field::Obstacle o;
        o.start = osg::Vec3(float(1.5 - 1.2 * t), -0.6f, 0.0f);
        o.end = osg::Vec3(float(1.5 - 1.2 * t), 0.4f, 0.9f);
        o.radius = 0.2f;
        return std::vector<Field::Obstacle>{o};
    };
    field->setObstacles(leg(0.0));
    field->setYieldRecovery(2.0f);
    const test::GrassWindReference windReference(*field);
    osg::Vec2d direction(field->getWindDirection().x(), field->getWindDirection().y());
    direction.normalize();
    const Comparison c = compare(*field, leg, 1.25, 25, 0.05, mode, [&](const osg::Vec4& root, double t) {
        return direction * windReference.sway(root.x(), root.y(), t);
    });
    INFO(c.compared << " compared, " << c.pushed << " pushed; worst " << c.worst << " of the height");
    CHECK(c.compared > 2800);
    // GLSL's sin on the wrapped phase against std::sin on the whole one: the wind tests' bound.
    CHECK(c.worst < 2e-4);
    CHECK(c.pushed > 50);
}

TEST_CASE("the field as drawn bends where an obstacle reaches and nowhere else", "[render][GrassField][yield]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    auto render = [mode](bool withSphere) {
        osg::ref_ptr<Field> field = smallField(6000);
        field->setTileSize(1.0f);                          // many tiles: most drawn without the obstacles' work
        if (withSphere) field->setObstacles(rolling(1.0)); // at x = -0.5
        offscreen::RenderSettings settings;
        settings.width = 240, settings.height = 120;
        settings.glMode = mode;
        settings.frameFromBound = false;
        settings.view = {osg::Vec3d(0, 0, 9), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 1, 0)};
        settings.fovy = 20.0;
        return test::renderOrFail(field.get(), settings);
    };
    osg::ref_ptr<osg::Image> still = render(false), pushed = render(true);
    // The view: x = -3..3 across 240 pixels (40 a metre) at the ground. The sphere (x = -0.5, y = 0.1) reaches
    // 0.5 + 0.7 m of blade middles, and those blades' tops 0.7 further: 1.9 m, 76 pixels (the blades' own
    // width and the perspective of their height add a little).
    int changed = 0, outside = 0;
    for (int y = 0; y < still->t(); ++y)
        for (int x = 0; x < still->s(); ++x)
        {
            const osg::Vec4 a = test::pixelAt(*still, x, y), b = test::pixelAt(*pushed, x, y);
            if ((a - b).length() < 1e-6f) continue;
            ++changed;
            const double dx = (x + 0.5 - 120.0) / 40.0 + 0.5, dy = (y + 0.5 - 60.0) / 40.0 - 0.1;
            if (std::sqrt(dx * dx + dy * dy) > 2.3) ++outside;
        }
    INFO(changed << " pixels changed, " << outside << " of them beyond the sphere's reach");
    CHECK(changed > 500);
    CHECK(outside == 0);
}
