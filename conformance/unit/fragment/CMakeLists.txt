# Unit tests of the fragment stage (src/fragment): pure functions of a band of rows, a
# fragment state and a span, compiled straight into the test.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)

add_executable(test_fragment test_fragment.c ${PGL_SRC}/fragment/fragment.c
               ${PGL_SRC}/fragment/fog.c ${PGL_SRC}/fragment/stencil.c
               ${PGL_SRC}/fragment/accum.c)
target_include_directories(test_fragment PRIVATE ${PROJECT_SOURCE_DIR}/include ${PGL_SRC})
target_link_libraries(test_fragment PRIVATE m)
add_test(NAME fragment.test_fragment COMMAND test_fragment)
set_tests_properties(fragment.test_fragment PROPERTIES LABELS unit)

# The colour operations: alpha test, blending, logic op (fragment/color_ops.h).
add_executable(test_color_ops test_color_ops.c ${PGL_SRC}/fragment/fragment.c
               ${PGL_SRC}/fragment/fog.c ${PGL_SRC}/fragment/accum.c)
target_include_directories(test_color_ops PRIVATE ${PROJECT_SOURCE_DIR}/include ${PGL_SRC})
target_link_libraries(test_color_ops PRIVATE m)
add_test(NAME fragment.test_color_ops COMMAND test_color_ops)
set_tests_properties(fragment.test_color_ops PROPERTIES LABELS unit)
