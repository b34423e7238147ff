# Error-semantics probes: GL 1.1 + OSMesa programs that print one line per check (the
# call and the error or queried value). Each is built against Mesa and against PGL,
# like the image scenes (same options, see ../scenes/CMakeLists.txt); its test requires
# the two outputs to be the same text, and on a mismatch leaves both and a diff in
# <build>/conformance/probes/out/<name>/.
#
#   pgl_add_probe(<name> [RANKS <n>...] [PARTITIONED])   source <name>.c, plus the
#       shared probe.c; RANKS: the PGL side also runs under mpiexec at these rank counts
#       (every rank must print Mesa's answers); PARTITIONED: and again at each with
#       PGL_STREAMS=partitioned
# The Mesa/PGL link rules and options are shared with the scenes.
include(${CMAKE_CURRENT_SOURCE_DIR}/../scenes/sides.cmake)
if(NOT PGL_MESA_OSMESA_LIBRARY OR NOT PGL_MESA_GLU_LIBRARY)
  return()
endif()

function(pgl_add_probe name)
  cmake_parse_arguments(P "PARTITIONED" "" "RANKS" ${ARGN})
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
            -DMPIEXEC=${MPIEXEC_EXECUTABLE} "-DRANKS=${ranks}" -DPARTITIONED=${P_PARTITIONED}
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
# The seeded API fuzzer (issue 20): each seed's random calls and their errors, PGL's
# against Mesa's (run_fuzz.cmake). Sanitized, fewer seeds: the same calls take longer.
add_executable(probe_api_fuzz_mesa api_fuzz.c probe.c)
pgl_scene_link(probe_api_fuzz_mesa mesa)
if(PGL_SCENE_CANDIDATE)
  add_executable(probe_api_fuzz_cand api_fuzz.c probe.c)
  pgl_scene_link(probe_api_fuzz_cand ${PGL_SCENE_CANDIDATE})
  set(seeds 1-24)
  if(PGL_SANITIZE)
    set(seeds 1-8)
  endif()
  add_test(NAME probe.api_fuzz
    COMMAND ${CMAKE_COMMAND} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/api_fuzz
            -DREF_EXE=$<TARGET_FILE:probe_api_fuzz_mesa>
            -DCAND_EXE=$<TARGET_FILE:probe_api_fuzz_cand> -DSEEDS=${seeds} -DCALLS=4000
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(probe.api_fuzz PROPERTIES LABELS probe TIMEOUT 900
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
# OSMesaPostprocess where Mesa refuses (issue 16): unknown names, after the first
# OSMesaMakeCurrent, off: the picture unfiltered in both.
pgl_add_probe(osmesa_postprocess)
# Selection and feedback (issue 16): errors and state, hit records, feedback streams;
# the streams at 2 to 4 ranks with replicated and with partitioned streams (every rank
# prints the one-rank answer; run_probe.cmake's PARTITIONED).
pgl_add_probe(select_errors RANKS 3)
pgl_add_probe(select_hits RANKS 2 3 4 PARTITIONED)
pgl_add_probe(feedback_stream RANKS 2 3 4 PARTITIONED)
# Evaluators (issue 16): maps, grids, queries, errors, lists and attributes, also at 3
# ranks (evaluation happens on every rank as it records).
pgl_add_probe(eval_errors RANKS 3)
# The accumulation buffer (issue 15): state, errors, lists, attributes and Mesa's values
# of every operation, also at 3 ranks (each rank applies glAccum to its rows).
pgl_add_probe(accum RANKS 3)
# Antialiasing state (issue 15): the three caps, their attribute groups, lists, hints.
pgl_add_probe(smooth_state)
# The raster position and pixel transfer state (issue 16), also at 3 ranks.
pgl_add_probe(raster_pixels RANKS 3)
pgl_add_probe(pixels_errors RANKS 3)
# The raster position and pixel rectangles in selection and feedback (issue 16).
pgl_add_probe(pixels_feedback RANKS 3)
