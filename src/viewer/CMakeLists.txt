# pgl-view, the remote display (Crockett 1994, section 5), and pgl_wire: the stream's pure
# parts (codecs and protocol, no MPI) that the viewer shares with the rendering side's
# tests and fuzzers. libpgl compiles the same sources itself, with hidden visibility.
file(GLOB PGL_WIRE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/codec/*.c)
list(APPEND PGL_WIRE_SOURCES ${PROJECT_SOURCE_DIR}/src/stream/protocol.c)
add_library(pgl_wire STATIC ${PGL_WIRE_SOURCES})
# Not include/: the viewer draws with the system's OpenGL headers, not PGL's.
target_include_directories(pgl_wire PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(pgl_wire PUBLIC ${PGL_CODEC_LIBS})

find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
add_executable(pgl-view pgl-view.c)
target_link_libraries(pgl-view PRIVATE pgl_wire PkgConfig::GLFW3 OpenGL::GL)
install(TARGETS pgl-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
