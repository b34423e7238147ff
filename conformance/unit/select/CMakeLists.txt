# Tests of the pure parts of selection and feedback (src/select/log.c, output.c): the
# log's bound by the buffer's size, what reaches the buffer, the answers and the hit
# depths. Compiled straight in. Agreement with Mesa is the probes' job
# (probe.select_hits, probe.feedback_stream).
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)
add_executable(test_select_log test_select_log.c ${PGL_SRC}/select/log.c ${PGL_SRC}/select/output.c)
target_include_directories(test_select_log PRIVATE ${PROJECT_SOURCE_DIR}/include ${PGL_SRC})
target_link_libraries(test_select_log PRIVATE m)
add_test(NAME select.test_select_log COMMAND test_select_log)
set_tests_properties(select.test_select_log PROPERTIES LABELS unit)
