# An outside project that uses an installed osgShaderFX the way a user would.
cmake_minimum_required(VERSION 3.16)
project(osgShaderFXConsumer LANGUAGES CXX)

set(CONSUMER_REQUIRED_VERSION 0.1 CACHE STRING "osgShaderFX version the consumer asks for")
find_package(osgShaderFX ${CONSUMER_REQUIRED_VERSION} REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE osgShaderFX::osgShaderFX)
target_compile_definitions(consumer PRIVATE CONSUMER_PLUGIN_DIR="${osgShaderFX_PLUGIN_DIR}")
