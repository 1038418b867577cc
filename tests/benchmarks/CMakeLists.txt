# Benchmarks print figures; they are not tests (not registered with CTest).
add_library(osgShaderFXBenchmarkSupport STATIC MallocThresholds.cpp MallocThresholds.h)
target_include_directories(osgShaderFXBenchmarkSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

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

# The soak: not a test (CI runs a short version from .ci/run).
add_executable(osgshaderfx_soak SoakProgram.cpp)
target_link_libraries(osgshaderfx_soak PRIVATE osgShaderFXBenchmarkSupport osgShaderFXRenderSupport)
