/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The examples' keys (examples/common/ExampleControls.h), pressed as osgViewer delivers them, on the
 * showcase scene: each changes what it says, by the amount it says, and osgViewer's help handler lists
 * every one. Expected values from the keys' descriptions and the thesis's curve.
 */
#include "ExampleControls.h"
#include "ShowcaseScene.h"

#include <catch2/catch.hpp>

#include <osg/ApplicationUsage>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include <cmath>
#include <vector>

using namespace osgShaderFX;

namespace {

struct NoActions : osgGA::GUIActionAdapter
{
    void requestRedraw() override {}
    void requestContinuousUpdate(bool) override {}
    void requestWarpPointer(float, float) override {}
};

bool press(osgGA::GUIEventHandler& handler, int key, double time = 0.0)
{
    osg::ref_ptr<osgGA::GUIEventAdapter> ea = new osgGA::GUIEventAdapter;
    ea->setEventType(osgGA::GUIEventAdapter::KEYDOWN);
    ea->setKey(key);
    ea->setTime(time);
    NoActions aa;
    return handler.handle(*ea, aa, nullptr, nullptr);
}

template <class T> T* named(osg::Node& scene, const std::string& name)
{
    struct Find : osg::NodeVisitor
    {
        Find(const std::string& n) : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), name(n) {}
        void apply(osg::Node& node) override
        {
            if (!found && node.getName() == name) found = dynamic_cast<T*>(&node);
            traverse(node);
        }
        void apply(osg::Drawable& d) override
        {
            if (!found && d.getName() == name) found = dynamic_cast<T*>(&d);
        }
        std::string name;
        T* found = nullptr;
    } find(name);
    scene.accept(find);
    REQUIRE(find.found != nullptr);
    return find.found;
}

double smoothstep(double e0, double e1, double x)
{
    const double t = std::min(std::max((x - e0) / (e1 - e0), 0.0), 1.0);
    return t * t * (3 - 2 * t);
}

} // namespace

TEST_CASE("the examples' keys change what they say and are listed for the help handler", "[examples]")
{
    osg::ref_ptr<osg::Node> scene = scenes::createShowcaseScene(100);
    const examples::Controls controls = examples::controlsFor(*scene);
    osg::ref_ptr<osgGA::GUIEventHandler> handler = examples::createKeyHandler(controls);

    osg::ref_ptr<osg::ApplicationUsage> usage = new osg::ApplicationUsage;
    handler->getUsage(*usage);
    const std::vector<char> keys = {'e', 'i', 'r', 'R', 'x', 'X', 'p', '[', ']', 'w', 'W', 'd', 'D', 'c', 'C'};
    CHECK(usage->getKeyboardMouseBindings().size() == keys.size());
    for (char k : keys)
    {
        INFO("key " << k);
        CHECK(usage->getKeyboardMouseBindings().count(std::string(1, k)) == 1);
    }
    CHECK_FALSE(press(*handler, 'q')); // not ours: osgViewer's handlers get it

    auto* ornaments = named<AnisotropicEffect>(*scene, "ornaments");
    auto* steel = named<AnisotropicEffect>(*scene, "brushed-steel");
    auto* morph = named<MorphGeometry>(*scene, "sphere-to-box");
    auto* grass = named<GrassField>(*scene, "grass");

    REQUIRE(press(*handler, 'x'));
    CHECK(ornaments->getExponent() == Approx(48.0f * 1.5f));
    CHECK(steel->getExponent() == Approx(24.0f * 1.5f));
    REQUIRE(press(*handler, 'X'));
    CHECK(ornaments->getExponent() == Approx(48.0f));
    REQUIRE(press(*handler, 'r'));
    CHECK(ornaments->getTableResolution() == 512);
    REQUIRE(press(*handler, 'R'));
    REQUIRE(press(*handler, 'R'));
    CHECK(steel->getTableResolution() == 128);
    REQUIRE(press(*handler, 'i'));
    CHECK(ornaments->getTableIndexing() == AnisotropicEffect::DOT_PRODUCT);
    // Evaluation: the first effect's next, for all: ANALYTIC -> PER_VERTEX.
    REQUIRE(press(*handler, 'e'));
    CHECK(ornaments->getEvaluation() == AnisotropicEffect::PER_VERTEX);
    CHECK(steel->getEvaluation() == AnisotropicEffect::PER_VERTEX);
    CHECK(controls.text().find("PER_VERTEX / PER_VERTEX, Exponent 48") != std::string::npos);

    // Paused at t = 1.5 s of a 6 s cycle: the thesis's curve at 0.25 holds the shape of that moment.
    REQUIRE(morph->getWeightMode() == MorphGeometry::TIME_DRIVEN);
    REQUIRE(press(*handler, 'p', 1.5));
    CHECK(morph->getWeightMode() == MorphGeometry::STATIC);
    const double curve = smoothstep(0.0, 0.5, 0.25) - smoothstep(0.5, 1.0, 0.25);
    CHECK(morph->getWeight(0) == Approx(curve).margin(1e-6));
    CHECK(controls.text().find("paused, weight 0.50") != std::string::npos);
    REQUIRE(press(*handler, ']'));
    CHECK(morph->getWeight(0) == Approx(curve + 0.1).margin(1e-6));
    REQUIRE(press(*handler, 'p'));
    CHECK(morph->getWeightMode() == MorphGeometry::TIME_DRIVEN);
    CHECK(morph->getWeight(0) == 1.0f);

    const float strength = grass->getWindStrength();
    REQUIRE(press(*handler, 'w'));
    CHECK(grass->getWindStrength() == Approx(strength + 0.25f));
    const osg::Vec2 before = grass->getWindDirection();
    REQUIRE(press(*handler, 'd'));
    const osg::Vec2 after = grass->getWindDirection();
    const double turned = std::atan2(after.y(), after.x()) - std::atan2(before.y(), before.x());
    CHECK(osg::RadiansToDegrees(turned) == Approx(30.0).margin(1e-3));
    CHECK(after.length() == Approx(before.length()));
    REQUIRE(press(*handler, 'c'));
    CHECK(grass->getCount() == 200);
    REQUIRE(press(*handler, 'C'));
    REQUIRE(press(*handler, 'C'));
    CHECK(grass->getCount() == 50);
    CHECK(controls.text().find("Grass: Count 50") != std::string::npos);
}
