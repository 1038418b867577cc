/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * How a class's property table (AnisotropicEffectProperties.h) declares its properties. A table is one
 * macro, CLASS_PROPERTIES(P), calling P once per property in the order files hold them:
 *
 *   P(name, kind, type, default, min, max, rebuilds, uniform, layout, unit, what it does)
 *
 *   name      setName()/getName(), the property's name in .osgt files and as a pseudo-loader option
 *   kind      ENUM, BOOL, INT, UINT, FLOAT, VEC2, VEC3, VEC4: the accessors are made from the row (below);
 *             BOOL_BY_HAND, INT_BY_HAND, UINT_BY_HAND, FLOAT_BY_HAND, VEC2_BY_HAND, VEC3_BY_HAND: a value stored and
 * serialized from the row, accessors written by the class; IMAGE (min: what the class does without one) and OBJECT
 * (min, max: the type and the default as the README writes them): stored, checked and serialized by the class type the
 * C++ type of the value default   the constructor's value (the one place it is written), in parentheses min, max  the
 * range of a number or an enum's values: a setter clamps to it, with a message rebuilds  what a change makes again, for
 * the class (STATE, TABLE, TANGENTS, TRAVERSAL, BOUND, NONE, or'ed) uniform   the shader uniform holding the value, or
 * "" layout    the file layout that added it (osgShaderFX/Version.h's OSGSHADERFX_SERIALIZER_VERSION) unit, what it
 * does: the README's columns
 *
 * The setters made from a row: a number outside [min, max] is clamped (NaN takes the default), an enum
 * outside it takes the default, a vector that is not finite keeps the previous value; each with one
 * osg::notify warning naming the class and the property. An unchanged value changes nothing.
 */
#ifndef OSGSHADERFX_PROPERTIES_H
#define OSGSHADERFX_PROPERTIES_H 1

// Inside the class: the accessors of one row (nothing for the kinds the class writes by hand).
#define OSGSHADERFX_PROPERTY_ACCESSORS(NAME, KIND, TYPE, ...) OSGSHADERFX_PROPERTY_ACCESSORS_##KIND(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_BY_VALUE(NAME, TYPE)                                                                      \
    void set##NAME(TYPE value);                                                                                        \
    TYPE get##NAME() const                                                                                             \
    {                                                                                                                  \
        return _properties.NAME;                                                                                       \
    }
#define OSGSHADERFX_PROPERTY_BY_REFERENCE(NAME, TYPE)                                                                  \
    void set##NAME(const TYPE& value);                                                                                 \
    const TYPE& get##NAME() const                                                                                      \
    {                                                                                                                  \
        return _properties.NAME;                                                                                       \
    }
#define OSGSHADERFX_PROPERTY_ACCESSORS_ENUM(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_VALUE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_BOOL(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_VALUE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_INT(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_VALUE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_UINT(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_VALUE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_FLOAT(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_VALUE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_VEC2(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_REFERENCE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_VEC3(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_REFERENCE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_VEC4(NAME, TYPE) OSGSHADERFX_PROPERTY_BY_REFERENCE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_BOOL_BY_HAND(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_INT_BY_HAND(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_UINT_BY_HAND(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_FLOAT_BY_HAND(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_VEC2_BY_HAND(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_VEC3_BY_HAND(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_IMAGE(NAME, TYPE)
#define OSGSHADERFX_PROPERTY_ACCESSORS_OBJECT(NAME, TYPE)

// Inside the class's `Properties` struct: the stored value of one row, at its default.
#define OSGSHADERFX_PROPERTY_MEMBER(NAME, KIND, TYPE, DEFAULT, ...)                                                    \
    OSGSHADERFX_PROPERTY_MEMBER_##KIND(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT) TYPE NAME = DEFAULT;
#define OSGSHADERFX_PROPERTY_MEMBER_ENUM(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_BOOL(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_INT(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_UINT(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_VEC2(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_FLOAT(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_VEC3(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_VEC4(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_BOOL_BY_HAND(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_INT_BY_HAND(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_UINT_BY_HAND(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_FLOAT_BY_HAND(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_VEC2_BY_HAND(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_VEC3_BY_HAND(NAME, TYPE, DEFAULT) OSGSHADERFX_PROPERTY_STORED(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_IMAGE(NAME, TYPE, DEFAULT)
#define OSGSHADERFX_PROPERTY_MEMBER_OBJECT(NAME, TYPE, DEFAULT)

#endif
