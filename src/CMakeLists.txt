# libpgl: one shared library holding GL 1.1, GLU and OSMesa entry points.
# Every .c file under src/ except the viewer program belongs to it; the folders are the
# pipeline stages (see docs/architecture.md), so adding a file to a stage needs no edit here.
file(GLOB_RECURSE PGL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
list(FILTER PGL_SOURCES EXCLUDE REGEX "/src/viewer/")

# The image stream's codecs beside Crockett 1994's (src/codec/): zlib and LZ4.
# Plain paths, not imported targets: the static copy carries them into test folders.
find_package(ZLIB REQUIRED)
find_library(PGL_LZ4_LIBRARY lz4 REQUIRED)
find_path(PGL_LZ4_INCLUDE_DIR lz4.h REQUIRED)
set(PGL_CODEC_LIBS ${ZLIB_LIBRARIES} ${PGL_LZ4_LIBRARY} CACHE INTERNAL "zlib and LZ4, for the stream's codecs")

# Compiled once; the shared library exports the API, and a static copy lets unit tests
# call the hidden-visibility stage functions directly.
add_library(pgl_objects OBJECT ${PGL_SOURCES})
set_target_properties(pgl_objects PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_include_directories(pgl_objects
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pgl_objects PRIVATE PGL_BUILDING_LIBRARY)
# PGL never reads errno after maths calls; this lets lrint and sqrtf become single
# instructions in the per-pixel paths.
target_compile_options(pgl_objects PRIVATE -fno-math-errno)
target_link_libraries(pgl_objects PRIVATE MPI::MPI_C PNG::PNG ${PGL_CODEC_LIBS})

# GLUT's bitmap fonts, generated at build time from the X fonts.
include(${CMAKE_CURRENT_SOURCE_DIR}/glut/fonts.cmake)

add_library(pgl_core STATIC $<TARGET_OBJECTS:pgl_objects>)
target_include_directories(pgl_core PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pgl_core PUBLIC MPI::MPI_C PNG::PNG m ${PGL_CODEC_LIBS})

add_library(pgl SHARED $<TARGET_OBJECTS:pgl_objects>)
add_library(PGL::pgl ALIAS pgl)
set_target_properties(pgl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Installed, the headers live in include/pgl/GL, not include/GL: a prefix shared with
# other software (/usr/local) must not put PGL's GL/gl.h in front of Mesa's for every
# program built there. Programs that ask for PGL (pkg-config, find_package) get
# -I<prefix>/include/pgl.
set(PGL_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/pgl)
target_include_directories(pgl INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${PGL_INSTALL_INCLUDEDIR}>)
target_link_libraries(pgl PRIVATE MPI::MPI_C PNG::PNG m ${PGL_CODEC_LIBS})

# The viewer program and the stream's pure parts it shares with the tests.
add_subdirectory(viewer)

install(TARGETS pgl EXPORT PGLTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES
  ${PROJECT_SOURCE_DIR}/include/GL/gl.h ${PROJECT_SOURCE_DIR}/include/GL/glu.h
  ${PROJECT_SOURCE_DIR}/include/GL/osmesa.h ${PROJECT_SOURCE_DIR}/include/GL/pgl.h
  DESTINATION ${PGL_INSTALL_INCLUDEDIR}/GL)
# GLUT's headers (freeglut.h only includes glut.h), installed beside the others.
install(FILES ${PROJECT_SOURCE_DIR}/include/GL/glut.h ${PROJECT_SOURCE_DIR}/include/GL/freeglut.h DESTINATION ${PGL_INSTALL_INCLUDEDIR}/GL)

# Binary drop-in: a directory of its own, <libdir>/pgl, holding the names programs built
# against Mesa are linked with, each a link to libpgl, which exports every GL 1.1, GLU
# and OSMesa entry point of Mesa's libraries (api/entries.def). Nothing there is on the
# loader's path unless asked for: pglrun puts it first for one run.
set(PGL_DROPIN_NAMES libOSMesa.so.8 libGL.so.1 libOpenGL.so.0 libGLU.so.1)
# GLUT (src/glut/) is part of libpgl too: freeglut's name in the issue, and the one
# Debian 12's freeglut 3.4 binaries are linked against.
list(APPEND PGL_DROPIN_NAMES libglut.so.3 libglut.so.3.12)
install(CODE "
  set(dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pgl\")
  file(MAKE_DIRECTORY \"\${dir}\")
  foreach(name ${PGL_DROPIN_NAMES})
    file(CREATE_LINK ../libpgl.so.${PROJECT_VERSION_MAJOR} \"\${dir}/\${name}\" SYMBOLIC)
  endforeach()
  message(STATUS \"Drop-in names: \${dir}\")
")
# pglrun finds that directory relative to itself, so the install stays relocatable.
file(RELATIVE_PATH PGL_BIN_TO_DROPIN /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR}/pgl)
configure_file(${PROJECT_SOURCE_DIR}/scripts/pglrun.in ${CMAKE_CURRENT_BINARY_DIR}/pglrun @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/pglrun DESTINATION ${CMAKE_INSTALL_BINDIR})

include(CMakePackageConfigHelpers)
install(EXPORT PGLTargets NAMESPACE PGL:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PGL)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/PGLConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/PGLConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PGL)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PGLConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PGLConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/PGLConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PGL)
# The .pc file sits in <libdir>/pkgconfig: climb that many folders to the prefix.
string(REGEX REPLACE "[^/]+" ".." PGL_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(${PROJECT_SOURCE_DIR}/cmake/pgl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/pgl.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pgl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
