# Example scenes (shared with the render tests, which probe and golden-test
# exactly what the examples show) and the example programs.
add_library(osgShaderFXExamples STATIC
    common/AnisotropicScene.cpp
    common/AnisotropicScene.h
    common/DiffuseSphere.cpp
    common/DiffuseSphere.h
    common/ExampleMain.cpp
    common/ExampleMain.h
    common/GrassScene.cpp
    common/GrassScene.h
    common/MorphScene.cpp
    common/MorphScene.h)
osgshaderfx_embed_shaders(osgShaderFXExamples
    FUNCTION osgShaderFX::examples::findExampleShader
    FILES
        "${PROJECT_SOURCE_DIR}/shaders/examples/DiffuseSphere.vert"
        "${PROJECT_SOURCE_DIR}/shaders/examples/DiffuseSphere.frag")
target_include_directories(osgShaderFXExamples PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(osgShaderFXExamples PUBLIC osgShaderFXOffscreen osgShaderFX::osgShaderFX)
target_compile_options(osgShaderFXExamples PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# osgshaderfx_add_example(name [RENDER_ARGS args...]): RENDER_ARGS are passed
# when render-examples renders it offscreen.
function(osgshaderfx_add_example name)
    cmake_parse_arguments(ARG "" "" "RENDER_ARGS" ${ARGN})
    add_executable(${name} ${name}/main.cpp)
    set_property(GLOBAL PROPERTY OSGSHADERFX_RENDER_ARGS_${name} ${ARG_RENDER_ARGS})
    target_link_libraries(${name} PRIVATE osgShaderFXExamples)
    target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
    set_property(GLOBAL APPEND PROPERTY OSGSHADERFX_EXAMPLES ${name})
endfunction()

osgshaderfx_add_example(osgshaderfx_aniso)
osgshaderfx_add_example(osgshaderfx_grass RENDER_ARGS --time 2 --eye 0,-14,5 --center 0,0,0.4 --up 0,0,1)
osgshaderfx_add_example(osgshaderfx_morph RENDER_ARGS --time 1)
osgshaderfx_add_example(osgshaderfx_sphere)

# The main job: every example rendered offscreen to <build>/renders/<name>.png.
set(OSGSHADERFX_RENDER_DIR "${PROJECT_BINARY_DIR}/renders")
get_property(examples GLOBAL PROPERTY OSGSHADERFX_EXAMPLES)
set(renderCommands)
foreach(example IN LISTS examples)
    string(REPLACE "osgshaderfx_" "" short "${example}")
    get_property(extra GLOBAL PROPERTY OSGSHADERFX_RENDER_ARGS_${example})
    list(APPEND renderCommands
        COMMAND $<TARGET_FILE:${example}> --offscreen "${OSGSHADERFX_RENDER_DIR}/${short}.png" ${extra})
endforeach()
add_custom_target(render-examples
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${OSGSHADERFX_RENDER_DIR}"
    ${renderCommands}
    COMMAND "${CMAKE_COMMAND}" -E echo "Renders are in ${OSGSHADERFX_RENDER_DIR}"
    DEPENDS ${examples}
    VERBATIM)
