# Parallel tests: SPMD programs that call MPI themselves (partitioned streams, disagreeing
# cooperative state, edge cases of the decomposition, split communicators), and unit
# tests of the exchange's message checker. The image scenes at 1-4 ranks live in
# conformance/scenes; these cover what a program that never calls MPI cannot reach.
#
# Every test is labelled "parallel" and has a timeout: a hang is a failure, not a stall.

# As root, Open MPI's mpiexec refuses to start unless told (scripts/mpi-env.sh exports
# the same); yield_when_idle keeps oversubscribed ranks from spinning on two cores.
set(PGL_PARALLEL_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_mpi_yield_when_idle=1 OMPI_MCA_mca_base_component_disable_dlclose=1)

add_library(pgl_par_common STATIC par.c)
target_link_libraries(pgl_par_common PUBLIC pgl MPI::MPI_C)

function(pgl_parallel_program name)
  add_executable(par_${name} ${name}.c)
  target_link_libraries(par_${name} PRIVATE pgl_par_common pgl MPI::MPI_C)
endfunction()

# pgl_parallel_test(<test name> <ranks> <program> <arguments>... [TIMEOUT s])
function(pgl_parallel_test test np program)
  cmake_parse_arguments(T "" "TIMEOUT" "ENV" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  if(PGL_SANITIZE)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 4")
  endif()
  add_test(NAME parallel.${test}
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:par_${program}>
            ${T_UNPARSED_ARGUMENTS})
  set_tests_properties(parallel.${test} PROPERTIES LABELS parallel TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "${PGL_PARALLEL_ENV};${T_ENV}")
endfunction()

# pgl_parallel_compare(<test name> <program> <mode> <run>...): see run_compare.cmake.
function(pgl_parallel_compare test program mode)
  string(REPLACE ";" "#" runs "${ARGN}")
  add_test(NAME parallel.${test}
    COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DEXE=$<TARGET_FILE:par_${program}>
            -DMODE=${mode} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/${test} "-DRUNS=${runs}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compare.cmake)
  # Each run starts MPI afresh: seconds apiece under the sanitizers.
  set(timeout 120)
  if(PGL_SANITIZE)
    set(timeout 480)
  endif()
  set_tests_properties(parallel.${test} PROPERTIES LABELS parallel TIMEOUT ${timeout}
    ENVIRONMENT "${PGL_PARALLEL_ENV}")
endfunction()

pgl_parallel_program(partitioned)
# The one-rank run draws everything; the others split it, at several rank counts, run
# twice at 3 ranks, and under exchange settings that change message timing and routing.
pgl_parallel_compare(partitioned_split partitioned split
  1 3 3,PGL_MESSAGE_SPANS=1 2,PGL_ROWS=strips 4,PGL_EXCHANGE_BYTES=4096
  3,PGL_TRANSPORT=messages 2,PGL_TRANSPORT=messages,PGL_MESSAGE_SPANS=1)
# Ties resolve by the documented interleaving (checked in the program); the same bytes
# every run, whatever the message timing.
pgl_parallel_compare(partitioned_ties partitioned ties
  3 3,PGL_MESSAGE_SPANS=1 3,PGL_ROWS=strips,PGL_MESSAGE_SPANS=2 3,PGL_TRANSPORT=messages)

# Blending with partitioned streams: the picture the documented interleaving gives,
# whatever the message timing, routing or transport, run after run (issue 15).
pgl_parallel_program(partitioned_blend)
pgl_parallel_compare(partitioned_blend_3 partitioned_blend blend
  3 3,PGL_MESSAGE_SPANS=1 3,PGL_ROWS=strips,PGL_MESSAGE_SPANS=2 3,PGL_TRANSPORT=messages
  3,PGL_EXCHANGE_BYTES=4096,PGL_TRANSPORT=messages,PGL_MESSAGE_SPANS=1)
pgl_parallel_compare(partitioned_blend_2 partitioned_blend blend
  2 2,PGL_ROWS=strips 2,PGL_TRANSPORT=messages)

pgl_parallel_program(disagree)
pgl_parallel_test(disagree_2 2 disagree TIMEOUT 30)
pgl_parallel_test(disagree_3 3 disagree TIMEOUT 30)

# OSMesaMakeCurrent ends a frame that only some ranks drew in, on every rank.
pgl_parallel_program(rebind)
pgl_parallel_test(rebind_2 2 rebind TIMEOUT 30)
pgl_parallel_test(rebind_3 3 rebind TIMEOUT 30)

# The exchange's message checker: malformed headers and a seeded mutation loop.
add_executable(par_divisor divisor.c)
target_link_libraries(par_divisor PRIVATE pgl_core)
add_test(NAME parallel.divisor COMMAND par_divisor)
set_tests_properties(parallel.divisor PROPERTIES LABELS "parallel;unit" TIMEOUT 60)

add_executable(par_msgcheck msgcheck.c)
target_link_libraries(par_msgcheck PRIVATE pgl_core)
add_test(NAME parallel.msgcheck COMMAND par_msgcheck 300000)
set_tests_properties(parallel.msgcheck PROPERTIES LABELS "parallel;unit" TIMEOUT 60)

# Edge cases, all in one run per rank count: 4 ranks put more ranks than rows in the
# 7x2 window, 3 ranks in the 1x1 window (and 2x7 in strips of 3 rows).
pgl_parallel_program(edges)
pgl_parallel_test(edges_3 3 edges all TIMEOUT 90)
pgl_parallel_test(edges_4 4 edges all TIMEOUT 90)
pgl_parallel_test(edges_split 4 edges split TIMEOUT 30)
pgl_parallel_test(edges_messages_4 4 edges all TIMEOUT 90 ENV PGL_TRANSPORT=messages)

# Two-step routing (src/exchange/relay.c). The grid's routes and the exchange's sizes for
# 1 to 150 ranks, without MPI:
add_executable(par_routes routes.c)
target_link_libraries(par_routes PRIVATE pgl_core)
add_test(NAME parallel.routes COMMAND par_routes)
set_tests_properties(parallel.routes PROPERTIES LABELS "parallel;unit" TIMEOUT 60)
# The exchange alone under real ranks, direct (over shared memory and over messages) and
# two-step in each run: every span once,
# in key order, to its owner; O(sqrt p) partners. 5 ranks make a short last row (3 + 2),
# 7 a last row of one, 9 a full 3 x 3 grid; one-span messages and the smallest cap
# stress credits and forwarding.
add_executable(par_exchange_order exchange_order.c)
target_link_libraries(par_exchange_order PRIVATE pgl_core MPI::MPI_C)
set(PGL_ORDER_SCENARIOS_5 spread one_owner empty tiny strips)
set(PGL_ORDER_SCENARIOS_7 spread empty tiny)
set(PGL_ORDER_SCENARIOS_9 one_owner strips)
foreach(np 5 7 9)
  add_test(NAME parallel.exchange_order_${np}
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:par_exchange_order>
            1 4096 ${PGL_ORDER_SCENARIOS_${np}})
  # One-span messages between 9 oversubscribed ranks take long on a loaded machine.
  set(timeout 150)
  if(PGL_SANITIZE)
    set(timeout 600)
  endif()
  set_tests_properties(parallel.exchange_order_${np} PROPERTIES LABELS parallel
    TIMEOUT ${timeout} ENVIRONMENT "${PGL_PARALLEL_ENV}")
endforeach()
# The shared-memory exchange against a rank that publishes an impossible queue position.
add_executable(par_shm_hostile shm_hostile.c)
target_link_libraries(par_shm_hostile PRIVATE pgl_core MPI::MPI_C)
add_test(NAME parallel.shm_hostile
  COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:par_shm_hostile>)
set_tests_properties(parallel.shm_hostile PROPERTIES LABELS parallel TIMEOUT 60
  ENVIRONMENT "${PGL_PARALLEL_ENV}")
# Messages as long as the cap allows and queues of a few spans: at the end of a frame a
# source still waits for room at some owners after it has told others it is done.
add_test(NAME parallel.exchange_order_3_full
  COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:par_exchange_order>
          16777216 4096 spread one_owner empty tiny strips)
set_tests_properties(parallel.exchange_order_3_full PROPERTIES LABELS parallel TIMEOUT 120
  ENVIRONMENT "${PGL_PARALLEL_ENV}")
add_test(NAME parallel.exchange_order_8_long
  COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 8 $<TARGET_FILE:par_exchange_order>
          64 65536 spread one_owner)
set_tests_properties(parallel.exchange_order_8_long PROPERTIES LABELS parallel TIMEOUT 300
  ENVIRONMENT "${PGL_PARALLEL_ENV}")
# Pictures through GL: the decomposition's edge cases (a rank with no primitives, every
# primitive on one rank's rows, more ranks than rows) with two-step routing, one-span
# messages and the smallest cap, at a short and a full grid; and partitioned streams
# giving the one-rank image's bytes through two-step routing at 5 to 8 ranks.
set(PGL_TWO_STEP_STRESS PGL_ROUTING=two-step PGL_MESSAGE_SPANS=1 PGL_EXCHANGE_BYTES=4096)
pgl_parallel_test(two_step_edges_5 5 edges empty_rank one_band tiny TIMEOUT 60
  ENV ${PGL_TWO_STEP_STRESS})
pgl_parallel_test(two_step_edges_9 9 edges empty_rank one_band tiny TIMEOUT 90
  ENV ${PGL_TWO_STEP_STRESS})
pgl_parallel_compare(two_step_partitioned partitioned split
  1 5,PGL_ROUTING=two-step,PGL_MESSAGE_SPANS=1,PGL_EXCHANGE_BYTES=4096
  8,PGL_ROUTING=two-step,PGL_ROWS=strips 6,PGL_ROUTING=two-step,PGL_MESSAGE_SPANS=2)
# A serial program calling a GL/pgl.h setter before its first OSMesaCreateContext still
# gets replicated streams: every rank's buffer holds the image.
add_executable(par_setter_first setter_first.c)
target_link_libraries(par_setter_first PRIVATE pgl)
pgl_parallel_test(setter_first 3 setter_first TIMEOUT 60)
# Out of memory at a frame end, through the test-only failing allocator
# (src/exchange/fault.h, PGL_TEST_FAIL_ALLOC=<site>:<frame>[:<rank>]): frame 2 fails on
# every rank with GL_OUT_OF_MEMORY and a message naming the failure, and frame 3 gives
# frame 1's bytes; or, where shared memory cannot be had, frame 2 falls back on messages.
# At one rank no site exists and every frame renders.
pgl_parallel_program(oom)
foreach(np 1 2 3)
  pgl_parallel_test(oom_settings_${np} ${np} oom oom 1 "comparing settings" TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=settings:2:1)
  pgl_parallel_test(oom_segments_${np} ${np} oom oom 0 "checking cooperative state"
    TIMEOUT 30 ENV PGL_TEST_FAIL_ALLOC=segments:2)
  pgl_parallel_test(oom_segment_list_${np} ${np} oom oom 1 "listing segments" TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=segment_list:2:1)
  # Shared memory set up anew (the last rank's exchange was remade), rank 0 short of
  # memory for its private queues, and no shared memory: nothing to render with.
  pgl_parallel_test(oom_shm_create_${np} ${np} oom oom 0 "message buffers" TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=shm_release:2:0,shm_create:2)
  pgl_parallel_test(oom_shm_stage_${np} ${np} oom oom 0 "message buffers" TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=shm_release:2:0,shm_stage:2:1)
endforeach()
foreach(np 2 3)
  # No shared memory (or no staging buffers), but the private queues are there: messages.
  pgl_parallel_test(oom_shm_fallback_${np} ${np} oom ok TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=shm_create:2)
  pgl_parallel_test(oom_shm_stage_fallback_${np} ${np} oom ok TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=shm_stage:2:0)
  # Short of private queues, but the shared segments replace them.
  pgl_parallel_test(oom_shm_release_${np} ${np} oom ok TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=shm_release:2:0)
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/textures.cmake)
# The stencil buffer under partitioned streams: order-dependent stencil counts follow the
# documented interleaving (checked in the program), the same bytes every run.
pgl_parallel_program(stencil_order)
pgl_parallel_compare(stencil_order stencil_order order
  3 3,PGL_MESSAGE_SPANS=1 3,PGL_ROWS=strips,PGL_MESSAGE_SPANS=2 3,PGL_TRANSPORT=messages)
pgl_parallel_compare(stencil_order_2 stencil_order order 2 2,PGL_TRANSPORT=messages)
# GLU quadrics under partitioned streams (issue 16): each rank draws its own atoms with
# its own quadric objects and display lists; the same bytes as one rank drawing them all.
pgl_parallel_program(quadrics_partitioned)
pgl_parallel_compare(quadrics_partitioned quadrics_partitioned split
  1 2 3 4 3,PGL_MESSAGE_SPANS=1 2,PGL_ROWS=strips 3,PGL_TRANSPORT=messages)

# Selection and feedback with partitioned streams (issue 16): every rank's own data,
# the merged answer on every rank against the documented order (the program makes the
# expectation under replicated streams), hits of one name drawn on several ranks.
pgl_parallel_program(select_partitioned)
target_link_libraries(par_select_partitioned PRIVATE m)
pgl_parallel_test(select_partitioned_1 1 select_partitioned 256)
pgl_parallel_test(select_partitioned_3 3 select_partitioned 256)
pgl_parallel_test(select_partitioned_4_batch2 4 select_partitioned 2)
pgl_parallel_test(select_partitioned_2_batch1 2 select_partitioned 1)

# Partitioned streams with evaluators (issue 16): every rank evaluates its own patches
# and curves with maps of its own; one rank's picture at every count and setting.
pgl_parallel_program(eval_partitioned)
pgl_parallel_compare(eval_partitioned eval_partitioned split
  1 2 3 4 3,PGL_MESSAGE_SPANS=1 2,PGL_ROWS=strips)
# Junk on the wire (issue 13): at frame 2 every rank sends the next a 1 KiB credit message
# and a 1 KiB spans message of no valid header, as a hostile or broken peer might; once
# with messages of one span (the junk larger than the receive buffer: taken off the wire
# without allocating, Open MPI's truncation error not fatal) and once of 512 (the junk
# read and refused). Frame 2 must render as if nothing had come.
foreach(np 2 3)
  pgl_parallel_test(junk_messages_small_${np} ${np} oom ok TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=junk_credit:2,junk_spans:2 PGL_TRANSPORT=messages
        PGL_MESSAGE_SPANS=1)
  pgl_parallel_test(junk_messages_${np} ${np} oom ok TIMEOUT 30
    ENV PGL_TEST_FAIL_ALLOC=junk_credit:2,junk_spans:2 PGL_TRANSPORT=messages)
endforeach()
# The accumulation buffer under partitioned streams (issue 15): glAccum applied by every
# owner to its rows in order, scissored; its memory reported; a disagreeing glAccum.
pgl_parallel_program(accum_partitioned)
pgl_parallel_test(accum_partitioned_1 1 accum_partitioned TIMEOUT 30)
pgl_parallel_test(accum_partitioned_3 3 accum_partitioned TIMEOUT 60)
pgl_parallel_test(accum_partitioned_4_strips 4 accum_partitioned TIMEOUT 60 ENV PGL_ROWS=strips)
pgl_parallel_test(accum_partitioned_2_messages 2 accum_partitioned TIMEOUT 60
                  ENV PGL_TRANSPORT=messages)
# Partitioned streams with bitmaps, pixel rectangles and glCopyPixels (issue 16): the
# one-rank run draws everything; the others split it, and must give the same bytes.
pgl_parallel_program(pixels_partitioned)
pgl_parallel_compare(pixels_partitioned pixels_partitioned split
  1 2 3 4 3,PGL_MESSAGE_SPANS=1 2,PGL_ROWS=strips 3,PGL_TRANSPORT=messages)
