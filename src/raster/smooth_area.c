/* Antialiased points and polygons (GL 1.1 sections 3.3.1, 3.5.1, 3.10): the coverage of
 * each pixel square by the primitive's region goes into the fragment's alpha.
 *
 * Mesa 22's llvmpipe does not do this: its smooth points are round but every pixel is
 * wholly covered or not, and GL_POLYGON_SMOOTH changes nothing (docs/differences.md).
 * PGL follows the specification: the region of a point is the disc of diameter the
 * point size (not rounded) centred on the vertex; that of a polygon, the triangle itself.
 * The size is clamped to [1, 255], the range glGet answers.
 * Coverage is the area of the region within the pixel square, counted on a grid of
 * 16 x 16 samples at (x + (i + 0.5) / 16, y + (j + 0.5) / 16), so within 1/256 of the
 * area; a pixel whose square lies wholly inside (or outside) is found from its corners
 * without sampling. The scenes compare with Mesa drawing the same regions 16 times
 * larger without antialiasing and averaging each 16 x 16 block: the same samples.
 *
 * Every pixel with some coverage is a fragment. Attributes are the primitive's, at the
 * pixel centre (constant over a point; the triangle's planes, carried on outside it for
 * pixels whose centre is not inside). Runs of fully covered pixels are ordinary spans,
 * the other pixels spans of one pixel whose alpha is multiplied by their coverage, so
 * coverage needs nothing of the wire format (raster/smooth.c says the same of lines,
 * and how textured primitives take coverage after the texture environment). The polygon stipple and the polygon offset apply.
 *
 * Workload: a smooth point costs about its perimeter in sampled pixels; a smooth
 * triangle is walked over its bounding box, sampling the pixels its edges cross: meant
 * for the antialiased outlines and markers of legacy programs, not for meshes. */
#include "raster/raster.h"

#include <math.h>
#include <stddef.h>

#include "raster/fill.h"

enum { GRID = 16 };

/* Where coverage goes: runs of full coverage become one span, other pixels one each. */
typedef struct emitter {
    const pgl_raster_params *params;
    pgl_span_sink sink;
    void *user;
} emitter;

static void emit(const emitter *e, const pgl_span *at_pixel, int32_t n, float coverage)
{
    pgl_span s = *at_pixel;
    s.n = n;
    if (coverage < 1.0f)
        pgl_raster_cover(&s, coverage, e->params->tex_planes != NULL);
    e->sink(e->user, &s);
}

/* --- points --- */

typedef struct disc {
    float cx, cy, r2;
} disc;

static int in_disc(const disc *d, float x, float y)
{
    const float dx = x - d->cx, dy = y - d->cy;
    return dx * dx + dy * dy < d->r2;
}

static float disc_coverage(const disc *d, int32_t x, int32_t y)
{
    const float x0 = (float)x, y0 = (float)y, x1 = x0 + 1.0f, y1 = y0 + 1.0f;
    /* The square's nearest and farthest points from the centre. */
    const float nx = d->cx < x0 ? x0 : (d->cx > x1 ? x1 : d->cx);
    const float ny = d->cy < y0 ? y0 : (d->cy > y1 ? y1 : d->cy);
    if (!in_disc(d, nx, ny))
        return 0.0f;
    const float fx = d->cx - x0 > x1 - d->cx ? x0 : x1;
    const float fy = d->cy - y0 > y1 - d->cy ? y0 : y1;
    if (in_disc(d, fx, fy))
        return 1.0f;
    int inside = 0;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++)
            inside += in_disc(d, x0 + ((float)i + 0.5f) / GRID, y0 + ((float)j + 0.5f) / GRID);
    return (float)inside / (GRID * GRID);
}

void pgl_raster_point_smooth(const pgl_raster_params *params, const pgl_wvertex *v,
                             pgl_span_sink sink, void *user)
{
    /* The size clamped to the range glGet(GL_POINT_SIZE_RANGE) reports, [1, 255]
     * (section 3.3.1: an antialiased point's size is clamped to the supported range). */
    const float size = params->point_size < 1.0f ? 1.0f
                       : params->point_size > 255.0f ? 255.0f : params->point_size;
    const float r = size * 0.5f;
    if (!(r > 0.0f) || !isfinite(r) || !isfinite(v->x) || !isfinite(v->y))
        return;
    const disc d = {v->x, v->y, r * r};
    double bx0 = floor((double)v->x - r), by0 = floor((double)v->y - r);
    double bx1 = ceil((double)v->x + r), by1 = ceil((double)v->y + r);
    const int32_t x0 = bx0 > params->clip_x0 ? (int32_t)bx0 : params->clip_x0;
    const int32_t y0 = by0 > params->clip_y0 ? (int32_t)by0 : params->clip_y0;
    const int32_t x1 = bx1 < params->clip_x1 ? (int32_t)bx1 : params->clip_x1;
    const int32_t y1 = by1 < params->clip_y1 ? (int32_t)by1 : params->clip_y1;
    if (x0 >= x1 || y0 >= y1)
        return;

    if (params->tex_planes) {
        /* Constant over the point, as for non-antialiased points (point.c). */
        *params->tex_planes = (pgl_tex_planes){
            .ox = v->x, .oy = v->y, .s0 = v->tex[0], .t0 = v->tex[1], .q0 = v->tex[3],
        };
    }
    pgl_span s;
    s.segment = params->segment;
    s.order = params->order;
    s.flags = (uint16_t)(params->flags & ~PGL_SPAN_PERSPECTIVE);
    s.z = v->z;
    s.dz = 0.0f;
    s.q = 1.0f;
    s.dq = 0.0f;
    s.f = v->fog;
    s.df = 0.0f;
    for (int i = 0; i < 4; i++) {
        s.c[i] = (params->flags & PGL_SPAN_FLAT) ? params->flat_color[i] : v->c[i];
        s.dc[i] = 0.0f;
    }
    const emitter e = {params, sink, user};
    for (int32_t y = y0; y < y1; y++) {
        s.y = y;
        int32_t run = -1;
        for (int32_t x = x0; x <= x1; x++) {
            const float c = x < x1 ? disc_coverage(&d, x, y) : 0.0f;
            if (c >= 1.0f) {
                if (run < 0)
                    run = x;
                continue;
            }
            if (run >= 0) {
                s.x = run;
                emit(&e, &s, x - run, 1.0f);
                run = -1;
            }
            if (c > 0.0f) {
                s.x = x;
                emit(&e, &s, 1, c);
            }
        }
    }
}

/* --- triangles --- */

/* Edge functions oriented so that the inside is >= 0 for all three. */
typedef struct tri {
    float a[3], b[3], c[3];
} tri;

static float edge_at(const tri *t, int k, float x, float y)
{
    return t->a[k] * x + t->b[k] * y + t->c[k];
}

static int in_tri(const tri *t, float x, float y)
{
    return edge_at(t, 0, x, y) >= 0.0f && edge_at(t, 1, x, y) >= 0.0f &&
           edge_at(t, 2, x, y) >= 0.0f;
}

static float tri_coverage(const tri *t, int32_t x, int32_t y)
{
    const float x0 = (float)x, y0 = (float)y, x1 = x0 + 1.0f, y1 = y0 + 1.0f;
    int all_in = 1;
    for (int k = 0; k < 3; k++) {
        const float e00 = edge_at(t, k, x0, y0), e10 = edge_at(t, k, x1, y0);
        const float e01 = edge_at(t, k, x0, y1), e11 = edge_at(t, k, x1, y1);
        if (e00 < 0.0f && e10 < 0.0f && e01 < 0.0f && e11 < 0.0f)
            return 0.0f; /* wholly outside one edge */
        all_in &= e00 >= 0.0f && e10 >= 0.0f && e01 >= 0.0f && e11 >= 0.0f;
    }
    if (all_in)
        return 1.0f;
    int inside = 0;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++)
            inside += in_tri(t, x0 + ((float)i + 0.5f) / GRID, y0 + ((float)j + 0.5f) / GRID);
    return (float)inside / (GRID * GRID);
}

static int stippled_out(const pgl_raster_params *params, int32_t x, int32_t y)
{
    return params->stipple_rows &&
           !((params->stipple_rows[(uint32_t)y & 31u] >> ((uint32_t)x & 31u)) & 1u);
}

void pgl_raster_triangle_smooth(const pgl_raster_params *params, const pgl_wvertex *v0,
                                const pgl_wvertex *v1, const pgl_wvertex *v2,
                                pgl_span_sink sink, void *user)
{
    const pgl_wvertex *v[3] = {v0, v1, v2};
    const float det = (v1->x - v0->x) * (v2->y - v0->y) - (v2->x - v0->x) * (v1->y - v0->y);
    if (!(det != 0.0f) || !isfinite(det))
        return;
    tri t;
    for (int k = 0; k < 3; k++) {
        const pgl_wvertex *p = v[k], *q = v[(k + 1) % 3];
        /* Inside to the left of p -> q for counter-clockwise triangles. */
        float a = p->y - q->y, b = q->x - p->x;
        float c = -(a * p->x + b * p->y);
        if (det < 0.0f) {
            a = -a;
            b = -b;
            c = -c;
        }
        t.a[k] = a;
        t.b[k] = b;
        t.c[k] = c;
    }
    float fx0 = v0->x, fx1 = v0->x, fy0 = v0->y, fy1 = v0->y;
    for (int k = 1; k < 3; k++) {
        fx0 = fminf(fx0, v[k]->x);
        fx1 = fmaxf(fx1, v[k]->x);
        fy0 = fminf(fy0, v[k]->y);
        fy1 = fmaxf(fy1, v[k]->y);
    }
    const double bx0 = floor(fx0), by0 = floor(fy0), bx1 = ceil(fx1), by1 = ceil(fy1);
    const int32_t x0 = bx0 > params->clip_x0 ? (int32_t)bx0 : params->clip_x0;
    const int32_t y0 = by0 > params->clip_y0 ? (int32_t)by0 : params->clip_y0;
    const int32_t x1 = bx1 < params->clip_x1 ? (int32_t)bx1 : params->clip_x1;
    const int32_t y1 = by1 < params->clip_y1 ? (int32_t)by1 : params->clip_y1;
    if (x0 >= x1 || y0 >= y1)
        return;

    pgl_raster_planes pl;
    pgl_raster_triangle_planes(params, v0, v1, v2, &pl);
    const emitter e = {params, sink, user};
    pgl_span s;
    for (int32_t y = y0; y < y1; y++) {
        int32_t run = -1;
        for (int32_t x = x0; x <= x1; x++) {
            float c = x < x1 ? tri_coverage(&t, x, y) : 0.0f;
            if (x < x1 && stippled_out(params, x, y))
                c = 0.0f;
            if (c >= 1.0f) {
                if (run < 0)
                    run = x;
                continue;
            }
            if (run >= 0) {
                pgl_raster_eval(params, &pl, run, y, &s);
                s.x = run;
                s.y = y;
                emit(&e, &s, x - run, 1.0f);
                run = -1;
            }
            if (c > 0.0f) {
                pgl_raster_eval(params, &pl, x, y, &s);
                s.x = x;
                s.y = y;
                emit(&e, &s, 1, c);
            }
        }
    }
}
