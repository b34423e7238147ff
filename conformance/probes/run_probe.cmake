# Test driver of one error probe: cmake -DNAME= -DOUT_DIR= -DREF_EXE= [-DCAND_EXE=]
# [-DMPIEXEC= -DRANKS=2|3] -P run_probe.cmake. Runs both sides and requires the same
# stdout; with RANKS, the PGL side also runs under MPIEXEC at each of those rank counts,
# and every rank must print what Mesa printed.
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})

function(run_side label exe txt)
  execute_process(COMMAND ${exe} RESULT_VARIABLE rc OUTPUT_FILE ${txt}
                  ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${NAME}: ${label} failed (${rc}):\n${err}")
  endif()
endfunction()

run_side("Mesa" ${REF_EXE} ${OUT_DIR}/mesa.txt)
if(NOT CAND_EXE)
  message(STATUS "${NAME}: Mesa side ran; no candidate built, nothing compared")
  return()
endif()
if(NOT EXISTS ${CAND_EXE})
  message(FATAL_ERROR "${NAME}: the PGL-side program is missing")
endif()
run_side("PGL" ${CAND_EXE} ${OUT_DIR}/pgl.txt)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT_DIR}/mesa.txt ${OUT_DIR}/pgl.txt
                RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  find_program(DIFF diff)
  if(DIFF)
    execute_process(COMMAND ${DIFF} -u ${OUT_DIR}/mesa.txt ${OUT_DIR}/pgl.txt
                    OUTPUT_FILE ${OUT_DIR}/${NAME}.diff)
    file(READ ${OUT_DIR}/${NAME}.diff d)
  else()
    set(d "(no diff program; compare mesa.txt and pgl.txt)")
  endif()
  message(FATAL_ERROR "${NAME}: PGL's answers differ from Mesa's:\n${d}")
endif()
string(REPLACE "|" ";" RANKS "${RANKS}")
foreach(n ${RANKS})
  set(dir ${OUT_DIR}/np${n})
  execute_process(COMMAND ${MPIEXEC} --oversubscribe -np ${n} --output-filename ${dir} ${CAND_EXE}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${NAME}: PGL at ${n} ranks failed (${rc}):\n${err}")
  endif()
  math(EXPR last "${n} - 1")
  foreach(r RANGE ${last})
    file(GLOB out ${dir}/*/rank.${r}/stdout)
    if(NOT out)
      message(FATAL_ERROR "${NAME}: no output of rank ${r} of ${n} in ${dir}")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT_DIR}/mesa.txt ${out}
                    RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      message(FATAL_ERROR "${NAME}: rank ${r} of ${n} answers differently from Mesa: ${out}")
    endif()
  endforeach()
endforeach()
# PARTITIONED: the same rank counts with partitioned streams (the probe itself divides
# its work by rank then, and every rank must still print Mesa's one-rank answer).
if(PARTITIONED)
  foreach(n ${RANKS})
    set(dir ${OUT_DIR}/np${n}-partitioned)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env PGL_STREAMS=partitioned
                            ${MPIEXEC} --oversubscribe -np ${n} --output-filename ${dir} ${CAND_EXE}
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err TIMEOUT 120)
    if(NOT rc STREQUAL "0")
      message(FATAL_ERROR "${NAME}: PGL at ${n} ranks, partitioned, failed (${rc}):\n${err}")
    endif()
    math(EXPR last "${n} - 1")
    foreach(r RANGE ${last})
      file(GLOB out ${dir}/*/rank.${r}/stdout)
      if(NOT out)
        message(FATAL_ERROR "${NAME}: no output of rank ${r} of ${n} (partitioned) in ${dir}")
      endif()
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT_DIR}/mesa.txt ${out}
                      RESULT_VARIABLE same)
      if(NOT same EQUAL 0)
        message(FATAL_ERROR "${NAME}: rank ${r} of ${n} (partitioned) answers differently from Mesa: ${out}")
      endif()
    endforeach()
  endforeach()
endif()
message(STATUS "${NAME}: outputs identical")
