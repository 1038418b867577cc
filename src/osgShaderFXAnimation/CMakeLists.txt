# libosgShaderFXAnimation: osgAnimation's morphs and channels on osgShaderFX's MorphGeometry. A library of its
# own: osgAnimation links osgViewer, osgGA and osgText, which libosgShaderFX keeps out.
include(osgShaderFXOpenSceneGraphAnimation)

add_library(osgShaderFXAnimation SHARED
    MorphGeometryAnimation.cpp
    "${PROJECT_SOURCE_DIR}/include/osgShaderFX/MorphGeometryAnimation.h")
add_library(osgShaderFX::osgShaderFXAnimation ALIAS osgShaderFXAnimation)
target_link_libraries(osgShaderFXAnimation PUBLIC osgShaderFX::osgShaderFX osgShaderFX::OpenSceneGraphAnimation)
target_compile_definitions(osgShaderFXAnimation PRIVATE OSGSHADERFXANIMATION_LIBRARY)
target_compile_options(osgShaderFXAnimation PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
set_target_properties(osgShaderFXAnimation PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    EXPORT_NAME osgShaderFXAnimation
    PUBLIC_HEADER "${PROJECT_SOURCE_DIR}/include/osgShaderFX/MorphGeometryAnimation.h")
target_link_options(osgShaderFXAnimation PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wl,--as-needed>)

install(TARGETS osgShaderFXAnimation
    EXPORT osgShaderFXTargets
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
    PUBLIC_HEADER DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/osgShaderFX")
