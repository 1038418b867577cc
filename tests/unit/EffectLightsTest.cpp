/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The effect kit's lights (EffectLights), one row per class that takes them: the same list, the same
 * refusals naming the class, the same update-traversal bookkeeping. */
#include "NotifyCapture.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <functional>
#include <string>

using namespace osgShaderFX;

namespace {

struct LitClass
{
    const char* name;
    std::function<osg::ref_ptr<osg::Node>()> make;
    std::function<osg::ref_ptr<osg::Node>(const osg::Node&)> copy;
};

EffectLights& lightsOf(osg::Node& node)
{
    return *dynamic_cast<EffectLights*>(&node);
}

const LitClass kClasses[] = {
    {"AnisotropicEffect", [] { return osg::ref_ptr<osg::Node>(new AnisotropicEffect); },
     [](const osg::Node& n) {
         return osg::ref_ptr<osg::Node>(new AnisotropicEffect(static_cast<const AnisotropicEffect&>(n)));
     }},
    {"MorphGeometry", [] { return osg::ref_ptr<osg::Node>(new MorphGeometry); },
     [](const osg::Node& n) {
         return osg::ref_ptr<osg::Node>(new MorphGeometry(static_cast<const MorphGeometry&>(n)));
     }},
};

} // namespace

TEST_CASE("both lit classes keep the lights given, refuse a ninth naming the class, and ask for the update "
          "traversal once while they hold any",
          "[EffectLights]")
{
    for (const LitClass& c : kClasses)
    {
        INFO(c.name);
        osg::ref_ptr<osg::Node> node = c.make();
        EffectLights& lights = lightsOf(*node);
        CHECK(node->getNumChildrenRequiringUpdateTraversal() == 0);
        osg::ref_ptr<osg::Light> eye = new osg::Light(2);
        lights.addLight(new osg::Light(0));
        lights.addLight(eye.get(), true);
        CHECK(lights.getNumLights() == 2);
        CHECK(lights.getLight(1) == eye.get());
        CHECK(lights.isLightInEyeSpace(1));
        CHECK_FALSE(lights.isLightInEyeSpace(0));
        CHECK(lights.getLight(2) == nullptr);
        CHECK(node->getNumChildrenRequiringUpdateTraversal() == 1); // once, however many lights

        test::NotifyCapture capture;
        for (int i = 0; i < 7; ++i) lights.addLight(new osg::Light(i));
        CHECK(lights.getNumLights() == EffectLights::getMaxNumLights());
        CHECK(capture.contains(std::string("osgShaderFX::") + c.name + ": at most 8 lights"));
        lights.addLight(nullptr);
        CHECK(lights.getNumLights() == 8);

        osg::ref_ptr<osg::Node> copy = c.copy(*node);
        CHECK(lightsOf(*copy).getNumLights() == 8);
        CHECK(lightsOf(*copy).getLight(1) == eye.get());
        CHECK(copy->getNumChildrenRequiringUpdateTraversal() == 1);

        lights.removeLights();
        CHECK(lights.getNumLights() == 0);
        CHECK(node->getNumChildrenRequiringUpdateTraversal() == 0);
        lights.removeLights(); // nothing to forget: nothing changes
        CHECK(node->getNumChildrenRequiringUpdateTraversal() == 0);
        CHECK(lightsOf(*copy).getNumLights() == 8); // the copy's list is its own
    }
}
