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
# Both sides are ordinary targets of 'all': a scene that does not build against PGL is a
# build failure, like any other.
#
# Running the PGL side under MPI, at test time:
#   PGL_SCENE_LAUNCH="mpirun --oversubscribe --allow-run-as-root -np N" \
#   PGL_SCENE_RANKS="1 2 3 4" ctest -L scene
# runs the PGL picture at each rank count (the word N is replaced by the count, or the
# count is appended) and requires the pictures to be byte-identical. Both can also be
# set at configure time (cache variables of the same names). Outputs land in
# <build>/conformance/scenes/out/<name>/.

include(${CMAKE_CURRENT_SOURCE_DIR}/sides.cmake)
if(NOT PGL_MESA_OSMESA_LIBRARY OR NOT PGL_MESA_GLU_LIBRARY)
  return()
endif()

# The PNG writer uses no GL header, so one copy serves both sides.
add_library(scene_png STATIC scene_png.c)
target_link_libraries(scene_png PUBLIC PNG::PNG)
if(PGL_SANITIZE)
  # Linked into the unsanitized Mesa side too (see sides.cmake).
  target_compile_options(scene_png PRIVATE -fno-sanitize=all)
endif()
target_include_directories(scene_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

function(pgl_add_scene name)
  cmake_parse_arguments(S "" "SOURCE" "ARGS;REF_ARGS;COMPARE;VARIANTS" ${ARGN})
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
      add_executable(scene_${stem}_cand ${S_SOURCE})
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
  string(REPLACE ";" "#" variants "${S_VARIANTS}")
  add_test(NAME scene.${name}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/${name}
            -DREF_EXE=$<TARGET_FILE:scene_${stem}_mesa> -DCAND_EXE=${cand}
            -DIMGCMP=$<TARGET_FILE:imgcmp> "-DSCENE_ARGS=${args}" "-DREF_ARGS=${ref_args}"
            "-DCOMPARE=${compare}"
            "-DLAUNCH=${PGL_SCENE_LAUNCH}" "-DRANKS=${ranks}" "-DCAND_ENVS=${variants}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_scene.cmake)
  # Each PGL run is an mpiexec launch (seconds under a sanitizer): the limit grows with
  # the number of runs.
  list(LENGTH S_VARIANTS nvariants)
  if(nvariants EQUAL 0)
    set(nvariants 1)
  endif()
  math(EXPR limit "300 * ${nvariants}")
  set_tests_properties(scene.${name} PROPERTIES LABELS scene TIMEOUT ${limit})
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/scenes.cmake)
