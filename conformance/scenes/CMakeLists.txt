# Image scenes: small GL 1.1 + GLU + OSMesa programs, each built twice from one source,
# against the system Mesa (the reference) and against PGL (the candidate). One CTest test
# per scene runs both and compares the pictures with imgcmp (conformance/tools).
#
#   pgl_add_scene(<name> [SOURCE <file.c>] [ARGS <scene arguments>...]
#                 [REF_ARGS <arguments for the Mesa side only>...]
#                 [COMPARE <imgcmp thresholds>...])
#
# SOURCE defaults to <name>.c; one source may serve several tests with different ARGS
# (the scene gets the PNG path as argv[1], then ARGS). REF_ARGS, where given, replace
# ARGS on the Mesa side: for a feature Mesa lacks whose picture must equal that of one
# it has (OSMESA_BGR against OSMESA_RGB). COMPARE is empty for the strict
# default, every pixel identical; a scene that loosens it cites in a comment the GL 1.1
# rule that gives implementations the freedom.
#
# The PGL-side programs are not part of 'all': a GL 1.1 call that PGL does not declare yet
# would otherwise break everyone's build. The test fixture conformance.build_candidates
# builds them (keep-going) before the first scene runs, and a scene whose program did
# not build fails on its own, pointing at the build log.
#
# Running the PGL side under MPI, at test time:
#   PGL_SCENE_LAUNCH="mpirun --oversubscribe --allow-run-as-root -np N" \
#   PGL_SCENE_RANKS="1 2 3 4" ctest -L scene
# runs the PGL picture at each rank count (the word N is replaced by the count, or the
# count is appended) and requires the pictures to be byte-identical. Both can also be
# set at configure time (cache variables of the same names). Outputs land in
# <build>/conformance/scenes/out/<name>/.

find_library(PGL_MESA_OSMESA_LIBRARY OSMesa)
find_library(PGL_MESA_GLU_LIBRARY GLU)
if(NOT PGL_MESA_OSMESA_LIBRARY OR NOT PGL_MESA_GLU_LIBRARY)
  message(STATUS "scenes: no system OSMesa/GLU found, image scenes are not built")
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
set(PGL_SCENE_LAUNCH "" CACHE STRING "Launcher prefix for the PGL side, e.g. 'mpirun -np N'")
set(PGL_SCENE_RANKS "1" CACHE STRING "Rank counts to run the PGL side at, e.g. '1 2 3 4'")

if(PGL_SCENES_MESA_SELFCHECK)
  set(PGL_SCENE_CANDIDATE mesa CACHE INTERNAL "")
  message(STATUS "scenes: self-check, both sides built against Mesa")
elseif(PGL_SCENES_AGAINST_PGL AND _pgl_ready)
  set(PGL_SCENE_CANDIDATE pgl CACHE INTERNAL "")
else()
  set(PGL_SCENE_CANDIDATE "" CACHE INTERNAL "")
  message(STATUS "scenes: PGL side not built (PGL_SCENES_AGAINST_PGL=${PGL_SCENES_AGAINST_PGL}, headers and target ready=${_pgl_ready}); Mesa side only")
endif()

# Where the fixture that builds the PGL side leaves its compiler output.
set(PGL_CANDIDATE_BUILD_LOG ${PROJECT_BINARY_DIR}/conformance/candidates-build.log CACHE INTERNAL "")

# The PNG writer uses no GL header, so one copy serves both sides.
add_library(scene_png STATIC scene_png.c)
target_link_libraries(scene_png PUBLIC PNG::PNG)
target_include_directories(scene_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# pgl_scene_link(<target> <side>): makes <target> a program of one side.
# Mesa: system headers only (nothing adds PGL's include dir), libOSMesa ahead of libGLU
# so that GLU's own GL calls bind to OSMesa's entry points. PGL: the pgl target brings
# its include dir, searched before /usr/include, and provides GL, GLU and OSMesa.
function(pgl_scene_link target side)
  if(side STREQUAL "mesa")
    target_link_libraries(${target} PRIVATE ${PGL_MESA_OSMESA_LIBRARY} ${PGL_MESA_GLU_LIBRARY} m)
  else()
    target_link_libraries(${target} PRIVATE pgl m)
  endif()
endfunction()

function(pgl_add_scene name)
  cmake_parse_arguments(S "" "SOURCE" "ARGS;REF_ARGS;COMPARE" ${ARGN})
  if(NOT DEFINED S_REF_ARGS)
    set(S_REF_ARGS ${S_ARGS})
  endif()
  if(NOT S_SOURCE)
    set(S_SOURCE ${name}.c)
  endif()
  get_filename_component(stem ${S_SOURCE} NAME_WE)
  if(NOT TARGET scene_${stem}_mesa)
    add_executable(scene_${stem}_mesa ${S_SOURCE})
    target_link_libraries(scene_${stem}_mesa PRIVATE scene_png)
    pgl_scene_link(scene_${stem}_mesa mesa)
    set_property(GLOBAL APPEND PROPERTY PGL_CONFORMANCE_REFERENCES scene_${stem}_mesa)
    if(PGL_SCENE_CANDIDATE)
      # Built by the test fixture, not by 'all' (see tools/CMakeLists.txt).
      add_executable(scene_${stem}_cand EXCLUDE_FROM_ALL ${S_SOURCE})
      target_link_libraries(scene_${stem}_cand PRIVATE scene_png)
      pgl_scene_link(scene_${stem}_cand ${PGL_SCENE_CANDIDATE})
      set_property(GLOBAL APPEND PROPERTY PGL_CONFORMANCE_CANDIDATES scene_${stem}_cand)
    endif()
  endif()
  set(cand "")
  if(PGL_SCENE_CANDIDATE)
    set(cand $<TARGET_FILE:scene_${stem}_cand>)
  endif()
  # Lists travel to the driver joined with '|', since ';' would split the argument.
  string(REPLACE ";" "|" args "${S_ARGS}")
  string(REPLACE ";" "|" ref_args "${S_REF_ARGS}")
  string(REPLACE ";" "|" compare "${S_COMPARE}")
  string(REPLACE ";" "|" ranks "${PGL_SCENE_RANKS}")
  add_test(NAME scene.${name}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/${name}
            -DREF_EXE=$<TARGET_FILE:scene_${stem}_mesa> -DCAND_EXE=${cand}
            -DIMGCMP=$<TARGET_FILE:imgcmp> -DBUILD_LOG=${PGL_CANDIDATE_BUILD_LOG} "-DSCENE_ARGS=${args}" "-DREF_ARGS=${ref_args}"
            "-DCOMPARE=${compare}"
            "-DLAUNCH=${PGL_SCENE_LAUNCH}" "-DRANKS=${ranks}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_scene.cmake)
  set_tests_properties(scene.${name} PROPERTIES LABELS scene TIMEOUT 300)
  if(PGL_SCENE_CANDIDATE)
    set_tests_properties(scene.${name} PROPERTIES FIXTURES_REQUIRED pgl_candidates)
  endif()
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/scenes.cmake)
