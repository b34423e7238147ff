# Driver of robust.crash_ends_*: the job must end by itself, failing, well inside the
# limit (a hang is what is tested against, so the limit is the test).
# TRANSPORT (optional): PGL_TRANSPORT for the job. EXPECT (optional): a line the job's
# standard error must hold. The exit case waits PGL_TIMEOUT=3 s before it ends the job.
if(DEFINED TRANSPORT)
  set(ENV{PGL_TRANSPORT} ${TRANSPORT})
endif()
set(ENV{PGL_TIMEOUT} 3)
string(TIMESTAMP t0 "%s")
execute_process(COMMAND ${MPIEXEC} --oversubscribe --allow-run-as-root -np 2 ${PROGRAM} ${HOW}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
if(rc MATCHES "timeout")
  message(FATAL_ERROR "the job did not end within 60 s after a crash (${HOW})\n${out}")
endif()
if(rc EQUAL 0 OR out MATCHES "survived|never joined")
  message(FATAL_ERROR "the crash (${HOW}) did not end the job as a failure: ${rc}\n${out}")
endif()
if(DEFINED EXPECT AND NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "the job's message is not \"${EXPECT}\":\n${err}")
endif()
message(STATUS "${HOW}: the job ended in ${seconds} s with status ${rc}")
