/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_TESTS_MORPHGEOMETRYANIMATIONSCENE_H
#define OSGSHADERFX_TESTS_MORPHGEOMETRYANIMATIONSCENE_H 1

#include <osg/Geode>
#include <osg/Group>
#include <osgAnimation/BasicAnimationManager>
#include <osgAnimation/Channel>
#include <osgAnimation/MorphGeometry>

#include <initializer_list>
#include <string>
#include <utility>

namespace osgShaderFX {
namespace test {

/// An osgAnimation scene as osganimationmorph builds one, in code: a unit UV sphere (per-vertex normals, a
/// material) as an osgAnimation::MorphGeometry with two targets, "stretch" (x times 1.6, the ellipsoid's
/// normals) and "squash" (z times 0.45), given as shapes (NORMALIZED) or as displacements (RELATIVE); an
/// osgAnimation::UpdateMorph "MorphCallback" on its Geode, and a BasicAnimationManager on the root playing
/// one LOOP animation of two linear float channels, "0" and "1", whose keys keyedWeight() gives.
struct AnimationMorphScene
{
    osg::ref_ptr<osg::Group> root;
    osg::ref_ptr<osg::Geode> geode;
    osg::ref_ptr<osgAnimation::MorphGeometry> morph;
    osg::ref_ptr<osgAnimation::BasicAnimationManager> manager;
    osg::ref_ptr<osgAnimation::Animation> animation;
};

/// A linear float channel named `name` for the callback `target`, keys (time, value).
osgAnimation::FloatLinearChannel* floatChannel(const std::string& name, const std::string& target,
                                               std::initializer_list<std::pair<double, float>> keys);

/// A root holding `child`, whose BasicAnimationManager (its update callback) plays `animation` in `mode`.
osg::ref_ptr<osg::Group> playedUnder(osg::Node* child, osgAnimation::Animation* animation,
                                     osgAnimation::Animation::PlayMode mode = osgAnimation::Animation::STAY);

/// The keys of the scene's channel `i` (0 or 1), to change them.
osgAnimation::FloatKeyframeContainer& channelKeys(AnimationMorphScene& scene, unsigned int i);

/// The scene above; `rig`: the morph is a one-bone osgAnimation::RigGeometry's source, under a Skeleton.
AnimationMorphScene animationMorphScene(osgAnimation::MorphGeometry::Method method, bool rig = false);

/// The sphere of the scene: `rings` x `segments` quads, radius 1, centred at the origin.
osg::ref_ptr<osg::Geometry> animationSphere(unsigned int rings, unsigned int segments);

/// Target `target`'s weight at simulation time `t` from the channels' keys (written here, as the scene
/// writes them): channel 0 (0, 0) (1, 1) (2, 0), channel 1 (0, 0.1) (2, 0.7), linear, looping every 2 s.
double keyedWeight(unsigned int target, double t);

} // namespace test
} // namespace osgShaderFX

#endif
