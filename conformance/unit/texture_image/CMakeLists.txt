# test_texture_image: the texel conversions of src/texture (format.c, unpack.c,
# readback.c) against Mesa 22's glTexImage2D and glGetTexImage. One driver (cases.c)
# runs every internal format x format x type x pixel-store case through two programs:
# texture_image_mesa, linked with the system's libOSMesa and headers, and
# texture_image_pgl, linked with pgl_core and no GL context. The test requires the
# same text from both (conformance/probes/run_probe.cmake); on a mismatch both outputs
# and a diff are left in <build>/conformance/unit/texture_image/out/.
find_library(PGL_MESA_OSMESA_LIBRARY OSMesa)
if(NOT PGL_MESA_OSMESA_LIBRARY)
  message(STATUS "texture_image: no system OSMesa, test_texture_image not built")
  return()
endif()

add_executable(texture_image_mesa mesa_side.c cases.c)
target_link_libraries(texture_image_mesa PRIVATE ${PGL_MESA_OSMESA_LIBRARY} m)
# Mesa as installed is the reference, not the sanitized build under test.
if(PGL_SANITIZE)
  target_compile_options(texture_image_mesa PRIVATE -fno-sanitize=all)
  target_link_options(texture_image_mesa PRIVATE -fno-sanitize=all)
endif()

add_executable(texture_image_pgl pgl_side.c cases.c)
target_link_libraries(texture_image_pgl PRIVATE pgl_core)

add_test(NAME texture_image.test_texture_image
  COMMAND ${CMAKE_COMMAND} -DNAME=texture_image -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out
          -DREF_EXE=$<TARGET_FILE:texture_image_mesa> -DCAND_EXE=$<TARGET_FILE:texture_image_pgl>
          -P ${PROJECT_SOURCE_DIR}/conformance/probes/run_probe.cmake)
set_tests_properties(texture_image.test_texture_image PROPERTIES LABELS unit TIMEOUT 120)
