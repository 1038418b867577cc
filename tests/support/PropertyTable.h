/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * A class's property table (osgShaderFX/AnisotropicEffectProperties.h, GrassFieldProperties.h) as data the
 * tests read: one row per property with the README's columns written from the row and from a
 * default-constructed object, the range, and bad values set through the class's own setters. For C one of
 * AnisotropicEffect and GrassField. */
#ifndef OSGSHADERFX_TESTS_PROPERTYTABLE_H
#define OSGSHADERFX_TESTS_PROPERTYTABLE_H 1

#include <osg/Object>

#include <functional>
#include <string>
#include <vector>

namespace osgShaderFX {
namespace test {

struct PropertyRow
{
    std::string name, kind, type, defaultText, unit, doc;
    double min = 0.0, max = 0.0;
    int layout = 0;
    /// The README's row: | `Name` | type | default | unit | what it does |
    std::string markdown() const;
};

/// A bad value for one property, tried on a new object whose value was first moved off its default: what
/// the README's bad-input table says of it, and whether the object took the safe value.
struct BadValueRow
{
    std::string input;   ///< "`setExponent(-1)`"
    std::string message; ///< a fragment of the message: "Exponent -1 is outside 0..10000"
    std::string safe;    ///< "0"
    std::function<bool()> run;
};

template <class C> std::vector<PropertyRow> propertiesOf();
/// Below the range, above it (integers), NaN (floats), an unknown enum value, a non-finite vector: for each
/// row whose setter the table makes.
template <class C> std::vector<BadValueRow> badValuesOf();
/// Whether `o` (a C) differs from a new C in property `name`, by the class's getter (OBJECT rows: false).
template <class C> bool differsIn(const osg::Object& o, const std::string& name);
/// Sets every property `o`'s table gives a layout after `layout` (`only` that one, when named) back to a new
/// object's value, by the class's setters: the object a file of that layout means. OBJECT rows are the caller's.
template <class C> void resetAfterLayout(osg::Object& o, int layout, const std::string& only = std::string());

/// The rows of the first Markdown table after the line `heading` in `markdown` (the header and its rule left out).
std::vector<std::string> markdownTableAfter(const std::string& markdown, const std::string& heading);

} // namespace test
} // namespace osgShaderFX

#endif
