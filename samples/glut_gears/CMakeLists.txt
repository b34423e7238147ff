# glut_gears: the gears through GLUT, built against PGL's GLUT and, for the benchmark
# (bench.sh), against freeglut on Mesa.
pgl_sample_pgl_executable(glut_gears glut_gears.c)
find_library(PGL_GEARS_FREEGLUT glut)
find_library(PGL_GEARS_MESA_GL GL)
if(PGL_GEARS_FREEGLUT AND PGL_GEARS_MESA_GL)
  add_executable(glut_gears_mesa glut_gears.c)
  target_link_libraries(glut_gears_mesa PRIVATE ${PGL_GEARS_FREEGLUT} ${PGL_GEARS_MESA_GL} m)
  if(PGL_SANITIZE)
    target_compile_options(glut_gears_mesa PRIVATE -fno-sanitize=all)
    target_link_options(glut_gears_mesa PRIVATE -fno-sanitize=all)
  endif()
endif()
configure_file(bench.sh ${CMAKE_CURRENT_BINARY_DIR}/bench.sh COPYONLY)

# Smoke test only: a few frames at a small size.
pgl_sample_smoke_test(sample.glut_gears OUTPUT gears_3.ppm
  COMMAND ${CMAKE_COMMAND} -E env PGL_OUTPUT=gears_%d.ppm $<TARGET_FILE:glut_gears> 5 64 48)
