# Helpers shared by the sample folders.
#
#   pgl_sample_pgl_executable(<target> <sources>...)
#     The sources as a program of PGL (GL, GLU and OSMesa all from the pgl target).
#
#   pgl_sample_mesa_executable(<target> <sources>...)
#     The same sources as a program of Mesa's OSMesa and GLU, compiled with the system
#     headers only (nothing here adds PGL's include dir), libOSMesa ahead of libGLU so
#     that GLU's own GL calls bind to OSMesa. Skipped when the system has no OSMesa.
#
#   pgl_sample_smoke_test(<name> OUTPUT <file> COMMAND <program> <args>...)
#     Runs the program in a scratch folder and passes when it exits 0 and leaves a
#     non-empty <file>. No timing and no picture comparison: samples are not tests.

# Headers shared by the samples (common/): plain C, no GL implementation's own.
set(PGL_SAMPLES_COMMON_DIR ${CMAKE_CURRENT_LIST_DIR}/../common)

find_library(PGL_SAMPLES_OSMESA_LIBRARY OSMesa)
find_library(PGL_SAMPLES_GLU_LIBRARY GLU)

function(pgl_sample_mesa_executable target)
  if(NOT PGL_SAMPLES_OSMESA_LIBRARY OR NOT PGL_SAMPLES_GLU_LIBRARY)
    message(STATUS "samples: no system OSMesa/GLU, ${target} is not built")
    return()
  endif()
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE
    ${PGL_SAMPLES_OSMESA_LIBRARY} ${PGL_SAMPLES_GLU_LIBRARY} PNG::PNG m)
  target_include_directories(${target} PRIVATE ${PGL_SAMPLES_COMMON_DIR})
endfunction()

set(PGL_SAMPLES_SMOKE_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/smoke_test.cmake)

function(pgl_sample_smoke_test name)
  cmake_parse_arguments(S "" "OUTPUT" "COMMAND" ${ARGN})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/smoke/${name})
  string(REPLACE ";" "|" cmd "${S_COMMAND}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DDIR=${dir} -DOUTPUT=${S_OUTPUT} "-DCMD=${cmd}"
            -P ${PGL_SAMPLES_SMOKE_SCRIPT})
  set_tests_properties(${name} PROPERTIES LABELS sample TIMEOUT 120)
endfunction()

# While libpgl still lacks entry points that GL/gl.h declares and the samples call
# (glEnable, glDisable, glGetError, glGetString at the time of writing), the PGL-side
# programs stay out of 'all' so that everyone's build still links; build them by name
# (cmake --build <dir> --target hello_pgl). Turn this on once they link.
set(PGL_SAMPLES_PGL_IN_ALL ON)

function(pgl_sample_pgl_executable target)
  if(PGL_SAMPLES_PGL_IN_ALL)
    add_executable(${target} ${ARGN})
  else()
    add_executable(${target} EXCLUDE_FROM_ALL ${ARGN})
  endif()
  target_link_libraries(${target} PRIVATE pgl PNG::PNG m)
  target_include_directories(${target} PRIVATE ${PGL_SAMPLES_COMMON_DIR})
endfunction()
