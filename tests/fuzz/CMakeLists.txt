# Fuzzing: tests/fuzz/README.md. The replay tool runs the saved corpus and every crash input as a
# regular test in every build (sanitizers included in the debug preset); the libFuzzer harness itself
# is built by OSGSHADERFX_BUILD_FUZZERS with clang (the fuzz preset).
# What OSG_LIBRARY_PATH would say: OSG looks for osgPlugins-<version>/osgdb_serializers_osgshaderfx.so under it.
set(fuzz_library_dir "${PROJECT_BINARY_DIR}/lib")

add_executable(osgshaderfx_fuzz_replay PluginFuzzer.cpp FuzzReplayMain.cpp)
target_compile_definitions(osgshaderfx_fuzz_replay PRIVATE OSGSHADERFX_FUZZ_REPLAY
    OSGSHADERFX_FUZZ_LIBRARY_DIR="${fuzz_library_dir}")
target_link_libraries(osgshaderfx_fuzz_replay PRIVATE osgShaderFX::osgShaderFX osgShaderFX::OpenSceneGraph)
add_dependencies(osgshaderfx_fuzz_replay osgdb_serializers_osgshaderfx)
file(GLOB fuzz_inputs CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/corpus/plugin/*" "${CMAKE_CURRENT_SOURCE_DIR}/crashes/plugin/*")
add_test(NAME fuzz/plugin-corpus-and-crashes COMMAND osgshaderfx_fuzz_replay ${fuzz_inputs})
set_tests_properties(fuzz/plugin-corpus-and-crashes PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "${OSGSHADERFX_TEST_ENVIRONMENT}")
# Inputs that once crashed our code and whose failed read still leaks in OSG's reader (KNOWN_OSG_ISSUES.md,
# OSG-2: a cycle closed while the read fails; the same input with osg::Group for our classes leaks alike):
# replayed without LeakSanitizer, every other check kept.
file(GLOB fuzz_osg_leak_inputs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/crashes/plugin-osg-leak/*")
add_test(NAME fuzz/plugin-crashes-leaking-in-osg COMMAND osgshaderfx_fuzz_replay ${fuzz_osg_leak_inputs})
set_tests_properties(fuzz/plugin-crashes-leaking-in-osg PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "${OSGSHADERFX_TEST_ENVIRONMENT};ASAN_OPTIONS=detect_leaks=0:abort_on_error=0")

# The pseudo-loaders' option strings: the same way.
add_executable(osgshaderfx_fuzz_replay_pseudoloader PseudoLoaderFuzzer.cpp FuzzReplayMain.cpp)
target_compile_definitions(osgshaderfx_fuzz_replay_pseudoloader PRIVATE OSGSHADERFX_FUZZ_REPLAY
    OSGSHADERFX_FUZZ_LIBRARY_DIR="${fuzz_library_dir}")
target_link_libraries(osgshaderfx_fuzz_replay_pseudoloader PRIVATE osgShaderFX::osgShaderFX
    osgShaderFX::OpenSceneGraph)
add_dependencies(osgshaderfx_fuzz_replay_pseudoloader osgdb_serializers_osgshaderfx osgdb_aniso osgdb_grass
    osgdb_morph)
file(GLOB fuzz_pseudo_inputs CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/corpus/pseudoloader/*" "${CMAKE_CURRENT_SOURCE_DIR}/crashes/pseudoloader/*")
add_test(NAME fuzz/pseudoloader-corpus-and-crashes COMMAND osgshaderfx_fuzz_replay_pseudoloader ${fuzz_pseudo_inputs})
set_tests_properties(fuzz/pseudoloader-corpus-and-crashes PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "${OSGSHADERFX_TEST_ENVIRONMENT}")

if(OSGSHADERFX_BUILD_FUZZERS)
    add_executable(osgshaderfx_fuzz_plugin PluginFuzzer.cpp)
    target_compile_definitions(osgshaderfx_fuzz_plugin PRIVATE OSGSHADERFX_FUZZ_LIBRARY_DIR="${fuzz_library_dir}")
    target_link_libraries(osgshaderfx_fuzz_plugin PRIVATE osgShaderFX::osgShaderFX osgShaderFX::OpenSceneGraph)
    target_link_options(osgshaderfx_fuzz_plugin PRIVATE -fsanitize=fuzzer)
    add_dependencies(osgshaderfx_fuzz_plugin osgdb_serializers_osgshaderfx)
    add_executable(osgshaderfx_fuzz_pseudoloader PseudoLoaderFuzzer.cpp)
    target_compile_definitions(osgshaderfx_fuzz_pseudoloader PRIVATE
        OSGSHADERFX_FUZZ_LIBRARY_DIR="${fuzz_library_dir}")
    target_link_libraries(osgshaderfx_fuzz_pseudoloader PRIVATE osgShaderFX::osgShaderFX osgShaderFX::OpenSceneGraph)
    target_link_options(osgshaderfx_fuzz_pseudoloader PRIVATE -fsanitize=fuzzer)
    add_dependencies(osgshaderfx_fuzz_pseudoloader osgdb_serializers_osgshaderfx osgdb_aniso osgdb_grass osgdb_morph)
endif()
