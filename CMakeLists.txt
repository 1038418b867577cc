cmake_minimum_required(VERSION 3.16...3.25)

project(osgShaderFX
    VERSION 0.1.0
    DESCRIPTION "OpenSceneGraph NodeKit: anisotropic lighting, GPU morphing and wind-swept grass"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(osgShaderFXOpenSceneGraph)
include(osgShaderFXEmbedShaders)

option(OSGSHADERFX_BUILD_OFFSCREEN "Build the OSMesa offscreen renderer and the render tool" ON)
option(OSGSHADERFX_BUILD_EXAMPLES "Build the examples" ON)
option(OSGSHADERFX_BUILD_TESTS "Build the tests" ON)
option(OSGSHADERFX_BUILD_BENCHMARKS "Build the benchmarks and the soak (with the tests)" ON)
option(OSGSHADERFX_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; see the fuzz preset)" OFF)

# Everything lands in a few folders of the build tree, so osgviewer finds the
# plugin with OSG_LIBRARY_PATH=<build>/lib and tools run without installing.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(OSGSHADERFX_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/${OSGSHADERFX_OSG_PLUGIN_DIR_NAME}")

# The build graph points one way: library -> plugin -> (offscreen, tools) -> examples -> tests, with
# the scenes examples and tests share beside them. Nothing depends on the examples or the tests.
add_subdirectory(src/osgShaderFX)
add_subdirectory(src/osgShaderFXAnimation)
add_subdirectory(src/osgPlugins/serializers)
add_subdirectory(src/osgPlugins/pseudoloader)
if(OSGSHADERFX_BUILD_OFFSCREEN OR OSGSHADERFX_BUILD_EXAMPLES)
    include(osgShaderFXOpenSceneGraphViewer)
endif()
if(OSGSHADERFX_BUILD_OFFSCREEN)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
    add_subdirectory(src/offscreen)
    add_subdirectory(src/tools/osgshaderfx_render)
endif()
if(OSGSHADERFX_BUILD_EXAMPLES OR OSGSHADERFX_BUILD_TESTS)
    add_subdirectory(src/scenes)
endif()
if(OSGSHADERFX_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(OSGSHADERFX_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

# The API reference (Doxygen, warnings as errors for undocumented public members).
find_package(Doxygen)
if(DOXYGEN_FOUND)
    configure_file("${PROJECT_SOURCE_DIR}/cmake/Doxyfile.in" "${PROJECT_BINARY_DIR}/Doxyfile" @ONLY)
    add_custom_target(docs
        COMMAND Doxygen::doxygen "${PROJECT_BINARY_DIR}/Doxyfile"
        WORKING_DIRECTORY "${PROJECT_BINARY_DIR}"
        COMMENT "API reference in ${PROJECT_BINARY_DIR}/docs/html"
        VERBATIM)
endif()

include(cmake/osgShaderFXPackage.cmake)
