/* Replicated streams: which rank draws which part of the frame. The one place that says
 * it; recording (which vertices a rank keeps) and the frame's replay (which batches a
 * rank draws, in which order) both ask here.
 *
 * Every rank records the same primitives. Each primitive is cut into batches of `batch`
 * units (triangles, segments, points..., see pgl_geometry_units) from its first unit on;
 * the batches are numbered over the whole frame in stream order, and batch b is drawn by
 * rank b mod size with order b + 1, so that the owners apply spans in exactly the
 * one-rank order and the image does not depend on the rank count. size is 1 where
 * nothing is shared (one rank, or partitioned streams: a rank draws all it records). */
#ifndef PGL_RECORD_SHARE_H
#define PGL_RECORD_SHARE_H

#include <stdint.h>

struct pgl_config;

typedef struct pgl_share {
    uint32_t rank, size;
    uint32_t batch; /* units per batch, at least 1 */
} pgl_share;

/* The share in force now (rank, rank count, stream mode and batch size settings). */
void pgl_share_current(pgl_share *s, const struct pgl_config *cfg);

static inline int pgl_share_mine(const pgl_share *s, uint64_t batch)
{
    return s->size <= 1 || batch % s->size == s->rank;
}

/* Batches of a primitive of units units. */
static inline uint64_t pgl_share_batches(const pgl_share *s, uint32_t units)
{
    return ((uint64_t)units + s->batch - 1) / s->batch;
}

/* Of batches first .. first + j - 1 (a primitive's first j), how many are this rank's:
 * where batch first + j starts in a primitive that keeps only this rank's batches. */
static inline uint32_t pgl_share_mine_before(const pgl_share *s, uint64_t first, uint32_t j)
{
    if (s->size <= 1)
        return j;
    /* This rank's batches in [0, n): ceil((n - rank) / size) for n > rank. */
    const uint64_t a = first, b = first + j, r = s->rank, p = s->size;
    const uint64_t upto_b = b > r ? (b - r + p - 1) / p : 0;
    const uint64_t upto_a = a > r ? (a - r + p - 1) / p : 0;
    return (uint32_t)(upto_b - upto_a);
}

#endif
