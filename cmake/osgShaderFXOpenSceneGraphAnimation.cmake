# osgAnimation for libosgShaderFXAnimation, wrapped as osgShaderFX::OpenSceneGraph is (that file says why):
#
#   osgShaderFX::OpenSceneGraphAnimation   osgAnimation (which links osgViewer, osgGA and osgText)
#
# Used by this build and by the installed osgShaderFXConfig.cmake.

if(NOT TARGET osgShaderFX::OpenSceneGraphAnimation)
    find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgAnimation)

    add_library(osgShaderFX::OpenSceneGraphAnimation INTERFACE IMPORTED)
    set_target_properties(osgShaderFX::OpenSceneGraphAnimation PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${OPENSCENEGRAPH_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${OSGANIMATION_LIBRARY}")
endif()
