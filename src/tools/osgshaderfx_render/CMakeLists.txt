add_executable(osgshaderfx_render main.cpp)
target_link_libraries(osgshaderfx_render PRIVATE osgShaderFXOffscreen)
target_compile_options(osgshaderfx_render PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
install(TARGETS osgshaderfx_render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
