# ctest -L package: install the build into a fresh prefix, check what landed,
# then configure, build and run an outside consumer with find_package() and
# compile one with pkg-config.
#   cmake -DBUILD_DIR= -DCONSUMER_DIR= -DWORK_DIR= -DOSG_PLUGIN_DIR_NAME= -DVERSION= -DLIBDIR=
#         [-DCXX_FLAGS= -DCXX_COMPILER=] -P InstallAndConsume.cmake
# CXX_FLAGS and CXX_COMPILER are the build's: a consumer of a sanitized library is sanitized too.

function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        string(REPLACE ";" " " command "${ARGN}")
        message(FATAL_ERROR "failed (${result}): ${command}\n${out}\n${err}")
    endif()
    set(RUN_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

set(CMAKE_INSTALL_LIBDIR "${LIBDIR}")
set(lib "${prefix}/${CMAKE_INSTALL_LIBDIR}")
string(REGEX MATCH "^[0-9]+" major "${VERSION}")
foreach(file
        "include/osgShaderFX/Export.h"
        "include/osgShaderFX/ShaderLoader.h"
        "include/osgShaderFX/Version.h"
        "${CMAKE_INSTALL_LIBDIR}/libosgShaderFX.so"
        "${CMAKE_INSTALL_LIBDIR}/libosgShaderFX.so.${major}"
        "${CMAKE_INSTALL_LIBDIR}/libosgShaderFX.so.${VERSION}"
        "${CMAKE_INSTALL_LIBDIR}/${OSG_PLUGIN_DIR_NAME}/osgdb_serializers_osgshaderfx.so"
        "${CMAKE_INSTALL_LIBDIR}/cmake/osgShaderFX/osgShaderFXConfig.cmake"
        "${CMAKE_INSTALL_LIBDIR}/cmake/osgShaderFX/osgShaderFXConfigVersion.cmake"
        "${CMAKE_INSTALL_LIBDIR}/cmake/osgShaderFX/osgShaderFXTargets.cmake"
        "${CMAKE_INSTALL_LIBDIR}/pkgconfig/osgShaderFX.pc")
    if(NOT EXISTS "${prefix}/${file}")
        message(FATAL_ERROR "install is missing ${file}")
    endif()
endforeach()
message(STATUS "installed files present")

# The library must not depend on OSMesa: only the tools and tests do.
run(ldd "${lib}/libosgShaderFX.so")
if(RUN_OUTPUT MATCHES "OSMesa")
    message(FATAL_ERROR "libosgShaderFX.so links OSMesa:\n${RUN_OUTPUT}")
endif()
message(STATUS "ldd libosgShaderFX.so: no OSMesa")

# The package asks for what the library links (osg, osgDB, osgUtil, osgShadow, OpenThreads), not the viewer's parts.
run(ldd "${lib}/libosgShaderFX.so")
foreach(extra osgViewer osgGA osgText osgFX)
    if(RUN_OUTPUT MATCHES "lib${extra}\\.")
        message(FATAL_ERROR "libosgShaderFX.so links ${extra}:\n${RUN_OUTPUT}")
    endif()
endforeach()
file(READ "${lib}/cmake/osgShaderFX/osgShaderFXConfig.cmake" config)
file(READ "${lib}/cmake/osgShaderFX/osgShaderFXOpenSceneGraph.cmake" wrapper)
file(READ "${lib}/pkgconfig/osgShaderFX.pc" pc)
foreach(extra osgViewer osgGA)
    if(config MATCHES "${extra}" OR wrapper MATCHES "${extra}" OR pc MATCHES "${extra}")
        message(FATAL_ERROR "the installed package asks for ${extra}, which the library does not link")
    endif()
endforeach()
message(STATUS "the package asks for osg, osgDB, osgUtil, osgShadow and OpenThreads only")

# find_package() consumer.
set(consumerBuild "${WORK_DIR}/consumer-build")
set(compiler)
if(CXX_COMPILER)
    set(compiler "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run("${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${consumerBuild}" "-DCMAKE_PREFIX_PATH=${prefix}" ${compiler}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
run("${CMAKE_COMMAND}" --build "${consumerBuild}")
run("${consumerBuild}/consumer")
message(STATUS "find_package consumer: ${RUN_OUTPUT}")

# SameMajorVersion: a consumer asking for 1.0 must not accept 0.x.
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${WORK_DIR}/consumer-major"
                        "-DCMAKE_PREFIX_PATH=${prefix}" -DCONSUMER_REQUIRED_VERSION=1.0
                RESULT_VARIABLE refused OUTPUT_QUIET ERROR_QUIET)
if(refused EQUAL 0)
    message(FATAL_ERROR "find_package(osgShaderFX 1.0) accepted version ${VERSION}")
endif()
message(STATUS "find_package(osgShaderFX 1.0) refused ${VERSION}, as SameMajorVersion says")

# pkg-config consumer.
find_program(PKG_CONFIG pkg-config)
if(CXX_COMPILER)
    set(CXX "${CXX_COMPILER}")
else()
    find_program(CXX NAMES c++ g++)
endif()
separate_arguments(extraFlags UNIX_COMMAND "${CXX_FLAGS}")
if(PKG_CONFIG AND CXX)
    set(ENV{PKG_CONFIG_PATH} "${lib}/pkgconfig")
    run("${PKG_CONFIG}" --cflags --libs osgShaderFX)
    string(STRIP "${RUN_OUTPUT}" flags)
    separate_arguments(flags UNIX_COMMAND "${flags}")
    run("${CXX}" -std=c++17 ${extraFlags} "${CONSUMER_DIR}/main.cpp" -o "${WORK_DIR}/consumer-pkgconfig"
        "-DCONSUMER_PLUGIN_DIR=\"${lib}/${OSG_PLUGIN_DIR_NAME}\"" ${flags} "-Wl,-rpath,${lib}")
    run("${WORK_DIR}/consumer-pkgconfig")
    message(STATUS "pkg-config consumer: ${RUN_OUTPUT}")
else()
    message(FATAL_ERROR "pkg-config or a C++ compiler is missing")
endif()
