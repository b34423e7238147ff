# Test driver of one image scene (see CMakeLists.txt here). Run as
#   cmake -DNAME= -DOUT_DIR= -DREF_EXE= [-DCAND_EXE=] -DIMGCMP= [-DSCENE_ARGS=a|b]
#         [-DCOMPARE=opt|value] [-DLAUNCH=...] [-DRANKS=1|2] [-DCAND_ENVS=V=x,W=y#U=z]
#         -P run_scene.cmake
# Renders the reference (Mesa) picture, then the candidate (PGL) picture at every rank
# count, requires the candidate pictures to be byte-identical to each other, and compares
# the first with the reference through imgcmp. The environment variables
# PGL_SCENE_LAUNCH and PGL_SCENE_RANKS override LAUNCH and RANKS.
string(REPLACE "|" ";" SCENE_ARGS "${SCENE_ARGS}")
string(REPLACE "|" ";" REF_ARGS "${REF_ARGS}")
string(REPLACE "|" ";" COMPARE "${COMPARE}")
if(DEFINED ENV{PGL_SCENE_LAUNCH})
  set(LAUNCH "$ENV{PGL_SCENE_LAUNCH}")
endif()
if(DEFINED ENV{PGL_SCENE_RANKS})
  set(RANKS "$ENV{PGL_SCENE_RANKS}")
endif()
string(REGEX REPLACE "[ ,|;]+" ";" RANKS "${RANKS}")
list(FILTER RANKS EXCLUDE REGEX "^$")
if(NOT RANKS)
  set(RANKS 1)
endif()

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})

# render(<label> <png> <args> <command...>): runs one side, which must exit 0 and leave
# the PNG; args is a '|'-separated list of the scene's arguments after the PNG path.
function(render label png args)
  string(REPLACE "|" ";" args "${args}")
  execute_process(COMMAND ${ARGN} ${png} ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  file(WRITE ${png}.log "${out}${err}")
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${NAME}: ${label} failed (${rc}):\n${out}${err}")
  endif()
  if(NOT EXISTS ${png})
    message(FATAL_ERROR "${NAME}: ${label} exited 0 but wrote no ${png}:\n${out}${err}")
  endif()
endfunction()

string(REPLACE ";" "|" ref_args "${REF_ARGS}")
string(REPLACE ";" "|" cand_args "${SCENE_ARGS}")
render("Mesa reference" ${OUT_DIR}/mesa.png "${ref_args}" ${REF_EXE})
if(NOT CAND_EXE)
  message(STATUS "${NAME}: reference rendered; no candidate built, nothing compared")
  return()
endif()

if(NOT EXISTS ${CAND_EXE})
  message(FATAL_ERROR "${NAME}: the PGL-side program is missing")
endif()

# Variants: '#'-separated sets of environment settings (',' between variables), each
# run at every rank count; "default" is none.
if(NOT CAND_ENVS)
  set(CAND_ENVS default)
endif()
string(REPLACE "#" ";" CAND_ENVS "${CAND_ENVS}")
set(runs "")
foreach(variant ${CAND_ENVS})
  foreach(n ${RANKS})
    list(APPEND runs "${n}@${variant}")
  endforeach()
endforeach()

set(first "")
foreach(run ${runs})
  string(REGEX REPLACE "@.*" "" n "${run}")
  string(REGEX REPLACE "^[0-9]+@" "" variant "${run}")
  if("${LAUNCH}" STREQUAL "")
    if(NOT n EQUAL 1)
      message(FATAL_ERROR "${NAME}: ${n} ranks asked for but PGL_SCENE_LAUNCH is empty")
    endif()
    set(cmd ${CAND_EXE})
  else()
    separate_arguments(cmd UNIX_COMMAND "${LAUNCH}")
    list(FIND cmd N at)
    if(at EQUAL -1)
      list(APPEND cmd ${n})
    else()
      list(REMOVE_AT cmd ${at})
      list(INSERT cmd ${at} ${n})
    endif()
    list(APPEND cmd ${CAND_EXE})
  endif()
  if(NOT variant STREQUAL "default")
    # Settings of PGL's own (message length, row ownership...): the picture must not
    # depend on them, which the byte-identity check across runs below verifies.
    string(REPLACE "," ";" env "${variant}")
    set(cmd ${CMAKE_COMMAND} -E env ${env} ${cmd})
  endif()
  string(MAKE_C_IDENTIFIER "${variant}" tag)
  set(png ${OUT_DIR}/pgl-np${n}-${tag}.png)
  render("PGL at ${n} rank(s), ${variant}" ${png} "${cand_args}" ${cmd})

  # Every rank ran the whole program and saved its own buffer. A scene is a serial
  # program, so PGL runs it with replicated streams, and then every rank's buffer holds
  # the image (docs/parallel.md): any other rank's picture must be rank 0's, byte for byte.
  file(GLOB others ${png}.rank*)
  foreach(o ${others})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${png} ${o} RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      message(FATAL_ERROR "${NAME}: ${o} differs from rank 0's buffer")
    endif()
  endforeach()

  if("${first}" STREQUAL "")
    set(first ${png})
  else()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${first} ${png} RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      execute_process(COMMAND ${IMGCMP} --name ${NAME}.np${n}-vs-first --out-dir ${OUT_DIR} ${first} ${png})
      message(FATAL_ERROR "${NAME}: PGL picture at ${n} ranks (${variant}) is not byte-identical to ${first}")
    endif()
  endif()
endforeach()

execute_process(COMMAND ${IMGCMP} --name ${NAME} --out-dir ${OUT_DIR} ${COMPARE}
                        ${OUT_DIR}/mesa.png ${first}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME}: PGL differs from Mesa beyond the thresholds; see ${OUT_DIR}")
endif()
