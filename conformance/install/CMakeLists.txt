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

# install.dropin: the install leaves the system's headers first (PGL's are under
# include/pgl), and a binary built against Mesa (-lOSMesa -lGLU) runs unchanged on PGL
# through pglrun at 1, 2 and 4 ranks, byte-identical across them and close to Mesa's
# picture of the same binary (dropin_test.cmake).
add_test(NAME install.dropin
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/dropin-work
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DMPIEXEC=${MPIEXEC_EXECUTABLE}
    -DIMGCMP=$<TARGET_FILE:imgcmp>
    "-DEXTRA_FLAGS=${_extra}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/dropin_test.cmake)
# The binary runs on Mesa under the sanitizer too: Mesa's own allocations are not PGL's
# leaks, and slow unwinding on malloc deadlocks under llvmpipe's threads.
set_tests_properties(install.dropin PROPERTIES LABELS install TIMEOUT 600
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LSAN_OPTIONS=fast_unwind_on_malloc=1")

# install.glfw: GLFW's OSMesa context back end on PGL through pglrun, under Xvfb.
find_program(PGL_XVFB_FOR_GLFW Xvfb)
find_library(PGL_GLFW_LIBRARY glfw)
if(PGL_XVFB_FOR_GLFW AND PGL_GLFW_LIBRARY)
  add_test(NAME install.glfw
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/glfw_test.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/glfw-work
            ${MPIEXEC_EXECUTABLE} ${CMAKE_C_COMPILER} "${_extra}")
  set_tests_properties(install.glfw PROPERTIES LABELS install TIMEOUT 300 RESOURCE_LOCK xvfb
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LSAN_OPTIONS=fast_unwind_on_malloc=1")
else()
  message(STATUS "install: no Xvfb or GLFW, install.glfw is not run")
endif()
