# Tools of the conformance machinery: imgcmp compares a scene's Mesa and PGL pictures.
# They use only libpng, never GL, so they build whatever state the library is in.
add_executable(imgcmp imgcmp.c)
target_link_libraries(imgcmp PRIVATE PNG::PNG)

# The comparison is itself tested: a picture and deliberately damaged copies of it must
# pass and fail as the thresholds say, and a failure must leave its difference image.
add_executable(imgcmp_testpng imgcmp_testpng.c)
target_link_libraries(imgcmp_testpng PRIVATE PNG::PNG)
add_test(NAME tools.imgcmp_selftest
  COMMAND ${CMAKE_COMMAND} -DIMGCMP=$<TARGET_FILE:imgcmp> -DTESTPNG=$<TARGET_FILE:imgcmp_testpng>
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/selftest -P ${CMAKE_CURRENT_SOURCE_DIR}/imgcmp_selftest.cmake)
set_tests_properties(tools.imgcmp_selftest PROPERTIES TIMEOUT 60)

# The fixture that builds every PGL-side program of the scenes and probes (they are
# EXCLUDE_FROM_ALL there) before the first of them runs. It keeps going past programs
# that do not compile, removes stale copies first so an old binary never stands in for
# a failed build, and always succeeds: each test then fails by itself if its own
# program is missing. This folder is read after probes/ and scenes/, so the list is full.
get_property(_candidates GLOBAL PROPERTY PGL_CONFORMANCE_CANDIDATES)
if(_candidates)
  add_custom_target(pgl_conformance_candidates)
  add_dependencies(pgl_conformance_candidates ${_candidates})
  set(_stale "")
  foreach(t ${_candidates})
    list(APPEND _stale $<TARGET_FILE:${t}>)
  endforeach()
  if(CMAKE_GENERATOR MATCHES "Ninja")
    set(_keep_going -k 0)
  else()
    set(_keep_going -k)
  endif()
  string(REPLACE ";" "|" _stale "${_stale}")
  string(REPLACE ";" "|" _keep_going "${_keep_going}")
  add_test(NAME conformance.build_candidates
    COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} "-DSTALE=${_stale}"
            "-DKEEP_GOING=${_keep_going}" -DLOG=${PGL_CANDIDATE_BUILD_LOG}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/build_candidates.cmake)
  set_tests_properties(conformance.build_candidates PROPERTIES
    FIXTURES_SETUP pgl_candidates TIMEOUT 900 LABELS "scene;probe")
endif()

# Everything on the Mesa side plus the tools, for building the harness alone while the
# library does not build: cmake --build <dir> --target pgl_conformance_references
get_property(_references GLOBAL PROPERTY PGL_CONFORMANCE_REFERENCES)
add_custom_target(pgl_conformance_references)
add_dependencies(pgl_conformance_references imgcmp imgcmp_testpng ${_references})
