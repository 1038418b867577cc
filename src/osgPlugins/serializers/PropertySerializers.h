/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * A wrapper made from a class's property table (osgShaderFX/Properties.h): one strict serializer per row
 * (StrictValues.h), registered in the table's order, each under the layout that added it (Versions.h). The
 * including file defines SFX_SERIALIZED_CLASS, `kOwner` and `defaults()`, names the enums' values with
 * SFX_NAME_ENUMS and writes the functions of the OBJECT rows itself.
 */
#ifndef OSGSHADERFX_SERIALIZERS_PROPERTYSERIALIZERS_H
#define OSGSHADERFX_SERIALIZERS_PROPERTYSERIALIZERS_H 1

#include "StrictValues.h"
#include "Versions.h"

#include <osgShaderFX/Version.h>

#include <osgDB/ObjectWrapper>

#include <utility>
#include <vector>

namespace osgShaderFX {
namespace serializers {

/// The names of enum E's values, as files write them; filled by SFX_NAME_ENUMS.
template <class E> std::vector<std::pair<const char*, E>>& enumNames()
{
    static std::vector<std::pair<const char*, E>> names;
    return names;
}

} // namespace serializers
} // namespace osgShaderFX

/// In the including file, at namespace scope: fills enumNames() from a table's ENUMS(E) macro.
#define SFX_NAME_ENUMS(ENUMS)                                                                                          \
    const bool kEnumsNamed = [] {                                                                                      \
        ENUMS(SFX_NAME_ENUM_VALUE)                                                                                     \
        return true;                                                                                                   \
    }();
#define SFX_NAME_ENUM_VALUE(TYPE, VALUE)                                                                               \
    osgShaderFX::serializers::enumNames<SFX_SERIALIZED_CLASS::TYPE>().push_back({#VALUE, SFX_SERIALIZED_CLASS::VALUE});

// At namespace scope: the read, write and check functions of each row.
#define SFX_PROPERTY_FUNCTIONS(NAME, KIND, TYPE, DEFAULT, MIN, ...) SFX_PROPERTY_FUNCTIONS_##KIND(NAME, TYPE, MIN)
#define SFX_PROPERTY_FUNCTIONS_ENUM(NAME, TYPE, MIN)                                                                   \
    SFX_STRICT_ENUM(SFX_SERIALIZED_CLASS, NAME, osgShaderFX::serializers::enumNames<TYPE>())
#define SFX_PROPERTY_FUNCTIONS_BOOL(NAME, TYPE, MIN)                                                                   \
    SFX_STRICT_ENUM(SFX_SERIALIZED_CLASS, NAME, osgShaderFX::serializers::kBools)
#define SFX_PROPERTY_FUNCTIONS_BOOL_BY_HAND(NAME, TYPE, MIN)                                                           \
    SFX_STRICT_ENUM(SFX_SERIALIZED_CLASS, NAME, osgShaderFX::serializers::kBools)
#define SFX_PROPERTY_FUNCTIONS_INT(NAME, TYPE, MIN) SFX_STRICT_NUMBER(SFX_SERIALIZED_CLASS, NAME, TYPE)
#define SFX_PROPERTY_FUNCTIONS_INT_BY_HAND(NAME, TYPE, MIN) SFX_STRICT_NUMBER(SFX_SERIALIZED_CLASS, NAME, TYPE)
#define SFX_PROPERTY_FUNCTIONS_FLOAT(NAME, TYPE, MIN) SFX_STRICT_NUMBER(SFX_SERIALIZED_CLASS, NAME, TYPE)
#define SFX_PROPERTY_FUNCTIONS_UINT(NAME, TYPE, MIN) SFX_STRICT_NUMBER(SFX_SERIALIZED_CLASS, NAME, TYPE)
#define SFX_PROPERTY_FUNCTIONS_UINT_BY_HAND(NAME, TYPE, MIN) SFX_STRICT_NUMBER(SFX_SERIALIZED_CLASS, NAME, TYPE)
#define SFX_PROPERTY_FUNCTIONS_FLOAT_BY_HAND(NAME, TYPE, MIN) SFX_STRICT_NUMBER(SFX_SERIALIZED_CLASS, NAME, TYPE)
#define SFX_PROPERTY_FUNCTIONS_VEC2(NAME, TYPE, MIN) SFX_STRICT_VEC(SFX_SERIALIZED_CLASS, NAME, osg::Vec2f, 2)
#define SFX_PROPERTY_FUNCTIONS_VEC2_BY_HAND(NAME, TYPE, MIN) SFX_STRICT_VEC(SFX_SERIALIZED_CLASS, NAME, osg::Vec2f, 2)
#define SFX_PROPERTY_FUNCTIONS_VEC3(NAME, TYPE, MIN) SFX_STRICT_VEC(SFX_SERIALIZED_CLASS, NAME, osg::Vec3f, 3)
#define SFX_PROPERTY_FUNCTIONS_VEC3_BY_HAND(NAME, TYPE, MIN) SFX_STRICT_VEC(SFX_SERIALIZED_CLASS, NAME, osg::Vec3f, 3)
#define SFX_PROPERTY_FUNCTIONS_VEC4(NAME, TYPE, MIN) SFX_STRICT_VEC(SFX_SERIALIZED_CLASS, NAME, osg::Vec4f, 4)
#define SFX_PROPERTY_FUNCTIONS_IMAGE(NAME, TYPE, MIN) SFX_STRICT_IMAGE(SFX_SERIALIZED_CLASS, NAME, MIN)
#define SFX_PROPERTY_FUNCTIONS_OBJECT(NAME, TYPE, MIN)

// In the wrapper's body: every row of layout 0 in order, then the version-0 ASCII copies of the later rows,
// then each later layout's rows under UPDATE_TO_VERSION_SCOPED (Versions.h says why).
#define SFX_ADD_PROPERTY_SERIALIZERS(TABLE)                                                                            \
    {                                                                                                                  \
        int layout = 0;                                                                                                \
        TABLE(SFX_ADD_PROPERTY_OF_LAYOUT)                                                                              \
        TABLE(SFX_ADD_PROPERTY_VERSION_0_ASCII)                                                                        \
        for (layout = 1; layout <= OSGSHADERFX_SERIALIZER_VERSION; ++layout)                                           \
        {                                                                                                              \
            UPDATE_TO_VERSION_SCOPED(layout)                                                                           \
            TABLE(SFX_ADD_PROPERTY_OF_LAYOUT)                                                                          \
        }                                                                                                              \
    }
#define SFX_ADD_PROPERTY_OF_LAYOUT(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, UNIFORM, LAYOUT, ...)                \
    if ((LAYOUT) == layout) ADD_USER_SERIALIZER(NAME);
#define SFX_ADD_PROPERTY_VERSION_0_ASCII(NAME, KIND, TYPE, DEFAULT, MIN, MAX, REBUILDS, UNIFORM, LAYOUT, ...)          \
    if ((LAYOUT) > 0) SFX_ADD_VERSION_0_ASCII_SERIALIZER(NAME);

#endif
