/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: how a MorphGeometry's targets are stored for the GPU (texture buffers of four components a texel,
 * in 32- or 16-bit floats). Not installed. */
#ifndef OSGSHADERFX_MORPHGEOMETRYBUFFERS_H
#define OSGSHADERFX_MORPHGEOMETRYBUFFERS_H 1

#include <osg/Array>
#include <osg/TextureBuffer>

#include <vector>

namespace osgShaderFX {
namespace detail {

/// The IEEE 754 half nearest to f (ties to even), subnormals kept; beyond 65504 infinity (callers keep such
/// values in full floats).
unsigned short halfOf(float f);

/// One texture buffer of `arrays` (each `count` vectors, or null for zeros), array s at texels s * count on:
/// RGBA32F, or RGBA16F with `half`.
osg::ref_ptr<osg::TextureBuffer> targetBuffer(const std::vector<const osg::Vec3Array*>& arrays, unsigned int count,
                                              bool half);

} // namespace detail
} // namespace osgShaderFX

#endif
