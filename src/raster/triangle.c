/* Filled triangles: point sampling at pixel centres, llvmpipe's fixed-point edges.
 *
 * Vertices are snapped to 1/256 pixel (fill.h) and covered by the exact integer walker
 * in fill.c, so coverage is a function of the snapped vertices only and two triangles
 * sharing an edge never both cover, nor both miss, a centre on it. Attributes are planes
 * through the unsnapped float vertices, as llvmpipe's setup computes them: z linearly
 * in window space; colour (and the fog coordinate) linearly, or as colour / w and 1 / w
 * under PGL_SPAN_PERSPECTIVE for the fragment stage to divide.
 *
 * Workload: the benchmark draws 100,000 triangles of a few pixels each per frame, so
 * this is setup-bound: no allocation, one pass over the vertices. */
#include "raster/raster.h"

#include "raster/fill.h"

/* Gradient weights of (a1 - a0) and (a2 - a0) for an attribute a at the three vertices:
 * the triangle's shape, computed once and shared by every attribute. */
typedef struct plane_weights {
    float ex, ey, fx, fy;
} plane_weights;

/* The plane through a0, a1, a2 at v0, v1, v2: its value at v0 and its x and y
 * gradients. Every attribute (z, 1 / w, colour, fog; divided by w or not) is fitted by
 * this one formula, so all of them round alike. */
static inline void fit_plane(const plane_weights *w, float a0, float a1, float a2,
                             float *p0, float *px, float *py)
{
    float d1 = a1 - a0, d2 = a2 - a0;
    *p0 = a0;
    *px = d1 * w->ex + d2 * w->fx;
    *py = d1 * w->ey + d2 * w->fy;
}

void pgl_raster_triangle(const pgl_raster_params *params, const pgl_wvertex *v0,
                         const pgl_wvertex *v1, const pgl_wvertex *v2,
                         pgl_span_sink sink, void *user)
{
    if (params->smooth & PGL_RASTER_SMOOTH_POLYGONS) {
        pgl_raster_triangle_smooth(params, v0, v1, v2, sink, user);
        return;
    }
    int64_t x[3], y[3];
    x[0] = pgl_raster_snap(v0->x);
    y[0] = pgl_raster_snap(v0->y);
    x[1] = pgl_raster_snap(v1->x);
    y[1] = pgl_raster_snap(v1->y);
    x[2] = pgl_raster_snap(v2->x);
    y[2] = pgl_raster_snap(v2->y);

    /* Trivial reject against the clip rectangle before any attribute work: whole
     * batches of off-screen triangles then cost only the snap. */
    int64_t xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
    for (int i = 1; i < 3; i++) {
        if (x[i] < xmin) xmin = x[i];
        if (x[i] > xmax) xmax = x[i];
        if (y[i] < ymin) ymin = y[i];
        if (y[i] > ymax) ymax = y[i];
    }
    if (xmax < (int64_t)params->clip_x0 * PGL_FIX_ONE
        || xmin >= (int64_t)params->clip_x1 * PGL_FIX_ONE
        || ymax < (int64_t)params->clip_y0 * PGL_FIX_ONE
        || ymin >= (int64_t)params->clip_y1 * PGL_FIX_ONE)
        return;

    pgl_raster_planes pl;
    pgl_raster_triangle_planes(params, v0, v1, v2, &pl);
    if (params->stipple_rows)
        pgl_raster_fill_stippled(params, x, y, 3, &pl, params->stipple_rows, sink, user);
    else
        pgl_raster_fill(params, x, y, 3, &pl, sink, user);
}

void pgl_raster_triangle_planes(const pgl_raster_params *params, const pgl_wvertex *v0,
                                const pgl_wvertex *v1, const pgl_wvertex *v2,
                                pgl_raster_planes *out)
{
    /* Planes through the float vertices. det is twice the signed area. */
    float dx1 = v1->x - v0->x, dy1 = v1->y - v0->y;
    float dx2 = v2->x - v0->x, dy2 = v2->y - v0->y;
    float det = dx1 * dy2 - dx2 * dy1;
    float inv = det != 0.0f ? 1.0f / det : 0.0f;
    const plane_weights w = {
        .ex = dy2 * inv, .ey = -dx2 * inv,
        .fx = -dy1 * inv, .fy = dx1 * inv,
    };

    pgl_raster_planes pl;
    pl.ox = v0->x;
    pl.oy = v0->y;
    fit_plane(&w, v0->z, v1->z, v2->z, &pl.z0, &pl.zx, &pl.zy);
    pl.z0 += params->depth_offset; /* polygon offset: the plane moves, its slopes stay */
    /* The q plane (1 / w) is what the fragment stage divides smooth colour and fog by
     * under perspective; flat colour is not divided, so without fog q stays 1. */
    if (params->flags & PGL_SPAN_FLAT) {
        if ((params->flags & PGL_SPAN_PERSPECTIVE) && (params->flags & PGL_SPAN_FOG)) {
            fit_plane(&w, v0->inv_w, v1->inv_w, v2->inv_w, &pl.q0, &pl.qx, &pl.qy);
        } else {
            pl.q0 = 1.0f;
            pl.qx = pl.qy = 0.0f;
        }
        for (int i = 0; i < 4; i++)
            pl.c0[i] = pl.cx[i] = pl.cy[i] = 0.0f;
    } else if (params->flags & PGL_SPAN_PERSPECTIVE) {
        fit_plane(&w, v0->inv_w, v1->inv_w, v2->inv_w, &pl.q0, &pl.qx, &pl.qy);
        for (int i = 0; i < 4; i++)
            fit_plane(&w, v0->c[i] * v0->inv_w, v1->c[i] * v1->inv_w, v2->c[i] * v2->inv_w,
                      &pl.c0[i], &pl.cx[i], &pl.cy[i]);
    } else {
        pl.q0 = 1.0f;
        pl.qx = pl.qy = 0.0f;
        for (int i = 0; i < 4; i++)
            fit_plane(&w, v0->c[i], v1->c[i], v2->c[i], &pl.c0[i], &pl.cx[i], &pl.cy[i]);
    }

    pl.f0 = pl.fx = pl.fy = 0.0f;
    if (params->flags & PGL_SPAN_FOG) {
        if (params->flags & PGL_SPAN_PERSPECTIVE)
            fit_plane(&w, v0->fog * v0->inv_w, v1->fog * v1->inv_w, v2->fog * v2->inv_w,
                      &pl.f0, &pl.fx, &pl.fy);
        else
            fit_plane(&w, v0->fog, v1->fog, v2->fog, &pl.f0, &pl.fx, &pl.fy);
    }

    if (params->tex_planes) {
        pgl_tex_planes *tp = params->tex_planes;
        tp->ox = v0->x;
        tp->oy = v0->y;
        fit_plane(&w, v0->tex[0] * v0->inv_w, v1->tex[0] * v1->inv_w, v2->tex[0] * v2->inv_w,
                  &tp->s0, &tp->sx, &tp->sy);
        fit_plane(&w, v0->tex[1] * v0->inv_w, v1->tex[1] * v1->inv_w, v2->tex[1] * v2->inv_w,
                  &tp->t0, &tp->tx, &tp->ty);
        fit_plane(&w, v0->tex[3] * v0->inv_w, v1->tex[3] * v1->inv_w, v2->tex[3] * v2->inv_w,
                  &tp->q0, &tp->qx, &tp->qy);
    }
    *out = pl;
}
