# spin: the interactive sample (a scene turned and zoomed from pgl-view) and the
# stream's speed benchmark (bench.sh: frames per second delivered to a viewer, bytes per
# frame, per codec; codec_bench: the codecs against zlib and LZ4 on recorded frames).
pgl_sample_pgl_executable(spin spin.c)

add_executable(codec_bench codec_bench.c)
target_link_libraries(codec_bench PRIVATE pgl_wire)

configure_file(bench.sh ${CMAKE_CURRENT_BINARY_DIR}/bench.sh COPYONLY)

# Smoke test only: a few frames, no viewer, a non-empty picture.
pgl_sample_smoke_test(sample.spin OUTPUT spin_smoke.ppm
  COMMAND $<TARGET_FILE:spin> --size 64 48 --frames 3 --ppm spin_smoke.ppm)
