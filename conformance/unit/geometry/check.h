/* Minimal checking for the geometry unit tests: CHECK records a failure with its line
 * and carries on, so one run reports every broken property; main returns
 * check_result(), non-zero when anything failed (CTest then fails the test). */
#ifndef PGL_TEST_GEOMETRY_CHECK_H
#define PGL_TEST_GEOMETRY_CHECK_H

#include <stdio.h>

static int check_failures;

#define CHECK(cond, ...)                                                         \
    do {                                                                         \
        if (!(cond)) {                                                           \
            check_failures++;                                                    \
            if (check_failures <= 50) {                                          \
                fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, \
                        #cond);                                                  \
                fprintf(stderr, __VA_ARGS__);                                    \
                fputc('\n', stderr);                                             \
            }                                                                    \
        }                                                                        \
    } while (0)

static inline int check_result(const char *name)
{
    if (check_failures)
        fprintf(stderr, "%s: %d check(s) failed\n", name, check_failures);
    else
        printf("%s: all checks passed\n", name);
    return check_failures != 0;
}

/* Deterministic pseudo-random numbers (xorshift), so a failure reproduces. */
static unsigned long long check_rng_state = 0x9e3779b97f4a7c15ull;

static inline double check_rand(double lo, double hi)
{
    check_rng_state ^= check_rng_state << 13;
    check_rng_state ^= check_rng_state >> 7;
    check_rng_state ^= check_rng_state << 17;
    return lo + (hi - lo) * (double)(check_rng_state >> 11) / 9007199254740992.0;
}

#endif
