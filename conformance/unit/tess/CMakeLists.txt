# The GLU tessellator (src/glu/tess*.c) against Mesa's libGLU: both run in one process on
# the same contours (PGL's copy compiled in under other names), and what their callbacks
# receive is compared at test time: covered region, orientation, COMBINE calls, edge
# flags, boundary loops, errors and properties.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)

find_library(PGL_REF_OSMESA NAMES OSMesa)
find_library(PGL_REF_GLU_STATIC NAMES libGLU.a)
if(PGL_REF_OSMESA AND PGL_REF_GLU_STATIC)
  enable_language(CXX)  # the static GLU is C++ and wants its runtime
  add_executable(test_tess_mesa test_tess_mesa.c pgl_side_tess.c)
  target_include_directories(test_tess_mesa PRIVATE ${PGL_SRC}
    ${PROJECT_SOURCE_DIR}/conformance/unit/geometry)
  set_target_properties(test_tess_mesa PROPERTIES LINKER_LANGUAGE CXX)
  target_link_libraries(test_tess_mesa PRIVATE ${PGL_REF_GLU_STATIC} ${PGL_REF_OSMESA} m)
  add_test(NAME tess.test_tess_mesa COMMAND test_tess_mesa)
  set_tests_properties(tess.test_tess_mesa PROPERTIES LABELS unit)
else()
  message(STATUS "tess: OSMesa or static libGLU not found, test_tess_mesa skipped")
endif()
