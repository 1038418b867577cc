/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * The three effects side by side in one small scene, everything in it animated: for the threading tests
 * and the soak. */
#ifndef OSGSHADERFX_SCENES_ALLEFFECTSSCENE_H
#define OSGSHADERFX_SCENES_ALLEFFECTSSCENE_H 1

#include <osg/Group>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace scenes {

/// The morph example (a time-driven sphere to box) at x = -1.6, an analytic ornament at x = 1.6, and a
/// windy field of `grassCount` blades, scaled by 0.15, behind them.
osg::ref_ptr<osg::Group> createAllEffectsScene(unsigned int grassCount);

} // namespace scenes
} // namespace osgShaderFX

#endif
