/* Non-antialiased lines, as llvmpipe draws them for GL.
 *
 * llvmpipe turns every line into a parallelogram and fills it with the triangle
 * machinery: for an x-major line the parallelogram spans width pixels vertically around
 * the segment (y-major: horizontally), with the integer-rounded width, and its two ends
 * are moved to pixel boundaries so that the GL 1.1 "diamond exit" rule decides whether
 * the first and last pixels are drawn. We compute the same four corners and hand them to
 * the exact fill in fill.c, so width 1 and wide lines share one path.
 *
 * llvmpipe does this in its own window space, whose y axis points down (the GL
 * framebuffer is flipped for it), and the diamond tests look at floor() and the signs of
 * coordinates there; the results differ from a y-up evaluation exactly when a coordinate
 * is integral. So the end-point decisions below run on y-down coordinates and the corners
 * are mapped back to y-up lattice coordinates afterwards
 * (y_lattice = 256 (H - 1) - y_down_lattice for a framebuffer of height H).
 *
 * Which y-down coordinates: llvmpipe's own, y_down = H - y_up computed by its viewport
 * transform, are not in general H minus the rounded y-up float (nor its negation plus
 * H): a vertex meant to lie on a pixel centre typically ends up a few ulps off it in one
 * space and exactly on it in the other, and the diamond tests turn that into a drawn or
 * dropped end pixel. pgl_raster_line_ydown takes them from the caller (the geometry stage
 * computes them as Mesa does); pgl_raster_line uses -y with H = 0, exact for the
 * already-exact window coordinates of the raster tests.
 *
 * Attributes vary along the major axis only (GL's "wide line" formula): for x-major
 * lines a(x) = a0 + (x - x0) (a1 - a0) / (x1 - x0), independent of y. */
#include "raster/raster.h"

#include <math.h>

#include "raster/fill.h"

static inline int sgn(float v)
{
    return v >= 0.0f;
}

static inline float fracf(float v)
{
    return v - floorf(v);
}

/* llvmpipe snaps with util_iround (half away from zero). x is the same in both spaces;
 * llvmpipe's y is H - y, positive on screen, where that means half up (also in the
 * -y space of pgl_raster_line, which is off by the integer H). */
static inline int64_t snap_x(float v)
{
    return pgl_raster_iround(v * (float)PGL_FIX_ONE);
}

static inline int64_t snap_y(float v)
{
    return (int64_t)floorf(v * (float)PGL_FIX_ONE + 0.5f);
}

/* The plane of an attribute that goes from a0 at v0 to a1 at v1 along the line's major
 * axis: gx, gy are the gradient of the 0..1 parameter, one of them zero. Every attribute
 * (z, 1 / w, colour, fog; divided by w or not) is fitted by this one formula. */
static inline void fit_line_plane(float gx, float gy, float a0, float a1, float *p0,
                                  float *px, float *py)
{
    *p0 = a0;
    *px = (a1 - a0) * gx;
    *py = (a1 - a0) * gy;
}

void pgl_raster_line(const pgl_raster_params *params, const pgl_wvertex *v0,
                     const pgl_wvertex *v1, pgl_span_sink sink, void *user)
{
    pgl_raster_line_ydown(params, v0, v1, 0, -v0->y, -v1->y, sink, user);
}

void pgl_raster_line_ydown(const pgl_raster_params *params, const pgl_wvertex *v0,
                           const pgl_wvertex *v1, int32_t height, float y0_down,
                           float y1_down, pgl_span_sink sink, void *user)
{
    if (params->smooth & PGL_RASTER_SMOOTH_LINES) {
        pgl_raster_line_smooth(params, v0, v1, sink, user);
        return;
    }
    /* Flipped-space end points: a = first vertex, b = second. */
    float ax = v0->x, ay = y0_down;
    float bx = v1->x, by = y1_down;
    float dx = ax - bx, dy = ay - by;
    if (dx == 0.0f && dy == 0.0f)
        return;

    float width = params->line_width > 1.0f ? params->line_width : 1.0f;
    int64_t iw = pgl_raster_iround(width);
    if (iw < 1)
        iw = 1;
    int64_t half = iw * PGL_FIX_ONE / 2;

    float adx = ax - floorf(ax) - 0.5f, ady = ay - floorf(ay) - 0.5f;
    float bdx = bx - floorf(bx) - 0.5f, bdy = by - floorf(by) - 0.5f;
    float xo = 0.0f, yo = 0.0f, xo_end = 0.0f, yo_end = 0.0f;
    int draw_start, draw_end, will_start, will_end;
    float sx, sy, ex, ey;   /* corners' anchor points after the swap */
    int64_t X[4], Y[4];

    if (fabsf(dx) >= fabsf(dy)) {
        float dydx = dy / dx;
        if (bdy == -0.5f && dy < 0.0f)
            bdy = 0.5f;
        /* Does the segment leave the diamond of the first pixel? */
        if (fabsf(adx) + fabsf(ady) < 0.5f)
            draw_start = 1;
        else if (sgn(adx) == sgn(-dx))
            draw_start = 0;
        else if (sgn(-ady) != sgn(dy))
            draw_start = 1;
        else {
            float t = fracf(ay) + adx * dydx;
            draw_start = t < 1.0f && t > 0.0f;
        }
        /* Does it leave the diamond of the last pixel (which then is not drawn)? */
        if (fabsf(bdx) + fabsf(bdy) < 0.5f)
            draw_end = 0;
        else if (sgn(bdx) != sgn(-dx))
            draw_end = 0;
        else if (sgn(-bdy) == sgn(dy))
            draw_end = 1;
        else {
            float t = fracf(by) + bdx * dydx;
            draw_end = t < 1.0f && t > 0.0f;
        }
        /* Would the parallelogram, left as it is, already include the end pixels? These
         * are Mesa 22's tests (later versions changed them; the comparison test pins
         * the ones the reference OSMesa uses). */
        will_start = sgn(-adx) != sgn(dx);
        will_end = sgn(bdx) == sgn(-dx) || bdx == 0.0f;
        if (dx < 0.0f) {
            /* a lies left of b: llvmpipe anchors the corners at the right-hand end
             * first; the end offsets follow their own end point. */
            sx = bx; sy = by; ex = ax; ey = ay;
            if (will_start != draw_start) {
                xo_end = -adx - 0.5f;
                yo_end = xo_end * dydx;
            }
            if (will_end != draw_end) {
                xo = -bdx - 0.5f;
                yo = xo * dydx;
            }
        } else {
            sx = ax; sy = ay; ex = bx; ey = by;
            if (will_start != draw_start) {
                xo = -adx + 0.5f;
                yo = xo * dydx;
            }
            if (will_end != draw_end) {
                xo_end = -bdx + 0.5f;
                yo_end = xo_end * dydx;
            }
        }
        X[0] = X[3] = snap_x(sx + xo - 0.5f);
        X[1] = X[2] = snap_x(ex + xo_end - 0.5f);
        int64_t ys = snap_y(sy + yo - 0.5f), ye = snap_y(ey + yo_end - 0.5f);
        Y[0] = ys - half;
        Y[1] = ye - half;
        Y[2] = ye + half;
        Y[3] = ys + half;
    } else {
        float dxdy = dx / dy;
        if (bdx == -0.5f && dx < 0.0f)
            bdx = 0.5f;
        if (fabsf(adx) + fabsf(ady) < 0.5f)
            draw_start = 1;
        else if (sgn(-ady) == sgn(dy))
            draw_start = 0;
        else if (sgn(adx) != sgn(-dx))
            draw_start = 1;
        else {
            float t = fracf(ax) + ady * dxdy;
            draw_start = t < 1.0f && t > 0.0f;
        }
        if (fabsf(bdx) + fabsf(bdy) < 0.5f)
            draw_end = 0;
        else if (sgn(-bdy) != sgn(dy))
            draw_end = 0;
        else if (sgn(bdx) == sgn(-dx))
            draw_end = 1;
        else {
            float t = fracf(bx) + bdy * dxdy;
            draw_end = t < 1.0f && t >= 0.0f;
        }
        will_start = sgn(ady) == sgn(dy);
        will_end = sgn(-bdy) == sgn(dy) || bdy == 0.0f;
        if (dy > 0.0f) {
            sx = bx; sy = by; ex = ax; ey = ay;
            if (will_start != draw_start) {
                yo_end = -ady + 0.5f;
                xo_end = yo_end * dxdy;
            }
            if (will_end != draw_end) {
                yo = -bdy + 0.5f;
                xo = yo * dxdy;
            }
        } else {
            sx = ax; sy = ay; ex = bx; ey = by;
            if (will_start != draw_start) {
                yo = -ady - 0.5f;
                xo = yo * dxdy;
            }
            if (will_end != draw_end) {
                yo_end = -bdy - 0.5f;
                xo_end = yo_end * dxdy;
            }
        }
        int64_t xs = snap_x(sx + xo - 0.5f), xe = snap_x(ex + xo_end - 0.5f);
        X[0] = xs - half;
        X[1] = xe - half;
        X[2] = xe + half;
        X[3] = xs + half;
        Y[0] = Y[3] = snap_y(sy + yo - 0.5f);
        Y[1] = Y[2] = snap_y(ey + yo_end - 0.5f);
    }
    /* Back to y-up lattice coordinates: y_up = H - y_down, and the lattice is offset by
     * half a pixel in each space, so y_up_lattice = 256 (H - 1) - y_down_lattice. */
    const int64_t flip = ((int64_t)height - 1) * PGL_FIX_ONE;
    for (int i = 0; i < 4; i++)
        Y[i] = flip - Y[i];

    /* Attributes along the major axis, in y-up window space. */
    pgl_raster_planes pl;
    pl.ox = v0->x;
    pl.oy = v0->y;
    float gx = 0.0f, gy = 0.0f;   /* d(param)/dx, d(param)/dy of a 0..1 parameter */
    if (fabsf(dx) >= fabsf(dy))
        gx = 1.0f / (v1->x - v0->x);
    else
        gy = 1.0f / (v1->y - v0->y);
    fit_line_plane(gx, gy, v0->z, v1->z, &pl.z0, &pl.zx, &pl.zy);
    if (params->flags & PGL_SPAN_PERSPECTIVE) {
        fit_line_plane(gx, gy, v0->inv_w, v1->inv_w, &pl.q0, &pl.qx, &pl.qy);
        for (int i = 0; i < 4; i++)
            fit_line_plane(gx, gy, v0->c[i] * v0->inv_w, v1->c[i] * v1->inv_w, &pl.c0[i],
                           &pl.cx[i], &pl.cy[i]);
        fit_line_plane(gx, gy, v0->fog * v0->inv_w, v1->fog * v1->inv_w, &pl.f0, &pl.fx,
                       &pl.fy);
    } else {
        pl.q0 = 1.0f;
        pl.qx = pl.qy = 0.0f;
        for (int i = 0; i < 4; i++)
            fit_line_plane(gx, gy, v0->c[i], v1->c[i], &pl.c0[i], &pl.cx[i], &pl.cy[i]);
        fit_line_plane(gx, gy, v0->fog, v1->fog, &pl.f0, &pl.fx, &pl.fy);
    }
    if (params->tex_planes) {
        pgl_tex_planes *tp = params->tex_planes;
        tp->ox = v0->x;
        tp->oy = v0->y;
        fit_line_plane(gx, gy, v0->tex[0] * v0->inv_w, v1->tex[0] * v1->inv_w, &tp->s0,
                       &tp->sx, &tp->sy);
        fit_line_plane(gx, gy, v0->tex[1] * v0->inv_w, v1->tex[1] * v1->inv_w, &tp->t0,
                       &tp->tx, &tp->ty);
        fit_line_plane(gx, gy, v0->tex[3] * v0->inv_w, v1->tex[3] * v1->inv_w, &tp->q0,
                       &tp->qx, &tp->qy);
    }

    pgl_raster_fill(params, X, Y, 4, &pl, sink, user);
}
