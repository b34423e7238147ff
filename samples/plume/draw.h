/* draw.h: the plume's GL 1.1 calls, the same source for PGL and for Mesa.
 *
 * Every rank calls plume_draw once a step with its own particles (partitioned streams:
 * each rank describes only what it holds). What every rank must set alike under PGL
 * (viewport, clear colour, depth test) is set alike here; the box outline and the
 * nozzle are drawn by rank 0 only, since one copy of them is enough. */
#ifndef PLUME_DRAW_H
#define PLUME_DRAW_H

#include "dsmc.h"

typedef struct plume_view {
    double yaw, pitch, distance; /* degrees, degrees, box lengths */
    int dragging;
    float last_x, last_y;
} plume_view;

void plume_view_reset(plume_view *v);

/* Vertex and colour arrays for the particles, reused from step to step. */
typedef struct plume_arrays {
    float *xyz;
    unsigned char *rgba;  /* 4 bytes a particle: a vertex format every GL fetches natively */
    size_t cap;
} plume_arrays;

/* One frame's calls, up to but not including the frame end. Returns -1 when out of
 * memory for the arrays (nothing drawn), else 0. */
int plume_draw(const plume_sim *s, plume_arrays *a, const plume_view *v, int rank, int width,
               int height);

void plume_arrays_free(plume_arrays *a);

#endif
