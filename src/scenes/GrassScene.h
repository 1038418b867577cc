/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * The thesis's grass scene: a textured ground quad, crossed-quad grass objects, wind. */
#ifndef OSGSHADERFX_SCENES_GRASSSCENE_H
#define OSGSHADERFX_SCENES_GRASSSCENE_H 1

#include <osgShaderFX/GrassField.h>

#include <osg/ref_ptr>

namespace osgShaderFX {
namespace scenes {

/// A 20 m x 20 m field of `count` objects (seed 1) on its ground quad, or on `ground` when given.
osg::ref_ptr<GrassField> createGrassScene(unsigned int count = 6000, osg::Node* ground = nullptr);

} // namespace scenes
} // namespace osgShaderFX

#endif
