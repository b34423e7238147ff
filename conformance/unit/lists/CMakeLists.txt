# Unit tests of display-list replay (src/record/list*.c, src/api/state_call.c), against
# the static library so that they can read the context's test hooks.
add_executable(test_list_replay test_list_replay.c)
target_link_libraries(test_list_replay PRIVATE pgl_core)
add_test(NAME unit.list_replay COMMAND test_list_replay)
set_tests_properties(unit.list_replay PROPERTIES LABELS unit TIMEOUT 60
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The replay benchmark (plain GL + OSMesa; see its header), and a short run of it so
# that it keeps working.
add_executable(list_replay_bench list_replay_bench.c)
target_link_libraries(list_replay_bench PRIVATE pgl)
add_test(NAME unit.list_replay_bench COMMAND list_replay_bench 960 3)
set_tests_properties(unit.list_replay_bench PROPERTIES LABELS unit TIMEOUT 60
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
