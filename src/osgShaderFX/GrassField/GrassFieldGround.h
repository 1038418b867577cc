/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: GrassField's ground quad (GrassFieldGround.vert and .frag). Not installed. */
#ifndef OSGSHADERFX_GRASSFIELDGROUND_H
#define OSGSHADERFX_GRASSFIELDGROUND_H 1

#include <osg/Geode>
#include <osg/Vec2>

namespace osgShaderFX {
namespace grass {

/// The rectangle between two corners at height `z`, textured with the procedural ground every two
/// metres, under its own program.
osg::ref_ptr<osg::Geode> createGround(const osg::Vec2& corner, const osg::Vec2& opposite, float z);

} // namespace grass
} // namespace osgShaderFX

#endif
