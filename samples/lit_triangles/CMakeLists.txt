# The lit variant of the figure-7 benchmark (see lit_triangles.c), built against PGL and
# against Mesa from one source; bench.sh runs both in one go.
pgl_sample_pgl_executable(lit_triangles_pgl lit_triangles.c)
pgl_sample_mesa_executable(lit_triangles_mesa lit_triangles.c)
configure_file(bench.sh ${CMAKE_CURRENT_BINARY_DIR}/bench.sh COPYONLY)
