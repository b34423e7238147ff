# Unit tests of glReadPixels' packing (src/api/pixel_pack.c): client layout, clipping
# and the component conversions, with golden values measured from Mesa 22's
# glReadPixels. The module is pure, so it is compiled straight into the test.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)

add_executable(test_pixel_pack test_pixel_pack.c ${PGL_SRC}/api/pixel_pack.c
               ${PGL_SRC}/api/pixel_pack_stencil.c)
target_include_directories(test_pixel_pack PRIVATE ${PROJECT_SOURCE_DIR}/include ${PGL_SRC})
target_link_libraries(test_pixel_pack PRIVATE m)
add_test(NAME pixels.test_pixel_pack COMMAND test_pixel_pack)
set_tests_properties(pixels.test_pixel_pack PROPERTIES LABELS unit)
