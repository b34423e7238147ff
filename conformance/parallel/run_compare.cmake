# Runs one parallel test program several times and requires every run's output file to
# be byte-identical to the first run's: run-to-run determinism, and independence from
# the rank count and the exchange settings.
#
#   cmake -DMPIEXEC=<mpiexec> -DEXE=<program> -DMODE=<first argument> -DOUT_DIR=<dir>
#         "-DRUNS=<np>[,VAR=value...]#<np>[,VAR=value...]#..." -P run_compare.cmake
#
# Run i writes OUT_DIR/<MODE>.<i>.bin (the program's second argument); the outputs stay
# there for inspection when runs differ.
file(MAKE_DIRECTORY ${OUT_DIR})
string(REPLACE "#" ";" runs "${RUNS}")
set(i 0)
set(first "")
foreach(run ${runs})
  string(REPLACE "," ";" parts "${run}")
  list(POP_FRONT parts np)
  set(out ${OUT_DIR}/${MODE}.${i}.bin)
  file(REMOVE ${out})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env ${parts}
            ${MPIEXEC} --oversubscribe -np ${np} ${EXE} ${MODE} ${out}
    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${MODE} run ${i} (${run}) failed (${rc}):\n${stdout}\n${stderr}")
  endif()
  if(first STREQUAL "")
    set(first ${out})
    set(first_run ${run})
  else()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${first} ${out}
                    RESULT_VARIABLE differ)
    if(NOT differ EQUAL 0)
      message(FATAL_ERROR "${MODE}: run ${i} (${run}) differs from run 0 (${first_run}); "
                          "see ${OUT_DIR}")
    endif()
  endif()
  message(STATUS "${MODE} run ${i} (${run}): ok")
  math(EXPR i "${i} + 1")
endforeach()
