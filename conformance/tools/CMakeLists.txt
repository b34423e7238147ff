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
set_tests_properties(tools.imgcmp_selftest PROPERTIES LABELS tools TIMEOUT 60)

# Everything on the Mesa side plus the tools, for building the harness alone while the
# library does not build: cmake --build <dir> --target pgl_conformance_references
get_property(_references GLOBAL PROPERTY PGL_CONFORMANCE_REFERENCES)
add_custom_target(pgl_conformance_references)
add_dependencies(pgl_conformance_references imgcmp imgcmp_testpng ${_references})
