/* Clipping of lines and polygons against the view volume, the guard band and the user
 * clip planes (conventions in clip.h).
 *
 * Polygons: Sutherland-Hodgman, one plane at a time. Once a polygon needs clipping at
 * all, it goes through every plane in a fixed order, even planes its original vertices
 * satisfy: a cut point can land a rounding error outside a later plane, and a neighbour
 * sharing the edge must then make the same second cut, whatever its third vertex. Plane
 * distances and cut points are computed in double (the view-volume distances are then
 * exact, so inside/outside decisions are too), and new points on an exact plane are
 * snapped onto it. Lines: the same plane loop on two endpoints.
 *
 * Workload: called only for primitives whose outcodes say they straddle a plane, which
 * with a guard band is mostly the near plane; the outcode fast paths come first. */
#include "geometry/clip.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <string.h>

/* What one plane needs: the guard band, and the user planes' coefficients. */
typedef struct plane_env {
    const pgl_clip_config *cfg;
    double g;
    bool exact_xy;      /* g == 1: cut points can be snapped onto the x and y planes */
} plane_env;

static plane_env make_env(const pgl_clip_config *cfg)
{
    plane_env e = { .cfg = cfg, .g = 1.0, .exact_xy = true };
    const float g = cfg->guard_band;

    /* A NaN, infinite or sub-unit guard band would make w = 0 or interior points
     * ambiguous; fall back to exact clipping. */
    if (g > 1.0f && g <= 1e30f) {
        e.g = g;
        e.exact_xy = false;
    }
    return e;
}

static bool plane_enabled(const plane_env *e, int plane)
{
    if (plane >= 6 && plane < 6 + PGL_CLIP_MAX_USER_PLANES)
        return (e->cfg->user_enabled >> (plane - 6)) & 1u;
    return true;
}

/* Signed distance of v to a plane, >= 0 inside. */
static double plane_dist(const plane_env *e, int plane, const pgl_cvertex *v)
{
    const double x = v->clip[0], y = v->clip[1], z = v->clip[2], w = v->clip[3];

    switch (plane) {
    case 0: return e->g * w - x;
    case 1: return e->g * w + x;
    case 2: return e->g * w - y;
    case 3: return e->g * w + y;
    case 4: return w - z;
    case 5: return w + z;
    default: {
        const float *p = e->cfg->user_plane[plane - 6];
        return (double)p[0] * v->eye[0] + (double)p[1] * v->eye[1] +
               (double)p[2] * v->eye[2] + (double)p[3] * v->eye[3];
    }
    }
}

unsigned pgl_clip_user_outcode(const pgl_clip_config *cfg, const pgl_cvertex *v)
{
    const plane_env e = make_env(cfg);
    unsigned code = 0;

    for (int p = 6; p < PGL_CLIP_PLANES; p++)
        if (plane_enabled(&e, p) && !(plane_dist(&e, p, v) >= 0.0))
            code |= 1u << p;
    return code;
}

static bool vertex_finite(const plane_env *e, const pgl_cvertex *v)
{
    for (int i = 0; i < 4; i++)
        if (!isfinite(v->clip[i]))
            return false;
    if (e->cfg->user_enabled & ((1u << PGL_CLIP_MAX_USER_PLANES) - 1u))
        for (int i = 0; i < 4; i++)
            if (!isfinite(v->eye[i]))
                return false;
    return true;
}

/* dst = the point where the edge from in (d_in > 0) to out (d_out < 0) crosses the plane.
 * Always parameterised from the inside end, so the result does not depend on the
 * direction in which a primitive walks the edge. The edge flag is left to the caller. */
static void cut(const plane_env *e, int plane, pgl_cvertex *dst, const pgl_cvertex *in,
                double d_in, const pgl_cvertex *out, double d_out)
{
    const double t = d_in / (d_in - d_out);    /* in (0, 1]: d_in > 0 > d_out */
    const float *a = in->clip, *b = out->clip;  /* clip[] starts the float run */
    float v[PGL_CVERTEX_FLOATS];

    for (int i = 0; i < PGL_CVERTEX_FLOATS; i++)
        v[i] = (float)(a[i] + t * ((double)b[i] - a[i]));

    /* On an exact plane, put the point on it: the rasterizer then never sees |x| > w
     * from this cut, and depth stays in range. */
    switch (plane) {
    case 0: if (e->exact_xy) v[0] = v[3]; break;
    case 1: if (e->exact_xy) v[0] = -v[3]; break;
    case 2: if (e->exact_xy) v[1] = v[3]; break;
    case 3: if (e->exact_xy) v[1] = -v[3]; break;
    case 4: v[2] = v[3]; break;
    case 5: v[2] = -v[3]; break;
    default: break;
    }
    memcpy(dst->clip, v, sizeof v);
}

/* The float run clip[0..PGL_CVERTEX_FLOATS-1] must be contiguous for cut(). */
_Static_assert(offsetof(pgl_cvertex, eye) == offsetof(pgl_cvertex, clip) + 4 * sizeof(float),
               "pgl_cvertex floats are not contiguous");
_Static_assert(offsetof(pgl_cvertex, attr) == offsetof(pgl_cvertex, clip) + 8 * sizeof(float),
               "pgl_cvertex floats are not contiguous");
_Static_assert(offsetof(pgl_cvertex, clip) == 0 &&
               offsetof(pgl_cvertex, edge) >= PGL_CVERTEX_FLOATS * sizeof(float),
               "pgl_cvertex floats are not contiguous");

/* One Sutherland-Hodgman pass. Returns the new count, or -1 when the output would not
 * fit (possible only for a non-convex input). */
static int clip_plane(const plane_env *e, int plane, const pgl_cvertex *src, int n,
                      pgl_cvertex *dst)
{
    /* Edges created along a user plane are drawn in polygon mode GL_LINE, those along
     * the view volume are not (Mesa draw module, following NVIDIA). */
    const uint8_t new_edge = plane >= 6 && plane < 6 + PGL_CLIP_MAX_USER_PLANES;
    double d[PGL_CLIP_MAX_VERTS];
    int m = 0;

    for (int i = 0; i < n; i++)
        d[i] = plane_dist(e, plane, &src[i]);

    for (int i = 0; i < n; i++) {
        const int j = i + 1 == n ? 0 : i + 1;
        const pgl_cvertex *p = &src[i], *q = &src[j];
        const bool p_in = d[i] >= 0.0, q_in = d[j] >= 0.0;

        if (p_in) {
            if (m >= PGL_CLIP_MAX_VERTS)
                return -1;
            dst[m++] = *p;
        }
        if (p_in == q_in)
            continue;
        if (p_in) {
            /* Leaving: the rest of the boundary up to the re-entry point runs along
             * the plane. If p lies on the plane, p itself is that point. */
            if (d[i] == 0.0) {
                dst[m - 1].edge = new_edge;
                continue;
            }
            if (m >= PGL_CLIP_MAX_VERTS)
                return -1;
            cut(e, plane, &dst[m], p, d[i], q, d[j]);
            dst[m++].edge = new_edge;
        } else {
            /* Entering: the piece from the cut to q is part of edge p-q. If q lies on
             * the plane the cut is q, emitted on the next step. */
            if (d[j] == 0.0)
                continue;
            if (m >= PGL_CLIP_MAX_VERTS)
                return -1;
            cut(e, plane, &dst[m], q, d[j], p, d[i]);
            dst[m++].edge = p->edge;
        }
    }
    return m;
}

int pgl_clip_polygon(const pgl_clip_config *cfg, const pgl_cvertex *in, int n,
                     pgl_cvertex *out)
{
    const plane_env e = make_env(cfg);
    unsigned any = 0, all = ~0u;

    if (n < 3 || n > PGL_CLIP_MAX_INPUT)
        return 0;
    for (int i = 0; i < n; i++) {
        if (!vertex_finite(&e, &in[i]))
            return 0;
        const unsigned code = pgl_clip_outcode(cfg, &in[i]);
        any |= code;
        all &= code;
    }
    if (all)
        return 0;
    memcpy(out, in, (size_t)n * sizeof *in);
    if (!any)
        return n;

    /* Ping-pong between out and a scratch buffer; the last pass must land in out. */
    pgl_cvertex scratch[PGL_CLIP_MAX_VERTS];
    pgl_cvertex *cur = out, *next = scratch;
    for (int p = 0; p < PGL_CLIP_PLANES; p++) {
        if (!plane_enabled(&e, p))
            continue;
        const int m = clip_plane(&e, p, cur, n, next);
        if (m < 3)
            return 0;
        pgl_cvertex *t = cur;
        cur = next;
        next = t;
        n = m;
    }
    /* Inside every view plane, w > 0 except at the clip-space origin (see clip.h). */
    for (int i = 0; i < n; i++)
        if (!(cur[i].clip[3] > 0.0f))
            return 0;
    if (cur != out)
        memcpy(out, cur, (size_t)n * sizeof *out);
    return n;
}

int pgl_clip_line(const pgl_clip_config *cfg, pgl_cvertex *a, pgl_cvertex *b)
{
    const plane_env e = make_env(cfg);

    if (!vertex_finite(&e, a) || !vertex_finite(&e, b))
        return 0;
    const unsigned ca = pgl_clip_outcode(cfg, a), cb = pgl_clip_outcode(cfg, b);
    if (ca & cb)
        return 0;
    if (!(ca | cb))
        return 1;

    for (int p = 0; p < PGL_CLIP_PLANES; p++) {
        if (!plane_enabled(&e, p))
            continue;
        const double da = plane_dist(&e, p, a), db = plane_dist(&e, p, b);
        const bool a_in = da >= 0.0, b_in = db >= 0.0;
        if (a_in && b_in)
            continue;
        if (!a_in && !b_in)
            return 0;
        /* When the inside end lies on the plane, the cut is that end: the segment
         * shrinks to a point, which is what is visible of it. */
        if (!a_in) {
            const uint8_t flag = a->edge;
            if (db == 0.0)
                *a = *b;
            else
                cut(&e, p, a, b, db, a, da);
            a->edge = flag;
        } else {
            const uint8_t flag = b->edge;
            if (da == 0.0)
                *b = *a;
            else
                cut(&e, p, b, a, da, b, db);
            b->edge = flag;
        }
    }
    return a->clip[3] > 0.0f && b->clip[3] > 0.0f;
}
