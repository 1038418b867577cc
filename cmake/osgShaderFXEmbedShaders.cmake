# osgshaderfx_embed_shaders(<target> FUNCTION <c++ name> FILES <file>...)
#
# Wraps each GLSL file in a raw string literal (delimiter `sfx`) inside a .cpp
# generated in the build tree, and adds that .cpp to <target>. The generated
# file defines
#
#     const char* <c++ name>(const std::string& fileName);
#
# (the name may be namespace-qualified, a::b::name), which returns the
# embedded source of the file whose base name (for example
# "AnisotropicEffect.frag") matches, or nullptr. The .cpp is regenerated
# whenever a shader changes; it is never committed.

set(_OSGSHADERFX_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/osgShaderFXEmbedShadersScript.cmake")

function(osgshaderfx_embed_shaders target)
    cmake_parse_arguments(ARG "" "FUNCTION" "FILES" ${ARGN})
    if(NOT ARG_FUNCTION OR NOT ARG_FILES)
        message(FATAL_ERROR "osgshaderfx_embed_shaders(${target}): FUNCTION and FILES are required")
    endif()

    set(absFiles)
    foreach(file IN LISTS ARG_FILES)
        get_filename_component(abs "${file}" ABSOLUTE)
        list(APPEND absFiles "${abs}")
    endforeach()

    string(REPLACE "::" "_" stem "${ARG_FUNCTION}")
    set(output "${CMAKE_CURRENT_BINARY_DIR}/${stem}.cpp")
    string(REPLACE ";" "|" fileArg "${absFiles}")
    add_custom_command(
        OUTPUT "${output}"
        COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${output}" "-DFUNCTION=${ARG_FUNCTION}"
                "-DFILES=${fileArg}" -P "${_OSGSHADERFX_EMBED_SCRIPT}"
        DEPENDS ${absFiles} "${_OSGSHADERFX_EMBED_SCRIPT}"
        COMMENT "Embedding shaders into ${stem}.cpp"
        VERBATIM)
    target_sources(${target} PRIVATE "${output}")
endfunction()
