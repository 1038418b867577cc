# This build only (not installed): what the offscreen renderer, the tools and the examples link
# beside the library's OSG libraries.
#
#   osgShaderFX::OpenSceneGraphViewer  osgShaderFX::OpenSceneGraph plus osgGA and osgViewer

include(osgShaderFXOpenSceneGraph)
if(NOT TARGET osgShaderFX::OpenSceneGraphViewer)
    find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgGA osgViewer)
    add_library(osgShaderFX::OpenSceneGraphViewer INTERFACE IMPORTED)
    set_target_properties(osgShaderFX::OpenSceneGraphViewer PROPERTIES
        INTERFACE_LINK_LIBRARIES "${OSGVIEWER_LIBRARY};${OSGGA_LIBRARY};osgShaderFX::OpenSceneGraph")
endif()
