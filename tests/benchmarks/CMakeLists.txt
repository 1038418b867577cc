# Benchmarks print figures; they are not tests (not registered with CTest).
add_executable(osgshaderfx_benchmark_offscreen OffscreenRendererBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_offscreen PRIVATE osgShaderFXExamples)

# Compared with OSG's own effect, so this one also links osgFX.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgFX)
add_executable(osgshaderfx_benchmark_aniso AnisotropicEffectBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_aniso PRIVATE osgShaderFXRenderSupport "${OSGFX_LIBRARY}")

# Compared with osgAnimation::MorphGeometry.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgAnimation)
add_executable(osgshaderfx_benchmark_morph MorphGeometryBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_morph PRIVATE osgShaderFXExamples osgShaderFXTestSupport
    "${OSGANIMATION_LIBRARY}")

add_executable(osgshaderfx_benchmark_grass GrassFieldBenchmark.cpp)
# The render support's GrassField probe measures each sine method's error on the GPU.
target_link_libraries(osgshaderfx_benchmark_grass PRIVATE osgShaderFXRenderSupport)
