# Unit tests of the pure geometry modules: matrices (src/math), clipping
# (src/geometry/clip.c) and the GLU viewing functions (src/glu). The modules are compiled
# straight into each test, so the tests need nothing else of the library.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)

function(pgl_geometry_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PGL_SRC}
    ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE m)
  add_test(NAME geometry.${name} COMMAND ${name})
  set_tests_properties(geometry.${name} PROPERTIES LABELS unit)
endfunction()

pgl_geometry_test(test_matrix test_matrix.c ${PGL_SRC}/math/matrix.c)
pgl_geometry_test(test_clip test_clip.c ${PGL_SRC}/geometry/clip.c ${PGL_SRC}/math/matrix.c)
pgl_geometry_test(test_glu test_glu.c ${PGL_SRC}/glu/glu.c ${PGL_SRC}/math/matrix.c)
# Polygon offset and the stipples (issue 15).
pgl_geometry_test(test_rastops test_rastops.c ${PGL_SRC}/geometry/rastops.c
  ${PGL_SRC}/raster/fill.c ${PGL_SRC}/raster/triangle.c ${PGL_SRC}/raster/smooth_area.c
  ${PGL_SRC}/raster/smooth.c)

# Bit-exactness against the reference itself: Mesa's matrix stack (through OSMesa) and
# the system's SGI GLU, when both are installed. Built against the system headers only,
# so PGL's own GL headers play no part; PGL's GLU is compiled in under renamed symbols.
find_library(PGL_REF_OSMESA NAMES OSMesa)
find_library(PGL_REF_GLU_STATIC NAMES libGLU.a)
find_path(PGL_REF_OSMESA_INCLUDE GL/osmesa.h)
if(PGL_REF_OSMESA AND PGL_REF_GLU_STATIC AND PGL_REF_OSMESA_INCLUDE)
  enable_language(CXX)  # the static GLU is C++ and wants its runtime
  add_executable(test_mesa_ref test_mesa_ref.c mesa_ref_glu.c ${PGL_SRC}/math/matrix.c)
  target_include_directories(test_mesa_ref PRIVATE ${PGL_SRC} ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(test_mesa_ref PROPERTIES LINKER_LANGUAGE CXX)
  target_link_libraries(test_mesa_ref PRIVATE ${PGL_REF_GLU_STATIC} ${PGL_REF_OSMESA} m)
  add_test(NAME geometry.test_mesa_ref COMMAND test_mesa_ref)
  # Mesa keeps a few allocations until exit; not ours to report under PGL_SANITIZE.
  # .ci/run's LSAN_OPTIONS ask for slow unwinding on every malloc, which deadlocks in
  # libgcc's unwinder once Mesa's llvmpipe threads run (reproduced: every run hangs); with
  # leak reports off here, fast unwinding is all that is needed.
  set_tests_properties(geometry.test_mesa_ref PROPERTIES LABELS unit
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LSAN_OPTIONS=fast_unwind_on_malloc=1")
else()
  message(STATUS "geometry: OSMesa or static libGLU not found, test_mesa_ref skipped")
endif()

# The evaluators' arithmetic against Mesa's feedback (issue 16), when OSMesa is there.
if(PGL_REF_OSMESA AND PGL_REF_OSMESA_INCLUDE)
  add_executable(test_eval_mesa test_eval_mesa.c ${PGL_SRC}/geometry/eval.c)
  target_include_directories(test_eval_mesa PRIVATE ${PGL_SRC} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_eval_mesa PRIVATE ${PGL_REF_OSMESA} m)
  add_test(NAME geometry.test_eval_mesa COMMAND test_eval_mesa)
  set_tests_properties(geometry.test_eval_mesa PROPERTIES LABELS unit
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LSAN_OPTIONS=fast_unwind_on_malloc=1")
endif()
