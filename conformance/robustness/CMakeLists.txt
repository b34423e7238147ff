# Bad input: hostile coordinates and sizes, calls without a context, OSMesa misuse. Each
# program must finish, without a sanitizer report, inside its time limit.
foreach(t hostile_geometry no_context huge_viewport)
  add_executable(robust_${t} ${t}.c)
  target_link_libraries(robust_${t} PRIVATE pgl m)
  add_test(NAME robust.${t} COMMAND robust_${t})
  set_tests_properties(robust.${t} PROPERTIES LABELS robustness TIMEOUT 120)
endforeach()
