/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: the setters a property table's rows make (osgShaderFX/Properties.h says what each checks). The
 * including file defines SFX_PROPERTY_CLASS (the class) and `kOwner` (its name for messages), and the class
 * has `_properties` and `void propertyChanged(unsigned int rebuilds)`. Not installed.
 */
#ifndef OSGSHADERFX_PROPERTYSETTERS_H
#define OSGSHADERFX_PROPERTYSETTERS_H 1

#include "Validation.h"

namespace osgShaderFX {
namespace detail {
namespace rebuilds {

/// What a property's change makes again (a row's `rebuilds`, or'ed).
enum Rebuild : unsigned int
{
    NONE = 0,
    STATE = 1,     ///< the StateSet (uniforms, defines, textures)
    TABLE = 2,     ///< a table the state is made from
    TANGENTS = 4,  ///< what the children are prepared with
    TRAVERSAL = 8, ///< whether the update traversal is needed
    BOUND = 16     ///< the bound
};

} // namespace rebuilds
} // namespace detail
} // namespace osgShaderFX

#define SFX_DEFINE_PROPERTY_SETTER(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, ...)                                 \
    SFX_DEFINE_PROPERTY_SETTER_##KIND(NAME, TYPE, DEFAULT, MIN, MAX, REBUILDS)

#define SFX_PROPERTY_STORE(NAME, REBUILDS)                                                                             \
    if (value == _properties.NAME) return;                                                                             \
    _properties.NAME = value;                                                                                          \
    {                                                                                                                  \
        using namespace osgShaderFX::detail::rebuilds;                                                                 \
        propertyChanged(REBUILDS);                                                                                     \
    }

#define SFX_DEFINE_PROPERTY_SETTER_ENUM(NAME, TYPE, DEFAULT, MIN, MAX, REBUILDS)                                       \
    void SFX_PROPERTY_CLASS::set##NAME(TYPE value)                                                                     \
    {                                                                                                                  \
        if (int(value) < (MIN) || int(value) > (MAX))                                                                  \
        {                                                                                                              \
            osgShaderFX::detail::refuse(kOwner, #NAME)                                                                 \
                << int(value) << " is not one of its values " << (MIN) << ".." << (MAX) << "; using the default "      \
                << int(DEFAULT) << std::endl;                                                                          \
            value = DEFAULT;                                                                                           \
        }                                                                                                              \
        SFX_PROPERTY_STORE(NAME, REBUILDS)                                                                             \
    }

#define SFX_DEFINE_PROPERTY_SETTER_NUMBER(NAME, TYPE, DEFAULT, MIN, MAX, REBUILDS)                                     \
    void SFX_PROPERTY_CLASS::set##NAME(TYPE value)                                                                     \
    {                                                                                                                  \
        value = osgShaderFX::detail::inRange<TYPE>(kOwner, #NAME, value, (MIN), (MAX), DEFAULT);                       \
        SFX_PROPERTY_STORE(NAME, REBUILDS)                                                                             \
    }
#define SFX_DEFINE_PROPERTY_SETTER_INT(...) SFX_DEFINE_PROPERTY_SETTER_NUMBER(__VA_ARGS__)
#define SFX_DEFINE_PROPERTY_SETTER_UINT(...) SFX_DEFINE_PROPERTY_SETTER_NUMBER(__VA_ARGS__)
#define SFX_DEFINE_PROPERTY_SETTER_FLOAT(...) SFX_DEFINE_PROPERTY_SETTER_NUMBER(__VA_ARGS__)

#define SFX_DEFINE_PROPERTY_SETTER_BOOL(NAME, TYPE, DEFAULT, MIN, MAX, REBUILDS)                                       \
    void SFX_PROPERTY_CLASS::set##NAME(TYPE value)                                                                     \
    {                                                                                                                  \
        SFX_PROPERTY_STORE(NAME, REBUILDS)                                                                             \
    }

#define SFX_DEFINE_PROPERTY_SETTER_VECTOR(NAME, TYPE, DEFAULT, MIN, MAX, REBUILDS)                                     \
    void SFX_PROPERTY_CLASS::set##NAME(const TYPE& value)                                                              \
    {                                                                                                                  \
        if (!osgShaderFX::detail::finite(value))                                                                       \
        {                                                                                                              \
            osgShaderFX::detail::refuse(kOwner, #NAME) << "must be finite; keeping the previous value" << std::endl;   \
            return;                                                                                                    \
        }                                                                                                              \
        SFX_PROPERTY_STORE(NAME, REBUILDS)                                                                             \
    }
#define SFX_DEFINE_PROPERTY_SETTER_VEC2(...) SFX_DEFINE_PROPERTY_SETTER_VECTOR(__VA_ARGS__)
#define SFX_DEFINE_PROPERTY_SETTER_VEC3(...) SFX_DEFINE_PROPERTY_SETTER_VECTOR(__VA_ARGS__)
#define SFX_DEFINE_PROPERTY_SETTER_VEC4(...) SFX_DEFINE_PROPERTY_SETTER_VECTOR(__VA_ARGS__)

// Written by the class.
#define SFX_DEFINE_PROPERTY_SETTER_BOOL_BY_HAND(...)
#define SFX_DEFINE_PROPERTY_SETTER_INT_BY_HAND(...)
#define SFX_DEFINE_PROPERTY_SETTER_UINT_BY_HAND(...)
#define SFX_DEFINE_PROPERTY_SETTER_FLOAT_BY_HAND(...)
#define SFX_DEFINE_PROPERTY_SETTER_VEC2_BY_HAND(...)
#define SFX_DEFINE_PROPERTY_SETTER_VEC3_BY_HAND(...)
#define SFX_DEFINE_PROPERTY_SETTER_IMAGE(...)
#define SFX_DEFINE_PROPERTY_SETTER_OBJECT(...)

// The row's uniform, where it has one, into `ss` (the class's StateSet being made).
#define SFX_ADD_PROPERTY_UNIFORM(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, UNIFORM, ...)                          \
    SFX_ADD_PROPERTY_UNIFORM_##KIND(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)                                                                  \
    if (sizeof(UNIFORM) > 1) ss->addUniform(new osg::Uniform(UNIFORM, _properties.NAME));
#define SFX_ADD_PROPERTY_UNIFORM_ENUM(NAME, UNIFORM)                                                                   \
    if (sizeof(UNIFORM) > 1) ss->addUniform(new osg::Uniform(UNIFORM, int(_properties.NAME)));
#define SFX_ADD_PROPERTY_UNIFORM_BOOL(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_INT(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_UINT(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_VEC2(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_UINT_BY_HAND(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_FLOAT_BY_HAND(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_VEC2_BY_HAND(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_FLOAT(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_VEC3(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_VEC4(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_INT_BY_HAND(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_BOOL_BY_HAND(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_VEC3_BY_HAND(NAME, UNIFORM) SFX_ADD_PROPERTY_UNIFORM_VALUE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_IMAGE(NAME, UNIFORM)
#define SFX_ADD_PROPERTY_UNIFORM_OBJECT(NAME, UNIFORM)

#endif
