# OSG 3.6.5 ships no CMake package: wrap FindOpenSceneGraph once in an INTERFACE target. Used both by
# this build and by the installed osgShaderFXConfig.cmake, so the two cannot disagree; it asks for what
# libosgShaderFX links and nothing more:
#
#   osgShaderFX::OpenSceneGraph        osg, osgDB, osgUtil, osgShadow, OpenThreads
#
# Sets OSGSHADERFX_OSG_VERSION (3.6.5) and OSGSHADERFX_OSG_PLUGIN_DIR_NAME (osgPlugins-3.6.5).

if(NOT TARGET osgShaderFX::OpenSceneGraph)
    find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgUtil osgShadow)

    add_library(osgShaderFX::OpenSceneGraph INTERFACE IMPORTED)
    set_target_properties(osgShaderFX::OpenSceneGraph PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${OPENSCENEGRAPH_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${OSGSHADOW_LIBRARY};${OSGUTIL_LIBRARY};${OSGDB_LIBRARY};${OSG_LIBRARY};${OPENTHREADS_LIBRARY}")
endif()
set(OSGSHADERFX_OSG_VERSION "${OPENSCENEGRAPH_VERSION}")
set(OSGSHADERFX_OSG_PLUGIN_DIR_NAME "osgPlugins-${OPENSCENEGRAPH_VERSION}")
