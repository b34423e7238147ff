/* Clipping of lines and polygons in homogeneous clip space (GL 1.1 section 2.11).
 *
 * A vertex is inside the view volume when -g w <= x, y <= g w and -w <= z <= w, where
 * g >= 1 is the guard-band factor: with g > 1, triangles that merely cross the sides of
 * the screen are left whole and the rasterizer's scissoring to the drawable rectangle
 * does the rest, which is cheaper and keeps their vertices exact. That is only correct
 * when the viewport covers the rasterizer's clip rectangle; otherwise use g = 1. z is
 * always clipped exactly. User clip planes are in eye space: inside when
 * a xe + b ye + c ze + d we >= 0. The view-volume planes imply w >= 0, with w = 0 only at
 * the clip-space origin, which only a degenerate projection or a (0, 0, 0, 0) vertex can
 * produce: a primitive that would keep that point is dropped, so every survivor has
 * w > 0 and can be divided by it.
 *
 * Every float of a pgl_cvertex from clip[0] on (PGL_CVERTEX_FLOATS of them) is
 * interpolated linearly. New points are always computed from the inside endpoint of an
 * edge towards the outside one, in double precision, so two primitives sharing an edge
 * cut it at bit-identical points. Primitives with a NaN or infinite coordinate are
 * dropped whole. Edge flags: the parts of an original edge keep its flag; an edge that
 * clipping creates along a view-volume plane is not drawn in polygon mode GL_LINE or
 * GL_POINT (flag 0), one along a user clip plane is (flag 1), as Mesa's draw module does.
 *
 * Pure functions of their arguments; no allocation; a few hundred bytes of stack. */
#ifndef PGL_GEOMETRY_CLIP_H
#define PGL_GEOMETRY_CLIP_H

#include "geometry/vertex.h"

enum {
    PGL_CLIP_MAX_USER_PLANES = 6,
    /* x <= gw, x >= -gw, y <= gw, y >= -gw, z <= w, z >= -w, then the user planes */
    PGL_CLIP_PLANES = 6 + PGL_CLIP_MAX_USER_PLANES,
    /* Largest polygon pgl_clip_polygon accepts (quads are clipped whole). */
    PGL_CLIP_MAX_INPUT = 4,
    /* Each plane adds at most one vertex to a convex polygon. */
    PGL_CLIP_MAX_VERTS = PGL_CLIP_MAX_INPUT + PGL_CLIP_PLANES,
};

/* Outcode bits: bit i set when plane i is violated. */
enum {
    PGL_CLIP_RIGHT = 1u << 0,       /* x > g w */
    PGL_CLIP_LEFT = 1u << 1,        /* x < -g w */
    PGL_CLIP_TOP = 1u << 2,         /* y > g w */
    PGL_CLIP_BOTTOM = 1u << 3,      /* y < -g w */
    PGL_CLIP_FAR = 1u << 4,         /* z > w */
    PGL_CLIP_NEAR = 1u << 5,        /* z < -w */
    PGL_CLIP_USER0 = 1u << 6,       /* user plane i is bit 6 + i */
    PGL_CLIP_W = 1u << 12,          /* w <= 0 (not a plane: see above) */
};

typedef struct pgl_clip_config {
    unsigned user_enabled;      /* bit i: user plane i enabled (GL_CLIP_PLANE0 + i) */
    float user_plane[PGL_CLIP_MAX_USER_PLANES][4];  /* eye-space (a, b, c, d) */
    float guard_band;           /* g; values below 1 (a zeroed config) mean 1 */
} pgl_clip_config;

/* The user-plane bits of pgl_clip_outcode (bit PGL_CLIP_USER0 << i for plane i). */
unsigned pgl_clip_user_outcode(const pgl_clip_config *cfg, const pgl_cvertex *v);

/* Bitmask of the planes v violates (PGL_CLIP_*), plus PGL_CLIP_W when w <= 0. A NaN
 * coordinate violates every plane that reads it. Disabled user planes are never
 * reported.
 *
 * Every vertex of every triangle comes here (about a tenth of a frame as a loop over the
 * planes), so the view volume is tested inline, without the loop, and the user planes
 * only when one is enabled. The distances are the clipper's own, in double (clip.c
 * plane_dist: g w - x and so on), so the decisions are bit for bit the clipper's;
 * conformance/unit/geometry/test_clip.c checks the two against each other. */
static inline unsigned pgl_clip_outcode(const pgl_clip_config *cfg, const pgl_cvertex *v)
{
    const double x = v->clip[0], y = v->clip[1], z = v->clip[2], w = v->clip[3];
    const float gf = cfg->guard_band;
    const double gw = (gf > 1.0f && gf <= 1e30f ? (double)gf : 1.0) * w;
    unsigned code = (!(gw - x >= 0.0) ? PGL_CLIP_RIGHT : 0u) |
                    (!(gw + x >= 0.0) ? PGL_CLIP_LEFT : 0u) |
                    (!(gw - y >= 0.0) ? PGL_CLIP_TOP : 0u) |
                    (!(gw + y >= 0.0) ? PGL_CLIP_BOTTOM : 0u) |
                    (!(w - z >= 0.0) ? PGL_CLIP_FAR : 0u) |
                    (!(w + z >= 0.0) ? PGL_CLIP_NEAR : 0u) |
                    (!(v->clip[3] > 0.0f) ? PGL_CLIP_W : 0u);
    if (cfg->user_enabled)
        code |= pgl_clip_user_outcode(cfg, v);
    return code;
}

/* Clips the convex polygon in[0..n-1] (3 <= n <= PGL_CLIP_MAX_INPUT, in GL vertex
 * order) and writes the result to out, which has room for PGL_CLIP_MAX_VERTS vertices.
 * Returns the number of output vertices: 0 when nothing is visible, the primitive had a
 * non-finite coordinate, would keep a w = 0 point, or n is out of range; otherwise >= 3. Vertex order, and so
 * the facing, is preserved; out[0] is a copy of in[0] when in[0] is inside. in and out
 * must not overlap. */
int pgl_clip_polygon(const pgl_clip_config *cfg, const pgl_cvertex *in, int n,
                     pgl_cvertex *out);

/* Clips the segment a-b in place. Returns 1 when part of it is visible, 0 otherwise
 * (a and b are then unspecified). */
int pgl_clip_line(const pgl_clip_config *cfg, pgl_cvertex *a, pgl_cvertex *b);

#endif
