/* A vertex between transformation and the viewport mapping (clip space).
 *
 * The geometry stage transforms each recorded vertex into one of these, clips the
 * primitive in homogeneous clip space, then maps the survivors to window coordinates
 * (pgl_wvertex, raster/span.h). Every field from `clip` to the end of `attr` is a float
 * that clipping interpolates linearly, so new attributes (texture coordinates, fog,
 * back-face colours) are added to `attr` without touching the clipper. */
#ifndef PGL_GEOMETRY_VERTEX_H
#define PGL_GEOMETRY_VERTEX_H

#include <stdint.h>

enum {
    PGL_ATTR_COLOR = 0,     /* RGBA, 4 floats: the front colour when lit */
    PGL_ATTR_BACK = 4,      /* RGBA, 4 floats: the back colour under two-sided lighting */
    PGL_ATTR_FOG = 8,       /* the fog coordinate: |z_eye|, 1 float */
    PGL_ATTR_TEX = 9,       /* texture coordinates s, t, r, q after texgen and the texture
                             * matrix, 4 floats (only when textured) */
    PGL_ATTR_COUNT = 13,
};

/* Faces whose lit colour a vertex may still lack (pgl_cvertex.unlit). */
enum { PGL_FACE_FRONT = 1, PGL_FACE_BACK = 2 };

struct pgl_rvertex;

typedef struct pgl_cvertex {
    float clip[4];              /* clip coordinates x, y, z, w */
    float eye[4];               /* eye coordinates, for user clip planes */
    float attr[PGL_ATTR_COUNT]; /* interpolated attributes, see PGL_ATTR_* */
    uint8_t edge;               /* edge flag of the edge that starts at this vertex */
    /* Two-sided lighting of polygons waits for the facing: PGL_FACE_* bits of the
     * colours not yet made, from the recorded vertex lit_from. 0 once clipped. */
    uint8_t unlit;
    const struct pgl_rvertex *lit_from;
} pgl_cvertex;

/* Number of floats that clipping interpolates, starting at clip[0]. */
#define PGL_CVERTEX_FLOATS (4 + 4 + PGL_ATTR_COUNT)

#endif
