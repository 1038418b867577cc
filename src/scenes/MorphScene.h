/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * A sphere morphing into a box and back: the box target is built with
 * projectOntoTarget() from the sphere's centre, the thesis's method.
 */
#ifndef OSGSHADERFX_SCENES_MORPHSCENE_H
#define OSGSHADERFX_SCENES_MORPHSCENE_H 1

#include <osgShaderFX/MorphGeometry.h>

#include <osg/Node>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace scenes {

/// An axis-aligned box of the given half size as indexed triangles with per-face normals.
osg::ref_ptr<osg::Geometry> createBoxGeometry(float halfSize);

/// `source` morphing onto `target` (projected from the source's centre),
/// time-driven there and back over `period` seconds.
osg::ref_ptr<MorphGeometry> createProjectedMorph(const osg::Geometry& source, osg::Node& target, double period = 4.0);

/// The example: a unit sphere (48 x 24) morphing into a box of side 2 and back, every 4 s.
osg::ref_ptr<osg::Node> createMorphScene();

} // namespace scenes
} // namespace osgShaderFX

#endif
