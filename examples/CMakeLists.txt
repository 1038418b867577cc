# The example programs: each builds its scene from src/scenes (shared with the tests, which probe and
# golden-test exactly what the examples show) and runs it through ExampleMain: a viewer window, or with
# the offscreen part built, --offscreen OUT.png.
# The windows' keys and overlay: no OSMesa, so the unit tests can press the keys.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgText)
add_library(osgShaderFXExampleControls STATIC
    common/ExampleControls.cpp
    common/ExampleControls.h)
target_include_directories(osgShaderFXExampleControls PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(osgShaderFXExampleControls PUBLIC osgShaderFX::osgShaderFX osgShaderFX::OpenSceneGraphViewer
    ${OSGTEXT_LIBRARY})
target_compile_options(osgShaderFXExampleControls PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

add_library(osgShaderFXExampleMain STATIC
    common/ExampleMain.cpp
    common/ExampleMain.h)
target_include_directories(osgShaderFXExampleMain PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(osgShaderFXExampleMain PUBLIC osgShaderFXScenes osgShaderFXExampleControls)
if(OSGSHADERFX_BUILD_OFFSCREEN)
    target_link_libraries(osgShaderFXExampleMain PUBLIC osgShaderFXOffscreen)
    target_compile_definitions(osgShaderFXExampleMain PRIVATE OSGSHADERFX_HAVE_OFFSCREEN)
endif()
target_compile_options(osgShaderFXExampleMain PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# osgshaderfx_add_example(name [RENDER_FILE file] [RENDER_ARGS args...]): RENDER_ARGS are passed
# when render-examples renders it offscreen; with RENDER_FILE, the artist's file is what is rendered
# (by osgshaderfx_render, as a user would), not the program's scene.
function(osgshaderfx_add_example name)
    cmake_parse_arguments(ARG "" "RENDER_FILE" "RENDER_ARGS" ${ARGN})
    add_executable(${name} ${name}/main.cpp)
    set_property(GLOBAL PROPERTY OSGSHADERFX_RENDER_ARGS_${name} ${ARG_RENDER_ARGS})
    set_property(GLOBAL PROPERTY OSGSHADERFX_RENDER_FILE_${name} ${ARG_RENDER_FILE})
    target_link_libraries(${name} PRIVATE osgShaderFXExampleMain)
    target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
    set_property(GLOBAL APPEND PROPERTY OSGSHADERFX_EXAMPLES ${name})
endfunction()

osgshaderfx_add_example(osgshaderfx_aniso)
osgshaderfx_add_example(osgshaderfx_grass RENDER_ARGS --time 2 --eye 0,-14,5 --center 0,0,0.4 --up 0,0,1)
osgshaderfx_add_example(osgshaderfx_morph RENDER_ARGS --time 1)
osgshaderfx_add_example(osgshaderfx_showcase RENDER_FILE "${CMAKE_CURRENT_SOURCE_DIR}/data/showcase.osgt"
    RENDER_ARGS --time 2 --size 800x600)
osgshaderfx_add_example(osgshaderfx_sphere)

# The main job: every example rendered offscreen to <build>/renders/<name>.png.
if(NOT OSGSHADERFX_BUILD_OFFSCREEN)
    message(STATUS "osgShaderFX: OSGSHADERFX_BUILD_OFFSCREEN is OFF: no render-examples target")
    return()
endif()
set(OSGSHADERFX_RENDER_DIR "${PROJECT_BINARY_DIR}/renders")
get_property(examples GLOBAL PROPERTY OSGSHADERFX_EXAMPLES)
set(renderCommands)
foreach(example IN LISTS examples)
    string(REPLACE "osgshaderfx_" "" short "${example}")
    get_property(extra GLOBAL PROPERTY OSGSHADERFX_RENDER_ARGS_${example})
    get_property(file GLOBAL PROPERTY OSGSHADERFX_RENDER_FILE_${example})
    if(file)
        list(APPEND renderCommands
            COMMAND "${CMAKE_COMMAND}" -E env "OSG_LIBRARY_PATH=${PROJECT_BINARY_DIR}/lib"
                    $<TARGET_FILE:osgshaderfx_render> "${file}" -o "${OSGSHADERFX_RENDER_DIR}/${short}.png" ${extra})
    else()
        list(APPEND renderCommands
            COMMAND $<TARGET_FILE:${example}> --offscreen "${OSGSHADERFX_RENDER_DIR}/${short}.png" ${extra})
    endif()
endforeach()
add_custom_target(render-examples
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${OSGSHADERFX_RENDER_DIR}"
    ${renderCommands}
    COMMAND "${CMAKE_COMMAND}" -E echo "Renders are in ${OSGSHADERFX_RENDER_DIR}"
    DEPENDS ${examples} osgshaderfx_render osgdb_serializers_osgshaderfx
    VERBATIM)

# The README's pictures (pictures/pictures.txt): rendered from the artist's files by osgshaderfx_render
# into the source tree, to be committed.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/pictures/pictures.txt")
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pictures/pictures.txt" pictureLines REGEX "^[a-z]")
set(pictureCommands)
foreach(line IN LISTS pictureLines)
    separate_arguments(words UNIX_COMMAND "${line}")
    list(POP_FRONT words pictureName pictureFile)
    list(APPEND pictureCommands
        COMMAND "${CMAKE_COMMAND}" -E env "OSG_LIBRARY_PATH=${PROJECT_BINARY_DIR}/lib"
                $<TARGET_FILE:osgshaderfx_render> "${CMAKE_CURRENT_SOURCE_DIR}/data/${pictureFile}"
                -o "${CMAKE_CURRENT_SOURCE_DIR}/pictures/${pictureName}.png" ${words})
endforeach()
add_custom_target(readme-pictures
    ${pictureCommands}
    DEPENDS osgshaderfx_render osgdb_serializers_osgshaderfx
    VERBATIM)
