# libosgShaderFX: the NodeKit itself. Depends on OpenSceneGraph only.
set(OSGSHADERFX_PUBLIC_HEADERS
    "${PROJECT_SOURCE_DIR}/include/osgShaderFX/AnisotropicEffect.h"
    "${PROJECT_SOURCE_DIR}/include/osgShaderFX/EffectLights.h"
    "${PROJECT_SOURCE_DIR}/include/osgShaderFX/Export.h"
    "${PROJECT_SOURCE_DIR}/include/osgShaderFX/GrassField.h"
    "${PROJECT_SOURCE_DIR}/include/osgShaderFX/MorphGeometry.h"
    "${PROJECT_SOURCE_DIR}/include/osgShaderFX/ShaderLoader.h"
    "${PROJECT_BINARY_DIR}/include/osgShaderFX/Version.h")

set(OSGSHADERFX_SHADERS
    "${PROJECT_SOURCE_DIR}/shaders/AnisotropicEffect.glsl"
    "${PROJECT_SOURCE_DIR}/shaders/AnisotropicEffect.vert"
    "${PROJECT_SOURCE_DIR}/shaders/AnisotropicEffect.frag"
    "${PROJECT_SOURCE_DIR}/shaders/AnisotropicEffectModels.glsl"
    "${PROJECT_SOURCE_DIR}/shaders/Fog.glsl"
    "${PROJECT_SOURCE_DIR}/shaders/GrassField.vert"
    "${PROJECT_SOURCE_DIR}/shaders/GrassField.frag"
    "${PROJECT_SOURCE_DIR}/shaders/GrassFieldGround.vert"
    "${PROJECT_SOURCE_DIR}/shaders/GrassFieldGround.frag"
    "${PROJECT_SOURCE_DIR}/shaders/MorphGeometry.glsl"
    "${PROJECT_SOURCE_DIR}/shaders/MorphGeometry.vert"
    "${PROJECT_SOURCE_DIR}/shaders/MorphGeometry.frag"
    "${PROJECT_SOURCE_DIR}/shaders/Shadow.glsl"
    "${PROJECT_SOURCE_DIR}/shaders/ShaderLoader.glsl"
    "${PROJECT_SOURCE_DIR}/shaders/ShaderLoader.vert")

configure_file("${PROJECT_SOURCE_DIR}/include/osgShaderFX/Version.h.in"
               "${PROJECT_BINARY_DIR}/include/osgShaderFX/Version.h" @ONLY)

# By area: kit/ holds what every effect shares, each effect's folder its own maths and data (the
# folder, like its files, named by the effect's base name).
add_library(osgShaderFX SHARED
    kit/Cycles.h
    kit/DrawState.cpp
    kit/DrawState.h
    kit/EffectLights.cpp
    kit/FileVersion.cpp
    kit/FileVersion.h
    kit/FlattenGuard.cpp
    kit/Fog.cpp
    kit/Fog.h
    kit/Shadow.cpp
    kit/Shadow.h
    kit/GLObjects.h
    kit/LightList.cpp
    kit/LightList.h
    kit/PopulatedArray.h
    kit/ShaderLoader.cpp
    kit/StatePush.h
    kit/TextureSetup.h
    kit/TextureUnits.cpp
    kit/TextureUnits.h
    kit/Validation.h
    kit/Version.cpp
    AnisotropicEffect/AnisotropicEffect.cpp
    AnisotropicEffect/AnisotropicEffectTable.cpp
    AnisotropicEffect/AnisotropicEffectTangents.cpp
    GrassField/GrassField.cpp
    GrassField/GrassFieldGround.cpp
    GrassField/GrassFieldGround.h
    GrassField/GrassFieldPages.cpp
    GrassField/GrassFieldPages.h
    GrassField/GrassFieldPick.cpp
    GrassField/GrassFieldPick.h
    GrassField/GrassFieldPlacement.cpp
    GrassField/GrassFieldRandom.h
    GrassField/GrassFieldRecord.h
    GrassField/GrassFieldTextures.cpp
    GrassField/GrassFieldTextures.h
    GrassField/GrassFieldTiles.cpp
    GrassField/GrassFieldTiles.h
    GrassField/GrassFieldWind.cpp
    GrassField/GrassFieldYield.cpp
    MorphGeometry/MorphGeometry.cpp
    MorphGeometry/MorphGeometryBuffers.cpp
    MorphGeometry/MorphGeometryBuffers.h
    MorphGeometry/MorphGeometryBuilder.cpp
    MorphGeometry/MorphGeometryLook.cpp
    MorphGeometry/MorphGeometryShape.cpp
    MorphGeometry/MorphGeometryUnits.h
    ${OSGSHADERFX_PUBLIC_HEADERS})
add_library(osgShaderFX::osgShaderFX ALIAS osgShaderFX)
osgshaderfx_embed_shaders(osgShaderFX
    FUNCTION osgShaderFX::detail::findLibraryShader
    FILES ${OSGSHADERFX_SHADERS})

# The internal headers by area: "kit/Validation.h", "GrassField/GrassFieldTiles.h".
target_include_directories(osgShaderFX PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(osgShaderFX PUBLIC
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
    "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(osgShaderFX PUBLIC osgShaderFX::OpenSceneGraph)
target_compile_definitions(osgShaderFX PRIVATE OSGSHADERFX_LIBRARY)
target_compile_features(osgShaderFX PUBLIC cxx_std_17)
target_compile_options(osgShaderFX PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
set_target_properties(osgShaderFX PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    EXPORT_NAME osgShaderFX
    PUBLIC_HEADER "${OSGSHADERFX_PUBLIC_HEADERS}")
# The library must never pull in OSMesa (or libGL beyond what OSG links):
# --as-needed keeps unused libraries out of its DT_NEEDED list.
target_link_options(osgShaderFX PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wl,--as-needed>)

install(TARGETS osgShaderFX
    EXPORT osgShaderFXTargets
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
    PUBLIC_HEADER DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/osgShaderFX")
