# The pseudo-loaders osgdb_aniso, osgdb_grass and osgdb_morph: OSG looks a plugin up by the file's last
# extension, so each is a module of its own, all three built from PseudoLoader.cpp. They read their options
# through the serializer plugin (found by osgDB at run time, as any file of our classes finds it).
foreach(extension aniso grass morph)
    set(target osgdb_${extension})
    add_library(${target} MODULE PseudoLoader.cpp)
    target_compile_definitions(${target} PRIVATE SFX_PSEUDO_EXTENSION=${extension})
    target_link_libraries(${target} PRIVATE osgShaderFX::osgShaderFX)
    # .morph without Target converts osgAnimation's morphs: only it links osgAnimation (and its viewer).
    if(extension STREQUAL "morph")
        target_link_libraries(${target} PRIVATE osgShaderFX::osgShaderFXAnimation)
        target_compile_definitions(${target} PRIVATE SFX_PSEUDO_CONVERTS_ANIMATION)
    endif()
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
    # As the serializer plugin: never unmapped (osgDB closes plugins at exit; LeakSanitizer).
    target_link_options(${target} PRIVATE "LINKER:-z,nodelete")
    add_dependencies(${target} osgdb_serializers_osgshaderfx)
    set_target_properties(${target} PROPERTIES
        PREFIX ""
        CXX_VISIBILITY_PRESET hidden
        LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib/${OSGSHADERFX_OSG_PLUGIN_DIR_NAME}"
        INSTALL_RPATH "$ORIGIN/..")
    install(TARGETS ${target} LIBRARY DESTINATION "${OSGSHADERFX_PLUGIN_INSTALL_DIR}")
endforeach()
