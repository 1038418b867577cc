# Install rules for the CMake package (osgShaderFX::osgShaderFX), a build-tree
# export, and the pkg-config file.
include(CMakePackageConfigHelpers)

set(OSGSHADERFX_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/osgShaderFX")

configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/osgShaderFXConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/cmake/install/osgShaderFXConfig.cmake"
    INSTALL_DESTINATION "${OSGSHADERFX_CMAKE_INSTALL_DIR}"
    PATH_VARS OSGSHADERFX_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/osgShaderFXConfigVersion.cmake"
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion)

install(EXPORT osgShaderFXTargets
    NAMESPACE osgShaderFX::
    FILE osgShaderFXTargets.cmake
    DESTINATION "${OSGSHADERFX_CMAKE_INSTALL_DIR}")
install(FILES
    "${PROJECT_BINARY_DIR}/cmake/install/osgShaderFXConfig.cmake"
    "${PROJECT_BINARY_DIR}/osgShaderFXConfigVersion.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/osgShaderFXOpenSceneGraph.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/osgShaderFXOpenSceneGraphAnimation.cmake"
    DESTINATION "${OSGSHADERFX_CMAKE_INSTALL_DIR}")

# Build tree: find_package(osgShaderFX) with osgShaderFX_DIR=<build> works
# without installing; there the plugin folder is the build tree's.
function(_osgshaderfx_configure_build_tree_config)
    # Local to this function: the install rules keep the install-relative value.
    set(OSGSHADERFX_PLUGIN_INSTALL_DIR "${PROJECT_BINARY_DIR}/lib/${OSGSHADERFX_OSG_PLUGIN_DIR_NAME}")
    configure_package_config_file(
        "${PROJECT_SOURCE_DIR}/cmake/osgShaderFXConfig.cmake.in"
        "${PROJECT_BINARY_DIR}/osgShaderFXConfig.cmake"
        INSTALL_DESTINATION "${PROJECT_BINARY_DIR}"
        INSTALL_PREFIX "${PROJECT_BINARY_DIR}"
        PATH_VARS OSGSHADERFX_PLUGIN_INSTALL_DIR)
endfunction()
_osgshaderfx_configure_build_tree_config()
export(EXPORT osgShaderFXTargets
    NAMESPACE osgShaderFX::
    FILE "${PROJECT_BINARY_DIR}/osgShaderFXTargets.cmake")
configure_file("${PROJECT_SOURCE_DIR}/cmake/osgShaderFXOpenSceneGraph.cmake"
               "${PROJECT_BINARY_DIR}/osgShaderFXOpenSceneGraph.cmake" COPYONLY)
configure_file("${PROJECT_SOURCE_DIR}/cmake/osgShaderFXOpenSceneGraphAnimation.cmake"
               "${PROJECT_BINARY_DIR}/osgShaderFXOpenSceneGraphAnimation.cmake" COPYONLY)

configure_file("${PROJECT_SOURCE_DIR}/cmake/osgShaderFX.pc.in" "${PROJECT_BINARY_DIR}/osgShaderFX.pc" @ONLY)
configure_file("${PROJECT_SOURCE_DIR}/cmake/osgShaderFXAnimation.pc.in" "${PROJECT_BINARY_DIR}/osgShaderFXAnimation.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/osgShaderFX.pc" "${PROJECT_BINARY_DIR}/osgShaderFXAnimation.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
