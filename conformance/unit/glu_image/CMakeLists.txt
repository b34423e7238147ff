# Tests of GLU's image functions (src/glu/mipmap.c): the pure scaling and halving through
# pgl_core, and the whole entry points against Mesa's libGLU, both running on Mesa's GL
# in one process (PGL's copy compiled in under other names, as geometry.test_mesa_ref
# does), compared texel by texel at test time.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)

add_executable(test_glu_image test_glu_image.c pgl_side_mipmap.c)
target_include_directories(test_glu_image PRIVATE ${PGL_SRC}
  ${PROJECT_SOURCE_DIR}/conformance/unit/geometry)
target_link_libraries(test_glu_image PRIVATE pgl_core)
add_test(NAME glu_image.test_glu_image COMMAND test_glu_image)
set_tests_properties(glu_image.test_glu_image PROPERTIES LABELS unit)

find_library(PGL_REF_OSMESA NAMES OSMesa)
find_library(PGL_REF_GLU_STATIC NAMES libGLU.a)
find_path(PGL_REF_OSMESA_INCLUDE GL/osmesa.h)
if(PGL_REF_OSMESA AND PGL_REF_GLU_STATIC AND PGL_REF_OSMESA_INCLUDE)
  enable_language(CXX)  # the static GLU is C++ and wants its runtime
  add_executable(test_glu_image_mesa test_glu_image_mesa.c pgl_side_mipmap.c)
  target_include_directories(test_glu_image_mesa PRIVATE ${PGL_SRC}
    ${PROJECT_SOURCE_DIR}/conformance/unit/geometry)
  set_target_properties(test_glu_image_mesa PROPERTIES LINKER_LANGUAGE CXX)
  target_link_libraries(test_glu_image_mesa PRIVATE ${PGL_REF_GLU_STATIC} ${PGL_REF_OSMESA} m)
  add_test(NAME glu_image.test_glu_image_mesa COMMAND test_glu_image_mesa)
  # .ci/run's LSAN_OPTIONS ask for slow unwinding on every malloc, which deadlocks in
  # libgcc's unwinder once Mesa's llvmpipe threads run (reproduced: every run hangs); with
  # leak reports off here, fast unwinding is all that is needed.
  set_tests_properties(glu_image.test_glu_image_mesa PROPERTIES LABELS unit
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LSAN_OPTIONS=fast_unwind_on_malloc=1")
else()
  message(STATUS "glu_image: OSMesa or static libGLU not found, test_glu_image_mesa skipped")
endif()
