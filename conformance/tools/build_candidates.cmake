# Fixture: builds the PGL-side conformance programs, keeping going past failures.
# -DBINARY_DIR= -DSTALE=a|b -DKEEP_GOING=-k -DLOG= -P build_candidates.cmake
string(REPLACE "|" ";" STALE "${STALE}")
string(REPLACE "|" ";" KEEP_GOING "${KEEP_GOING}")
file(REMOVE ${STALE})
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --target pgl_conformance_candidates
                        -- ${KEEP_GOING}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE ${LOG} "${out}${err}")
set(missing "")
foreach(exe ${STALE})
  if(NOT EXISTS ${exe})
    get_filename_component(n ${exe} NAME)
    list(APPEND missing ${n})
  endif()
endforeach()
if(missing)
  message(STATUS "PGL-side programs that did not build: ${missing}; compiler output in ${LOG}")
else()
  message(STATUS "all PGL-side programs built (${LOG})")
endif()
