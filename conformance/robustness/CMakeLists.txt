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
