# bigframe: a 16384 x 16384 frame written in parallel (PNG and PPM) and every rank's peak
# memory against docs/architecture.md, invariant 3. Run it by hand:
#   mpirun -np 4 samples/bigframe/bigframe --out /tmp
# The smoke test runs a small frame on one rank.
pgl_sample_pgl_executable(bigframe bigframe.c)
target_link_libraries(bigframe PRIVATE MPI::MPI_C)

pgl_sample_smoke_test(sample.bigframe OUTPUT bigframe.png
  COMMAND $<TARGET_FILE:bigframe> --size 256 --out .)
