/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "PropertyTable.h"

#include <osgShaderFX/AnisotropicEffect.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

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
std::string text(float v)
{
    return number(v);
}
std::string text(const osg::Vec3& v)
{
    return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}
std::string text(const osg::Vec4& v)
{
    return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ", " + number(v.w()) + ")";
}

// The enum values' names, from the table's ENUMS macro: names[enum][value].
const std::map<std::string, std::map<int, std::string>>& anisotropicNames()
{
    static const std::map<std::string, std::map<int, std::string>> names = [] {
        std::map<std::string, std::map<int, std::string>> n;
#define SFX_TEST_ENUM_NAME(TYPE, VALUE) n["AnisotropicEffect::" #TYPE][int(AnisotropicEffect::VALUE)] = #VALUE;
        OSGSHADERFX_ANISOTROPICEFFECT_ENUMS(SFX_TEST_ENUM_NAME)
#undef SFX_TEST_ENUM_NAME
        return n;
    }();
    return names;
}

const char* typeOfKind(const std::string& kind)
{
    if (kind == "ENUM") return "enum";
    if (kind == "BOOL") return "bool";
    if (kind == "INT" || kind == "INT_BY_HAND") return "int";
    if (kind == "FLOAT") return "float";
    if (kind == "VEC3" || kind == "VEC3_BY_HAND") return "Vec3";
    if (kind == "VEC4") return "Vec4";
    if (kind == "IMAGE") return "image";
    return "";
}

// The default as the README writes it, from a new object's getter.
#define SFX_DEFAULT_TEXT(NAME, KIND, TYPE) SFX_DEFAULT_TEXT_##KIND(NAME, TYPE)
#define SFX_DEFAULT_TEXT_ENUM(NAME, TYPE) "`" + anisotropicNames().at(#TYPE).at(int(e->get##NAME())) + "`"
#define SFX_DEFAULT_TEXT_BOOL(NAME, TYPE) text(e->get##NAME())
#define SFX_DEFAULT_TEXT_INT(NAME, TYPE) text(e->get##NAME())
#define SFX_DEFAULT_TEXT_INT_BY_HAND(NAME, TYPE) text(e->get##NAME())
#define SFX_DEFAULT_TEXT_FLOAT(NAME, TYPE) text(e->get##NAME())
#define SFX_DEFAULT_TEXT_VEC3(NAME, TYPE) text(e->get##NAME())
#define SFX_DEFAULT_TEXT_VEC3_BY_HAND(NAME, TYPE) text(e->get##NAME())
#define SFX_DEFAULT_TEXT_VEC4(NAME, TYPE) text(e->get##NAME())
#define SFX_DEFAULT_TEXT_IMAGE(NAME, TYPE) (e->get##NAME() ? std::string("set") : std::string("none"))
#define SFX_DEFAULT_TEXT_OBJECT(NAME, TYPE) std::string()

template <class T> double asNumber(T v)
{
    return double(v);
}
inline double asNumber(const char*)
{
    return 0.0;
}

} // namespace

std::string PropertyRow::markdown() const
{
    // An empty cell as the README writes it: "| |".
    auto cell = [](const std::string& text) { return text.empty() ? std::string(" |") : " " + text + " |"; };
    return "|" + cell("`" + name + "`") + cell(type) + cell(defaultText) + cell(unit) + cell(doc);
}

std::vector<PropertyRow> anisotropicEffectProperties()
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    std::vector<PropertyRow> rows;
#define SFX_TEST_ROW(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, UNIFORM, LAYOUT, UNIT, DOC)                        \
    {                                                                                                                  \
        PropertyRow row;                                                                                               \
        row.name = #NAME, row.kind = #KIND, row.unit = UNIT, row.doc = DOC, row.layout = LAYOUT;                       \
        row.type = typeOfKind(row.kind);                                                                               \
        row.defaultText = SFX_DEFAULT_TEXT(NAME, KIND, TYPE);                                                          \
        row.min = asNumber(MIN), row.max = asNumber(MAX);                                                              \
        if (row.kind == "OBJECT") row.type = std::string(asText(MIN)), row.defaultText = asText(MAX);                  \
        rows.push_back(row);                                                                                           \
    }
    auto asText = [](auto v) -> std::string {
        if constexpr (std::is_same<decltype(v), const char*>::value)
            return v;
        else
            return std::string();
    };
    OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(SFX_TEST_ROW)
#undef SFX_TEST_ROW
    return rows;
}

std::vector<BadValueRow> anisotropicEffectBadValues()
{
    using Effect = AnisotropicEffect;
    std::vector<BadValueRow> rows;
    const float nan = std::numeric_limits<float>::quiet_NaN();
#define SFX_BAD_ROWS(NAME, KIND, TYPE, DEFAULT, MIN, MAX, ...) SFX_BAD_ROWS_##KIND(NAME, TYPE, DEFAULT, MIN, MAX)
#define SFX_BAD_NUMBER(NAME, TYPE, MIN, MAX, VALUE, VALUE_TEXT, EXPECTED, EXPECTED_TEXT)                               \
    rows.push_back({"`set" #NAME "(" + std::string(VALUE_TEXT) + ")`",                                                 \
                    #NAME " " + std::string(VALUE_TEXT) + " is outside " + number(MIN) + ".." + number(MAX),           \
                    EXPECTED_TEXT, [=] {                                                                               \
                        osg::ref_ptr<Effect> e = new Effect;                                                           \
                        e->set##NAME(TYPE(VALUE));                                                                     \
                        return e->get##NAME() == TYPE(EXPECTED);                                                       \
                    }});
#define SFX_BAD_ROWS_INT(NAME, TYPE, DEFAULT, MIN, MAX)                                                                \
    SFX_BAD_NUMBER(NAME, TYPE, MIN, MAX, (MIN)-1, number((MIN)-1), MIN, number(MIN))                                   \
    SFX_BAD_NUMBER(NAME, TYPE, MIN, MAX, (MAX) + 1, number((MAX) + 1), MAX, number(MAX))
#define SFX_BAD_ROWS_FLOAT(NAME, TYPE, DEFAULT, MIN, MAX)                                                              \
    SFX_BAD_NUMBER(NAME, TYPE, MIN, MAX, (MIN)-1, number((MIN)-1), MIN, number(MIN))                                   \
    SFX_BAD_NUMBER(NAME, TYPE, MIN, MAX, nan, "nan", DEFAULT, "the default, " + number(DEFAULT))
#define SFX_BAD_ROWS_ENUM(NAME, TYPE, DEFAULT, MIN, MAX)                                                               \
    rows.push_back({"`set" #NAME "(" #NAME "(" + std::to_string((MAX) + 7) + "))`",                                    \
                    #NAME " " + std::to_string((MAX) + 7) + " is not one of its values",                               \
                    "the default, `" + anisotropicNames().at(#TYPE).at(int(DEFAULT)) + "`", [=] {                      \
                        osg::ref_ptr<Effect> e = new Effect;                                                           \
                        e->set##NAME(TYPE((MAX) + 7));                                                                 \
                        return e->get##NAME() == DEFAULT;                                                              \
                    }});
#define SFX_BAD_ROWS_VECTOR(NAME, TYPE)                                                                                \
    rows.push_back({"`set" #NAME "` with NaN", #NAME " must be finite", "keeps the previous value", [=] {              \
                        osg::ref_ptr<Effect> e = new Effect;                                                           \
                        const TYPE before = e->get##NAME();                                                            \
                        TYPE bad = before;                                                                             \
                        bad[0] = nan;                                                                                  \
                        e->set##NAME(bad);                                                                             \
                        return e->get##NAME() == before;                                                               \
                    }});
#define SFX_BAD_ROWS_VEC3(NAME, TYPE, DEFAULT, MIN, MAX) SFX_BAD_ROWS_VECTOR(NAME, TYPE)
#define SFX_BAD_ROWS_VEC4(NAME, TYPE, DEFAULT, MIN, MAX) SFX_BAD_ROWS_VECTOR(NAME, TYPE)
#define SFX_BAD_ROWS_BOOL(...)
#define SFX_BAD_ROWS_INT_BY_HAND(...)
#define SFX_BAD_ROWS_VEC3_BY_HAND(...)
#define SFX_BAD_ROWS_IMAGE(...)
#define SFX_BAD_ROWS_OBJECT(...)
    OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(SFX_BAD_ROWS)
    return rows;
}

void anisotropicEffectResetAfterLayout(osg::Object& o, int layout, const std::string& only)
{
    AnisotropicEffect& e = dynamic_cast<AnisotropicEffect&>(o);
    osg::ref_ptr<AnisotropicEffect> d = new AnisotropicEffect;
#define SFX_RESET(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, UNIFORM, LAYOUT, ...)                                 \
    if ((LAYOUT) > layout && (only.empty() || only == #NAME))                                                          \
    {                                                                                                                  \
        SFX_RESET_##KIND(NAME)                                                                                         \
    }
#define SFX_RESET_VALUE(NAME) e.set##NAME(d->get##NAME());
#define SFX_RESET_ENUM(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_BOOL(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_INT(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_INT_BY_HAND(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_FLOAT(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_VEC3(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_VEC3_BY_HAND(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_VEC4(NAME) SFX_RESET_VALUE(NAME)
#define SFX_RESET_IMAGE(NAME) e.set##NAME(d->get##NAME());
#define SFX_RESET_OBJECT(NAME)
    OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(SFX_RESET)
}

bool anisotropicEffectDiffersIn(const osg::Object& o, const std::string& name)
{
    const AnisotropicEffect& e = dynamic_cast<const AnisotropicEffect&>(o);
    osg::ref_ptr<AnisotropicEffect> d = new AnisotropicEffect;
#define SFX_DIFFERS(NAME, KIND, ...) SFX_DIFFERS_##KIND(NAME)
#define SFX_DIFFERS_VALUE(NAME)                                                                                        \
    if (name == #NAME) return !(e.get##NAME() == d->get##NAME());
#define SFX_DIFFERS_ENUM(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_BOOL(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_INT(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_INT_BY_HAND(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_FLOAT(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_VEC3(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_VEC3_BY_HAND(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_VEC4(NAME) SFX_DIFFERS_VALUE(NAME)
#define SFX_DIFFERS_IMAGE(NAME)                                                                                        \
    if (name == #NAME) return e.get##NAME() != nullptr;
#define SFX_DIFFERS_OBJECT(NAME)
    OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(SFX_DIFFERS)
    if (name == "Lights") return e.getNumLights() > 0;
    return false;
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
