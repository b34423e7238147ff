# triangles: Crockett 1994's figure-7 benchmark, one source built against PGL
# (triangles_pgl) and against Mesa's OSMesa (triangles_mesa); bench.sh runs both and
# pixel_share compares their pictures.
pgl_sample_pgl_executable(triangles_pgl triangles.c)

pgl_sample_mesa_executable(triangles_mesa triangles.c)

add_executable(pixel_share pixel_share.c)
target_link_libraries(pixel_share PRIVATE PNG::PNG)

# The driver, next to the programs it runs, so that it needs no arguments there.
configure_file(bench.sh ${CMAKE_CURRENT_BINARY_DIR}/bench.sh COPYONLY)

# Smoke test only: a tiny scene runs and writes a non-empty PNG; no timing is checked.
pgl_sample_smoke_test(sample.triangles OUTPUT triangles_smoke.png
  COMMAND $<TARGET_FILE:triangles_pgl> --size 64 --count 1000 --frames 1
          --out triangles_smoke.png)
