# Test driver of probe.api_fuzz: cmake -DOUT_DIR= -DREF_EXE= -DCAND_EXE= -DSEEDS=a-b
# -DCALLS=n -P run_fuzz.cmake. For each seed, both sides make the same random calls
# (api_fuzz.c) and print each call's error; PGL must make every call and exit 0, and
# every line Mesa printed must be PGL's. Mesa 22 crashes on some sequences a program may
# legally make (a NULL dereference in its display-list code, mostly): its lines up to
# the crash are the reference, and how many were compared is said.
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
string(REPLACE "-" ";" range "${SEEDS}")
list(GET range 0 first)
list(GET range 1 last)
set(compared 0)
set(mesa_crashed 0)
foreach(seed RANGE ${first} ${last})
  set(m ${OUT_DIR}/mesa.${seed}.txt)
  set(p ${OUT_DIR}/pgl.${seed}.txt)
  execute_process(COMMAND ${REF_EXE} ${seed} ${CALLS} RESULT_VARIABLE mrc OUTPUT_FILE ${m}
                  ERROR_QUIET TIMEOUT 120)
  execute_process(COMMAND ${CAND_EXE} ${seed} ${CALLS} RESULT_VARIABLE prc OUTPUT_FILE ${p}
                  ERROR_VARIABLE perr TIMEOUT 300)
  if(NOT prc STREQUAL "0")
    message(FATAL_ERROR "seed ${seed}: PGL failed (${prc}); replay: ${CAND_EXE} ${seed} ${CALLS}\n${perr}")
  endif()
  file(STRINGS ${m} mesa_lines)
  file(STRINGS ${p} pgl_lines)
  list(LENGTH mesa_lines nm)
  list(LENGTH pgl_lines np)
  if(NOT np EQUAL CALLS)
    message(FATAL_ERROR "seed ${seed}: PGL printed ${np} of ${CALLS} calls")
  endif()
  if(NOT mrc STREQUAL "0")
    math(EXPR mesa_crashed "${mesa_crashed} + 1")
    # The last line may be cut short by the crash.
    math(EXPR nm "${nm} - 1")
  endif()
  if(nm GREATER 0)
    math(EXPR top "${nm} - 1")
    foreach(k RANGE ${top})
      list(GET mesa_lines ${k} a)
      list(GET pgl_lines ${k} b)
      if(NOT a STREQUAL b)
        message(FATAL_ERROR "seed ${seed}, call ${k}: Mesa says \"${a}\", PGL \"${b}\"; "
                            "replay: ${CAND_EXE} ${seed} ${CALLS} (and the _mesa twin)")
      endif()
    endforeach()
    math(EXPR compared "${compared} + ${nm}")
  endif()
endforeach()
if(compared EQUAL 0)
  message(FATAL_ERROR "no call compared: Mesa crashed at once on every seed")
endif()
message(STATUS "seeds ${SEEDS}: ${compared} calls' errors the same as Mesa's "
               "(Mesa crashed in ${mesa_crashed} seeds, compared up to the crash); "
               "PGL made all ${CALLS} calls of every seed")
