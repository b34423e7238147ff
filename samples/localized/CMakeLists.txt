# localized: geometry crowded into one corner of the screen (Crockett 1994's figure 5), one
# source built against PGL and against Mesa; samples/bench compares interleaved rows with
# strips on it.
pgl_sample_pgl_executable(localized_pgl localized.c)
pgl_sample_mesa_executable(localized_mesa localized.c)

# Smoke test only, one rank (no MPI launcher needed), tiny; no timing is checked.
pgl_sample_smoke_test(sample.localized OUTPUT localized_smoke.png
  COMMAND $<TARGET_FILE:localized_pgl> --size 64 --layers 2 --grid 8 --frames 1 --report
          --out localized_smoke.png)
