/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * What the examples' windows offer beyond the trackball: keys for what each effect varies, listed by
 * osgViewer's help handler (h), and an osgText overlay with the current settings and the frame time.
 * The keys act on the effects found in the scene, through their public setters (which validate: a key
 * pressed past a limit leaves the value at the limit's side, with the setter's message).
 *
 *   AnisotropicEffect  e evaluation, i table indexing, r/R table resolution x2 / /2, x/X exponent x1.5 / /1.5
 *   MorphGeometry      p play / pause (paused: the shape of that moment), [ / ] weight -0.1 / +0.1
 *   GrassField         w/W wind strength +0.25 / -0.25, d/D wind direction +30 / -30 degrees, c/C count x2 / /2
 */
#ifndef OSGSHADERFX_EXAMPLES_EXAMPLECONTROLS_H
#define OSGSHADERFX_EXAMPLES_EXAMPLECONTROLS_H 1

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <osg/Camera>
#include <osg/Node>
#include <osg/ref_ptr>
#include <osgGA/GUIEventHandler>

#include <functional>
#include <string>
#include <vector>

namespace osgShaderFX {
namespace examples {

/// A key an example reacts to; `action` gets the simulation time of the frame it is pressed in.
struct KeyBinding
{
    int key;
    std::string description;
    std::function<void(double simulationTime)> action;
};

/// Keys, and the overlay's lines (the current settings), asked for once a frame.
struct Controls
{
    std::vector<KeyBinding> keys;
    std::vector<std::function<std::string()>> settings;
    /// The overlay's text: the settings' lines.
    std::string text() const;
};

/// The keys above for every effect of each kind under `scene` (none where there is none).
Controls controlsFor(osg::Node& scene);

/// A handler that runs the bindings on KEYDOWN and lists them in getUsage (what osgViewer's help
/// handler shows on h).
osg::ref_ptr<osgGA::GUIEventHandler> createKeyHandler(const Controls& controls);

/// A HUD camera of the window's size drawing the controls' text and the frame time, top left: the
/// settings as they change, the frame time twice a second; laid out again only when the text changed.
osg::ref_ptr<osg::Camera> createOverlay(const Controls& controls, int width, int height);

} // namespace examples
} // namespace osgShaderFX

#endif
