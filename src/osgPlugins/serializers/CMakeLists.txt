# osgdb_serializers_osgshaderfx: OSG finds the wrappers of class osgShaderFX::X
# under exactly this name in <libdir>/osgPlugins-<OSG version>/.
add_library(osgdb_serializers_osgshaderfx MODULE
    AnisotropicEffect.cpp
    GrassField.cpp
    LibraryWrapper.cpp
    MorphGeometry.cpp
    MorphGeometryAnimation.cpp
    StrictValues.h)
target_link_libraries(osgdb_serializers_osgshaderfx PRIVATE osgShaderFX::osgShaderFX osgShaderFX::osgShaderFXAnimation)
target_compile_options(osgdb_serializers_osgshaderfx PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
# Never unmapped: osgDB closes its plugins at exit, and each class's default object (StrictValues.h's
# defaultObject(), made once, never destroyed) would then look leaked to LeakSanitizer.
target_link_options(osgdb_serializers_osgshaderfx PRIVATE "LINKER:-z,nodelete")
set_target_properties(osgdb_serializers_osgshaderfx PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib/${OSGSHADERFX_OSG_PLUGIN_DIR_NAME}"
    # Installed beside libosgShaderFX's folder: find it there without LD_LIBRARY_PATH.
    INSTALL_RPATH "$ORIGIN/..")

install(TARGETS osgdb_serializers_osgshaderfx
    LIBRARY DESTINATION "${OSGSHADERFX_PLUGIN_INSTALL_DIR}")
