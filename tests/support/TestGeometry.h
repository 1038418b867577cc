/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Small geometry the unit tests build (spheres and boxes come from src/scenes and OSG's shapes). */
#ifndef OSGSHADERFX_TESTS_TESTGEOMETRY_H
#define OSGSHADERFX_TESTS_TESTGEOMETRY_H 1

#include <osg/Geode>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace test {

/// A quad over x, y in [-size, size], at z = z0 along y = -size and z1 along y = size, counter-clockwise
/// seen from +z when `up` (its normal then points up), in a Geode.
osg::ref_ptr<osg::Geode> quad(float z0, float z1, bool up, float size = 10.0f);

} // namespace test
} // namespace osgShaderFX

#endif
