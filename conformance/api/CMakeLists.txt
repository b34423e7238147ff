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
