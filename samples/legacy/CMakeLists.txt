# legacy: one unchanged serial GL 1.1 + OSMesa program (legacy.c), built twice from the
# same source with no change: legacy_mesa against the system's Mesa, legacy_pgl against
# PGL. The test sample.legacy runs the PGL build under mpirun at 1, 2 and 4 ranks and
# holds every rank's picture to one another and to Mesa's (run_legacy.cmake).
pgl_sample_pgl_executable(legacy_pgl legacy.c)
pgl_sample_mesa_executable(legacy_mesa legacy.c)

if(TARGET legacy_mesa AND PGL_SANITIZE)
  # The reference is Mesa as installed: llvmpipe's JIT under ASan says nothing about PGL
  # (as for the conformance scenes, conformance/scenes/sides.cmake).
  target_compile_options(legacy_mesa PRIVATE -fno-sanitize=all)
  target_link_options(legacy_mesa PRIVATE -fno-sanitize=all)
endif()

if(PGL_BUILD_TESTS AND TARGET legacy_mesa)
  # Lit and smooth-shaded colours: the tolerance of the conformance scenes' lighting
  # (conformance/scenes/scenes.cmake, SMOOTH_COLOURS: GL 1.1 sections 2.1.1 and 2.13.9
  # leave the last unit of a computed colour open; coverage may not differ).
  set(legacy_compare "--min-identical|0|--tolerance|2|--min-within|100")
  add_test(NAME sample.legacy
    COMMAND ${CMAKE_COMMAND} -DPGL_EXE=$<TARGET_FILE:legacy_pgl>
            -DMESA_EXE=$<TARGET_FILE:legacy_mesa> -DIMGCMP=$<TARGET_FILE:imgcmp>
            -DMPIEXEC=${MPIEXEC_EXECUTABLE} "-DRANKS=1|2|4" "-DCOMPARE=${legacy_compare}"
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_legacy.cmake)
  # Seven MPI processes in all (1 + 2 + 4), each seconds to start under the sanitizers.
  set_tests_properties(sample.legacy PROPERTIES LABELS "sample;parallel" TIMEOUT 300)
endif()
