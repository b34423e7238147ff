/* Vertex sources: where the vertices of a recorded primitive come from when they are
 * not a plain pgl_rvertex array of the stream.
 *
 * Two kinds:
 *   - PATCH: vertices a display list owns, of which a leading run takes some current
 *     attributes (colour, normal, texture coordinates, edge flag) from the state at
 *     glCallList instead of from the list (the list never set them before those
 *     vertices). The list's array is shared by every call; only this small record is
 *     per call.
 *   - ARRAYS: vertex arrays as glVertexPointer and friends describe them (any type,
 *     size and stride), drawn in order or through an index array. The arrays are either
 *     copies in the stream (GL's rule: contents captured at the draw call) or the
 *     application's own memory (pglArraysStable: it promises them unchanged until the
 *     frame ends).
 *
 * The geometry stage reads only pgl_rvertex. pgl_vsource_draw converts a source into
 * blocks of them in a reused scratch buffer, one attribute at a time in loops chosen by
 * type before the loop starts, so the per-vertex hot loops never branch on where a
 * vertex came from. Primitives whose vertices are independent (points, lines,
 * triangles, quads) go in blocks that stay in cache; connected ones (strips, fans,
 * loops, polygons) are converted whole. */
#ifndef PGL_RECORD_VSOURCE_H
#define PGL_RECORD_VSOURCE_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdint.h>

#include "context/state.h"
#include "geometry/geometry.h"
#include "record/stream.h"

/* The attributes a vertex carries, in pgl_rvertex and in vertex-array order. */
enum {
    PGL_VATTR_VERTEX,
    PGL_VATTR_COLOR,
    PGL_VATTR_NORMAL,
    PGL_VATTR_TEXCOORD,
    PGL_VATTR_EDGE,
    PGL_VATTR_COUNT
};

/* One vertex array. element i is at ptr + i * stride; size components of type. */
typedef struct pgl_varray {
    const unsigned char *ptr;
    size_t stride;
    GLenum type;
    int size;
    int enabled;
} pgl_varray;

typedef enum pgl_vsource_kind { PGL_VSRC_PATCH, PGL_VSRC_ARRAYS } pgl_vsource_kind;

typedef struct pgl_vsource {
    pgl_vsource_kind kind;
    /* Values for attributes a vertex does not carry: the current state of the call. */
    pgl_current_state current;
    /* PATCH: vertex i takes attribute a from current when i < inherit[a - 1]
     * (a = PGL_VATTR_COLOR ... PGL_VATTR_EDGE). */
    const pgl_rvertex *vertices;
    uint32_t inherit[PGL_VATTR_COUNT - 1];
    /* ARRAYS: vertex i is element indices[i] (index_type GL_UNSIGNED_BYTE/SHORT/INT)
     * or, without indices, element first + i. */
    pgl_varray arrays[PGL_VATTR_COUNT];
    const void *indices;
    GLenum index_type;
    uint32_t first;
} pgl_vsource;

/* Reused conversion space (in the context): grows to the largest connected primitive
 * drawn from a source, and is kept. */
typedef struct pgl_vscratch {
    pgl_rvertex *v;
    size_t capacity;
} pgl_vscratch;

void pgl_vscratch_free(pgl_vscratch *scratch);

/* Converts vertices [start, start + n) of src into out. */
void pgl_vsource_gather(const pgl_vsource *src, uint32_t start, uint32_t n, pgl_rvertex *out);

/* Draws units [first_unit, first_unit + unit_count) of one recorded primitive (see
 * pgl_geometry_primitive), from its source if it has one. */
void pgl_vsource_draw(pgl_vscratch *scratch, const pgl_geometry_setup *setup,
                      const pgl_cmd_primitive *prim, uint32_t first_unit, uint32_t unit_count,
                      uint32_t segment, uint32_t order, pgl_span_sink sink, void *user);

/* Bytes of one element of an array of size components of type, 0 for a bad type. */
size_t pgl_varray_element_bytes(GLenum type, int size);

#endif
