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

/// Packed halves' scaling: per target s, the largest k up to 64 with |c| 2^k <= 65504 for every component c
/// of first[s] and second[s] (either may be null; 0 where both are zero). Scaled so, a target's components
/// keep a half's 11 bits down to 2^-29 of its largest; the shader's weight carries the 2^-k back.
std::vector<int> packedHalfExponents(const std::vector<const osg::Vec3Array*>& first,
                                     const std::vector<const osg::Vec3Array*>& second, unsigned int count);

/// `arrays` (each `count` vectors, or null for zeros) packed for targets weighted all at once, in groups of
/// K: vertex v's group g in texels 3 (v G + g) + axis (G groups), the group's k-th array in lane k: RGBA32F
/// (K = 4), or with `half` RGBA32UI of 8 halves, array s's components times 2^exponents[s], array 2 i of the
/// group in the low 16 bits of lane i and 2 i + 1 in the high (MorphGeometry.glsl's SFX_MORPH_PACKED).
osg::ref_ptr<osg::TextureBuffer> packedTargetBuffer(const std::vector<const osg::Vec3Array*>& arrays,
                                                    unsigned int count, bool half, const std::vector<int>& exponents);

} // namespace detail
} // namespace osgShaderFX

#endif
