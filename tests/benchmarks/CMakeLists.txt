# Benchmarks print figures; they are not tests (not registered with CTest).
add_executable(osgshaderfx_benchmark_offscreen OffscreenRendererBenchmark.cpp)
target_link_libraries(osgshaderfx_benchmark_offscreen PRIVATE osgShaderFXExamples)
