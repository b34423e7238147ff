/* migrate.c: the neighbour exchange of particles between slabs (see migrate.h).
 *
 * Each round, a rank takes out the particles left of its slab and those right of it,
 * sends each group to that neighbour with its count first (MPI_Sendrecv, so the two
 * directions never wait on each other), and appends what arrives. The particles are
 * sent as plain doubles (6 per particle) between ranks of one job on one kind of
 * machine. Most steps need one round plus one MPI_Allreduce that also sums the
 * population; the scratch groups are reused from step to step. */
#include "migrate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { TAG_COUNT = 410, TAG_PARTICLES = 411 };

/* Far above any population the sample is run with, far below what overflows. */
#define MAX_MESSAGE_PARTICLES (1LL << 28)

typedef struct group {
    plume_particle *p;
    size_t n, cap;
} group;

static group to_left, to_right, from_left, from_right;

static void fail(MPI_Comm comm, const char *what)
{
    int rank;
    MPI_Comm_rank(comm, &rank);
    fprintf(stderr, "plume: rank %d: %s\n", rank, what);
    MPI_Abort(comm, 1);
}

static void reserve(group *g, size_t n, MPI_Comm comm)
{
    if (n <= g->cap)
        return;
    size_t cap = g->cap ? g->cap : 256;
    while (cap < n)
        cap *= 2;
    plume_particle *p = realloc(g->p, cap * sizeof *p);
    if (!p)
        fail(comm, "out of memory for migrating particles");
    g->p = p;
    g->cap = cap;
}

static void push(group *g, const plume_particle *q, MPI_Comm comm)
{
    reserve(g, g->n + 1, comm);
    g->p[g->n++] = *q;
}

/* Sends out to dest and receives into in from src (either may be MPI_PROC_NULL). */
static void swap(group *out, int dest, group *in, int src, MPI_Comm comm)
{
    long long sent = (long long)out->n, got = 0;
    MPI_Sendrecv(&sent, 1, MPI_LONG_LONG, dest, TAG_COUNT, &got, 1, MPI_LONG_LONG, src,
                 TAG_COUNT, comm, MPI_STATUS_IGNORE);
    if (got < 0 || got > MAX_MESSAGE_PARTICLES)
        fail(comm, "a neighbour announced an impossible particle count");
    reserve(in, (size_t)got, comm);
    in->n = (size_t)got;
    /* 6 doubles a particle; counts stay below INT_MAX by MAX_MESSAGE_PARTICLES. */
    MPI_Sendrecv(out->p, (int)(sent * 6), MPI_DOUBLE, dest, TAG_PARTICLES, in->p,
                 (int)(got * 6), MPI_DOUBLE, src, TAG_PARTICLES, comm, MPI_STATUS_IGNORE);
}

static int outside(const plume_sim *s, const plume_particle *q)
{
    return (!s->first && q->x[0] < s->x0) || (!s->last && q->x[0] >= s->x1);
}

static void append(plume_sim *s, const group *g, long long *misplaced, MPI_Comm comm)
{
    if (plume_sim_reserve(s, s->n + g->n) != 0)
        fail(comm, "out of memory for arriving particles");
    for (size_t i = 0; i < g->n; i++) {
        *misplaced += outside(s, &g->p[i]);
        s->p[s->n++] = g->p[i];
    }
}

long long plume_migrate(plume_sim *s, MPI_Comm comm)
{
    int rank, size;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    int left = rank > 0 ? rank - 1 : MPI_PROC_NULL;
    int right = rank < size - 1 ? rank + 1 : MPI_PROC_NULL;
    for (;;) {
        to_left.n = to_right.n = 0;
        size_t kept = 0;
        for (size_t i = 0; i < s->n; i++) {
            const plume_particle *q = &s->p[i];
            if (!s->first && q->x[0] < s->x0)
                push(&to_left, q, comm);
            else if (!s->last && q->x[0] >= s->x1)
                push(&to_right, q, comm);
            else
                s->p[kept++] = *q;
        }
        s->n = kept;
        swap(&to_right, right, &from_left, left, comm);
        swap(&to_left, left, &from_right, right, comm);
        long long local[2] = {0, 0}, global[2];
        append(s, &from_left, &local[0], comm);
        append(s, &from_right, &local[0], comm);
        local[1] = (long long)s->n;
        MPI_Allreduce(local, global, 2, MPI_LONG_LONG, MPI_SUM, comm);
        if (global[0] == 0)
            return global[1];
    }
}

void plume_migrate_free(void)
{
    group *all[4] = {&to_left, &to_right, &from_left, &from_right};
    for (int i = 0; i < 4; i++) {
        free(all[i]->p);
        memset(all[i], 0, sizeof *all[i]);
    }
}
