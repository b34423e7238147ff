# The plume's determinism test (CMakeLists.txt): three 2-rank runs, seeds 7, 7 and 8;
# the first two final PNGs must be byte-identical, the third must differ.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
set(runs a:7 b:7 c:8)
foreach(run ${runs})
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 name)
  list(GET parts 1 seed)
  execute_process(COMMAND ${MPIEXEC} --oversubscribe -np 2 ${EXE} --particles 4000
                          --size 128 96 --steps 10 --fill 4 --seed ${seed} --quiet
                          --png ${name}.png
                  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run ${name} (seed ${seed}) exited with '${rc}'")
  endif()
  if(NOT EXISTS ${DIR}/${name}.png)
    message(FATAL_ERROR "run ${name} wrote no PNG")
  endif()
  file(SHA256 ${DIR}/${name}.png sum_${name})
endforeach()
if(NOT sum_a STREQUAL sum_b)
  message(FATAL_ERROR "the same seed gave different PNGs: ${sum_a} and ${sum_b}")
endif()
if(sum_a STREQUAL sum_c)
  message(FATAL_ERROR "seeds 7 and 8 gave the same PNG: the seed is not used")
endif()
message(STATUS "seed 7 twice: ${sum_a}; seed 8: ${sum_c}")
