/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Small geometry the unit tests build (spheres and boxes come from src/scenes and OSG's shapes). */
#ifndef OSGSHADERFX_TESTS_TESTGEOMETRY_H
#define OSGSHADERFX_TESTS_TESTGEOMETRY_H 1

#include <osg/Array>
#include <osg/Geode>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace test {

/// A quad over x, y in [-size, size], at z = z0 along y = -size and z1 along y = size, counter-clockwise
/// seen from +z when `up` (its normal then points up), in a Geode.
osg::ref_ptr<osg::Geode> quad(float z0, float z1, bool up, float size = 10.0f);

/// Each point of `a` times `s`, plus `offset`: a target shape made from a base.
osg::ref_ptr<osg::Vec3Array> scaled(const osg::Vec3Array& a, float s, const osg::Vec3& offset = osg::Vec3());

} // namespace test
} // namespace osgShaderFX

#endif
