# Frames to files: PGL_OUTPUT and pglWriteFrame, PNG and PPM, decoded by libpng and compared
# with the framebuffer at 1-4 ranks under both row ownerships and both stream modes; the
# parallel write of a large frame; refused patterns and names. Plus unit tests of the
# pure parts (patterns, PNG from independent runs). Labelled "output"; about a minute in
# all on two cores.
set(PGL_OUTPUT_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_mpi_yield_when_idle=1 OMPI_MCA_mca_base_component_disable_dlclose=1)
set(PGL_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${PGL_OUTPUT_DIR}) # the programs make their own folder in it

add_executable(test_output_units test_output_units.c)
target_link_libraries(test_output_units PRIVATE pgl_core PNG::PNG)
add_test(NAME output.units COMMAND test_output_units)
set_tests_properties(output.units PROPERTIES LABELS "output;unit" TIMEOUT 60)

add_executable(output_test output_test.c)
target_link_libraries(output_test PRIVATE pgl PNG::PNG)

# pgl_output_test(<name> <ranks> <env> <arguments>...): output_test under mpirun, its
# files in out/<name>.
function(pgl_output_test name np env)
  set(dir ${PGL_OUTPUT_DIR}/${name})
  string(REPLACE "@DIR@" "${dir}" env "${env}")
  string(REPLACE "@DIR@" "${dir}" args "${ARGN}")
  add_test(NAME output.${name}
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:output_test> ${args})
  set_tests_properties(output.${name} PROPERTIES LABELS output TIMEOUT 120
    ENVIRONMENT "${PGL_OUTPUT_ENV};${env}")
endfunction()

# Every rank count with each ownership; PNG and PPM patterns, the context formats with
# and without alpha; partitioned streams too (rank 0's buffer alone receives the image).
foreach(np 1 2 3 4)
  foreach(rows interleaved strips)
    if(np EQUAL 1 AND rows STREQUAL "strips")
      continue()
    endif()
    pgl_output_test(png_${np}_${rows} ${np} "PGL_ROWS=${rows};PGL_OUTPUT=@DIR@/f%03d.png"
                    frames @DIR@ png rgba 3)
    pgl_output_test(ppm_${np}_${rows} ${np} "PGL_ROWS=${rows};PGL_OUTPUT=@DIR@/f%03d.ppm"
                    frames @DIR@ ppm rgb 2)
  endforeach()
endforeach()
# Rounds of 4 rows (PGL_OUTPUT_ROUND_BYTES): many runs per rank, a short last one.
pgl_output_test(png_3_small_rounds 3
                "PGL_OUTPUT_ROUND_BYTES=3300;PGL_OUTPUT=@DIR@/f%03d.png" frames @DIR@ png rgba 2)
pgl_output_test(ppm_3_strips_small_rounds 3
                "PGL_ROWS=strips;PGL_OUTPUT_ROUND_BYTES=3300;PGL_OUTPUT=@DIR@/f%03d.ppm"
                frames @DIR@ ppm rgb 2)
pgl_output_test(png_rgb_4_strips_one_row 4
                "PGL_ROWS=strips;PGL_OUTPUT_ROUND_BYTES=1;PGL_OUTPUT=@DIR@/f%03d.png"
                frames @DIR@ png rgb 1)
pgl_output_test(png_rgb_3 3 "PGL_OUTPUT=@DIR@/f%03d.png" frames @DIR@ png rgb 2)
pgl_output_test(png_bgra_2_strips 2 "PGL_ROWS=strips;PGL_OUTPUT=@DIR@/f%03d.png"
                frames @DIR@ png bgra 2)
pgl_output_test(png_3_partitioned 3 "PGL_STREAMS=partitioned;PGL_OUTPUT=@DIR@/f%03d.png"
                frames @DIR@ png rgba 2)

# The parallel write of a large frame, on 4 ranks and on 3 with strips (the sanitized
# build uses a smaller one: shadow memory makes gigabytes slow).
if(PGL_SANITIZE)
  set(PGL_OUTPUT_BIG 1024)
else()
  set(PGL_OUTPUT_BIG 4096)
endif()
pgl_output_test(big_4 4 "" big @DIR@ ${PGL_OUTPUT_BIG})
pgl_output_test(big_3_strips 3 "PGL_ROWS=strips" big @DIR@ ${PGL_OUTPUT_BIG})
set_tests_properties(output.big_4 output.big_3_strips PROPERTIES TIMEOUT 300)

# Refused patterns and names: GL_FALSE and a reason, never a crash.
pgl_output_test(bad_2 2 "" bad @DIR@)
# PGL_OUTPUT refused, and PGL_OUTPUT in a directory that does not exist: rank 0 says so
# once and the program runs to its end.
pgl_output_test(env_refused 2 "PGL_OUTPUT=@DIR@/f%s.png" env @DIR@ "pgl: ignoring PGL_OUTPUT=")
pgl_output_test(env_missing_dir 2 "PGL_OUTPUT=@DIR@/missing/f%03d.png" env @DIR@
                "frame 0 not written to ")

# A disk that fills up (issue 20): frames past the file-size limit are refused, said,
# and the run goes on (full_disk.c). PGL_OUTPUT writes too, and must report its failure.
add_executable(output_full_disk full_disk.c)
target_link_libraries(output_full_disk PRIVATE pgl)
foreach(np 1 2)
  set(dir ${PGL_OUTPUT_DIR}/full_disk_${np})
  file(MAKE_DIRECTORY ${dir})
  add_test(NAME output.full_disk_${np}
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:output_full_disk>
            ${dir} 100000)
  set_tests_properties(output.full_disk_${np} PROPERTIES LABELS output TIMEOUT 120
    ENVIRONMENT "${PGL_OUTPUT_ENV};PGL_OUTPUT=${dir}/auto%03d.png"
    PASS_REGULAR_EXPRESSION "PGL_OUTPUT: frame [0-9]+ not written.*the refused frame: "
    FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()
