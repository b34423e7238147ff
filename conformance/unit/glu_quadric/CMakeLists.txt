# Tests of GLU's quadrics (src/glu/quadric*.c) and 3D mipmap builders (mipmap3d.c)
# against Mesa's libGLU at test time, both running on a GL the test itself provides.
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

  # The 3D mipmap builders against Mesa's GLU on a GL without 3D textures (the test is
  # that GL); PGL's image code compiled in under other names.
  add_library(glu_mipmap3d_pgl_side OBJECT ${PGL_SRC}/glu/mipmap.c ${PGL_SRC}/glu/mipmap3d.c)
  target_include_directories(glu_mipmap3d_pgl_side PRIVATE ${PGL_SRC})
  target_compile_options(glu_mipmap3d_pgl_side PRIVATE
    -include ${CMAKE_CURRENT_SOURCE_DIR}/pgl_side_names.h)
  add_executable(test_glu_mipmap3d_mesa test_glu_mipmap3d_mesa.c
    $<TARGET_OBJECTS:glu_mipmap3d_pgl_side>)
  target_include_directories(test_glu_mipmap3d_mesa PRIVATE
    ${PROJECT_SOURCE_DIR}/conformance/unit/geometry)
  target_link_libraries(test_glu_mipmap3d_mesa PRIVATE ${PGL_REF_GLU_STATIC} m)
  add_test(NAME glu_quadric.test_glu_mipmap3d_mesa COMMAND test_glu_mipmap3d_mesa)
  set_tests_properties(glu_quadric.test_glu_mipmap3d_mesa PROPERTIES LABELS unit)
else()
  message(STATUS "glu_quadric: static libGLU not found, its Mesa comparisons skipped")
endif()
