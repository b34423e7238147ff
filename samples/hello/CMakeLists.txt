# hello: one plain GL + GLU + OSMesa source, built against PGL (hello_pgl, the program
# scripts/demo.sh runs) and, when the system has them, against Mesa's OSMesa and GLU
# (hello_mesa, the reference picture to hold it against).
pgl_sample_pgl_executable(hello_pgl hello.c)

pgl_sample_mesa_executable(hello_mesa hello.c)

# Smoke test only: it runs and writes a non-empty PNG. The pictures are compared by the
# conformance scenes, not here.
pgl_sample_smoke_test(sample.hello OUTPUT hello_smoke.png
  COMMAND $<TARGET_FILE:hello_pgl> hello_smoke.png 64 64)
