# Tests of GLU's quadrics and small functions (src/glu/quadric*.c, glu_misc.c) against
# Mesa's libGLU at test time: both draw into the test's recording GL, call for call.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)

find_library(PGL_REF_GLU_STATIC NAMES libGLU.a)
if(PGL_REF_GLU_STATIC)
  # PGL's side: its sources as they are, their entry points renamed (pgl_side_names.h).
  set(pgl_side ${PGL_SRC}/glu/quadric.c ${PGL_SRC}/glu/quadric_sphere.c
    ${PGL_SRC}/glu/quadric_cylinder.c ${PGL_SRC}/glu/quadric_disk.c)
  add_library(glu_quadric_pgl_side OBJECT ${pgl_side})
  target_include_directories(glu_quadric_pgl_side PRIVATE ${PGL_SRC})
  target_compile_options(glu_quadric_pgl_side PRIVATE
    -include ${CMAKE_CURRENT_SOURCE_DIR}/pgl_side_names.h)
  add_executable(test_glu_quadric_mesa test_glu_quadric_mesa.c
    $<TARGET_OBJECTS:glu_quadric_pgl_side>)
  target_include_directories(test_glu_quadric_mesa PRIVATE ${PGL_SRC}
    ${PROJECT_SOURCE_DIR}/conformance/unit/geometry)
  # Only the static GLU's C members are pulled in (quadrics, projection, registry): no
  # C++ runtime and no GL library are needed.
  target_link_libraries(test_glu_quadric_mesa PRIVATE ${PGL_REF_GLU_STATIC} m)
  add_test(NAME glu_quadric.test_glu_quadric_mesa COMMAND test_glu_quadric_mesa)
  set_tests_properties(glu_quadric.test_glu_quadric_mesa PROPERTIES LABELS unit)
else()
  message(STATUS "glu_quadric: static libGLU not found, test_glu_quadric_mesa skipped")
endif()
