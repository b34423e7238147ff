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

# Hostile pixel rectangles and bitmaps (issue 16): a billion-pixel glDrawPixels, hostile
# zooms, positions and glCopyPixels rectangles.
add_executable(robust_hostile_pixels hostile_pixels.c)
target_link_libraries(robust_hostile_pixels PRIVATE pgl m)
add_test(NAME robust.hostile_pixels COMMAND robust_hostile_pixels)
set_tests_properties(robust.hostile_pixels PROPERTIES LABELS robustness TIMEOUT 300)
