# Driver of robust.destroy_pending: a 2-rank job that destroys contexts with frames
# pending must finish (status 0, every rank done) and say on stderr, for each rank, both
# times, that the frame was dropped.
execute_process(COMMAND ${MPIEXEC} --oversubscribe --allow-run-as-root -np 2 ${PROGRAM}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT out MATCHES "rank 0 done" OR NOT out MATCHES "rank 1 done")
  message(FATAL_ERROR "the job did not finish (${rc}):\n${out}\n${err}")
endif()
foreach(r 0 1)
  string(REGEX MATCHALL "rank ${r}: OSMesaDestroyContext dropped the frame" said "${err}")
  list(LENGTH said n)
  if(NOT n EQUAL 2)
    message(FATAL_ERROR "rank ${r} said ${n} times, not 2, that a frame was dropped:\n${err}")
  endif()
endforeach()
