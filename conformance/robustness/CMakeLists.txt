# Bad input: hostile coordinates and sizes, calls without a context, OSMesa misuse. Each
# program must finish, without a sanitizer report, inside its time limit.
foreach(t hostile_geometry no_context huge_viewport hostile_arrays null_pointers)
  add_executable(robust_${t} ${t}.c)
  target_link_libraries(robust_${t} PRIVATE pgl m)
endforeach()
add_test(NAME robust.hostile_geometry COMMAND robust_hostile_geometry)
add_test(NAME robust.no_context COMMAND robust_no_context)
add_test(NAME robust.hostile_arrays COMMAND robust_hostile_arrays)
add_test(NAME robust.null_pointers COMMAND robust_null_pointers)
# The 16384-pixel window in the release build; sanitized, a 4096 one (a gigabyte of
# shadowed memory takes minutes to clear).
if(PGL_SANITIZE)
  add_test(NAME robust.huge_viewport COMMAND robust_huge_viewport 4096)
else()
  add_test(NAME robust.huge_viewport COMMAND robust_huge_viewport)
endif()
set_tests_properties(robust.hostile_geometry robust.no_context robust.huge_viewport
                     robust.hostile_arrays robust.null_pointers
                     PROPERTIES LABELS robustness TIMEOUT 300)

# A crash on one rank ends the job (issue 20): a double free inside malloc, a SIGSEGV,
# abort(), each on rank 1 of a 2-rank job whose rank 0 waits in a frame end.
add_executable(robust_crash_ends crash_ends.c)
target_link_libraries(robust_crash_ends PRIVATE pgl)
foreach(how double segv abort)
  add_test(NAME robust.crash_ends_${how}
    COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DPROGRAM=$<TARGET_FILE:robust_crash_ends> -DHOW=${how}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/crash_ends.cmake)
  set_tests_properties(robust.crash_ends_${how} PROPERTIES LABELS robustness TIMEOUT 120)
endforeach()
# exit() on one rank of a program that leaves MPI to PGL: the job ends after the exiting
# rank's bounded wait (comm/exit.c), with a message naming the rank, over both transports.
foreach(transport shared messages)
  add_test(NAME robust.exit_ends_${transport}
    COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DPROGRAM=$<TARGET_FILE:robust_crash_ends> -DHOW=exit -DTRANSPORT=${transport}
            "-DEXPECT=rank 1 of 2 exited, but the other ranks did not reach their exit within 3 s"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/crash_ends.cmake)
  set_tests_properties(robust.exit_ends_${transport} PROPERTIES LABELS robustness TIMEOUT 120)
endforeach()
# Frame ends out of step between ranks: the job ends with a message saying which rank is
# in which call (comm/step.c), or, for a rank left waiting by one that exited, after the
# exiting rank's wait (comm/exit.c).
add_executable(robust_out_of_step out_of_step.c)
target_link_libraries(robust_out_of_step PRIVATE pgl)
add_test(NAME robust.out_of_step_read
  COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          -DPROGRAM=$<TARGET_FILE:robust_out_of_step> -DHOW=read
          "-DEXPECT=rank 0 is in glReadPixels \\(its frame end 2\\), rank 1 in glFinish \\(its frame end 2\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/crash_ends.cmake)
add_test(NAME robust.out_of_step_extra
  COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          -DPROGRAM=$<TARGET_FILE:robust_out_of_step> -DHOW=extra
          "-DEXPECT=rank 1 of 2 exited, but the other ranks did not reach their exit"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/crash_ends.cmake)
set_tests_properties(robust.out_of_step_read robust.out_of_step_extra
                     PROPERTIES LABELS robustness TIMEOUT 120)

# The evaluators (issue 16): NULL pointers, meshes over the whole integer range, large
# maps in a list.
add_executable(robust_eval_hostile eval_hostile.c)
target_link_libraries(robust_eval_hostile PRIVATE pgl m)
add_test(NAME robust.eval_hostile COMMAND robust_eval_hostile)
set_tests_properties(robust.eval_hostile PROPERTIES LABELS robustness TIMEOUT 300)
# OSMesaDestroyContext with a frame pending (issue 13): dropped, said, no rank waiting.
add_executable(robust_destroy_pending destroy_pending.c)
target_link_libraries(robust_destroy_pending PRIVATE pgl)
add_test(NAME robust.destroy_pending
  COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          -DPROGRAM=$<TARGET_FILE:robust_destroy_pending>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/destroy_pending.cmake)
set_tests_properties(robust.destroy_pending PROPERTIES LABELS robustness TIMEOUT 120)

# The accumulation buffer and antialiasing under hostile values (issue 15).
add_executable(robust_hostile_accum_smooth hostile_accum_smooth.c)
target_link_libraries(robust_hostile_accum_smooth PRIVATE pgl m)
add_test(NAME robust.hostile_accum_smooth COMMAND robust_hostile_accum_smooth)
set_tests_properties(robust.hostile_accum_smooth PROPERTIES LABELS robustness TIMEOUT 300)

# Hostile pixel rectangles and bitmaps (issue 16): a billion-pixel glDrawPixels, hostile
# zooms, positions and glCopyPixels rectangles.
add_executable(robust_hostile_pixels hostile_pixels.c)
target_link_libraries(robust_hostile_pixels PRIVATE pgl m)
add_test(NAME robust.hostile_pixels COMMAND robust_hostile_pixels)
set_tests_properties(robust.hostile_pixels PROPERTIES LABELS robustness TIMEOUT 300)
# A display list that calls itself twice (issue 20): 2^64 calls; with the frame's
# recording capped (PGL_STREAM_BYTES) the frame ends with GL_OUT_OF_MEMORY, no hang.
add_executable(robust_list_runaway list_runaway.c)
target_link_libraries(robust_list_runaway PRIVATE pgl)
add_test(NAME robust.list_runaway COMMAND robust_list_runaway)
set_tests_properties(robust.list_runaway PROPERTIES LABELS robustness TIMEOUT 60
                     ENVIRONMENT "PGL_STREAM_BYTES=67108864")
