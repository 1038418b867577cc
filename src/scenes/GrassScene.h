/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * The thesis's grass scene: a textured ground quad, crossed-quad grass objects, wind; and a ball rolling
 * through it, which the blades yield to. */
#ifndef OSGSHADERFX_SCENES_GRASSSCENE_H
#define OSGSHADERFX_SCENES_GRASSSCENE_H 1

#include <osgShaderFX/GrassField.h>

#include <osg/MatrixTransform>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace scenes {

/// A 20 m x 20 m field of `count` objects (seed 1) on its ground quad, or on `ground` when given.
osg::ref_ptr<GrassField> createGrassScene(unsigned int count = 6000, osg::Node* ground = nullptr);

/// A ball of `radius` rolling on the field's ground round a circle of 6 m about its centre, once in 12 s: a
/// sphere drawn under a transform whose update callback moves it and the field's obstacle 0 with it (the
/// field's obstacles are set to that one ball). Add it beside the field.
osg::ref_ptr<osg::MatrixTransform> createRollingBall(GrassField& field, float radius = 0.6f);

/// A paged field `side` m square about the origin at 50 blades per m^2 (PAGING_ON, pages within 60 m, fading
/// from 40 m), for the example's --area. With `fly`, under a transform whose update callback carries the world
/// back along -x at `speed` m/s: a camera standing still flies over the field along +x. The returned node
/// carries the view the example starts from (user values osgShaderFX_homeEye, osgShaderFX_homeCenter: 1.5 m
/// above the ground looking along +x) and the near/far ratio a view across kilometres needs
/// (osgShaderFX_nearFarRatio).
osg::ref_ptr<osg::Node> createGrassTerrain(double side, bool fly, double speed = 50.0);

/// `node` under a transform whose update callback carries it back along -x at `speed` m/s of simulation time
/// (none at a speed of 0): a camera standing still flies over it along +x.
osg::ref_ptr<osg::MatrixTransform> carryBack(osg::Node* node, double speed);

/// Where createRollingBall's ball is at simulation time t (its centre, the field's coordinates).
osg::Vec3 rollingBallCentre(const GrassField& field, float radius, double t);

} // namespace scenes
} // namespace osgShaderFX

#endif
