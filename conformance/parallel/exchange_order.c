/* The exchange on its own, under real MPI ranks: direct and two-step routing must
 * deliver every span exactly once, to the owner of its row, in the order the owner's
 * merge promises (exchange/exchange.h), whatever the traffic pattern:
 *
 *   spread     every source sends to rows all over the frame
 *   one_owner  every span goes to rank 0's rows
 *   empty      every third rank produces nothing
 *   tiny       a frame of 2 rows: most ranks own no row at all
 *
 * Each source emits primitives with keys (segment, k * p + rank + 1), a new segment
 * every 37 primitives, and a few spans per primitive from a generator every rank can
 * replay, so each owner knows exactly what it must receive. A span carries its source
 * in x and its number among that source's spans for this owner in n: the owner checks
 * that per-source numbers arrive in sequence (nothing lost, doubled or reordered), that
 * keys never decrease, that segment events come between the keys they separate, and
 * the totals. Two-step routing must also keep to O(sqrt p) partners and to the memory
 * cap. Direct routing runs over each transport: shared memory (all ranks are on this
 * machine, so it must be in use) and messages. Arguments: a message length, a memory cap
 * in bytes, the scenarios. */
#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "exchange/exchange.h"
#include "exchange/route.h"

static int rank, size, failures;

#define CHECK(ok, ...)                                            \
    do {                                                          \
        if (!(ok)) {                                              \
            failures++;                                           \
            if (failures < 20) {                                  \
                fprintf(stderr, "rank %d: %s:%d: ", rank, __FILE__, __LINE__); \
                fprintf(stderr, __VA_ARGS__);                     \
                fputc('\n', stderr);                              \
            }                                                     \
        }                                                         \
    } while (0)

enum { PRIMS = 100, SEGMENT_EVERY = 37 };

typedef struct scenario {
    const char *name;
    int height;
    int ownership;
} scenario;

/* The spans source s emits for primitive k: up to 4 rows (none on an empty rank). */
static int spans_of(const scenario *sc, int s, int k, int32_t rows[4])
{
    if (strcmp(sc->name, "empty") == 0 && s % 3 == 1)
        return 0;
    uint64_t h = (uint64_t)(s + 1) * 0x9E3779B97F4A7C15ull ^
                 (uint64_t)(k + 1) * 0xC2B2AE3D27D4EB4Full;
    h ^= h >> 29;
    int n = (int)(h % 5);
    for (int i = 0; i < n; i++) {
        h = h * 6364136223846793005ull + 1442695040888963407ull;
        int32_t y = (int32_t)((h >> 33) % (uint64_t)sc->height);
        if (strcmp(sc->name, "one_owner") == 0)
            y = sc->ownership == PGL_ROWS_STRIPS ? 0 : (y / size) * size; /* rank 0's rows */
        rows[i] = y;
    }
    return n;
}

static uint32_t segment_of(int k)
{
    return (uint32_t)(k / SEGMENT_EVERY);
}

typedef struct owner_state {
    const pgl_exchange *x;
    uint64_t last_key;
    uint32_t applied_segment;
    int32_t *next_n;            /* per source: the number expected next */
    uint64_t received;
} owner_state;

static void on_span(owner_state *o, const pgl_span *s);

static void on_apply(void *user, const pgl_span *spans, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++)
        on_span(user, &spans[i]);
}

static void on_span(owner_state *o, const pgl_span *s)
{
    uint64_t key = ((uint64_t)s->segment << 32) | s->order;
    CHECK(key >= o->last_key, "key (%u, %u) after a larger one", s->segment, s->order);
    o->last_key = key;
    CHECK(s->segment == o->applied_segment, "span of segment %u applied in segment %u",
          s->segment, o->applied_segment);
    CHECK(pgl_exchange_owner(o->x, s->y) == rank, "row %d is not ours", s->y);
    CHECK(s->x >= 0 && s->x < size, "source %d", s->x);
    if (s->x >= 0 && s->x < size) {
        CHECK(s->n == o->next_n[s->x], "from %d: span %d where %d was due", s->x, s->n,
              o->next_n[s->x]);
        o->next_n[s->x] = s->n + 1;
    }
    o->received++;
}

static void on_event(void *user, uint32_t segment)
{
    owner_state *o = user;
    CHECK(segment == o->applied_segment + 1, "event %u after segment %u", segment,
          o->applied_segment);
    o->applied_segment = segment;
}

static void run(const scenario *sc, int routing, int transport, int message_spans, size_t cap)
{
    pgl_exchange_config cfg = {rank, size, sc->height, sc->ownership, message_spans, cap,
                               routing, transport, 0};
    pgl_exchange *x = pgl_exchange_create(&cfg);
    CHECK(x != NULL, "exchange not made");
    if (!x)
        return;
    const int two_step = routing == PGL_ROUTE_TWO_STEP && size > 3;
    CHECK(pgl_exchange_two_step(x) == two_step, "two-step in use: %d", pgl_exchange_two_step(x));
    if (two_step)
        CHECK(pgl_exchange_buffer_bytes(x) <= cap, "%zu bytes of buffers over a cap of %zu",
              pgl_exchange_buffer_bytes(x), cap);
    int32_t *next_n = malloc((size_t)size * sizeof *next_n);
    int32_t *sent_n = malloc((size_t)size * sizeof *sent_n);
    for (int frame = 0; frame < 2; frame++) {
        owner_state o = {x, 0, 0, next_n, 0};
        for (int s = 0; s < size; s++)
            next_n[s] = sent_n[s] = 1;
        pgl_exchange_begin_frame(x, on_apply, on_event, &o);
        const int shared = !two_step && transport == PGL_TRANSPORT_AUTO && size > 1;
        CHECK(pgl_exchange_shared(x) == shared, "shared memory in use: %d",
              pgl_exchange_shared(x));
        uint32_t segment = 0;
        for (int k = 0; k < PRIMS; k++) {
            if (segment_of(k) != segment) {
                segment = segment_of(k);
                pgl_exchange_segment(x, segment);
            }
            uint32_t order = (uint32_t)(k * size + rank + 1);
            pgl_exchange_progress(x, segment, order);
            int32_t rows[4];
            int n = spans_of(sc, rank, k, rows);
            for (int i = 0; i < n; i++) {
                int d = pgl_exchange_owner(x, rows[i]);
                pgl_span sp;
                memset(&sp, 0, sizeof sp);
                sp.y = rows[i];
                sp.x = rank;
                sp.n = sent_n[d]++;
                sp.segment = segment;
                sp.order = order;
                pgl_exchange_send(x, &sp);
            }
        }
        pgl_exchange_end_frame(x);
        /* A rank leaves the exchange once it needs nothing more, while others may still be
         * finishing: the next frame's messages must not reach them yet. The frame stage
         * has collectives between frames (the cooperative-state check); so does this. */
        MPI_Barrier(MPI_COMM_WORLD);
        /* What every source owed us. */
        uint64_t due = 0;
        for (int s = 0; s < size; s++)
            for (int k = 0; k < PRIMS; k++) {
                int32_t rows[4];
                int n = spans_of(sc, s, k, rows);
                for (int i = 0; i < n; i++)
                    due += pgl_exchange_owner(x, rows[i]) == rank;
            }
        CHECK(o.received == due, "%s: received %llu spans, %llu due", sc->name,
              (unsigned long long)o.received, (unsigned long long)due);
        CHECK(o.applied_segment == segment_of(PRIMS - 1), "%u segments applied",
              o.applied_segment);
        const pgl_exchange_stats *st = pgl_exchange_frame_stats(x);
        pgl_grid g;
        pgl_grid_init(&g, size);
        int bound = two_step ? (g.cols - 1) + (g.rows - 1) + (g.cols - 1) : size - 1;
        CHECK((int)st->partners <= bound, "%s: %u partners, at most %d", sc->name,
              st->partners, bound);
        if (frame == 0) {
            double m[2] = {(double)st->messages_sent, (double)st->partners};
            double mx[2] = {m[0], m[1]};
            MPI_Allreduce(MPI_IN_PLACE, m, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
            MPI_Allreduce(MPI_IN_PLACE, mx, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
            if (rank == 0)
                printf("%-9s %-8s p=%d L=%d: messages per rank %.1f, partners mean %.1f max %.0f\n",
                       sc->name,
                       two_step ? "two-step"
                                : (pgl_exchange_shared(x) ? "shared" : "direct"),
                       size,
                       pgl_exchange_message_spans(x), m[0] / size, m[1] / size, mx[1]);
        }
    }
    free(next_n);
    free(sent_n);
    pgl_exchange_destroy(x);
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    if (pgl_comm_init() != 0) {
        fprintf(stderr, "no communicator\n");
        return 1;
    }
    rank = pgl_comm_rank();
    size = pgl_comm_size();
    if (argc < 4) {
        fprintf(stderr, "usage: %s message_spans cap_bytes scenario...\n", argv[0]);
        return 2;
    }
    int message_spans = atoi(argv[1]);
    size_t cap = (size_t)strtoull(argv[2], NULL, 10);
    for (int a = 3; a < argc; a++) {
        scenario sc = {argv[a], 97, PGL_ROWS_INTERLEAVED};
        if (strcmp(argv[a], "tiny") == 0)
            sc.height = 2;
        else if (strcmp(argv[a], "strips") == 0)
            sc.ownership = PGL_ROWS_STRIPS;
        else if (strcmp(argv[a], "spread") != 0 && strcmp(argv[a], "one_owner") != 0 &&
                 strcmp(argv[a], "empty") != 0) {
            fprintf(stderr, "unknown scenario %s\n", argv[a]);
            return 2;
        }
        run(&sc, PGL_ROUTE_DIRECT, PGL_TRANSPORT_AUTO, message_spans, cap);
        run(&sc, PGL_ROUTE_DIRECT, PGL_TRANSPORT_MESSAGES, message_spans, cap);
        run(&sc, PGL_ROUTE_TWO_STEP, PGL_TRANSPORT_AUTO, message_spans, cap);
    }
    int total = 0;
    MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    if (rank == 0)
        printf("%s: %d failure(s) over %d rank(s)\n", total ? "FAIL" : "PASS", total, size);
    MPI_Finalize();
    return total ? 1 : 0;
}
