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
#include <osgDB/Options>
#include <osgDB/OutputStream>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <istream>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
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

inline void warnBadValue(const char* owner, const char* property, const std::string& token, const std::string& kept,
                         const std::string& why = "is not a valid value")
{
    OSG_WARN << "osgShaderFX::" << owner << ": property " << property << ": '" << token << "' " << why << "; " << kept
             << std::endl;
}

/// A strict read: a bad or refused value fails the whole read with the message (InputStream::throwException,
/// which the osg2 reader returns as its error) instead of warning and keeping the default, and each
/// property records how many values it read, since OSG skips what a property leaves unread without a
/// word. The pseudo-loaders read their options so: options load exactly as written or not at all. Files
/// never are. The reader's owner lends one as plugin data (osgDB::Options::setPluginData) under
/// readRecordKey() on its own options; the read writes into the record, never into the options.
struct ReadRecord
{
    std::map<std::string, int> tokens; ///< property name -> values read
};

inline const char* readRecordKey()
{
    return "osgShaderFX.ReadRecord";
}

/// The strict read's record, or null for an ordinary (lenient) read.
inline ReadRecord* readRecord(const osgDB::InputStream& is)
{
    const osgDB::Options* options = is.getOptions();
    // The record is the lender's own, mutable object; Options hands plugin data back as const only.
    return options ? static_cast<ReadRecord*>(const_cast<void*>(options->getPluginData(readRecordKey()))) : nullptr;
}

inline bool strictValues(const osgDB::InputStream& is)
{
    return readRecord(is) != nullptr;
}

/// A bad token: a warning that keeps the default, or under strictValues() the read's error.
inline void badValue(osgDB::InputStream& is, const char* owner, const char* property, const std::string& token,
                     const std::string& why = "is not a valid value")
{
    if (strictValues(is))
        is.throwException(std::string("osgShaderFX::") + owner + ": property " + property + ": '" + token + "' " + why);
    else
        warnBadValue(owner, property, token, "keeping the default", why);
}

/// Under strictValues(), a value the class's setter did not take as given (refused, with its own message,
/// or clamped) fails the read.
template <class V>
void checkTaken(osgDB::InputStream& is, const V& given, const V& taken, const char* owner, const char* property)
{
    if (strictValues(is) && !(given == taken))
        is.throwException(std::string("osgShaderFX::") + owner + ": property " + property +
                          ": the class did not take the value as given (refused or adjusted)");
}

/// Under strictValues(), records that `property` was read as `tokens` values.
inline void noteRead(osgDB::InputStream& is, const char* property, int tokens)
{
    if (ReadRecord* record = readRecord(is)) record->tokens[property] = tokens;
}

/// One number of type T (int, unsigned int, float, double): binary as the type itself, ASCII as a token
/// parsed completely, integers as integers and range-checked against T, so no out-of-range conversion
/// ever happens. Returns false (value untouched, `why` says what is wrong) for a bad token.
template <class T> bool readNumber(osgDB::InputStream& is, T& value, std::string& token, std::string& why)
{
    if (is.isBinary())
    {
        T v{};
        is >> v;
        value = v;
        return true;
    }
    is >> token;
    const char* begin = token.c_str();
    char* end = nullptr;
    errno = 0;
    why = "is not a valid value";
    if constexpr (std::is_integral<T>::value)
    {
        const long long parsed = std::strtoll(begin, &end, 10);
        if (token.empty() || end != begin + token.size()) return false;
        if (errno == ERANGE || parsed < static_cast<long long>(std::numeric_limits<T>::min()) ||
            parsed > static_cast<long long>(std::numeric_limits<T>::max()))
        {
            why = "is outside " + std::to_string(std::numeric_limits<T>::min()) + ".." +
                  std::to_string(std::numeric_limits<T>::max());
            return false;
        }
        value = static_cast<T>(parsed);
    }
    else
    {
        const double parsed = std::strtod(begin, &end);
        if (token.empty() || end != begin + token.size()) return false;
        // Overflow, or beyond what T holds; an underflow to zero or a subnormal is taken as it is.
        if ((errno == ERANGE && std::fabs(parsed) > 1.0) ||
            (std::isfinite(parsed) && std::fabs(parsed) > double(std::numeric_limits<T>::max())))
        {
            why = "is out of range";
            return false;
        }
        value = static_cast<T>(parsed);
    }
    return true;
}

/// Writes a number so that it reads back exactly: integers as themselves, floats and doubles with
/// all their digits (9 and 17 significant; OSG's ASCII writer keeps 6).
template <class T> void writeNumber(osgDB::OutputStream& os, T value)
{
    if constexpr (std::is_integral<T>::value)
        os << value;
    else if (os.isBinary())
        os << value;
    else
    {
        char text[32];
        std::snprintf(text, sizeof(text), "%.*g", std::is_same<T, float>::value ? 9 : 17, double(value));
        os << std::string(text);
    }
}

/// Reads N floats; all or nothing.
template <int N> bool readFloats(osgDB::InputStream& is, float* out, const char* owner, const char* property)
{
    noteRead(is, property, N);
    float values[N];
    bool ok = true;
    std::string bad, why;
    for (int i = 0; i < N; ++i)
    {
        float v = 0.0f;
        std::string token, reason;
        if (!readNumber(is, v, token, reason))
        {
            ok = false;
            bad = token;
            why = reason;
        }
        values[i] = v;
    }
    if (!ok)
    {
        badValue(is, owner, property, bad, why);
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
    noteRead(is, property, 1);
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
        badValue(is, owner, property, std::to_string(i));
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
    badValue(is, owner, property, token);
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
        if (osgShaderFX::serializers::readEnum(is, value, NAMES, kOwner, #PROP))                                       \
        {                                                                                                              \
            o.set##PROP(value);                                                                                        \
            osgShaderFX::serializers::checkTaken(is, value, o.get##PROP(), kOwner, #PROP);                             \
        }                                                                                                              \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        osgShaderFX::serializers::writeEnum(os, o.get##PROP(), NAMES);                                                 \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

#define SFX_STRICT_NUMBER(CLASS, PROP, TYPE)                                                                           \
    SFX_CHECK_AGAINST_DEFAULT(CLASS, PROP)                                                                             \
    bool read##PROP(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        TYPE value{};                                                                                                  \
        std::string token, why;                                                                                        \
        osgShaderFX::serializers::noteRead(is, #PROP, 1);                                                              \
        if (osgShaderFX::serializers::readNumber<TYPE>(is, value, token, why))                                         \
        {                                                                                                              \
            o.set##PROP(value);                                                                                        \
            osgShaderFX::serializers::checkTaken(is, value, static_cast<TYPE>(o.get##PROP()), kOwner, #PROP);          \
        }                                                                                                              \
        else                                                                                                           \
            osgShaderFX::serializers::badValue(is, kOwner, #PROP, token, why);                                         \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        osgShaderFX::serializers::writeNumber<TYPE>(os, o.get##PROP());                                                \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

#define SFX_STRICT_VEC(CLASS, PROP, VEC, N)                                                                            \
    SFX_CHECK_AGAINST_DEFAULT(CLASS, PROP)                                                                             \
    bool read##PROP(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        VEC value;                                                                                                     \
        if (osgShaderFX::serializers::readFloats<N>(is, value.ptr(), kOwner, #PROP))                                   \
        {                                                                                                              \
            o.set##PROP(value);                                                                                        \
            osgShaderFX::serializers::checkTaken(is, value, VEC(o.get##PROP()), kOwner, #PROP);                        \
        }                                                                                                              \
        return true;                                                                                                   \
    }                                                                                                                  \
    bool write##PROP(osgDB::OutputStream& os, const CLASS& o)                                                          \
    {                                                                                                                  \
        for (int i = 0; i < N; ++i) osgShaderFX::serializers::writeNumber<float>(os, o.get##PROP()[i]);                \
        os << std::endl;                                                                                               \
        return true;                                                                                                   \
    }

/// "osg::StateSet" for an object, through osg::Object alone (for messages about what a file named).
inline std::string classNameOf(const osg::Object& object)
{
    return std::string(object.libraryName()) + "::" + object.className();
}

/// The object a property reads, when it is one of type T; otherwise null, with `other` set to the class
/// of what the file named instead ("" for nothing, or a class without a wrapper). A recycled UniqueID in
/// a file hands back whatever object was read under it before, of any type.
template <class T> osg::ref_ptr<T> readObjectChecked(osgDB::InputStream& is, std::string& other)
{
    osg::ref_ptr<osg::Object> object = is.readObject();
    other = object.valid() ? classNameOf(*object) : std::string();
    osg::ref_ptr<T> typed = dynamic_cast<T*>(object.get());
    if (typed.valid()) other.clear();
    return typed;
}

namespace detail {
/// OSG keeps an InputStream's iterator protected: a pointer to the member, taken here, reads it from any
/// InputStream (this class is never made).
struct IteratorOfStream : osgDB::InputStream
{
    static osgDB::InputIterator* of(osgDB::InputStream& is) { return (is.*(&IteratorOfStream::_in)).get(); }
};

/// Reads past the wrapped string at `in`'s position as OSG 3.6.5's AsciiInputIterator::readWrappedString
/// does: spaces and line ends skipped, then a quoted string to its closing quote (a backslash taking the next
/// character), or a bare one to a space, a NUL or a line end. False where the input ends first.
inline bool skipWrappedString(std::istream& in)
{
    char ch = 0;
    while (in.get(ch) && (ch == ' ' || ch == '\n' || ch == '\r'))
        ;
    if (!in) return false;
    if (ch == '"')
    {
        while (in.get(ch))
        {
            if (ch == '"') return true;
            if (ch == '\\' && !in.get(ch)) return false;
        }
        return false;
    }
    // OSG stops a bare string at a space, NUL or line end; the first character is taken either way.
    while (in.get(ch))
        if (ch == ' ' || ch == '\0' || ch == '\n') return true;
    return false;
}
} // namespace detail

/// Whether the string at an .osgt reader's position ends before the input does, looked at without
/// consuming it. OSG 3.6.5's AsciiInputIterator::readWrappedString reads on past the end of the input,
/// appending its last character until memory runs out (tests/fuzz/KNOWN_OSG_ISSUES.md, OSG-6); this scans
/// as it does (detail::skipWrappedString). On false the stream is left at its end, so OSG's next read fails
/// and the document stops there. Binary streams, and streams that cannot seek back, answer true and are
/// left to OSG.
inline bool wrappedStringEnds(osgDB::InputStream& is)
{
    if (is.isBinary()) return true;
    osgDB::InputIterator* iterator = detail::IteratorOfStream::of(is);
    std::istream* in = iterator != nullptr ? iterator->getStream() : nullptr;
    if (in == nullptr || !*in) return true;
    const std::istream::pos_type start = in->tellg();
    if (start == std::istream::pos_type(-1)) return true;
    if (!detail::skipWrappedString(*in)) return false;
    in->clear();
    in->seekg(start);
    return true;
}

namespace detail {
/// The objects an InputStream has read by UniqueID (protected in OSG, read as IteratorOfStream reads _in).
struct IdentifiersOfStream : osgDB::InputStream
{
    static bool knows(osgDB::InputStream& is, unsigned int id)
    {
        const IdentifierMap& read = is.*(&IdentifiersOfStream::_identifierMap);
        return read.find(id) != read.end();
    }
};

/// The .osgt image block of OSG 3.6.5's InputStream::readImage, token by token as it reads them (every
/// PROPERTY a token, matched or not): false, with `why`, where a count or string in it cannot be one of
/// the `left` bytes' input. True where the block is not one OSG would read so (left to OSG).
inline bool asciiImageFits(std::istream& in, osgDB::InputStream& is, std::streamoff left, std::string& why)
{
    std::string token;
    auto skip = [&](int tokens) {
        for (int i = 0; i < tokens; ++i)
            if (!(in >> token)) return false;
        return true;
    };
    if (is.getFileVersion() > 94 && !skip(2)) return true; // ClassName osg::Image
    if (!skip(2)) return true;                             // UniqueID N: an image read before is not read again
    if (IdentifiersOfStream::knows(is, unsigned(std::strtoul(token.c_str(), nullptr, 0)))) return true;
    if (!skip(1)) return true; // FileName
    if (!skipWrappedString(in))
    {
        why = "its file name's closing quote is missing";
        return false;
    }
    if (!skip(3) || std::strtol(token.c_str(), nullptr, 0) != osgDB::IMAGE_INLINE_DATA) return true; // WriteHint
    // Origin, Size (3), InternalTextureFormat, PixelFormat, DataType, Packing, AllocationMode; Data N {
    if (!skip(16 + 2)) return true;
    const unsigned int strings = unsigned(std::strtoul(token.c_str(), nullptr, 0));
    // OSG makes N - 1 mipmap sizes and N strings: N = 0 asks for 2^32 - 1 sizes; each string takes 2 bytes.
    if (strings == 0 || std::streamoff(strings) > left / 2)
    {
        why = strings == 0 ? "its Data count is 0 (OSG would make 2^32 - 1 mipmap sizes)"
                           : "its Data count " + token + " is more than the file holds";
        return false;
    }
    if (!skip(1)) return true; // {
    for (unsigned int i = 0; i < strings; ++i)
        if (!skipWrappedString(in))
        {
            why = "its data string's closing quote is missing";
            return false;
        }
    return true;
}

/// The same for an .osgb image block (4-byte ints in the file's byte order, strings after their length).
inline bool binaryImageFits(std::istream& in, osgDB::InputStream& is, std::streamoff left, bool swap, std::string& why)
{
    std::uint32_t value = 0;
    auto next = [&]() {
        char bytes[4];
        if (!in.read(bytes, 4)) return false;
        if (swap) std::swap(bytes[0], bytes[3]), std::swap(bytes[1], bytes[2]);
        std::memcpy(&value, bytes, 4);
        left -= 4;
        return true;
    };
    // A length or size from the file: false (with `why`) where it is more than is left of the file, else
    // its bytes skipped.
    auto skipped = [&](const char* what) {
        if (std::streamoff(value) > left)
        {
            why = std::string("its ") + what + "'s size " + std::to_string(value) + " is more than the file holds";
            return false;
        }
        in.seekg(std::streamoff(value), std::ios::cur);
        left -= std::streamoff(value);
        return true;
    };
    if (is.getFileVersion() > 94)
    {
        if (!next()) return true;
        if (!skipped("class name")) return false; // ClassName
    }
    if (!next() || IdentifiersOfStream::knows(is, value)) return true; // UniqueID
    if (!next()) return true;
    if (!skipped("file name")) return false;
    if (!next() || !next()) return true; // WriteHint, decision
    const std::uint32_t decision = value;
    if (decision == std::uint32_t(osgDB::IMAGE_INLINE_FILE)) return !next() || skipped("inline file");
    if (decision != std::uint32_t(osgDB::IMAGE_INLINE_DATA)) return true;
    for (int i = 0; i < 9; ++i)
        if (!next()) return true; // origin, s, t, r, formats, type, packing, mode
    if (!next()) return true;
    if (!skipped("data")) return false;
    if (!next()) return true;
    if (std::streamoff(value) > left / 4)
    {
        why = "its mipmap count " + std::to_string(value) + " is more than the file holds";
        return false;
    }
    return true;
}
} // namespace detail

/// Whether the image block at an InputStream's position holds only counts and sizes its input can: OSG
/// 3.6.5's readImage allocates what the file says (a data size, N strings and N - 1 mipmap sizes,
/// a string's length; KNOWN_OSG_ISSUES.md OSG-4), and reads a quoted string cut off by the end of an
/// .osgt without end (OSG-6). Looked at without consuming it, in both formats; on false, with `why`, the
/// stream is left at its end, so OSG reads no further. Streams that cannot seek answer true.
inline bool imageBlockFits(osgDB::InputStream& is, std::string& why)
{
    osgDB::InputIterator* iterator = detail::IteratorOfStream::of(is);
    std::istream* in = iterator != nullptr ? iterator->getStream() : nullptr;
    if (in == nullptr || !*in) return true;
    const std::istream::pos_type origin = in->tellg();
    if (origin == std::istream::pos_type(-1)) return true;
    in->seekg(0, std::ios::end);
    const std::istream::pos_type end = in->tellg();
    in->clear();
    in->seekg(origin);
    if (end == std::istream::pos_type(-1) || end < origin) return true;
    const std::streamoff left = end - origin;
    const bool fits = is.isBinary() ? detail::binaryImageFits(*in, is, left, iterator->getByteSwap() != 0, why)
                                    : detail::asciiImageFits(*in, is, left, why);
    in->clear();
    in->seekg(fits ? origin : end);
    return fits;
}

/// OSG's InputStream::readImage() returns the object a file's UniqueID names cast to osg::Image without
/// a check (src/osgDB/InputStream.cpp): a damaged file can name the effect itself there, and any member
/// of osg::Image called on it is undefined. Returns the image, or null with `other` set to the class of
/// what the file named instead. The object is looked at through osg::Object only until its type is known.
inline osg::ref_ptr<osg::Image> readImageChecked(osgDB::InputStream& is, std::string& other)
{
    other.clear();
    osg::ref_ptr<osg::Image> read = is.readImage();
    osg::Object* object = read.get();
    if (!object) return nullptr;
    osg::Image* image = dynamic_cast<osg::Image*>(object);
    if (!image) other = classNameOf(*object);
    return image;
}

// Images: written as OSG writes images (file name, or the pixels inline for
// images that have none). One that cannot be read back, or a UniqueID that
// names an object of another type, is reported by the property's name and the
// object works on without it.
#define SFX_STRICT_IMAGE(CLASS, PROP, WITHOUT)                                                                         \
    bool check##PROP(const CLASS& o)                                                                                   \
    {                                                                                                                  \
        return o.get##PROP() != nullptr;                                                                               \
    }                                                                                                                  \
    bool read##PROP(osgDB::InputStream& is, CLASS& o)                                                                  \
    {                                                                                                                  \
        osg::ref_ptr<osg::Image> image;                                                                                \
        std::string other;                                                                                             \
        /* Sizes the file cannot hold, or a string it cuts off, are not handed to OSG (OSG-4, OSG-6). */               \
        if (!osgShaderFX::serializers::imageBlockFits(is, other))                                                      \
        {                                                                                                              \
            OSG_WARN << "osgShaderFX::" << kOwner << ": property " #PROP ": " << other                                 \
                     << "; the file is read no further, and " WITHOUT << std::endl;                                    \
            return true;                                                                                               \
        }                                                                                                              \
        /* OSG's image reader throws on sizes from the file (std::length_error, bad_alloc): one message. */            \
        try                                                                                                            \
        {                                                                                                              \
            image = osgShaderFX::serializers::readImageChecked(is, other);                                             \
        }                                                                                                              \
        catch (const std::exception& e)                                                                                \
        {                                                                                                              \
            OSG_WARN << "osgShaderFX::" << kOwner << ": property " #PROP ": the image could not be read (" << e.what() \
                     << "); " WITHOUT << std::endl;                                                                    \
            return true;                                                                                               \
        }                                                                                                              \
        if (!other.empty())                                                                                            \
        {                                                                                                              \
            OSG_WARN << "osgShaderFX::" << kOwner << ": property " #PROP ": the file names an " << other               \
                     << " here, not an image; " WITHOUT << std::endl;                                                  \
        }                                                                                                              \
        else if (image.valid() && image->data())                                                                       \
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
