/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: the lights an effect is given for aliasing mode (where there is no gl_LightSource), and the
 * uniform arrays that mirror them: sfx_lightPosition, sfx_lightAmbient, sfx_lightDiffuse,
 * sfx_lightSpecular, sfx_lightAttenuation, sfx_lightSpot (direction, cos(cutoff)),
 * sfx_lightSpotExponent and sfx_lightEyeSpace. With none given, one light with osgViewer's headlight
 * values (eye-space (0, 0, 1, 0), diffuse 0.8, specular 1). Not installed.
 */
#ifndef OSGSHADERFX_LIGHTLIST_H
#define OSGSHADERFX_LIGHTLIST_H 1

#include <osg/Light>
#include <osg/StateSet>
#include <osg/Uniform>

#include <string>
#include <vector>

namespace osgShaderFX {
namespace detail {

/// The parts of the fixed-function lighting a light has (the bits of MorphGeometry.vert's
/// SFX_MORPH_LIGHT_KINDS): 1 a position (w not 0: a point or spot light), 2 a cone (a cutoff under 180
/// degrees), 4 a specular colour that is not black.
unsigned int lightPartsOf(const osg::Light& light);
/// Every part: what is assumed of a light not known when a shader is chosen.
const unsigned int kAllLightParts = 7;

class LightList
{
public:
    static unsigned int getMaxNumLights() { return 8; }

    LightList() = default;
    /// Copies the lights, not the uniforms (the copy makes its own with addUniforms()).
    LightList(const LightList& other) : _lights(other._lights) {}
    LightList& operator=(const LightList& other);

    /// Adds a light; false, with a warning naming `owner`, for null or a ninth light.
    bool add(const char* owner, osg::Light* light, bool eyeSpace);
    void clear() { _lights.clear(); }
    bool empty() const { return _lights.empty(); }
    unsigned int size() const { return static_cast<unsigned int>(_lights.size()); }
    osg::Light* light(unsigned int i) const { return i < _lights.size() ? _lights[i].light.get() : nullptr; }
    bool eyeSpace(unsigned int i) const { return i < _lights.size() && _lights[i].eyeSpace; }

    /// Elements in the uniform arrays: the lights given, or 1 (the headlight).
    unsigned int count() const { return _lights.empty() ? 1u : size(); }
    /// The lights' numbers for gl_LightSource in compatibility mode, "0" with none: "0, 3".
    std::string numbers() const;
    /// lightPartsOf() element i of the uniform arrays (the headlight's with none given).
    unsigned int parts(unsigned int i) const;

    /// New uniform arrays of count() elements in `ss`, filled now; DYNAMIC (with `ss`) when lights are
    /// given, since update() changes them each frame.
    void addUniforms(osg::StateSet& ss);
    /// Copies the given lights' values into the uniforms made last.
    void update();

private:
    struct Entry
    {
        osg::ref_ptr<osg::Light> light;
        bool eyeSpace = false;
    };
    std::vector<Entry> _lights;
    osg::ref_ptr<osg::Uniform> _position, _ambient, _diffuse, _specular, _attenuation, _spot, _spotExponent, _eyeSpace;
};

} // namespace detail
} // namespace osgShaderFX

#endif
