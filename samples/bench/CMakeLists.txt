# bench: the one command that runs every benchmark against Mesa and writes the report
# (run.sh). It sits in the build tree next to the programs it runs, so that it needs no
# arguments there. The smoke test runs its quick pass (tiny sizes, one round): it checks
# that the driver and the programs work together, not any figure.
configure_file(run.sh ${CMAKE_CURRENT_BINARY_DIR}/run.sh COPYONLY)
if(TARGET triangles_mesa AND TARGET localized_mesa)
  add_test(NAME sample.bench_quick
    COMMAND bash ${CMAKE_CURRENT_BINARY_DIR}/run.sh -q -r 1
            -b ${CMAKE_BINARY_DIR} -o ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(sample.bench_quick PROPERTIES LABELS sample TIMEOUT 600)
endif()
