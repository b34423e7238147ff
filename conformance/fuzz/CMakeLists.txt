# Fuzzing (libFuzzer, clang's): the codec's decoder and the stream's message reader, the
# two places that read what a socket delivers. The harnesses are built with clang
# whatever compiler builds the rest, with AddressSanitizer and UndefinedBehaviorSanitizer,
# and a short bounded run of each is a test. Longer runs by hand:
#   build/.../conformance/fuzz/fuzz_reader -max_total_time=600 corpus/
find_program(PGL_CLANG NAMES clang clang-14)
if(NOT PGL_CLANG)
  message(STATUS "fuzz: no clang, the fuzz harnesses are not built")
  return()
endif()
# libFuzzer ships with clang's runtime (Debian: libclang-rt-14-dev); check that it links.
execute_process(COMMAND ${CMAKE_COMMAND} -E echo "int LLVMFuzzerTestOneInput(const char *d, unsigned long n) { (void)d; (void)n; return 0; }"
  OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/probe.c)
execute_process(COMMAND ${PGL_CLANG} -fsanitize=fuzzer ${CMAKE_CURRENT_BINARY_DIR}/probe.c
  -o ${CMAKE_CURRENT_BINARY_DIR}/probe RESULT_VARIABLE fuzz_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT fuzz_rc EQUAL 0)
  message(STATUS "fuzz: clang cannot link libFuzzer, the fuzz harnesses are not built")
  return()
endif()

file(GLOB wire ${PROJECT_SOURCE_DIR}/src/codec/*.c)
list(APPEND wire ${PROJECT_SOURCE_DIR}/src/stream/protocol.c)
foreach(h fuzz_codec fuzz_reader)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${h})
  # A small frame limit keeps each input fast; the checks do not depend on it.
  add_custom_command(OUTPUT ${out}
    COMMAND ${PGL_CLANG} -std=c11 -g -O1 -Wall -Wextra -Werror
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -DPGL_CODEC_MAX_SIDE=512 -I${PROJECT_SOURCE_DIR}/src
            ${CMAKE_CURRENT_SOURCE_DIR}/${h}.c ${wire} ${PGL_CODEC_LIBS} -o ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${h}.c ${wire}
            ${PROJECT_SOURCE_DIR}/src/codec/codec.h ${PROJECT_SOURCE_DIR}/src/stream/protocol.h
    COMMENT "libFuzzer harness ${h}")
  add_custom_target(${h}_build ALL DEPENDS ${out})
  add_test(NAME fuzz.${h} COMMAND ${out} -runs=200000 -max_total_time=20 -rss_limit_mb=1024
           -seed=1 -print_final_stats=1)
  set_tests_properties(fuzz.${h} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
