/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "PropertyTable.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <type_traits>

namespace osgShaderFX {
namespace test {

namespace {

std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof(text), "%g", v);
    return text;
}

std::string text(bool v)
{
    return v ? "`TRUE`" : "`FALSE`";
}
std::string text(int v)
{
    return std::to_string(v);
}
std::string text(unsigned int v)
{
    return std::to_string(v);
}
std::string text(float v)
{
    return number(v);
}
std::string text(const osg::Vec2& v)
{
    return "(" + number(v.x()) + ", " + number(v.y()) + ")";
}
std::string text(const osg::Vec3& v)
{
    return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}
std::string text(const osg::Vec4& v)
{
    return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ", " + number(v.w()) + ")";
}

const char* typeOfKind(const std::string& kind)
{
    if (kind == "ENUM") return "enum";
    if (kind == "BOOL" || kind == "BOOL_BY_HAND") return "bool";
    if (kind == "INT" || kind == "INT_BY_HAND") return "int";
    if (kind == "UINT" || kind == "UINT_BY_HAND") return "unsigned int";
    if (kind == "FLOAT" || kind == "FLOAT_BY_HAND") return "float";
    if (kind == "VEC2" || kind == "VEC2_BY_HAND") return "Vec2";
    if (kind == "VEC3" || kind == "VEC3_BY_HAND") return "Vec3";
    if (kind == "VEC4") return "Vec4";
    if (kind == "IMAGE") return "image";
    return "";
}

template <class T> double asNumber(T v)
{
    if constexpr (std::is_arithmetic<T>::value)
        return double(v);
    else
        return 0.0;
}
template <class T> std::string asText(T v)
{
    if constexpr (std::is_same<T, const char*>::value)
        return v;
    else
        return std::string();
}

// The kinds whose value is stored from the row, and those whose setter the row makes.
#define SFX_STORED_ENUM(X) X
#define SFX_STORED_BOOL(X) X
#define SFX_STORED_INT(X) X
#define SFX_STORED_UINT(X) X
#define SFX_STORED_FLOAT(X) X
#define SFX_STORED_VEC2(X) X
#define SFX_STORED_VEC3(X) X
#define SFX_STORED_VEC4(X) X
#define SFX_STORED_BOOL_BY_HAND(X) X
#define SFX_STORED_INT_BY_HAND(X) X
#define SFX_STORED_UINT_BY_HAND(X) X
#define SFX_STORED_FLOAT_BY_HAND(X) X
#define SFX_STORED_VEC2_BY_HAND(X) X
#define SFX_STORED_VEC3_BY_HAND(X) X
#define SFX_STORED_IMAGE(X)
#define SFX_STORED_OBJECT(X)

// The default as the README writes it, from a new object's getter.
#define SFX_DEFAULT_TEXT(NAME, KIND, TYPE) SFX_DEFAULT_TEXT_##KIND(NAME, TYPE)
#define SFX_DEFAULT_TEXT_ENUM(NAME, TYPE) "`" + names.at(#TYPE).at(int(d->get##NAME())) + "`"
#define SFX_DEFAULT_TEXT_VALUE(NAME, TYPE) text(d->get##NAME())
#define SFX_DEFAULT_TEXT_BOOL SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_INT SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_UINT SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_FLOAT SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_VEC2 SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_VEC3 SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_VEC4 SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_BOOL_BY_HAND SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_INT_BY_HAND SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_UINT_BY_HAND SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_FLOAT_BY_HAND SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_VEC2_BY_HAND SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_VEC3_BY_HAND SFX_DEFAULT_TEXT_VALUE
#define SFX_DEFAULT_TEXT_IMAGE(NAME, TYPE) (d->get##NAME() ? std::string("set") : std::string("none"))
#define SFX_DEFAULT_TEXT_OBJECT(NAME, TYPE) std::string()

#define SFX_ROW(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, UNIFORM, LAYOUT, UNIT, DOC)                             \
    {                                                                                                                  \
        PropertyRow row;                                                                                               \
        row.name = #NAME, row.kind = #KIND, row.unit = UNIT, row.doc = DOC, row.layout = LAYOUT;                       \
        row.type = typeOfKind(row.kind);                                                                               \
        row.defaultText = SFX_DEFAULT_TEXT(NAME, KIND, TYPE);                                                          \
        row.min = asNumber(MIN), row.max = asNumber(MAX);                                                              \
        if (row.kind == "OBJECT") row.type = asText(MIN), row.defaultText = asText(MAX);                               \
        rows.push_back(row);                                                                                           \
    }

// Bad values, on an object whose value was first moved off its default (so that "the default" is seen taken).
#define SFX_BAD(NAME, KIND, TYPE, DEFAULT, MIN, MAX, ...) SFX_BAD_##KIND(NAME, TYPE, DEFAULT, MIN, MAX)
#define SFX_BAD_NUMBER(NAME, TYPE, DEFAULT, MIN, MAX, VALUE, VALUE_TEXT, EXPECTED, EXPECTED_TEXT)                      \
    rows.push_back({"`set" #NAME "(" + std::string(VALUE_TEXT) + ")`",                                                 \
                    #NAME " " + std::string(VALUE_TEXT) + " is outside " + number(MIN) + ".." + number(MAX),           \
                    EXPECTED_TEXT, [=] {                                                                               \
                        osg::ref_ptr<Class> o = new Class;                                                             \
                        o->set##NAME(static_cast<TYPE> DEFAULT == static_cast<TYPE>(MAX) ? static_cast<TYPE>(MIN)      \
                                                                                         : static_cast<TYPE>(MAX));    \
                        o->set##NAME(static_cast<TYPE>(VALUE));                                                        \
                        return o->get##NAME() == static_cast<TYPE>(EXPECTED);                                          \
                    }});
#define SFX_BAD_INTEGER(NAME, TYPE, DEFAULT, MIN, MAX)                                                                 \
    if ((MIN) > std::numeric_limits<TYPE>::min())                                                                      \
        SFX_BAD_NUMBER(NAME, TYPE, DEFAULT, MIN, MAX, (MIN)-1, number((MIN)-1), MIN, number(MIN))                      \
    if ((MAX) < std::numeric_limits<TYPE>::max())                                                                      \
    SFX_BAD_NUMBER(NAME, TYPE, DEFAULT, MIN, MAX, (MAX) + 1, number((MAX) + 1), MAX, number(MAX))
#define SFX_BAD_INT SFX_BAD_INTEGER
#define SFX_BAD_UINT SFX_BAD_INTEGER
#define SFX_BAD_FLOAT(NAME, TYPE, DEFAULT, MIN, MAX)                                                                   \
    SFX_BAD_NUMBER(NAME, TYPE, DEFAULT, MIN, MAX, (MIN)-1, number((MIN)-1), MIN, number(MIN))                          \
    SFX_BAD_NUMBER(NAME, TYPE, DEFAULT, MIN, MAX, nan, "nan", DEFAULT, "the default, " + number(DEFAULT))
#define SFX_BAD_ENUM(NAME, TYPE, DEFAULT, MIN, MAX)                                                                    \
    rows.push_back({"`set" #NAME "(" #NAME "(" + std::to_string((MAX) + 7) + "))`",                                    \
                    #NAME " " + std::to_string((MAX) + 7) + " is not one of its values",                               \
                    "the default, `" + names.at(#TYPE).at(int(DEFAULT)) + "`", [=] {                                   \
                        osg::ref_ptr<Class> o = new Class;                                                             \
                        o->set##NAME(TYPE(int(DEFAULT) == (MIN) ? (MAX) : (MIN)));                                     \
                        o->set##NAME(TYPE((MAX) + 7));                                                                 \
                        return o->get##NAME() == DEFAULT;                                                              \
                    }});
#define SFX_BAD_VECTOR(NAME, TYPE, DEFAULT, MIN, MAX)                                                                  \
    rows.push_back({"`set" #NAME "` with NaN", #NAME " must be finite", "keeps the previous value", [=] {              \
                        osg::ref_ptr<Class> o = new Class;                                                             \
                        const TYPE before = o->get##NAME();                                                            \
                        TYPE bad = before;                                                                             \
                        bad[0] = nan;                                                                                  \
                        o->set##NAME(bad);                                                                             \
                        return o->get##NAME() == before;                                                               \
                    }});
#define SFX_BAD_VEC2 SFX_BAD_VECTOR
#define SFX_BAD_VEC3 SFX_BAD_VECTOR
#define SFX_BAD_VEC4 SFX_BAD_VECTOR
#define SFX_BAD_BOOL(...)
#define SFX_BAD_BOOL_BY_HAND(...)
#define SFX_BAD_INT_BY_HAND(...)
#define SFX_BAD_UINT_BY_HAND(...)
#define SFX_BAD_FLOAT_BY_HAND(...)
#define SFX_BAD_VEC2_BY_HAND(...)
#define SFX_BAD_VEC3_BY_HAND(...)
#define SFX_BAD_IMAGE(...)
#define SFX_BAD_OBJECT(...)

#define SFX_DIFFERS(NAME, KIND, ...)                                                                                   \
    SFX_STORED_##KIND(if (name == #NAME) return !(e.get##NAME() == d->get##NAME());) SFX_DIFFERS_##KIND(NAME)
#define SFX_DIFFERS_IMAGE(NAME)                                                                                        \
    if (name == #NAME) return e.get##NAME() != nullptr;
#define SFX_DIFFERS_ENUM(NAME)
#define SFX_DIFFERS_BOOL(NAME)
#define SFX_DIFFERS_INT(NAME)
#define SFX_DIFFERS_UINT(NAME)
#define SFX_DIFFERS_FLOAT(NAME)
#define SFX_DIFFERS_VEC2(NAME)
#define SFX_DIFFERS_VEC3(NAME)
#define SFX_DIFFERS_VEC4(NAME)
#define SFX_DIFFERS_BOOL_BY_HAND(NAME)
#define SFX_DIFFERS_INT_BY_HAND(NAME)
#define SFX_DIFFERS_UINT_BY_HAND(NAME)
#define SFX_DIFFERS_FLOAT_BY_HAND(NAME)
#define SFX_DIFFERS_VEC2_BY_HAND(NAME)
#define SFX_DIFFERS_VEC3_BY_HAND(NAME)
#define SFX_DIFFERS_OBJECT(NAME)

#define SFX_RESET(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, UNIFORM, LAYOUT, ...)                                 \
    if ((LAYOUT) > layout && (only.empty() || only == #NAME))                                                          \
    {                                                                                                                  \
        SFX_STORED_##KIND(e.set##NAME(d->get##NAME());) SFX_RESET_##KIND(NAME)                                         \
    }
#define SFX_RESET_IMAGE(NAME) e.set##NAME(d->get##NAME());
#define SFX_RESET_ENUM(NAME)
#define SFX_RESET_BOOL(NAME)
#define SFX_RESET_INT(NAME)
#define SFX_RESET_UINT(NAME)
#define SFX_RESET_FLOAT(NAME)
#define SFX_RESET_VEC2(NAME)
#define SFX_RESET_VEC3(NAME)
#define SFX_RESET_VEC4(NAME)
#define SFX_RESET_BOOL_BY_HAND(NAME)
#define SFX_RESET_INT_BY_HAND(NAME)
#define SFX_RESET_UINT_BY_HAND(NAME)
#define SFX_RESET_FLOAT_BY_HAND(NAME)
#define SFX_RESET_VEC2_BY_HAND(NAME)
#define SFX_RESET_VEC3_BY_HAND(NAME)
#define SFX_RESET_OBJECT(NAME)

// The four functions of one class: `Class` and `names` (the enums' values by name) in scope.
#define SFX_TABLE_FUNCTIONS(CLASS, TABLE, ENUMS)                                                                       \
    const std::map<std::string, std::map<int, std::string>>& namesOf##CLASS()                                          \
    {                                                                                                                  \
        static const std::map<std::string, std::map<int, std::string>> names = [] {                                    \
            std::map<std::string, std::map<int, std::string>> n;                                                       \
            ENUMS(SFX_NAME_OF_##CLASS)                                                                                 \
            return n;                                                                                                  \
        }();                                                                                                           \
        return names;                                                                                                  \
    }                                                                                                                  \
    }                                                                                                                  \
    template <> std::vector<PropertyRow> propertiesOf<CLASS>()                                                         \
    {                                                                                                                  \
        const auto& names = namesOf##CLASS();                                                                          \
        osg::ref_ptr<CLASS> d = new CLASS;                                                                             \
        std::vector<PropertyRow> rows;                                                                                 \
        TABLE(SFX_ROW)                                                                                                 \
        return rows;                                                                                                   \
    }                                                                                                                  \
    template <> std::vector<BadValueRow> badValuesOf<CLASS>()                                                          \
    {                                                                                                                  \
        using Class = CLASS;                                                                                           \
        const auto& names = namesOf##CLASS();                                                                          \
        const float nan = std::numeric_limits<float>::quiet_NaN();                                                     \
        (void)nan;                                                                                                     \
        std::vector<BadValueRow> rows;                                                                                 \
        TABLE(SFX_BAD)                                                                                                 \
        return rows;                                                                                                   \
    }                                                                                                                  \
    template <> bool differsIn<CLASS>(const osg::Object& o, const std::string& name)                                   \
    {                                                                                                                  \
        const CLASS& e = dynamic_cast<const CLASS&>(o);                                                                \
        osg::ref_ptr<CLASS> d = new CLASS;                                                                             \
        TABLE(SFX_DIFFERS)                                                                                             \
        return false;                                                                                                  \
    }                                                                                                                  \
    template <> void resetAfterLayout<CLASS>(osg::Object & o, int layout, const std::string& only)                     \
    {                                                                                                                  \
        CLASS& e = dynamic_cast<CLASS&>(o);                                                                            \
        osg::ref_ptr<CLASS> d = new CLASS;                                                                             \
        TABLE(SFX_RESET)                                                                                               \
    }                                                                                                                  \
    namespace {

#define SFX_NAME_OF_AnisotropicEffect(TYPE, VALUE)                                                                     \
    n["AnisotropicEffect::" #TYPE][int(AnisotropicEffect::VALUE)] = #VALUE;
#define SFX_NAME_OF_GrassField(TYPE, VALUE) n["GrassField::" #TYPE][int(GrassField::VALUE)] = #VALUE;
#define SFX_NAME_OF_MorphGeometry(TYPE, VALUE) n["MorphGeometry::" #TYPE][int(MorphGeometry::VALUE)] = #VALUE;

SFX_TABLE_FUNCTIONS(AnisotropicEffect, OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES, OSGSHADERFX_ANISOTROPICEFFECT_ENUMS)
SFX_TABLE_FUNCTIONS(GrassField, OSGSHADERFX_GRASSFIELD_PROPERTIES, OSGSHADERFX_GRASSFIELD_ENUMS)
SFX_TABLE_FUNCTIONS(MorphGeometry, OSGSHADERFX_MORPHGEOMETRY_PROPERTIES, OSGSHADERFX_MORPHGEOMETRY_ENUMS)

} // namespace

std::string PropertyRow::markdown() const
{
    // An empty cell as the README writes it: "| |".
    auto cell = [](const std::string& text) { return text.empty() ? std::string(" |") : " " + text + " |"; };
    return "|" + cell("`" + name + "`") + cell(type) + cell(defaultText) + cell(unit) + cell(doc);
}

std::vector<std::string> markdownTableAfter(const std::string& markdown, const std::string& heading)
{
    std::vector<std::string> rows;
    std::istringstream in(markdown);
    std::string line;
    bool found = false, inTable = false;
    int skipped = 0;
    while (std::getline(in, line))
    {
        if (!found)
        {
            found = line == heading;
            continue;
        }
        if (line.rfind("|", 0) == 0)
        {
            inTable = true;
            if (skipped < 2)
                ++skipped; // the header and its rule
            else
                rows.push_back(line);
        }
        else if (inTable)
            break;
    }
    return rows;
}

} // namespace test
} // namespace osgShaderFX
