/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "TextureUnits.h"

#include <sstream>

namespace osgShaderFX {
namespace detail {

void TextureUnitUse::add(unsigned int unit, const osg::Object* user)
{
    if (unit >= kMaxTextureUnits) return;
    mask |= 1u << unit;
    users[unit] = user;
}

void TextureUnitUse::add(const osg::StateSet* ss)
{
    if (!ss) return;
    const osg::StateSet::TextureAttributeList& list = ss->getTextureAttributeList();
    for (unsigned int unit = 0; unit < list.size() && unit < kMaxTextureUnits; ++unit)
        if (ss->getTextureAttribute(unit, osg::StateAttribute::TEXTURE)) add(unit, ss);
}

void TextureUnitUse::add(const TextureUnitUse& other)
{
    for (unsigned int unit = 0; unit < kMaxTextureUnits; ++unit)
        if (other.taken(unit)) add(unit, other.users[unit].get());
}

std::string TextureUnitUse::describe(unsigned int first) const
{
    std::ostringstream text;
    const char* separator = "";
    for (unsigned int unit = first; unit < kMaxTextureUnits; ++unit)
        if (taken(unit))
        {
            text << separator << "unit " << unit << " (by "
                 << (users[unit] && !users[unit]->getName().empty()
                         ? "'" + users[unit]->getName() + "'"
                         : "an unnamed " + std::string(users[unit] ? users[unit]->className() : "StateSet"))
                 << ")";
            separator = ", ";
        }
    return text.str();
}

bool allocateTextureUnits(const TextureUnitUse& used, unsigned int first, unsigned int count, std::vector<int>& units)
{
    units.clear();
    for (unsigned int unit = first; unit < kMaxTextureUnits && units.size() < count; ++unit)
        if (!used.taken(unit)) units.push_back(int(unit));
    for (unsigned int unit = 1; unit < first && unit < kMaxTextureUnits && units.size() < count; ++unit)
        if (!used.taken(unit)) units.push_back(int(unit));
    if (units.size() == count) return true;
    units.clear();
    return false;
}

} // namespace detail
} // namespace osgShaderFX
