/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Reading property values without OSG's silent defaults. OSG's own value
 * serializers read "Exponent abc" as 0 and an unknown enum name as 0 without
 * a word; these read the token themselves, and on a bad one warn with the
 * class and property name and leave the constructor's value in place.
 */
#ifndef OSGSHADERFX_SERIALIZERS_STRICTVALUES_H
#define OSGSHADERFX_SERIALIZERS_STRICTVALUES_H 1

#include <osg/Image>
#include <osg/Notify>
#include <osg/Vec3f>
#include <osg/Vec4f>
#include <osgDB/InputStream>
#include <osgDB/OutputStream>

#include <cerrno>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace osgShaderFX {
namespace serializers {

/// An object of class T as its constructor made it (the one place its defaults are written down), made
/// on first use and never destroyed: a static osg::ref_ptr would be released after OSG's own singletons
/// at exit. One per class, not one per property and write.
template <class T> const T& defaultObject()
{
    static const T* const instance = [] {
        T* object = new T;
        object->ref();
        return object;
    }();
    return *instance;
}

/// TRUE and FALSE, for bool properties read with SFX_STRICT_ENUM.
const std::vector<std::pair<const char*, bool>> kBools = {{"FALSE", false}, {"TRUE", true}};

inline void warnBadValue(const char* owner, const char* property, const std::string& token, const std::string& kept)
{
    OSG_WARN << "osgShaderFX::" << owner << ": property " << property << ": '" << token << "' is not a valid value; "
             << kept << std::endl;
}

/// One number: binary as OSG writes it, ASCII as a token parsed completely.
/// Returns false (value untouched) when the ASCII token is not a number.
inline bool readNumber(osgDB::InputStream& is, double& value, bool integer, std::string& token)
{
    if (is.isBinary())
    {
        if (integer)
        {
            int i = 0;
            is >> i;
            value = i;
        }
        else
        {
            float f = 0.0f;
            is >> f;
            value = f;
        }
        return true;
    }
    is >> token;
    const char* begin = token.c_str();
    char* end = nullptr;
    errno = 0;
    const double parsed = integer ? double(std::strtol(begin, &end, 10)) : std::strtod(begin, &end);
    if (token.empty() || end != begin + token.size() || errno == ERANGE) return false;
    value = parsed;
    return true;
}

inline void writeNumber(osgDB::OutputStream& os, double value, bool integer)
{
    if (integer)
        os << static_cast<int>(value);
    else
        os << static_cast<float>(value);
}

/// Reads N floats; all or nothing.
template <int N> bool readFloats(osgDB::InputStream& is, float* out, const char* owner, const char* property)
{
    float values[N];
    bool ok = true;
    std::string bad;
    for (int i = 0; i < N; ++i)
    {
        double v = 0.0;
        std::string token;
        if (!readNumber(is, v, false, token))
        {
            ok = false;
            bad = token;
        }
        values[i] = static_cast<float>(v);
    }
    if (!ok)
    {
        warnBadValue(owner, property, bad, "keeping the default");
        return false;
    }
    for (int i = 0; i < N; ++i) out[i] = values[i];
    return true;
}

/// An enum by name (ASCII) or number (binary); names[i].second is the value.
template <class E>
bool readEnum(osgDB::InputStream& is, E& value, const std::vector<std::pair<const char*, E>>& names, const char* owner,
              const char* property)
{
    if (is.isBinary())
    {
        int i = 0;
        is >> i;
        for (const auto& n : names)
            if (int(n.second) == i)
            {
                value = n.second;
                return true;
            }
        warnBadValue(owner, property, std::to_string(i), "keeping the default");
        return false;
    }
    std::string token;
    is >> token;
    for (const auto& n : names)
        if (token == n.first)
        {
            value = n.second;
            return true;
        }
    warnBadValue(owner, property, token, "keeping the default");
    return false;
}

template <class E> void writeEnum(osgDB::OutputStream& os, E value, const std::vector<std::pair<const char*, E>>& names)
{
    if (os.isBinary())
    {
        os << int(value);
        return;
    }
    for (const auto& n : names)
        if (n.second == value)
        {
            os << std::string(n.first);
            return;
        }
    os << std::string(names.front().first);
}

// Serializer functions for one property of class CLASS, for ADD_USER_SERIALIZER(PROP). The including
// file provides `kOwner` (the class name for messages) and `defaults()` (a CLASS as its constructor
// made it, built once: the constructor is the one place a default is written). Values go through the
// class's validating setters; a property is written only where it differs from the constructor's value.
#define SFX_CHECK_AGAINST_DEFAULT(CLASS, PROP)                                                                         \
    bool check##PROP(const CLASS& o)                                                                                   \
    {                                                                                                                  \
        return o.get##PROP() != defaults().get##PROP();                                                                \
    }

#define SFX_STRICT_ENUM(CLASS, PROP, NAMES)                                                                            \
    SFX_CHECK_AGAINST_DEFAULT(CLASS, PROP)                                                                             \
    bool read##PROP(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        auto value = o.get##PROP();                                                                                    \
        if (osgShaderFX::serializers::readEnum(is, value, NAMES, kOwner, #PROP)) o.set##PROP(value);                   \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        osgShaderFX::serializers::writeEnum(os, o.get##PROP(), NAMES);                                                 \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

#define SFX_STRICT_NUMBER(CLASS, PROP, TYPE, INTEGER)                                                                  \
    SFX_CHECK_AGAINST_DEFAULT(CLASS, PROP)                                                                             \
    bool read##PROP(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        double value = 0.0;                                                                                            \
        std::string token;                                                                                             \
        if (osgShaderFX::serializers::readNumber(is, value, INTEGER, token))                                           \
            o.set##PROP(static_cast<TYPE>(value));                                                                     \
        else                                                                                                           \
            osgShaderFX::serializers::warnBadValue(kOwner, #PROP, token, "keeping the default");                       \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        osgShaderFX::serializers::writeNumber(os, o.get##PROP(), INTEGER);                                             \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

#define SFX_STRICT_VEC(CLASS, PROP, VEC, N)                                                                            \
    SFX_CHECK_AGAINST_DEFAULT(CLASS, PROP)                                                                             \
    bool read##PROP(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        VEC value;                                                                                                     \
        if (osgShaderFX::serializers::readFloats<N>(is, value.ptr(), kOwner, #PROP)) o.set##PROP(value);               \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        for (int i = 0; i < N; ++i) os << o.get##PROP()[i];                                                            \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

// Images: written as OSG writes images (file name, or the pixels inline for
// images that have none). One that cannot be read back is reported by the
// property's name and the object works on without it.
#define SFX_STRICT_IMAGE(CLASS, PROP, WITHOUT)                                                                         \
    bool check##PROP(const CLASS& o)                                                                                   \
    {                                                                                                                  \
        return o.get##PROP() != nullptr;                                                                               \
    }                                                                                                                  \
    bool read##PROP(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        osg::ref_ptr<osg::Image> image = is.readImage();                                                               \
        if (image.valid() && image->data())                                                                            \
            o.set##PROP(image.get());                                                                                  \
        else                                                                                                           \
            OSG_WARN << "osgShaderFX::" << kOwner << ": property " #PROP ": the image could not be read"               \
                     << (image.valid() ? " ('" + image->getFileName() + "')" : std::string()) << "; " WITHOUT          \
                     << std::endl;                                                                                     \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        os.writeImage(o.get##PROP());                                                                                  \
        return true;                                                                                                   \
    }

} // namespace serializers
} // namespace osgShaderFX

#endif
