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

void pgl_raster_triangle(const pgl_raster_params *params, const pgl_wvertex *v0,
                         const pgl_wvertex *v1, const pgl_wvertex *v2,
                         pgl_span_sink sink, void *user)
{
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

    /* Planes through the float vertices. det is twice the signed area. */
    float dx1 = v1->x - v0->x, dy1 = v1->y - v0->y;
    float dx2 = v2->x - v0->x, dy2 = v2->y - v0->y;
    float det = dx1 * dy2 - dx2 * dy1;
    float inv = det != 0.0f ? 1.0f / det : 0.0f;
    float ex = dy2 * inv, ey = -dx2 * inv;   /* gradient weights of (a1 - a0) */
    float fx = -dy1 * inv, fy = dx1 * inv;   /* gradient weights of (a2 - a0) */

    pgl_raster_planes pl;
    pl.ox = v0->x;
    pl.oy = v0->y;
    pl.z0 = v0->z;
    pl.zx = (v1->z - v0->z) * ex + (v2->z - v0->z) * fx;
    pl.zy = (v1->z - v0->z) * ey + (v2->z - v0->z) * fy;
    if (params->flags & PGL_SPAN_FLAT) {
        pl.q0 = 1.0f;
        pl.qx = pl.qy = 0.0f;
        for (int i = 0; i < 4; i++)
            pl.c0[i] = pl.cx[i] = pl.cy[i] = 0.0f;
    } else if (params->flags & PGL_SPAN_PERSPECTIVE) {
        float w0 = v0->inv_w, w1 = v1->inv_w, w2 = v2->inv_w;
        pl.q0 = w0;
        pl.qx = (w1 - w0) * ex + (w2 - w0) * fx;
        pl.qy = (w1 - w0) * ey + (w2 - w0) * fy;
        for (int i = 0; i < 4; i++) {
            float a0 = v0->c[i] * w0;
            float d1 = v1->c[i] * w1 - a0, d2 = v2->c[i] * w2 - a0;
            pl.c0[i] = a0;
            pl.cx[i] = d1 * ex + d2 * fx;
            pl.cy[i] = d1 * ey + d2 * fy;
        }
    } else {
        pl.q0 = 1.0f;
        pl.qx = pl.qy = 0.0f;
        for (int i = 0; i < 4; i++) {
            float d1 = v1->c[i] - v0->c[i], d2 = v2->c[i] - v0->c[i];
            pl.c0[i] = v0->c[i];
            pl.cx[i] = d1 * ex + d2 * fx;
            pl.cy[i] = d1 * ey + d2 * fy;
        }
    }

    pl.f0 = pl.fx = pl.fy = 0.0f;
    if (params->flags & PGL_SPAN_FOG) {
        if (params->flags & PGL_SPAN_PERSPECTIVE) {
            float w0 = v0->inv_w, w1 = v1->inv_w, w2 = v2->inv_w;
            if (params->flags & PGL_SPAN_FLAT) { /* the q plane was left constant */
                pl.q0 = w0;
                pl.qx = (w1 - w0) * ex + (w2 - w0) * fx;
                pl.qy = (w1 - w0) * ey + (w2 - w0) * fy;
            }
            float a0 = v0->fog * w0;
            float d1 = v1->fog * w1 - a0, d2 = v2->fog * w2 - a0;
            pl.f0 = a0;
            pl.fx = d1 * ex + d2 * fx;
            pl.fy = d1 * ey + d2 * fy;
        } else {
            float d1 = v1->fog - v0->fog, d2 = v2->fog - v0->fog;
            pl.f0 = v0->fog;
            pl.fx = d1 * ex + d2 * fx;
            pl.fy = d1 * ey + d2 * fy;
        }
    }

    pgl_raster_fill(params, x, y, 3, &pl, sink, user);
}
