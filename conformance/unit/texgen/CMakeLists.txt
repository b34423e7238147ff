# Tests of texture coordinate generation (src/geometry/texgen.c): the specification's
# formulas in double precision, and Mesa's generated coordinates read back through
# feedback mode at test time. The module is pure, so it is compiled straight in.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)

add_executable(test_texgen test_texgen.c ${PGL_SRC}/geometry/texgen.c ${PGL_SRC}/math/matrix.c)
target_include_directories(test_texgen PRIVATE ${PROJECT_SOURCE_DIR}/include ${PGL_SRC}
  ${PROJECT_SOURCE_DIR}/conformance/unit/geometry)
target_link_libraries(test_texgen PRIVATE m)
add_test(NAME texgen.test_texgen COMMAND test_texgen)
set_tests_properties(texgen.test_texgen PROPERTIES LABELS unit)

# Against Mesa: built on the system headers and libOSMesa only.
find_library(PGL_REF_OSMESA NAMES OSMesa)
find_path(PGL_REF_OSMESA_INCLUDE GL/osmesa.h)
if(PGL_REF_OSMESA AND PGL_REF_OSMESA_INCLUDE)
  add_executable(test_texgen_mesa test_texgen_mesa.c ${PGL_SRC}/geometry/texgen.c
    ${PGL_SRC}/math/matrix.c)
  target_include_directories(test_texgen_mesa PRIVATE ${PGL_SRC}
    ${PROJECT_SOURCE_DIR}/conformance/unit/geometry)
  target_link_libraries(test_texgen_mesa PRIVATE ${PGL_REF_OSMESA} m)
  add_test(NAME texgen.test_texgen_mesa COMMAND test_texgen_mesa)
  # .ci/run's LSAN_OPTIONS ask for slow unwinding on every malloc, which deadlocks in
  # libgcc's unwinder once Mesa's llvmpipe threads run (reproduced: every run hangs); with
  # leak reports off here, fast unwinding is all that is needed.
  set_tests_properties(texgen.test_texgen_mesa PROPERTIES LABELS unit
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LSAN_OPTIONS=fast_unwind_on_malloc=1")
else()
  message(STATUS "texgen: OSMesa not found, test_texgen_mesa skipped")
endif()
