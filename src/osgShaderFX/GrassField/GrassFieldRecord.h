/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: GrassField's 16-byte object record, one RGBA32UI texel of the objects' texture buffer:
 * the root's three floats (their bits), and one word holding the rotation's cosine and the object's
 * width and height, quantised. GrassField.vert decodes it; the two must match. The tint and the
 * rotation's sine are derived, not stored. Not installed.
 */
#ifndef OSGSHADERFX_GRASSFIELDRECORD_H
#define OSGSHADERFX_GRASSFIELDRECORD_H 1

#include <osg/Vec2>
#include <osg/Vec3>
#include <osg/Vec4>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace osgShaderFX {
namespace grass {

// An object's tint from its index, as the shader computes it: Fibonacci
// hashing (the top 24 bits of index * 2^32 / golden ratio; uint arithmetic
// wraps the same in both), uniform over [0, 1). Not stored, so an object is
// 16 bytes. Objects within a tile are in placement order, so neighbours in
// index are not neighbours on the ground.
inline float objectTint(unsigned int index)
{
    return float((std::uint32_t(index) * 0x9E3779B1u) >> 8) * (1.0f / 16777216.0f);
}

// The sine of a rotation in [0, pi) from its cosine, as the shader computes it.
inline float rotationSine(float cosine)
{
    return std::sqrt(std::max(0.0f, 1.0f - cosine * cosine));
}

// An object's shape in one 32-bit word, beside its root's three floats (one
// RGBA32UI texel, 16 bytes): the rotation's cosine in 1022 steps of [-1, 1]
// (bits 0-9, so -1, 0 and 1 are exact), width and height each in 2047 steps
// of their range (bits 10-20 and 21-31; the ends exact). `scale` is the
// shader's sfx_grassShape: (width min, width step, height min, height step).
const std::uint32_t kCosineSteps = 1022, kSizeSteps = 2047;
/// One RGBA32UI texel per object.
const double kObjectBytes = 16.0;

inline osg::Vec4 shapeScale(const osg::Vec2& widthRange, const osg::Vec2& heightRange)
{
    return osg::Vec4(widthRange.x(), (widthRange.y() - widthRange.x()) / float(kSizeSteps), heightRange.x(),
                     (heightRange.y() - heightRange.x()) / float(kSizeSteps));
}

// The nearest of steps + 1 values lo + k / perStep, k = 0..steps (0 for NaN). Clamped in float before the
// conversion: a range so narrow that perStep is infinite gives an infinite k (found by fuzzing).
inline std::uint32_t quantize(float value, float lo, float perStep, std::uint32_t steps)
{
    const float k = (value - lo) * perStep + 0.5f;
    return k > 0.0f ? std::uint32_t(std::min(k, float(steps))) : 0u;
}

// `perStep`: steps per unit of cosine, width and height (0 for an empty range).
inline std::uint32_t encodeShape(float cosine, float width, float height, const osg::Vec4& scale,
                                 const osg::Vec3& perStep)
{
    return quantize(cosine, -1.0f, perStep.x(), kCosineSteps) |
           quantize(width, scale.x(), perStep.y(), kSizeSteps) << 10 |
           quantize(height, scale.z(), perStep.z(), kSizeSteps) << 21;
}

// As GrassField.vert decodes it.
inline void decodeShape(std::uint32_t word, const osg::Vec4& scale, float& cosine, float& width, float& height)
{
    cosine = float(word & 1023u) * (2.0f / float(kCosineSteps)) - 1.0f;
    width = scale.x() + float((word >> 10) & 2047u) * scale.y();
    height = scale.z() + float(word >> 21) * scale.w();
}

inline std::uint32_t floatBits(float f)
{
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof(u));
    return u;
}

inline float bitsFloat(std::uint32_t u)
{
    float f;
    std::memcpy(&f, &u, sizeof(f));
    return f;
}

} // namespace grass
} // namespace osgShaderFX

#endif
