/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "MorphGeometryBuffers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace osgShaderFX {
namespace detail {

unsigned short halfOf(float f)
{
    std::uint32_t x;
    std::memcpy(&x, &f, sizeof x);
    const std::uint32_t sign = (x >> 16) & 0x8000u, ax = x & 0x7fffffffu;
    if (ax >= 0x7f800000u) return static_cast<unsigned short>(sign | 0x7c00u | (ax > 0x7f800000u ? 0x200u : 0u));
    if (ax >= 0x477ff000u) return static_cast<unsigned short>(sign | 0x7c00u); // rounds past 65504
    if (ax < 0x33000000u) return static_cast<unsigned short>(sign);            // below half the smallest
    const int e = int(ax >> 23) - 127;
    const std::uint32_t m = (ax & 0x7fffffu) | 0x800000u;
    const int shift = e < -14 ? 13 + (-14 - e) : 13; // subnormal halves keep fewer bits
    std::uint32_t h = e < -14 ? (m >> shift) : ((std::uint32_t(e + 15) << 10) | ((m >> 13) & 0x3ffu));
    const std::uint32_t rest = m & ((1u << shift) - 1u), halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (h & 1u))) ++h; // a carry rolls into the exponent, as it should
    return static_cast<unsigned short>(sign | h);
}

osg::ref_ptr<osg::TextureBuffer> targetBuffer(const std::vector<const osg::Vec3Array*>& arrays, unsigned int count,
                                              bool half)
{
    osg::ref_ptr<osg::TextureBuffer> buffer;
    if (half)
    {
        osg::ref_ptr<osg::Vec4usArray> data = new osg::Vec4usArray(arrays.size() * count);
        for (std::size_t s = 0; s < arrays.size(); ++s)
            if (arrays[s])
                for (unsigned int v = 0; v < count; ++v)
                {
                    const osg::Vec3& d = (*arrays[s])[v];
                    (*data)[s * count + v] = osg::Vec4us(halfOf(d.x()), halfOf(d.y()), halfOf(d.z()), 0);
                }
        buffer = new osg::TextureBuffer(data.get());
        buffer->setInternalFormat(GL_RGBA16F_ARB);
        return buffer;
    }
    osg::ref_ptr<osg::Vec4Array> data = new osg::Vec4Array(arrays.size() * count);
    for (std::size_t s = 0; s < arrays.size(); ++s)
        if (arrays[s])
            for (unsigned int v = 0; v < count; ++v) (*data)[s * count + v] = osg::Vec4((*arrays[s])[v], 0.0f);
    buffer = new osg::TextureBuffer(data.get());
    buffer->setInternalFormat(GL_RGBA32F_ARB);
    return buffer;
}

std::vector<int> packedHalfExponents(const std::vector<const osg::Vec3Array*>& first,
                                     const std::vector<const osg::Vec3Array*>& second, unsigned int count)
{
    std::vector<int> exponents(first.size(), 0);
    for (std::size_t s = 0; s < first.size(); ++s)
    {
        float largest = 0.0f;
        for (const osg::Vec3Array* a : {first[s], s < second.size() ? second[s] : nullptr})
            if (a)
                for (unsigned int v = 0; v < count && v < a->size(); ++v)
                    for (int axis = 0; axis < 3; ++axis) largest = std::max(largest, std::fabs((*a)[v][axis]));
        if (!(largest > 0.0f) || !std::isfinite(largest)) continue;
        // largest 2^k in [2^15, 2^16): one step down where it rounds past 65504; any finite float fits.
        int k = 15 - std::ilogb(largest);
        if (std::ldexp(double(largest), k) > 65504.0) --k;
        exponents[s] = std::min(64, k);
    }
    return exponents;
}

osg::ref_ptr<osg::TextureBuffer> packedTargetBuffer(const std::vector<const osg::Vec3Array*>& arrays,
                                                    unsigned int count, bool half, const std::vector<int>& exponents)
{
    const std::size_t lanes = half ? 8 : 4, groups = (arrays.size() + lanes - 1) / lanes;
    // Vertex v's group g in texels 3 (v groups + g) + axis; the group's k-th array in lane k.
    osg::ref_ptr<osg::TextureBuffer> buffer;
    if (half)
    {
        osg::ref_ptr<osg::Vec4uiArray> data = new osg::Vec4uiArray(count * 3 * groups);
        for (unsigned int v = 0; v < count; ++v)
            for (std::size_t s = 0; s < arrays.size(); ++s)
                if (arrays[s])
                    for (int axis = 0; axis < 3; ++axis)
                    {
                        unsigned int& word = (*data)[3 * (v * groups + s / lanes) + axis][int(s % lanes / 2)];
                        const float scaled = std::ldexp((*arrays[s])[v][axis], s < exponents.size() ? exponents[s] : 0);
                        word |= unsigned(halfOf(scaled)) << (s % 2 ? 16 : 0);
                    }
        buffer = new osg::TextureBuffer(data.get());
        buffer->setInternalFormat(GL_RGBA32UI_EXT);
        return buffer;
    }
    osg::ref_ptr<osg::Vec4Array> data = new osg::Vec4Array(count * 3 * groups);
    for (unsigned int v = 0; v < count; ++v)
        for (std::size_t s = 0; s < arrays.size(); ++s)
            if (arrays[s])
                for (int axis = 0; axis < 3; ++axis)
                    (*data)[3 * (v * groups + s / lanes) + axis][int(s % lanes)] = (*arrays[s])[v][axis];
    buffer = new osg::TextureBuffer(data.get());
    buffer->setInternalFormat(GL_RGBA32F_ARB);
    return buffer;
}

} // namespace detail
} // namespace osgShaderFX
