# bench: the one command that runs every benchmark against Mesa and writes the report
# (run.sh). It sits in the build tree next to the programs it runs, so that it needs no
# arguments there. The smoke test runs its quick pass (tiny sizes, one round): it checks
# that the driver and the programs work together, not any figure.
configure_file(run.sh ${CMAKE_CURRENT_BINARY_DIR}/run.sh COPYONLY)
# The Mesa builds it runs exist when the system has OSMesa and GLU (samples.cmake); they
# are not targets yet here, since this folder is added before theirs.
# Not in sanitized builds: the quick pass launches dozens of MPI jobs, which take minutes
# there, and it exercises the script, not PGL's memory safety (the scenes do that).
if(PGL_SAMPLES_OSMESA_LIBRARY AND PGL_SAMPLES_GLU_LIBRARY AND NOT PGL_SANITIZE)
  add_test(NAME sample.bench_quick
    COMMAND bash ${CMAKE_CURRENT_BINARY_DIR}/run.sh -q -r 1
            -b ${CMAKE_BINARY_DIR} -o ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(sample.bench_quick PROPERTIES LABELS sample TIMEOUT 600)
endif()
