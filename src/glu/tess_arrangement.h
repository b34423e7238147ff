/* The tessellator's working arrangement, shared by tess_arrange.c (projection, merging,
 * the weighted segments) and tess_cross.c (touching and crossing edges): vertices in no
 * particular order, some merged away, and the contours' directed edges between them.
 * Private to those two files. */
#ifndef PGL_GLU_TESS_ARRANGEMENT_H
#define PGL_GLU_TESS_ARRANGEMENT_H

#include "glu/tess.h"

typedef struct arrangement {
    pgl_tess_vertex *v;
    int nv, cap_v;
    bool *dead;         /* merged into another vertex */
    int (*e)[2];
    int ne, cap_e;
    bool oom;           /* set by the functions that allocate */
} arrangement;

/* Twice the signed area of triangle a b c in the plane: > 0 counter-clockwise. */
double pgl_tess_orient(const pgl_tess_vertex *a, const pgl_tess_vertex *b,
                       const pgl_tess_vertex *c);
/* Sweep order of two positions: -1, 0 (the same position) or 1. */
int pgl_tess_cmp_st(const pgl_tess_vertex *a, const pgl_tess_vertex *b);
/* The L1 distance in the plane, by which COMBINE's weights are measured. */
double pgl_tess_l1(const pgl_tess_vertex *a, const pgl_tess_vertex *b);

/* Appends a vertex (its index, or -1 out of memory) or an edge (false out of memory). */
int pgl_tess_add_vertex(arrangement *ar, const pgl_tess_vertex *v);
bool pgl_tess_add_edge(arrangement *ar, int from, int to);
/* Splits edge i at vertex x: i keeps its start, a new edge takes its end. */
bool pgl_tess_split_edge(arrangement *ar, int i, int x);

/* Calls COMBINE for the vertices src[] (-1 for none) with weights w[]; fills *out
 * (position given by the caller) with the weighted coordinates and the resulting data.
 * Data that must exist and does not is reported once (tess->fatal); returns false then. */
bool pgl_tess_combine(GLUtesselator *tess, const arrangement *ar, const int src[4],
                      const float w[4], bool needed, pgl_tess_vertex *out);

/* One pass over the edges: end points on other edges split those edges; if there were
 * none, the proper crossings are made. Returns whether anything changed. */
bool pgl_tess_intersect_all(GLUtesselator *tess, arrangement *ar);

#endif
