# Error-semantics probes: GL 1.1 + OSMesa programs that print one line per check (the
# call and the error or queried value). Each is built against Mesa and against PGL,
# like the image scenes (same options, see ../scenes/CMakeLists.txt); its test requires
# the two outputs to be the same text, and on a mismatch leaves both and a diff in
# <build>/conformance/probes/out/<name>/.
#
#   pgl_add_probe(<name> [RANKS <n>...])   source <name>.c, plus the shared probe.c;
#       RANKS: the PGL side also runs under mpiexec at these rank counts (every rank
#       must print Mesa's answers)
# The Mesa/PGL link rules and options are shared with the scenes.
include(${CMAKE_CURRENT_SOURCE_DIR}/../scenes/sides.cmake)
if(NOT PGL_MESA_OSMESA_LIBRARY OR NOT PGL_MESA_GLU_LIBRARY)
  return()
endif()

function(pgl_add_probe name)
  cmake_parse_arguments(P "" "" "RANKS" ${ARGN})
  add_executable(probe_${name}_mesa ${name}.c probe.c)
  pgl_scene_link(probe_${name}_mesa mesa)
  set_property(GLOBAL APPEND PROPERTY PGL_CONFORMANCE_REFERENCES probe_${name}_mesa)
  set(cand "")
  if(PGL_SCENE_CANDIDATE)
    add_executable(probe_${name}_cand ${name}.c probe.c)
    pgl_scene_link(probe_${name}_cand ${PGL_SCENE_CANDIDATE})
    set_property(GLOBAL APPEND PROPERTY PGL_CONFORMANCE_CANDIDATES probe_${name}_cand)
    set(cand $<TARGET_FILE:probe_${name}_cand>)
  endif()
  string(REPLACE ";" "|" ranks "${P_RANKS}")
  add_test(NAME probe.${name}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/${name}
            -DREF_EXE=$<TARGET_FILE:probe_${name}_mesa> -DCAND_EXE=${cand}
            -DMPIEXEC=${MPIEXEC_EXECUTABLE} "-DRANKS=${ranks}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_probe.cmake)
  # A sanitized MPI launch takes seconds per rank.
  set(timeout 120)
  if(P_RANKS AND PGL_SANITIZE)
    set(timeout 480)
  endif()
  set_tests_properties(probe.${name} PROPERTIES LABELS probe TIMEOUT ${timeout}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1")
endfunction()

pgl_add_probe(enum_value)
pgl_add_probe(begin_end_stack)
pgl_add_probe(context_osmesa)
pgl_add_probe(lighting_errors)
# The display-list probes also at 3 ranks: replay is per rank, errors must not be.
pgl_add_probe(lists_attrib RANKS 3)
pgl_add_probe(lists_lighting RANKS 3)
pgl_add_probe(lists_errors RANKS 3)
pgl_add_probe(lists_begin_end RANKS 3)
pgl_add_probe(osmesa_attribs)
pgl_add_probe(arrays_errors)
pgl_add_probe(legacy_enables)
pgl_add_probe(osmesa_sizes)
# The colour operations, the draw and read buffers and the colour-index calls (issue 15).
pgl_add_probe(color_ops_errors RANKS 3)
include(${CMAKE_CURRENT_LIST_DIR}/textures.cmake)
# The stencil buffer (issue 15): its state, errors, lists, attributes and values read
# back, also at 3 ranks (the values are gathered from every rank's rows).
pgl_add_probe(stencil RANKS 3)
# Polygon offset and the stipples (issue 15), also at 3 ranks.
pgl_add_probe(rastops_errors RANKS 3)
pgl_add_probe(rastops_depth)
# The raster position and pixel transfer state (issue 16), also at 3 ranks.
pgl_add_probe(raster_pixels RANKS 3)
pgl_add_probe(pixels_errors RANKS 3)
