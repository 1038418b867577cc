# Label `package`: install into a temporary prefix and build outside consumers.
add_test(NAME "package/install and consume with find_package and pkg-config"
    COMMAND "${CMAKE_COMMAND}"
        "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
        "-DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
        "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
        "-DOSG_PLUGIN_DIR_NAME=${OSGSHADERFX_OSG_PLUGIN_DIR_NAME}"
        "-DVERSION=${PROJECT_VERSION}"
        "-DLIBDIR=${CMAKE_INSTALL_LIBDIR}"
        # The consumers are built as the library was (the debug preset's sanitizers must come first).
        "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
        "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
        -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallAndConsume.cmake")
set_tests_properties("package/install and consume with find_package and pkg-config" PROPERTIES
    LABELS package
    TIMEOUT 300)
