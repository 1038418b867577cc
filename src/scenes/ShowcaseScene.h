/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The showcase: the thesis's three effects in one scene, composed as a user composes them. Grass grows on
 * a ground with relief (a GrassField whose GroundNode is the user's terrain, drawn with its own material);
 * three ornaments stand on it under one AnisotropicEffect; a sphere morphs into a box and back under a
 * second AnisotropicEffect, so it is lit anisotropically as it moves. The whole is tilted by 35 degrees
 * towards osgviewer's home view, which looks along +y. examples/data/showcase.osgt is this scene as a
 * file (`osgshaderfx_showcase --write`).
 */
#ifndef OSGSHADERFX_SCENES_SHOWCASESCENE_H
#define OSGSHADERFX_SCENES_SHOWCASESCENE_H 1

#include <osg/MatrixTransform>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace scenes {

/// The terrain's height at (x, y): 0.35 sin(0.6 x) cos(0.5 y) + 0.2 sin(0.3 (x + y)), over [-6, 6]^2.
float showcaseGroundHeight(float x, float y);

/// The showcase scene; `grassCount` blades on the terrain.
osg::ref_ptr<osg::MatrixTransform> createShowcaseScene(unsigned int grassCount = 9000);

} // namespace scenes
} // namespace osgShaderFX

#endif
