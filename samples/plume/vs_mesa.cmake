# The plume against Mesa (CMakeLists.txt): the same seed on one rank gives the same
# particles to both builds, so PGL's final PNG must match Mesa's, made in this run:
# nearly every pixel identical and all but a trace within 2 (colour rounding).
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
foreach(side pgl mesa)
  if(side STREQUAL pgl)
    set(exe ${PGL_EXE})
  else()
    set(exe ${MESA_EXE})
  endif()
  execute_process(COMMAND ${MPIEXEC} -np 1 --bind-to none ${exe} --particles 20000
                          --size 200 160 --steps 20 --fill 5 --seed 3 --quiet
                          --png ${side}.png
                  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the ${side} build exited with '${rc}'")
  endif()
endforeach()
execute_process(COMMAND ${SHARE} ${DIR}/pgl.png ${DIR}/mesa.png
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "identical=([0-9.]+) within2=([0-9.]+)")
  message(FATAL_ERROR "pixel_share failed: ${out}")
endif()
set(identical ${CMAKE_MATCH_1})
set(within2 ${CMAKE_MATCH_2})
message(STATUS "PGL against Mesa: ${out}")
if(identical LESS 98 OR within2 LESS 99.9)
  message(FATAL_ERROR "PGL's plume differs from Mesa's: ${out}")
endif()
