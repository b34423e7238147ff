/* The shared-memory exchange against a rank that publishes nonsense (src/exchange/
 * shared.c): a peer's queue positions are input like a message and are checked.
 *
 * Rank 1 sends its spans as usual and then, before ending the frame, publishes a tail
 * far beyond the queue to rank 0. Rank 0 must say so, drop that source, and end the
 * frame (no hang, no read outside the queue: the test runs under ASan in the sanitized
 * build); every other pair of ranks must deliver every span as usual. Runs at 3 ranks
 * or more. (What a rank that published nonsense does next is its own affair: an MPI
 * program whose rank misbehaves can stall its collectives in any case.) */
#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "comm/comm.h"
#include "exchange/exchange.h"
#include "exchange/exchange_impl.h"

static int rank, size, failures;

#define CHECK(ok, ...)                                                    \
    do {                                                                  \
        if (!(ok)) {                                                      \
            failures++;                                                   \
            fprintf(stderr, "rank %d: %s:%d: ", rank, __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                                 \
            fputc('\n', stderr);                                          \
        }                                                                 \
    } while (0)

enum { HEIGHT = 60, PRIMS = 40 };

static long received[64];

static void on_apply(void *user, const pgl_span *spans, uint32_t n)
{
    (void)user;
    for (uint32_t i = 0; i < n; i++)
        if (spans[i].x >= 0 && spans[i].x < 64)
            received[spans[i].x]++;
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    if (pgl_comm_init() != 0)
        return 1;
    rank = pgl_comm_rank();
    size = pgl_comm_size();
    if (size < 3 || size > 64) {
        fprintf(stderr, "run at 3 to 64 ranks\n");
        MPI_Finalize();
        return 2;
    }
    pgl_exchange_config cfg = {rank, size, HEIGHT, PGL_ROWS_INTERLEAVED, 4, 1 << 16,
                               PGL_ROUTE_DIRECT, PGL_TRANSPORT_AUTO, 0};
    pgl_exchange *x = pgl_exchange_create(&cfg);
    CHECK(x != NULL, "exchange not made");
    for (int frame = 0; x && frame < 1; frame++) {
        memset(received, 0, sizeof received);
        pgl_exchange_begin_frame(x, on_apply, NULL, NULL);
        CHECK(pgl_exchange_shared(x), "shared memory not in use");
        for (int k = 0; k < PRIMS; k++) {
            uint32_t order = (uint32_t)(k * size + rank + 1);
            pgl_exchange_progress(x, 0, order);
            for (int32_t y = 0; y < HEIGHT; y++) { /* one span per row: every owner */
                pgl_span s;
                memset(&s, 0, sizeof s);
                s.y = y;
                s.x = rank;
                s.n = 1;
                s.order = order;
                pgl_exchange_send(x, &s);
            }
        }
        if (frame == 0 && rank == 1 && x->shm_out) {
            pgl_shm_publish_all(x);
            shm_out *o = &x->shm_out[0];
            atomic_store_explicit(&o->ch->tail, o->written + x->Q + 5, memory_order_release);
            o->published = o->written;
        }
        pgl_exchange_end_frame(x);
        MPI_Barrier(MPI_COMM_WORLD);
        const long due = (long)PRIMS * (HEIGHT / size); /* HEIGHT is a multiple of 3, 4, 5 */
        if (rank == 0)
            CHECK(x->in[1].broken, "rank 1's impossible tail was not noticed");
        for (int s = 0; s < size; s++) {
            if (rank == 0 && s == 1)
                continue; /* some may have been applied before the damage */
            if (HEIGHT % size == 0)
                CHECK(received[s] == due, "frame %d: %ld spans from rank %d, %ld due", frame,
                      received[s], s, due);
        }
    }
    pgl_exchange_destroy(x);
    int total = 0;
    MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    if (rank == 0)
        printf("%s: %d failure(s) over %d rank(s)\n", total ? "FAIL" : "PASS", total, size);
    MPI_Finalize();
    return total ? 1 : 0;
}
