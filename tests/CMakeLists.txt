# Unit tests (label `unit`, no GL context, no OSMesa) and render tests (label `render`, OSMesa), both
# Catch2 v2, plus the install-and-consume package test. The tests depend on the library, the plugin,
# the scenes and (render tests) the offscreen part; nothing depends on them.
find_package(Catch2 2 REQUIRED)
find_package(glm CONFIG REQUIRED)
include(Catch)

set(OSGSHADERFX_TEST_OUTPUT_DIR "${PROJECT_BINARY_DIR}/tests/output")

# Test support without a GL context: references, the image comparator, round trips, the Catch main.
add_library(osgShaderFXTestSupport STATIC
    support/AnisotropicModelsReference.cpp
    support/AnisotropicModelsReference.h
    support/AnisotropicReference.cpp
    support/AnisotropicReference.h
    support/EveryProperty.cpp
    support/EveryProperty.h
    support/GrassWindReference.cpp
    support/GrassWindReference.h
    support/GrassYieldReference.cpp
    support/GrassYieldReference.h
    support/ImageCompare.cpp
    support/MorphGeometryAnimationScene.cpp
    support/MorphGeometryAnimationScene.h
    support/ImageCompare.h
    support/NotifyCapture.cpp
    support/PropertyTable.cpp
    support/PropertyTable.h
    support/NotifyCapture.h
    support/ReportTable.h
    support/SerializerRoundTrip.cpp
    support/SerializerRoundTrip.h
    support/Sha256.cpp
    support/Sha256.h
    support/TestFiles.cpp
    support/TestFiles.h
    support/TestGeometry.cpp
    support/TestGeometry.h
    support/TestMain.cpp
    support/TestShaders.cpp
    support/TestShaders.h
    support/UniformSnapshot.h)
osgshaderfx_embed_shaders(osgShaderFXTestSupport
    FUNCTION osgShaderFX::test::findTestShader
    FILES
        "${PROJECT_SOURCE_DIR}/shaders/tests/Passthrough.vert"
        "${PROJECT_SOURCE_DIR}/shaders/tests/PassthroughNormal.vert"
        "${PROJECT_SOURCE_DIR}/shaders/tests/Interpolated.frag"
        "${PROJECT_SOURCE_DIR}/shaders/tests/PassthroughTwo.vert"
        "${PROJECT_SOURCE_DIR}/shaders/tests/InterpolatedTwo.frag"
        "${PROJECT_SOURCE_DIR}/shaders/tests/PassthroughLookup.vert"
        "${PROJECT_SOURCE_DIR}/shaders/tests/Lookup.frag"
        "${PROJECT_SOURCE_DIR}/shaders/tests/Constant.frag"
        "${PROJECT_SOURCE_DIR}/shaders/tests/MorphAttribute.vert"
        "${PROJECT_SOURCE_DIR}/shaders/tests/NonFinite.frag"
        "${PROJECT_SOURCE_DIR}/shaders/tests/SimulationTime.frag")
target_include_directories(osgShaderFXTestSupport PUBLIC support)
target_link_libraries(osgShaderFXTestSupport PUBLIC Catch2::Catch2 glm::glm osgShaderFXScenes osgShaderFX::osgShaderFX
    osgShaderFX::osgShaderFXAnimation osgShaderFX::OpenSceneGraph)
target_compile_definitions(osgShaderFXTestSupport PUBLIC
    OSGSHADERFX_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    OSGSHADERFX_TEST_OUTPUT_DIR="${OSGSHADERFX_TEST_OUTPUT_DIR}")
target_compile_options(osgShaderFXTestSupport PUBLIC $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# Environment of every test: the plugin is found in the build tree as the
# README says, no shader override leaks in, and goldens are only rewritten
# when the developer asks.
set(OSGSHADERFX_TEST_ENVIRONMENT
    "OSG_LIBRARY_PATH=${PROJECT_BINARY_DIR}/lib"
    "OSG_FILE_PATH="
    "OSG_NOTIFY_LEVEL=WARN")

add_executable(osgShaderFXUnitTests
    unit/AnisotropicEffectModelsTest.cpp
    unit/AnisotropicEffectTest.cpp
    unit/BadInputCatalogueTest.cpp
    unit/EffectLightsTest.cpp
    unit/GoldenVersionsTest.cpp
    unit/GrassFieldReliabilityTest.cpp
    unit/GrassFieldTest.cpp
    unit/GrassFieldLodTest.cpp
    unit/GrassFieldPagesTest.cpp
    unit/GrassFieldYieldTest.cpp
    unit/MorphGeometryAnimationTest.cpp
    unit/MorphGeometryBuffersTest.cpp
    unit/MorphGeometryPickTest.cpp
    unit/MorphGeometryTest.cpp
    unit/ImageCompareTest.cpp
    unit/MutantListTest.cpp
    unit/PropertyTableTest.cpp
    unit/PseudoLoaderTest.cpp
    unit/SerializerImageTest.cpp
    unit/SerializerPluginTest.cpp
    unit/SerializerVersionsTest.cpp
    unit/ShaderLoaderTest.cpp
    unit/StockToolsTest.cpp
    unit/VersionTest.cpp)
target_link_libraries(osgShaderFXUnitTests PRIVATE osgShaderFXTestSupport)
# Debian's own tools (package openscenegraph), run on our files by the [stock] tests.
find_program(OSGSHADERFX_OSGCONV osgconv)
if(NOT OSGSHADERFX_OSGCONV)
    set(OSGSHADERFX_OSGCONV "")
endif()
target_compile_definitions(osgShaderFXUnitTests PRIVATE
    OSGSHADERFX_OSGCONV="${OSGSHADERFX_OSGCONV}"
    OSGSHADERFX_TEST_PROJECT_VERSION="${PROJECT_VERSION}"
    OSGSHADERFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(osgShaderFXUnitTests osgdb_serializers_osgshaderfx osgdb_aniso osgdb_grass osgdb_morph)
# -w NoTests: a test whose name does not reach Catch whole (CMake splits lists
# at ';' and keeps an open '[' with what follows) matches nothing, and must fail
# rather than pass having run nothing. Hidden cases ([.name]) are tools that a developer or another case runs
# (the layout files' source scene, the fresh process of SerializerPluginTest): not tests of their own.
catch_discover_tests(osgShaderFXUnitTests
    TEST_SPEC "~[stock]~[.]"
    TEST_PREFIX "unit/"
    EXTRA_ARGS -w NoTests
    PROPERTIES LABELS unit ENVIRONMENT "${OSGSHADERFX_TEST_ENVIRONMENT}")
# The cases that run Debian's own osgconv on our files: label stock (the sanitizer suite leaves them out:
# a stock binary has no sanitizer runtime to load our instrumented plugin with).
catch_discover_tests(osgShaderFXUnitTests
    TEST_SPEC "[stock]"
    TEST_PREFIX "stock/"
    EXTRA_ARGS -w NoTests
    PROPERTIES LABELS stock ENVIRONMENT "${OSGSHADERFX_TEST_ENVIRONMENT}")

# Debian's osgviewer on every example in a real window on Xvfb (label stock): skipped, visibly, where
# Xvfb or its tools are missing.
find_program(OSGSHADERFX_OSGVIEWER osgviewer)
if(NOT OSGSHADERFX_OSGVIEWER)
    set(OSGSHADERFX_OSGVIEWER "")
endif()
# osgviewer's loading path (its optimizer) on a scene a [stock] unit case writes, captured as below.
target_compile_definitions(osgShaderFXUnitTests PRIVATE
    OSGSHADERFX_OSGVIEWER="${OSGSHADERFX_OSGVIEWER}"
    OSGSHADERFX_CAPTURE_OSGVIEWER="${CMAKE_CURRENT_SOURCE_DIR}/stock/capture-osgviewer.sh")
add_executable(osgshaderfx_stock_viewer_test stock/StockViewerTest.cpp)
target_link_libraries(osgshaderfx_stock_viewer_test PRIVATE osgShaderFX::OpenSceneGraph)
target_compile_options(osgshaderfx_stock_viewer_test PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
add_dependencies(osgshaderfx_stock_viewer_test osgdb_serializers_osgshaderfx)
add_test(NAME stock/osgviewer-shows-every-example
    COMMAND osgshaderfx_stock_viewer_test "${OSGSHADERFX_OSGVIEWER}" "${CMAKE_CURRENT_SOURCE_DIR}/stock/capture-osgviewer.sh"
            "${PROJECT_SOURCE_DIR}/examples/data" "${OSGSHADERFX_TEST_OUTPUT_DIR}/stock-osgviewer")
set_tests_properties(stock/osgviewer-shows-every-example PROPERTIES
    LABELS stock SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${OSGSHADERFX_TEST_ENVIRONMENT}")

# The examples' keys, where the examples are built.
if(TARGET osgShaderFXExampleControls)
    target_sources(osgShaderFXUnitTests PRIVATE unit/ExampleControlsTest.cpp)
    target_link_libraries(osgShaderFXUnitTests PRIVATE osgShaderFXExampleControls)
endif()

add_subdirectory(package)
# Needs no OSMesa: the fuzz preset and the no-offscreen build have it too.
add_subdirectory(fuzz)

if(NOT OSGSHADERFX_BUILD_OFFSCREEN)
    message(STATUS "osgShaderFX: OSGSHADERFX_BUILD_OFFSCREEN is OFF: the render tests (label render) and the "
                   "benchmarks are left out; the unit and package tests are built")
    return()
endif()

# Test support that renders (OSMesa): the anisotropic reference scene, the grass probe, render helpers.
add_library(osgShaderFXRenderSupport STATIC
    support/AnisotropicTestScene.cpp
    support/AnisotropicTestScene.h
    support/GrassFieldProbe.cpp
    support/GrassFieldProbe.h
    support/RenderHelpers.cpp
    support/RenderHelpers.h)
target_link_libraries(osgShaderFXRenderSupport PUBLIC osgShaderFXOffscreen osgShaderFXTestSupport)

add_executable(osgShaderFXRenderTests
    render/AnisotropicEffectModelsRenderTest.cpp
    render/AnisotropicEffectPathsRenderTest.cpp
    render/AnisotropicEffectRenderTest.cpp
    render/AnisotropicEffectTexGenRenderTest.cpp
    render/CompositionRenderTest.cpp
    render/FogRenderTest.cpp
    render/DiffuseSphereRenderTest.cpp
    render/GrassFieldRenderTest.cpp
    render/GrassFieldLodRenderTest.cpp
    render/GrassFieldPagesRenderTest.cpp
    render/GrassFieldYieldRenderTest.cpp
    render/MorphGeometryAnimationRenderTest.cpp
    render/MorphGeometryLookRenderTest.cpp
    render/MorphGeometryRenderTest.cpp
    render/OffscreenRendererTest.cpp
    render/OptimizerRenderTest.cpp
    render/RenderToolTest.cpp
    render/SceneStateRenderTest.cpp
    render/ShadowRenderTest.cpp
    render/ShowcaseRenderTest.cpp
    render/ThreadingRenderTest.cpp)
target_link_libraries(osgShaderFXRenderTests PRIVATE osgShaderFXRenderSupport)
target_compile_definitions(osgShaderFXRenderTests PRIVATE
    OSGSHADERFX_RENDER_TOOL="$<TARGET_FILE:osgshaderfx_render>"
    OSGSHADERFX_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
# The render tests load .osgt files through osgDB, which needs the plugin.
add_dependencies(osgShaderFXRenderTests osgdb_serializers_osgshaderfx)
add_dependencies(osgShaderFXRenderTests osgshaderfx_render)
catch_discover_tests(osgShaderFXRenderTests
    TEST_PREFIX "render/"
    EXTRA_ARGS -w NoTests
    PROPERTIES LABELS render ENVIRONMENT "${OSGSHADERFX_TEST_ENVIRONMENT}")

if(OSGSHADERFX_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
