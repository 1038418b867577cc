/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_EXPORT_H
#define OSGSHADERFX_EXPORT_H 1

// OSGSHADERFX_EXPORT marks the public API of libosgShaderFX. The library is
// built with hidden visibility, so only what carries this macro is exported.
#if defined(_WIN32) && !defined(OSGSHADERFX_STATIC)
#    if defined(OSGSHADERFX_LIBRARY)
#        define OSGSHADERFX_EXPORT __declspec(dllexport)
#    else
#        define OSGSHADERFX_EXPORT __declspec(dllimport)
#    endif
#elif defined(__GNUC__)
#    define OSGSHADERFX_EXPORT __attribute__((visibility("default")))
#else
#    define OSGSHADERFX_EXPORT
#endif

// OSGSHADERFXANIMATION_EXPORT: the same for libosgShaderFXAnimation (osgAnimation's morphs and channels),
// a library of its own because osgAnimation links osgViewer, osgGA and osgText, which libosgShaderFX does not.
#if defined(_WIN32) && !defined(OSGSHADERFX_STATIC)
#    if defined(OSGSHADERFXANIMATION_LIBRARY)
#        define OSGSHADERFXANIMATION_EXPORT __declspec(dllexport)
#    else
#        define OSGSHADERFXANIMATION_EXPORT __declspec(dllimport)
#    endif
#elif defined(__GNUC__)
#    define OSGSHADERFXANIMATION_EXPORT __attribute__((visibility("default")))
#else
#    define OSGSHADERFXANIMATION_EXPORT
#endif

#endif
