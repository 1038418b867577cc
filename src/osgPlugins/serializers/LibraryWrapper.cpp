/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgdb_serializers_osgshaderfx: the .osgt/.osgb wrappers of the NodeKit's
 * classes, one file per class (AnisotropicEffect.cpp, MorphGeometry.cpp,
 * GrassField.cpp beside this one; MorphGeometryAnimation.cpp: osgShaderFX::UpdateMorph). OSG loads this module by name
 * the first time it meets a class `osgShaderFX::X` in a file.
 *
 * Each wrapper is registered with
 *
 *     REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_X, new osgShaderFX::X,
 *                                    osgShaderFX::X, "osg::Object osg::Node ... osgShaderFX::X")
 *
 * so its properties are versioned in the `osgShaderFX` custom domain
 * (OSGSHADERFX_SERIALIZER_VERSION in osgShaderFX/Version.h), not by OSG's SO
 * version. Properties of the first release are unscoped; each later addition
 * goes under UPDATE_TO_VERSION_SCOPED(n) (Versions.h has the layouts).
 *
 * The wrappers call the classes' public setters only, which validate each value
 * as it is read. What must wait for the whole object (an AnisotropicEffect's
 * tangents, whose children are read before its TangentSource) runs in a
 * finished-read callback; the rest the classes derive lazily, at the first cull
 * or an explicit build.
 *
 * As in OSG's own wrapper libraries, the list below and the library's symbol let
 * an application that links these sources statically pull every wrapper in with
 * USE_SERIALIZER_WRAPPER_LIBRARY(osgshaderfx); this build makes the module only.
 */
#include <osgShaderFX/Export.h>

#include <osgDB/ObjectWrapper>
#include <osgDB/Registry>

USE_SERIALIZER_WRAPPER(osgShaderFX_AnisotropicEffect)
USE_SERIALIZER_WRAPPER(osgShaderFX_GrassField)
USE_SERIALIZER_WRAPPER(osgShaderFX_MorphGeometry)
USE_SERIALIZER_WRAPPER(osgShaderFX_UpdateMorph)

extern "C" OSGSHADERFX_EXPORT void wrapper_serializer_library_osgshaderfx(void) {}
