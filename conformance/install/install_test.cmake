# Driver of install.consumers (see CMakeLists.txt). Fails on the first step that fails.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/pgl/GL/gl.h include/pgl/GL/glu.h include/pgl/GL/osmesa.h include/pgl/GL/pgl.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# 1. pkg-config, the README's command line: cc app.c $(pkg-config --cflags --libs pgl)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig:${prefix}/lib/x86_64-linux-gnu/pkgconfig)
execute_process(COMMAND pkg-config --cflags --libs pgl OUTPUT_VARIABLE flags
  RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config does not know pgl")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
step(${C_COMPILER} ${EXTRA_FLAGS} ${SOURCE_DIR}/app/app.c ${flags} -o ${WORK_DIR}/app_pkgconfig)
file(GLOB libdirs LIST_DIRECTORIES true ${prefix}/lib ${prefix}/lib/*-linux-gnu)
string(REPLACE ";" ":" ldpath "${libdirs}")
set(ENV{LD_LIBRARY_PATH} "${ldpath}")
step(${WORK_DIR}/app_pkgconfig ${WORK_DIR}/pkgconfig.ppm)

# 2. CMake: find_package(PGL) and PGL::pgl.
step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/app -B ${WORK_DIR}/cmake-build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${C_COMPILER}
  "-DCMAKE_C_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
step(${CMAKE_COMMAND} --build ${WORK_DIR}/cmake-build)
step(${WORK_DIR}/cmake-build/app ${WORK_DIR}/cmake.ppm)

file(READ ${WORK_DIR}/pkgconfig.ppm a HEX)
file(READ ${WORK_DIR}/cmake.ppm b HEX)
if(NOT a STREQUAL b OR a STREQUAL "")
  message(FATAL_ERROR "the two builds drew different images")
endif()
