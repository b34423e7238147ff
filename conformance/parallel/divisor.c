/* Unit test of the exchange's division by a fixed divisor (src/exchange/exchange_impl.h),
 * which finds the owner of every span's row: quotient and remainder must equal C's for
 * every divisor a rank count or a strip height can be and every row, so it is checked
 * against / and % over small divisors exhaustively near their multiples, over large and
 * edge divisors, and over seeded random pairs. No MPI. */
#include <stdint.h>
#include <stdio.h>

#include "exchange/exchange_impl.h"

static long failures;

static void check(uint32_t d, uint32_t a)
{
    pgl_divisor v = pgl_divisor_make(d);
    uint32_t q = pgl_divisor_div(v, a), r = pgl_divisor_mod(v, a);
    if (q != a / d || r != a % d) {
        if (failures++ < 10)
            fprintf(stderr, "%u / %u: got %u rem %u, want %u rem %u\n", a, d, q, r, a / d,
                    a % d);
    }
}

static uint64_t rng = 0x9E3779B97F4A7C15u;
static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 16);
}

int main(void)
{
    static const uint32_t big[] = {65535,      65536,      65537,          1u << 20,
                                   16384,      16385,      0x7FFFFFFFu,    0x80000000u,
                                   0x80000001u, UINT32_MAX - 1, UINT32_MAX};
    for (uint32_t d = 1; d <= 1024; d++) {
        for (uint32_t a = 0; a < 4 * d + 64; a++)
            check(d, a);
        for (uint32_t k = 1; k < 64; k++) {
            uint32_t m = UINT32_MAX / d / 64 * k * d; /* multiples spread over the range */
            check(d, m - 1);
            check(d, m);
            check(d, m + 1);
        }
        check(d, UINT32_MAX);
        check(d, UINT32_MAX - 1);
    }
    for (size_t i = 0; i < sizeof big / sizeof big[0]; i++) {
        const uint32_t d = big[i];
        const uint32_t edges[] = {0, 1, d - 1, d, d + 1, 2 * d - 1, UINT32_MAX - 1, UINT32_MAX};
        for (size_t j = 0; j < sizeof edges / sizeof edges[0]; j++)
            check(d, edges[j]);
        for (int k = 0; k < 10000; k++)
            check(d, next());
    }
    for (int k = 0; k < 2000000; k++) {
        uint32_t d = next() >> (next() % 32);
        check(d ? d : 1, next());
    }
    if (failures) {
        fprintf(stderr, "divisor: %ld wrong results\n", failures);
        return 1;
    }
    printf("divisor: every quotient and remainder matches C's\n");
    return 0;
}
