# The install test: `cmake --install` into a scratch prefix, then build an unchanged
# OSMesa program against the installed PGL twice, once with pkg-config exactly as the
# README says, once with find_package(PGL), and run both.
set(_extra "")
if(PGL_SANITIZE)
  set(_extra "-fsanitize=address,undefined")
endif()
add_test(NAME install.consumers
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DC_COMPILER=${CMAKE_C_COMPILER}
    "-DEXTRA_FLAGS=${_extra}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install.consumers PROPERTIES LABELS install TIMEOUT 300)
