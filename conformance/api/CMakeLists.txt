# The entry table (src/api/entries.def) against what it must agree with: the headers,
# the library's exports, Mesa's GL 1.1, GLU and OSMesa, and OSMesaGetProcAddress.
add_test(NAME api.table
  COMMAND ${CMAKE_COMMAND}
    -DTABLE=${PROJECT_SOURCE_DIR}/src/api/entries.def
    -DHEADERS=${PROJECT_SOURCE_DIR}/include/GL
    -DLIBRARY=$<TARGET_FILE:pgl>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/table_test.cmake)
set_tests_properties(api.table PROPERTIES LABELS api TIMEOUT 60)

add_executable(api_proc_address proc_address.c)
target_include_directories(api_proc_address PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(api_proc_address PRIVATE pgl ${CMAKE_DL_LIBS})
add_test(NAME api.proc_address COMMAND api_proc_address)
set_tests_properties(api.proc_address PROPERTIES LABELS api TIMEOUT 60)

# The debug channel: the reports through pglLastMessage and the callback, then the same
# program with PGL_DEBUG=1, whose stderr must carry the reports with the rank.
add_executable(api_debug debug.c)
target_link_libraries(api_debug PRIVATE pgl ${CMAKE_DL_LIBS})
add_test(NAME api.debug COMMAND api_debug)
add_test(NAME api.debug_print COMMAND api_debug)
set_tests_properties(api.debug PROPERTIES LABELS api TIMEOUT 60
  FAIL_REGULAR_EXPRESSION "PGL debug|FAIL")
set_tests_properties(api.debug_print PROPERTIES LABELS api TIMEOUT 60
  ENVIRONMENT PGL_DEBUG=1
  PASS_REGULAR_EXPRESSION "PGL debug, rank 0: glMatrixMode: GL_INVALID_ENUM: mode is not[^\n]*\n.*all checks passed")

# OSMesaCreateContextAttribs where PGL differs from Mesa by design (the rest is the
# osmesa_attribs probe, against Mesa).
add_executable(api_osmesa_attribs osmesa_attribs.c)
target_link_libraries(api_osmesa_attribs PRIVATE pgl)
add_test(NAME api.osmesa_attribs COMMAND api_osmesa_attribs)
set_tests_properties(api.osmesa_attribs PROPERTIES LABELS api TIMEOUT 60)

# The cases of docs/differences.md that no other test holds.
add_executable(api_differences differences.c)
target_link_libraries(api_differences PRIVATE pgl)
target_link_libraries(api_differences PRIVATE m)  # GLU checks (issue 16)
add_test(NAME api.differences COMMAND api_differences)
set_tests_properties(api.differences PROPERTIES LABELS api TIMEOUT 60)
