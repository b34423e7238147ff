# plume: Crockett 1994's DSMC demonstration (section 5.1): an SPMD particle simulation in
# which every rank draws its own particles each step. plume is built against PGL;
# plume_mesa is the same source drawing through Mesa's OSMesa on one rank, for
# bench.sh's PGL-against-Mesa figure. Both call MPI themselves.
set(PLUME_SOURCES plume.c dsmc.c migrate.c draw.c display.c table1.c)

pgl_sample_pgl_executable(plume ${PLUME_SOURCES})
target_link_libraries(plume PRIVATE MPI::MPI_C)

pgl_sample_mesa_executable(plume_mesa ${PLUME_SOURCES})
if(TARGET plume_mesa)
  target_link_libraries(plume_mesa PRIVATE MPI::MPI_C)
endif()

configure_file(bench.sh ${CMAKE_CURRENT_BINARY_DIR}/bench.sh COPYONLY)

# Open MPI as root, and oversubscribed ranks that yield instead of spinning.
set(PLUME_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_mpi_yield_when_idle=1 OMPI_MCA_mca_base_component_disable_dlclose=1)

# Smoke test at 2 ranks: a small plume for a few steps, with the conservation check on,
# writing its frames and a final PNG. Multi-rank: it runs in the sanitized build too.
pgl_sample_smoke_test(sample.plume OUTPUT plume_smoke.png
  COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:plume>
          --particles 3000 --size 160 128 --steps 12 --fill 4 --check --quiet
          --png plume_smoke.png)
set_tests_properties(sample.plume PROPERTIES LABELS "sample;parallel"
  ENVIRONMENT "${PLUME_TEST_ENV}")

# Determinism: the same seed gives the same final PNG bytes twice at 2 ranks, and
# another seed gives other bytes (so the comparison can tell).
add_test(NAME sample.plume_determinism
  COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DEXE=$<TARGET_FILE:plume>
          -DDIR=${CMAKE_CURRENT_BINARY_DIR}/determinism
          -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
set_tests_properties(sample.plume_determinism PROPERTIES LABELS "sample;parallel"
  TIMEOUT 180 ENVIRONMENT "${PLUME_TEST_ENV}")

# PGL's picture against Mesa's, both made now from the same seed on one rank. Not in
# sanitized builds: Mesa's driver under the sanitizers' slow unwinding deadlocks.
if(TARGET plume_mesa AND NOT PGL_SANITIZE) # pixel_share: samples/triangles
  add_test(NAME sample.plume_vs_mesa
    COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DPGL_EXE=$<TARGET_FILE:plume>
            -DMESA_EXE=$<TARGET_FILE:plume_mesa> -DSHARE=$<TARGET_FILE:pixel_share>
            -DDIR=${CMAKE_CURRENT_BINARY_DIR}/vs_mesa
            -P ${CMAKE_CURRENT_SOURCE_DIR}/vs_mesa.cmake)
  set_tests_properties(sample.plume_vs_mesa PROPERTIES LABELS sample TIMEOUT 120
    ENVIRONMENT "${PLUME_TEST_ENV}")
endif()

# Streaming: a headless pgl-view attaches to a 2-rank run and ends it with Q.
if(TARGET pgl-view)
  add_test(NAME sample.plume_stream
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stream_test.sh ${MPIEXEC_EXECUTABLE}
            $<TARGET_FILE:plume> $<TARGET_FILE:pgl-view> ${CMAKE_CURRENT_BINARY_DIR}/stream)
  set_tests_properties(sample.plume_stream PROPERTIES LABELS "sample;parallel;stream"
    TIMEOUT 180 ENVIRONMENT "${PLUME_TEST_ENV}")
endif()
