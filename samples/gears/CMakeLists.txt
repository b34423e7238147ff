# gears: the classic lit GL 1.x gears demo, one source built against PGL (gears_pgl) and
# against Mesa's OSMesa (gears_mesa), so that samples/bench can time both alike.
pgl_sample_pgl_executable(gears_pgl gears.c)
pgl_sample_mesa_executable(gears_mesa gears.c)

# Smoke test only: a few small frames, every one written, a non-empty last picture.
pgl_sample_smoke_test(sample.gears OUTPUT gears_last.png
  COMMAND $<TARGET_FILE:gears_pgl> --size 96 --frames 3 --every frame_
          --out gears_last.png --report)
