/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * One object of each class with every serialized property away from its default: what the round-trip
 * tests (in memory and through the stock osgconv) write and compare. */
#ifndef OSGSHADERFX_TESTS_EVERYPROPERTY_H
#define OSGSHADERFX_TESTS_EVERYPROPERTY_H 1

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <osg/Image>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace test {

/// A w x h RGBA image whose bytes are seed + 7 i.
osg::ref_ptr<osg::Image> patternImage(int w, int h, unsigned char seed);
/// A 4 x 4 RGBA8 image of one texel value: a map the same at every texture coordinate.
osg::ref_ptr<osg::Image> flatImage(unsigned char r, unsigned char g, unsigned char b, unsigned char a);

/// An effect with every property changed, lookup images, tangent map, maps and two lights included.
osg::ref_ptr<AnisotropicEffect> anisotropicEffectWithEveryProperty();

/// A 16-segment unit sphere with two targets (ABSOLUTE with normals and weight 1.5 named "big \"one\"",
/// RELATIVE without, weight -0.5, unnamed) and every other property changed, a light at number 3 included.
osg::ref_ptr<MorphGeometry> morphGeometryWithEveryProperty();

/// A field with every property changed (123 objects, seed 77, two waves, an 8 x 16 blade image whose
/// bytes are 31 i + 7, disabled), growing on `ground` where one is given.
osg::ref_ptr<GrassField> grassFieldWithEveryProperty(osg::Node* ground);

} // namespace test
} // namespace osgShaderFX

#endif
