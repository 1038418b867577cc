# Benchmarks print figures; they are not tests (not registered with CTest).
add_library(osgShaderFXBenchmarkSupport STATIC MallocThresholds.cpp MallocThresholds.h FramesInTurn.cpp FramesInTurn.h)
target_include_directories(osgShaderFXBenchmarkSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(osgShaderFXBenchmarkSupport PUBLIC osgShaderFXOffscreen)

add_executable(osgshaderfx_benchmark_offscreen OffscreenRendererBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_offscreen PRIVATE osgShaderFXBenchmarkSupport osgShaderFXOffscreen
    osgShaderFXScenes)

# Compared with OSG's own effect, so this one also links osgFX.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgFX)
add_executable(osgshaderfx_benchmark_aniso AnisotropicEffectBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_aniso PRIVATE osgShaderFXBenchmarkSupport osgShaderFXRenderSupport
    "${OSGFX_LIBRARY}")

# Compared with osgAnimation::MorphGeometry.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgAnimation)
add_executable(osgshaderfx_benchmark_morph MorphGeometryBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_morph PRIVATE osgShaderFXBenchmarkSupport osgShaderFXRenderSupport
    "${OSGANIMATION_LIBRARY}")

add_executable(osgshaderfx_benchmark_grass GrassFieldBenchmark.cpp)
# The render support's GrassField probe measures each sine method's error on the GPU.
target_link_libraries(osgshaderfx_benchmark_grass PRIVATE osgShaderFXBenchmarkSupport osgShaderFXRenderSupport)

# What fog and shadows above each effect cost (links osgShadow, as the library does).
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgShadow)
add_executable(osgshaderfx_benchmark_scenestate SceneStateBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_scenestate PRIVATE osgShaderFXBenchmarkSupport osgShaderFXRenderSupport
    "${OSGSHADOW_LIBRARY}")

# The soak: not a test (CI runs a short version from .ci/run).
add_executable(osgshaderfx_soak SoakProgram.cpp)
target_link_libraries(osgshaderfx_soak PRIVATE osgShaderFXBenchmarkSupport osgShaderFXRenderSupport)

# The report (cmake/osgShaderFXReport.cmake): the benchmarks and the stability tests, their tables as
# Markdown and gnuplot plots in <build>/report/report.md. report-quick runs the benchmarks' --quick.
find_program(OSGSHADERFX_GNUPLOT gnuplot)
if(NOT OSGSHADERFX_GNUPLOT)
    message(STATUS "osgShaderFX: gnuplot not found (Debian gnuplot-nox): the report will have no plots")
    set(OSGSHADERFX_GNUPLOT "")
endif()
foreach(variant report report-quick)
    set(quick OFF)
    if(variant STREQUAL "report-quick")
        set(quick ON)
    endif()
    add_custom_target(${variant}
        COMMAND "${CMAKE_COMMAND}" -DREPORT_DIR=${PROJECT_BINARY_DIR}/report -DQUICK=${quick}
                -DBENCH_ANISO=$<TARGET_FILE:osgshaderfx_benchmark_aniso>
                -DBENCH_MORPH=$<TARGET_FILE:osgshaderfx_benchmark_morph>
                -DBENCH_GRASS=$<TARGET_FILE:osgshaderfx_benchmark_grass>
                -DRENDER_TESTS=$<TARGET_FILE:osgShaderFXRenderTests> -DRENDER_TOOL=$<TARGET_FILE:osgshaderfx_render>
                -DLIBRARY_PATH=${PROJECT_BINARY_DIR}/lib -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                -DGNUPLOT=${OSGSHADERFX_GNUPLOT} -P "${PROJECT_SOURCE_DIR}/cmake/osgShaderFXReport.cmake"
        DEPENDS osgshaderfx_benchmark_aniso osgshaderfx_benchmark_morph osgshaderfx_benchmark_grass
                osgShaderFXRenderTests osgshaderfx_render osgdb_serializers_osgshaderfx
        USES_TERMINAL
        VERBATIM)
endforeach()
