/* Unit test of two-step routing's grid and sizes (src/exchange/route.h, relay.c), for
 * every rank count from 1 to 150, without MPI (creating an exchange sends nothing):
 *   - every route s -> relay -> d stays in s's row (or, from a short last row, the row
 *     above) and then in d's column, and the relay is a real rank;
 *   - every rank of a job computes the same message length (each checks what it
 *     receives against it);
 *   - the buffers an exchange allocates, forwarding queues included, stay within the
 *     cap (from 64 KiB, below which one span per queue can exceed the smallest caps). */
#include <stdio.h>
#include <stdlib.h>

#include "exchange/exchange.h"
#include "exchange/route.h"

static int failures;

#define EXPECT(cond, ...)                                   \
    do {                                                    \
        if (!(cond)) {                                      \
            if (++failures < 20) {                          \
                fprintf(stderr, "%s:%d: ", __FILE__, __LINE__); \
                fprintf(stderr, __VA_ARGS__);               \
                fputc('\n', stderr);                        \
            }                                               \
        }                                                   \
    } while (0)

static void routes(int p)
{
    pgl_grid g;
    pgl_grid_init(&g, p);
    EXPECT(g.cols * g.rows >= p && g.cols * (g.rows - 1) < p, "p=%d: grid %d x %d", p, g.rows,
           g.cols);
    EXPECT(g.cols * g.cols >= p && (g.cols - 1) * (g.cols - 1) < p, "p=%d: %d columns", p,
           g.cols);
    for (int s = 0; s < p; s++)
        for (int d = 0; d < p; d++) {
            if (s == d)
                continue;
            int m = pgl_grid_relay(&g, s, d);
            int row_ok = m / g.cols == s / g.cols ||
                         (s / g.cols == g.rows - 1 && m / g.cols == g.rows - 2);
            EXPECT(m >= 0 && m < p && m % g.cols == d % g.cols && row_ok,
                   "p=%d: %d -> %d relayed by %d", p, s, d, m);
            int first = pgl_grid_first_hop(&g, s, d), last = pgl_grid_last_hop(&g, s, d);
            EXPECT(first == (m == s ? d : m) && last == (m == s || m == d ? s : m),
                   "p=%d: %d -> %d hops %d, %d", p, s, d, first, last);
        }
}

static void sizes(int p, size_t cap, int message_spans)
{
    int L = -1;
    int ranks[3] = {0, p / 2, p - 1};
    for (int i = 0; i < 3; i++) {
        pgl_exchange_config cfg = {ranks[i], p, 1024, PGL_ROWS_INTERLEAVED, message_spans, cap,
                                   PGL_ROUTE_TWO_STEP, PGL_TRANSPORT_MESSAGES, 0};
        pgl_exchange *x = pgl_exchange_create(&cfg);
        EXPECT(x != NULL, "p=%d cap=%zu: not made", p, cap);
        if (!x)
            continue;
        EXPECT(pgl_exchange_two_step(x) == (p > 3), "p=%d: two-step %d", p,
               pgl_exchange_two_step(x));
        int l = pgl_exchange_message_spans(x);
        EXPECT(l >= 1 && l <= message_spans, "p=%d cap=%zu: message length %d", p, cap, l);
        EXPECT(L < 0 || l == L, "p=%d cap=%zu: rank %d has messages of %d spans, others %d",
               p, cap, ranks[i], l, L);
        L = l;
        /* Below some size the cap cannot be kept (each queue holds a span, each link two
         * buffers of one span, as with direct routing); 64 KiB is above it for p <= 150. */
        if (p > 3 && cap >= 65536)
            EXPECT(pgl_exchange_buffer_bytes(x) <= cap, "p=%d rank %d: %zu bytes over a cap of %zu",
                   p, ranks[i], pgl_exchange_buffer_bytes(x), cap);
        pgl_exchange_destroy(x);
    }
}

int main(void)
{
    const size_t caps[] = {4096, 65536, 1u << 20}; /* larger ones are the same shape */
    for (int p = 1; p <= 150; p++) {
        routes(p);
        for (int c = 0; c < 3; c++) {
            sizes(p, caps[c], 1);
            sizes(p, caps[c], 512);
        }
    }
    printf("%s: %d failure(s)\n", failures ? "FAIL" : "PASS", failures);
    return failures ? 1 : 0;
}
