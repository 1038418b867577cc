# Internal: OSMesa context, render-to-image and the render options, for the tools, the examples'
# --offscreen mode and the render tests. libosgShaderFX never links this (nor OSMesa), and nothing
# here depends on the plugin.
add_library(osgShaderFXOffscreen STATIC
    OffscreenRenderer.cpp
    OffscreenRenderer.h
    RenderOptions.cpp
    RenderOptions.h)
target_include_directories(osgShaderFXOffscreen PUBLIC "${PROJECT_SOURCE_DIR}/src")
# OSMesa first and kept even if it looks unused, so that the gl* symbols OSG
# calls resolve to OSMesa's, not to libGL's (which needs a display).
target_link_libraries(osgShaderFXOffscreen PUBLIC
    "-Wl,--no-as-needed" PkgConfig::OSMesa osgShaderFX::OpenSceneGraphViewer)
target_compile_options(osgShaderFXOffscreen PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
set_target_properties(osgShaderFXOffscreen PROPERTIES POSITION_INDEPENDENT_CODE ON)
