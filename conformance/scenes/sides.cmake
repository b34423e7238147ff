# The two sides of every conformance program, shared by scenes/ and probes/: which
# candidate is built (PGL, Mesa for a self-check, or none) and how each side links.
include_guard(GLOBAL)

# pgl_scene_link(<target> <side>): makes <target> a program of one side.
# Mesa: system headers only (nothing adds PGL's include dir), libOSMesa ahead of libGLU
# so that GLU's own GL calls bind to OSMesa's entry points. PGL: the pgl target brings
# its include dir, searched before /usr/include, and provides GL, GLU and OSMesa.
function(pgl_scene_link target side)
  if(side STREQUAL "mesa")
    target_link_libraries(${target} PRIVATE ${PGL_MESA_OSMESA_LIBRARY} ${PGL_MESA_GLU_LIBRARY} m)
    # The reference is Mesa as installed, not the sanitized build under test: its own
    # leaks and llvmpipe's JIT under ASan (minutes per frame) say nothing about PGL.
    if(PGL_SANITIZE)
      target_compile_options(${target} PRIVATE -fno-sanitize=all)
      target_link_options(${target} PRIVATE -fno-sanitize=all)
    endif()
  else()
    target_link_libraries(${target} PRIVATE pgl m)
  endif()
endfunction()

find_library(PGL_MESA_OSMESA_LIBRARY OSMesa)
find_library(PGL_MESA_GLU_LIBRARY GLU)
if(NOT PGL_MESA_OSMESA_LIBRARY OR NOT PGL_MESA_GLU_LIBRARY)
  message(STATUS "conformance: no system OSMesa/GLU found, scenes and probes are not built")
  return()
endif()

# The PGL side needs the library target and its three standard headers; while others
# are still writing them the default is to build the Mesa side only.
set(_pgl_ready OFF)
if(TARGET pgl AND EXISTS ${PROJECT_SOURCE_DIR}/include/GL/gl.h
   AND EXISTS ${PROJECT_SOURCE_DIR}/include/GL/glu.h
   AND EXISTS ${PROJECT_SOURCE_DIR}/include/GL/osmesa.h)
  set(_pgl_ready ON)
endif()
option(PGL_SCENES_AGAINST_PGL "Build the image scenes and probes against PGL too and compare with Mesa" ${_pgl_ready})
option(PGL_SCENES_MESA_SELFCHECK
  "Test the harness itself: build the candidate side against Mesa too (takes precedence over PGL)" OFF)
# Every scene runs on 1 to 4 ranks (oversubscribed on two cores) and must give the same
# bytes each time (docs/architecture.md, invariant 2).
# --allow-run-as-root: these machines work as root; Open MPI refuses it without the flag.
set(PGL_SCENE_LAUNCH "${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root -np N" CACHE STRING
    "Launcher prefix for the PGL side; N is replaced by the rank count")
set(PGL_SCENE_RANKS "1 2 3 4" CACHE STRING "Rank counts to run the PGL side at")

if(PGL_SCENES_MESA_SELFCHECK)
  set(PGL_SCENE_CANDIDATE mesa CACHE INTERNAL "")
  message(STATUS "scenes: self-check, both sides built against Mesa")
elseif(PGL_SCENES_AGAINST_PGL AND _pgl_ready)
  set(PGL_SCENE_CANDIDATE pgl CACHE INTERNAL "")
else()
  set(PGL_SCENE_CANDIDATE "" CACHE INTERNAL "")
  message(STATUS "scenes: PGL side not built (PGL_SCENES_AGAINST_PGL=${PGL_SCENES_AGAINST_PGL}, headers and target ready=${_pgl_ready}); Mesa side only")
endif()
