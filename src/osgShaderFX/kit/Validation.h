/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: how every setter checks what it is given. A value that cannot be honoured gets one
 * osg::notify warning naming the class, the property and the value, and a safe value is used. Not
 * installed.
 */
#ifndef OSGSHADERFX_VALIDATION_H
#define OSGSHADERFX_VALIDATION_H 1

#include <osg/Notify>
#include <osg/Vec2>
#include <osg/Vec3>
#include <osg/Vec4>

#include <algorithm>
#include <cmath>
#include <ostream>

namespace osgShaderFX {
namespace detail {

inline bool finite(float v)
{
    return std::isfinite(v);
}

inline bool finite(double v)
{
    return std::isfinite(v);
}

inline bool finite(const osg::Vec2& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y());
}

inline bool finite(const osg::Vec3& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

inline bool finite(const osg::Vec4& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()) && std::isfinite(v.w());
}

/// The warning stream for a refused value, opened with "osgShaderFX::<owner>: <property> "; the
/// caller writes the value and what is used instead, then std::endl.
inline std::ostream& refuse(const char* owner, const char* property)
{
    return osg::notify(osg::WARN) << "osgShaderFX::" << owner << ": " << property << " ";
}

/// `value` when it lies in [lo, hi]; otherwise the nearest end of the range (`fallback` for NaN),
/// with a warning "<property> <value> is outside lo..hi; using <safe>".
template <typename T> T inRange(const char* owner, const char* property, T value, T lo, T hi, T fallback)
{
    if (value >= lo && value <= hi) return value;                         // false for NaN
    const T safe = value == value ? std::clamp(value, lo, hi) : fallback; // NaN is not equal to itself
    refuse(owner, property) << value << " is outside " << lo << ".." << hi << "; using " << safe << std::endl;
    return safe;
}

} // namespace detail
} // namespace osgShaderFX

#endif
