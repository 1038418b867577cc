# Internal: OSMesa context + render-to-image, for tools, examples and tests.
# libosgShaderFX never links this (nor OSMesa).
add_library(osgShaderFXOffscreen STATIC
    OffscreenRenderer.cpp
    OffscreenRenderer.h)
target_include_directories(osgShaderFXOffscreen PUBLIC "${PROJECT_SOURCE_DIR}/src")
# OSMesa first and kept even if it looks unused, so that the gl* symbols OSG
# calls resolve to OSMesa's, not to libGL's (which needs a display).
target_link_libraries(osgShaderFXOffscreen PUBLIC
    "-Wl,--no-as-needed" OSMesa::OSMesa osgShaderFX::OpenSceneGraphViewer)
target_compile_options(osgShaderFXOffscreen PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
set_target_properties(osgShaderFXOffscreen PROPERTIES POSITION_INDEPENDENT_CODE ON)
