/* Convex polygon fill: the exact integer span walker behind triangles and wide lines.
 *
 * For each edge the inside test at a pixel centre is E = 256 A px + K(py) compared with
 * zero (strictly, or with ties, per the fill rule in fill.h). Solving for px gives, per
 * row, a lower bound (left edges, A > 0) or an exclusive upper bound (right edges,
 * A < 0) of the form ceil(N / D) with D > 0, where N changes by a constant per row. The
 * bound is stepped row to row with an integer quotient and remainder, so there is no
 * per-row division and no rounding anywhere. Horizontal edges only limit the row range.
 * The span of a row is the intersection of all bounds: no need to know which edges are
 * "active" on it, which is what makes the walker short and exact.
 *
 * Workload: called once per triangle or line; typical primitives are a few pixels high,
 * so setup (a handful of 64-bit divisions) dominates and is kept small. */
#include "raster/fill.h"

#include <stddef.h>

/* Floor division for d > 0. */
static inline int64_t floor_div(int64_t n, int64_t d)
{
    int64_t q = n / d;
    if ((n % d) != 0 && n < 0)
        q--;
    return q;
}

/* ceil(N / D) for the current row as quotient + remainder: N + D - 1 = q D + r,
 * 0 <= r < D. Stepping adds s = qs D + rs to N. */
typedef struct bound {
    int64_t q, r, d, qs, rs;
} bound;

static void bound_init(bound *b, int64_t n, int64_t d, int64_t step)
{
    int64_t m = n + d - 1;
    b->d = d;
    b->q = floor_div(m, d);
    b->r = m - b->q * d;
    /* Steps are usually smaller than d (edges steeper than 45 degrees in this sense);
     * avoid the division then. */
    if (step >= 0 && step < d) {
        b->qs = 0;
        b->rs = step;
    } else if (step < 0 && step >= -d) {
        b->qs = -1;
        b->rs = step + d;
    } else {
        b->qs = floor_div(step, d);
        b->rs = step - b->qs * d;
    }
}

static inline void bound_step(bound *b)
{
    b->q += b->qs;
    b->r += b->rs;
    if (b->r >= b->d) {
        b->r -= b->d;
        b->q++;
    }
}

void pgl_raster_eval(const pgl_raster_params *params, const pgl_raster_planes *pl,
                     int32_t px, int32_t py, pgl_span *s)
{
    float fx = (float)px + 0.5f - pl->ox;
    float fy = (float)py + 0.5f - pl->oy;
    s->segment = params->segment;
    s->order = params->order;
    s->flags = params->flags;
    s->z = pl->z0 + pl->zx * fx + pl->zy * fy;
    s->dz = pl->zx;
    s->f = s->df = 0.0f;
    if (params->flags & PGL_SPAN_FOG) {
        s->f = pl->f0 + pl->fx * fx + pl->fy * fy;
        s->df = pl->fx;
    }
    if (params->flags & PGL_SPAN_FLAT) {
        for (int i = 0; i < 4; i++) {
            s->c[i] = params->flat_color[i];
            s->dc[i] = 0.0f;
        }
        s->q = 1.0f;
        s->dq = 0.0f;
        /* Fog is interpolated even when colour is flat. */
        if ((params->flags & (PGL_SPAN_FOG | PGL_SPAN_PERSPECTIVE)) ==
            (PGL_SPAN_FOG | PGL_SPAN_PERSPECTIVE)) {
            s->q = pl->q0 + pl->qx * fx + pl->qy * fy;
            s->dq = pl->qx;
        }
        return;
    }
    for (int i = 0; i < 4; i++) {
        s->c[i] = pl->c0[i] + pl->cx[i] * fx + pl->cy[i] * fy;
        s->dc[i] = pl->cx[i];
    }
    if (params->flags & PGL_SPAN_PERSPECTIVE) {
        s->q = pl->q0 + pl->qx * fx + pl->qy * fy;
        s->dq = pl->qx;
    } else {
        s->q = 1.0f;
        s->dq = 0.0f;
    }
}

/* Smallest integer k with 256 k >= v (v in lattice units). */
static inline int64_t ceil_px(int64_t v)
{
    return floor_div(v + PGL_FIX_ONE - 1, PGL_FIX_ONE);
}

/* The runs of pixels [lo, hi) of row py that the stipple draws, each a span. */
static void emit_stippled(const pgl_raster_params *params, const pgl_raster_planes *planes,
                          const uint32_t *rows, int64_t py, int64_t lo, int64_t hi,
                          pgl_span_sink sink, void *user)
{
    const uint32_t row = rows[py & 31];
    int64_t x = lo;
    while (x < hi) {
        while (x < hi && !((row >> (x & 31)) & 1u))
            x++;
        int64_t end = x;
        while (end < hi && ((row >> (end & 31)) & 1u))
            end++;
        if (end > x) {
            pgl_span s;
            s.y = (int32_t)py;
            s.x = (int32_t)x;
            s.n = (int32_t)(end - x);
            pgl_raster_eval(params, planes, s.x, s.y, &s);
            sink(user, &s);
        }
        x = end;
    }
}

static void fill(const pgl_raster_params *params, const int64_t *x, const int64_t *y, int n,
                 const pgl_raster_planes *planes, const uint32_t *rows, pgl_span_sink sink,
                 void *user);

void pgl_raster_fill(const pgl_raster_params *params, const int64_t *x, const int64_t *y,
                     int n, const pgl_raster_planes *planes, pgl_span_sink sink, void *user)
{
    fill(params, x, y, n, planes, NULL, sink, user);
}

void pgl_raster_fill_stippled(const pgl_raster_params *params, const int64_t *x,
                              const int64_t *y, int n, const pgl_raster_planes *planes,
                              const uint32_t *rows, pgl_span_sink sink, void *user)
{
    fill(params, x, y, n, planes, rows, sink, user);
}

static void fill(const pgl_raster_params *params, const int64_t *x, const int64_t *y, int n,
                 const pgl_raster_planes *planes, const uint32_t *rows, pgl_span_sink sink,
                 void *user)
{
    /* Twice the signed area decides the winding; edges are then taken counter-clockwise
     * so that the interior is on the left of each, where E > 0. */
    int64_t area2 = 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        area2 += x[i] * y[j] - x[j] * y[i];
    }
    if (area2 == 0)
        return;

    int64_t ymin = y[0], ymax = y[0];
    for (int i = 1; i < n; i++) {
        if (y[i] < ymin) ymin = y[i];
        if (y[i] > ymax) ymax = y[i];
    }
    int64_t row0 = ceil_px(ymin);
    int64_t row1 = floor_div(ymax, PGL_FIX_ONE); /* inclusive */

    /* Collect the row-dependent x bounds; horizontal edges clip the row range. */
    int64_t n0[4], d0[4], st[4];
    int lower[4];
    int nb = 0;
    for (int k = 0; k < n; k++) {
        int i = area2 > 0 ? k : (n - k) % n;
        int j = area2 > 0 ? (k + 1) % n : (n - k - 1) % n;
        int64_t a = y[i] - y[j];
        int64_t b = x[j] - x[i];
        if (a == 0) {
            if (b == 0)
                continue;
            /* b > 0: bottom edge, centres on it are inside: py >= ceil(y / 256).
             * b < 0: top edge, centres on it are outside: py < ceil(y / 256). */
            int64_t c = ceil_px(y[i]);
            if (b > 0) {
                if (c > row0) row0 = c;
            } else {
                if (c - 1 < row1) row1 = c - 1;
            }
            continue;
        }
        /* K(py) = b (256 py - y_i) - a x_i, evaluated at py = 0 here and offset below. */
        int64_t k0 = -b * y[i] - a * x[i];
        int64_t kstep = b * PGL_FIX_ONE;
        if (a > 0) {            /* left edge: px >= ceil(-K / 256a), ties inside */
            n0[nb] = -k0;
            st[nb] = -kstep;
            d0[nb] = a * PGL_FIX_ONE;
            lower[nb] = 1;
        } else {                /* right edge: px < ceil(K / -256a), ties outside */
            n0[nb] = k0;
            st[nb] = kstep;
            d0[nb] = -a * PGL_FIX_ONE;
            lower[nb] = 0;
        }
        nb++;
    }

    if (row0 < params->clip_y0) row0 = params->clip_y0;
    if (row1 > params->clip_y1 - 1) row1 = params->clip_y1 - 1;
    if (row0 > row1)
        return;

    bound bd[4];
    for (int e = 0; e < nb; e++)
        bound_init(&bd[e], n0[e] + st[e] * row0, d0[e], st[e]);

    for (int64_t py = row0; py <= row1; py++) {
        int64_t lo = params->clip_x0, hi = params->clip_x1;
        for (int e = 0; e < nb; e++) {
            if (lower[e]) {
                if (bd[e].q > lo) lo = bd[e].q;
            } else {
                if (bd[e].q < hi) hi = bd[e].q;
            }
            bound_step(&bd[e]);
        }
        if (lo < hi && rows) {
            emit_stippled(params, planes, rows, py, lo, hi, sink, user);
        } else if (lo < hi) {
            pgl_span s;
            s.y = (int32_t)py;
            s.x = (int32_t)lo;
            s.n = (int32_t)(hi - lo);
            pgl_raster_eval(params, planes, s.x, s.y, &s);
            sink(user, &s);
        }
    }
}
