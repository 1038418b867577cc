/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_EFFECTLIGHTS_H
#define OSGSHADERFX_EFFECTLIGHTS_H 1

#include <osgShaderFX/Export.h>

#include <osg/Light>

#include <memory>

namespace osgShaderFX {

namespace detail {
class LightList;
}

/**
 * The lights an effect reads in aliasing mode, where GLSL has no gl_LightSource (in compatibility mode it
 * reads the lights OSG applies, by number): up to 8, their positions in world space or, with `eyeSpace`,
 * in eye space, copied into the effect's uniforms each frame. With none given, osgViewer's headlight values.
 * AnisotropicEffect and MorphGeometry derive from it beside their OSG class; it is no osg::Object.
 */
class OSGSHADERFX_EXPORT EffectLights
{
public:
    /// The most lights an effect reads.
    static unsigned int getMaxNumLights() { return 8; }

    /// Adds a light (a null or ninth one is refused with a message).
    void addLight(osg::Light* light, bool eyeSpace = false);
    /// Forgets the given lights: osgViewer's headlight values again.
    void removeLights();
    /// The number of lights given with addLight().
    unsigned int getNumLights() const;
    /// Light i as given, or null.
    osg::Light* getLight(unsigned int i) const;
    /// Whether light i's position was given in eye space.
    bool isLightInEyeSpace(unsigned int i) const;

protected:
    /// @cond INTERNAL
    /// `owner` names the class in messages.
    explicit EffectLights(const char* owner);
    /// Holds the same lights (the uniforms are the copy's own).
    EffectLights(const EffectLights& copy);
    EffectLights& operator=(const EffectLights&) = delete;
    virtual ~EffectLights();

    /// After every change of the list; `hadLights`: whether it held any before.
    virtual void lightsChanged(bool hadLights) = 0;
    detail::LightList& lightList() const { return *_lights; }

private:
    const char* _owner;
    std::unique_ptr<detail::LightList> _lights;
    /// @endcond
};

} // namespace osgShaderFX

#endif
