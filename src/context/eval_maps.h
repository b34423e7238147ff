/* The evaluators' maps (GL 1.1 section 5.1): for each of the nine targets of each
 * dimension, its order, domain and control points.
 *
 * Conventions: a target's index t is its token minus GL_MAP1_COLOR_4 (or
 * GL_MAP2_COLOR_4): colour, index, normal, texture coordinates 1 to 4, vertex 3 and 4.
 * Control points are floats, as Mesa keeps them (glMap*d converts), packed: point (i, j)
 * of a map of orders (uorder, vorder) at ((i * vorder) + j) * k, k the target's
 * component count, which is also the order glGetMap(GL_COEFF) returns them in. A map
 * of one dimension has vorder 1. points NULL: the initial map of table 6.22, order 1
 * over [0, 1] with the initial value of its attribute as its one point.
 *
 * Deferred rendering: evaluation happens when glEvalCoord/Point/Mesh is recorded, so
 * only the context holds maps; they are in no attribute group and never in the stream. */
#ifndef PGL_CONTEXT_EVAL_MAPS_H
#define PGL_CONTEXT_EVAL_MAPS_H

#include <GL/gl.h>

#define PGL_MAX_EVAL_ORDER 30
#define PGL_EVAL_TARGETS 9

enum pgl_eval_target {
    PGL_EVAL_COLOR_4, PGL_EVAL_INDEX, PGL_EVAL_NORMAL, PGL_EVAL_TEXTURE_COORD_1,
    PGL_EVAL_TEXTURE_COORD_2, PGL_EVAL_TEXTURE_COORD_3, PGL_EVAL_TEXTURE_COORD_4,
    PGL_EVAL_VERTEX_3, PGL_EVAL_VERTEX_4
};

typedef struct pgl_eval_map {
    int uorder, vorder;
    float u1, u2, v1, v2;
    float *points;
} pgl_eval_map;

typedef struct pgl_eval_maps {
    pgl_eval_map map1[PGL_EVAL_TARGETS], map2[PGL_EVAL_TARGETS];
} pgl_eval_maps;

/* The number of components of target t's points. */
int pgl_eval_components(int t);
/* The points of map m of target t, the initial one when none was given. */
const float *pgl_eval_points(const pgl_eval_map *m, int t);
/* Every map the initial one. */
void pgl_eval_maps_init(pgl_eval_maps *maps);
/* Releases every map's points (they revert to the initial maps). */
void pgl_eval_maps_free(pgl_eval_maps *maps);

#endif
