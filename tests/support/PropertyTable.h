/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * A class's property table (osgShaderFX/AnisotropicEffectProperties.h) as data the tests read: one row per
 * property with the README's columns written from the row and from a default-constructed object, the range
 * and a way to set an out-of-range value through the class's own setter. */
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

/// A bad value for one property, tried on a new object: what the README's bad-input table says of it, and
/// whether the object took the safe value.
struct BadValueRow
{
    std::string input;   ///< "`setExponent(-1)`"
    std::string message; ///< a fragment of the message: "Exponent -1 is outside 0..10000"
    std::string safe;    ///< "0"
    std::function<bool()> run;
};

std::vector<PropertyRow> anisotropicEffectProperties();
/// Below the range, above it, NaN, an unknown enum value, a non-finite vector: for each row whose setter the
/// table makes.
std::vector<BadValueRow> anisotropicEffectBadValues();
/// Sets every property `e`'s table gives a layout after `layout` (`only` that one, when named) back to a new
/// object's value, by the class's setters: the object a file of that layout means. OBJECT rows are the caller's.
void anisotropicEffectResetAfterLayout(osg::Object& e, int layout, const std::string& only = std::string());
/// Whether `o` (an AnisotropicEffect) differs from a new one in property `name`, by the class's getter.
bool anisotropicEffectDiffersIn(const osg::Object& o, const std::string& name);

/// The rows of the first Markdown table after the line `heading` in `markdown` (the header and its rule left out).
std::vector<std::string> markdownTableAfter(const std::string& markdown, const std::string& heading);

} // namespace test
} // namespace osgShaderFX

#endif
