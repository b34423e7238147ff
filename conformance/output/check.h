/* The checks of the two output tests (output_test.c, test_output_units.c): CHECK
 * reports a failed condition with its file, line and a printf-style message, counts it
 * in failures and carries on, so that one run names every broken property; each test
 * decides its exit status from failures. */
#ifndef PGL_TEST_OUTPUT_CHECK_H
#define PGL_TEST_OUTPUT_CHECK_H

#include <stdio.h>

static int failures;

#define CHECK(cond, ...)                                   \
    do {                                                   \
        if (!(cond)) {                                     \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                  \
            fputc('\n', stderr);                           \
            failures++;                                    \
        }                                                  \
    } while (0)

#endif
