/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "Shadow.h"

#include "DrawState.h"

#include <osg/Camera>
#include <osg/Notify>
#include <osg/io_utils>
#include <osgShadow/ShadowMap>
#include <osgShadow/ShadowedScene>
#include <osgShadow/ViewDependentShadowMap>

#include <OpenThreads/Mutex>
#include <OpenThreads/ScopedLock>

#include <set>
#include <sstream>

namespace osgShaderFX {
namespace detail {

namespace {

void warnUnsupportedOnce(const osgShadow::ShadowTechnique* technique)
{
    static OpenThreads::Mutex mutex;
    static std::set<const void*> warned;
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(mutex);
    if (!warned.insert(technique).second) return;
    OSG_WARN << "osgShaderFX: the effects receive no shadow from osgShadow::" << technique->className()
             << " (only ViewDependentShadowMap and ShadowMap); they are drawn unshadowed under it" << std::endl;
}

} // namespace

ShadowReceiving shadowReceivingAt(const osg::NodePath& path)
{
    ShadowReceiving receiving;
    // From the effect up: a camera first is the technique's shadow camera (the cast traversal) or a
    // render-to-texture camera of the user's, which the technique does not decorate either.
    for (auto node = path.rbegin(); node != path.rend(); ++node)
    {
        if (dynamic_cast<const osg::Camera*>(*node)) return receiving;
        const auto* scene = dynamic_cast<const osgShadow::ShadowedScene*>(*node);
        if (!scene) continue;
        const osgShadow::ShadowTechnique* technique = scene->getShadowTechnique();
        if (!technique) return receiving;
        if (const auto* vdsm = dynamic_cast<const osgShadow::ViewDependentShadowMap*>(technique))
        {
            const osgShadow::ShadowSettings* settings = scene->getShadowSettings();
            if (!settings) return receiving;
            receiving.technique = settings->getShaderHint() == osgShadow::ShadowSettings::NO_SHADERS ? 1 : 2;
            receiving.unit = settings->getBaseShadowTextureUnit();
            // Its shader reads a second map only when there are exactly two, and fixed function all of them:
            // the effects read the first two.
            receiving.maps = settings->getNumShadowMapsPerLight() >= 2 ? 2 : 1;
            receiving.owner = vdsm;
        }
        else if (const auto* map = dynamic_cast<const osgShadow::ShadowMap*>(technique))
        {
            receiving.technique = 3;
            receiving.unit = map->getTextureUnit();
            receiving.maps = 1;
            receiving.owner = map;
        }
        else
            warnUnsupportedOnce(technique);
        return receiving;
    }
    return receiving;
}

bool isShadowTechniqueState(const osg::StateSet& ss)
{
    return ss.getUniform("shadowTexture0") || ss.getUniform("osgShadow_shadowTexture");
}

osg::StateSet* ShadowStates::stateFor(const DrawState& drawn, bool aliasing)
{
    const ShadowReceiving& shadow = drawn.shadow;
    if (!shadow.technique) return nullptr;
    // The scene's colour (OpenGL 2.1, section 2.14.1: e_cm + a_cm a_cs), which fixed function's
    // gl_FrontLightModelProduct.sceneColor holds and a context with aliasing gets as a uniform.
    const osg::Vec4 emission =
        drawn.material ? drawn.material->getEmission(osg::Material::FRONT) : osg::Vec4(0, 0, 0, 1);
    const osg::Vec4 ambient =
        drawn.material ? drawn.material->getAmbient(osg::Material::FRONT) : osg::Vec4(0.2f, 0.2f, 0.2f, 1);
    const osg::Vec4 sceneAmbient =
        drawn.lightModel ? drawn.lightModel->getAmbientIntensity() : osg::Vec4(0.2f, 0.2f, 0.2f, 1);
    const osg::Vec4 sceneColor(emission.x() + ambient.x() * sceneAmbient.x(),
                               emission.y() + ambient.y() * sceneAmbient.y(),
                               emission.z() + ambient.z() * sceneAmbient.z(), ambient.w());

    std::ostringstream key;
    key << shadow.technique << ' ' << shadow.unit << ' ' << shadow.maps << ' ' << aliasing;
    if (aliasing) key << ' ' << sceneColor;
    auto found = _states.find(key.str());
    if (found != _states.end()) return found->second.get();
    if (_states.size() >= 16) _states.clear();

    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName("osgShaderFX shadow");
    ss->setDefine("SFX_SHADOW", std::to_string(shadow.technique));
    ss->setDefine("SFX_SHADOW_UNIT0", std::to_string(shadow.unit));
    if (shadow.maps == 2) ss->setDefine("SFX_SHADOW_UNIT1", std::to_string(shadow.unit + 1));
    if (aliasing)
    {
        ss->setDefine("SFX_SHADOW_UNIFORMS");
        ss->addUniform(new osg::Uniform("sfx_shadowSceneColor", sceneColor));
    }
    _states[key.str()] = ss;
    return ss.get();
}

} // namespace detail
} // namespace osgShaderFX
