# Internal: the geometry and scenes the examples and the tests share (the sphere, the box, the
# thesis's three scenes). Links the library alone: no OSMesa, no viewer.
add_library(osgShaderFXScenes STATIC
    AllEffectsScene.cpp
    AllEffectsScene.h
    AnisotropicScene.cpp
    AnisotropicScene.h
    DiffuseSphere.cpp
    DiffuseSphere.h
    GrassScene.cpp
    GrassScene.h
    MorphScene.cpp
    MorphScene.h
    ShowcaseScene.cpp
    ShowcaseScene.h)
osgshaderfx_embed_shaders(osgShaderFXScenes
    FUNCTION osgShaderFX::scenes::findSceneShader
    FILES
        "${PROJECT_SOURCE_DIR}/shaders/scenes/DiffuseSphere.vert"
        "${PROJECT_SOURCE_DIR}/shaders/scenes/DiffuseSphere.frag")
target_include_directories(osgShaderFXScenes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(osgShaderFXScenes PUBLIC osgShaderFX::osgShaderFX)
target_compile_options(osgShaderFXScenes PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
set_target_properties(osgShaderFXScenes PROPERTIES POSITION_INDEPENDENT_CODE ON)
