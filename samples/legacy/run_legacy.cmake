# Test driver of sample.legacy (see CMakeLists.txt here). Run as
#   cmake -DPGL_EXE= -DMESA_EXE= -DIMGCMP= -DMPIEXEC= -DRANKS=1|2|4 -DCOMPARE=a|b
#         -DOUT_DIR= -P run_legacy.cmake
# The program under test is serial and takes its output path on the command line, so it
# cannot tell the ranks' files apart by itself. mpirun's multiple-program form gives
# each rank its own path while they all still make one MPI_COMM_WORLD:
#   mpirun -np 1 legacy_pgl np2-rank0.png : -np 1 legacy_pgl np2-rank1.png
# Every rank's picture, at every rank count, must be the same bytes as the first; the
# first must match Mesa's picture of the same program made here, within COMPARE.
string(REPLACE "|" ";" RANKS "${RANKS}")
string(REPLACE "|" ";" COMPARE "${COMPARE}")
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})

function(run label)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "legacy: ${label} failed (${rc}):\n${out}${err}")
  endif()
endfunction()

run("Mesa build" ${MESA_EXE} ${OUT_DIR}/mesa.png)

set(first "")
foreach(n ${RANKS})
  set(cmd ${MPIEXEC} --oversubscribe --allow-run-as-root)
  set(pngs "")
  math(EXPR last "${n} - 1")
  foreach(r RANGE ${last})
    if(r GREATER 0)
      list(APPEND cmd ":")
    endif()
    set(png ${OUT_DIR}/np${n}-rank${r}.png)
    list(APPEND cmd -np 1 ${PGL_EXE} ${png})
    list(APPEND pngs ${png})
  endforeach()
  run("PGL build at ${n} rank(s)" ${cmd})
  foreach(png ${pngs})
    if(NOT EXISTS ${png})
      message(FATAL_ERROR "legacy: ${png} was not written")
    endif()
    if("${first}" STREQUAL "")
      set(first ${png})
      continue()
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${first} ${png}
                    RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      get_filename_component(stem ${png} NAME_WE)
      execute_process(COMMAND ${IMGCMP} --name ${stem}-vs-first --out-dir ${OUT_DIR}
                              ${first} ${png})
      message(FATAL_ERROR "legacy: ${png} is not byte for byte ${first}")
    endif()
  endforeach()
  list(LENGTH pngs count)
  message(STATUS "legacy: ${n} rank(s), ${count} picture(s), all the same bytes")
endforeach()

execute_process(COMMAND ${IMGCMP} --name legacy --out-dir ${OUT_DIR} ${COMPARE}
                        ${OUT_DIR}/mesa.png ${first}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "legacy: PGL's picture differs from Mesa's beyond the thresholds; see ${OUT_DIR}")
endif()
