/* Convex polygon fill shared by triangles and lines (internal to src/raster).
 *
 * Coordinates are llvmpipe-style fixed point on the pixel-centre lattice: a window
 * coordinate v becomes round((v - 0.5) * 256), so the centre of pixel (px, py) sits at
 * exactly (256 px, 256 py) and every inside test is exact integer arithmetic. Window y is
 * up. A centre exactly on an edge belongs to the polygon when the edge is a left edge
 * (interior towards +x) or a horizontal bottom edge (interior towards +y): the rule
 * Mesa's llvmpipe applies for GL, measured in conformance/unit/raster.
 *
 * Attributes are planes in window space, evaluated at pixel centres (x + 0.5, y + 0.5)
 * relative to an origin near the primitive, which keeps float cancellation small. */
#ifndef PGL_RASTER_FILL_H
#define PGL_RASTER_FILL_H

#include <stdint.h>

#include "raster/span.h"

#define PGL_FIX_ORDER 8
#define PGL_FIX_ONE (1 << PGL_FIX_ORDER)

/* Window coordinate to lattice fixed point: subtract the half-pixel offset, then round
 * to nearest with ties to even (as lrintf in the default rounding mode does). */
static inline int64_t pgl_raster_snap(float v)
{
    return (int64_t)__builtin_lrintf((v - 0.5f) * (float)PGL_FIX_ONE);
}

/* llvmpipe's util_iround, used by its line and point setup: round half away from
 * zero, computed as a float addition followed by truncation. */
static inline int64_t pgl_raster_iround(float v)
{
    return v >= 0.0f ? (int64_t)(v + 0.5f) : (int64_t)(v - 0.5f);
}

/* Attribute planes: a(px, py) = a0 + ax * (px + 0.5 - ox) + ay * (py + 0.5 - oy). */
typedef struct pgl_raster_planes {
    float ox, oy;
    float z0, zx, zy;
    float q0, qx, qy;
    float c0[4], cx[4], cy[4];
    float f0, fx, fy;           /* fog coordinate, under PGL_SPAN_FOG */
} pgl_raster_planes;

/* Emit the spans of the convex polygon x[0..n), y[0..n) (lattice fixed point, either
 * winding, n <= 4), clipped to the params' rectangle, one span per row, rows upwards.
 * Degenerate (zero-area) polygons produce nothing. */
void pgl_raster_fill(const pgl_raster_params *params, const int64_t *x, const int64_t *y,
                     int n, const pgl_raster_planes *planes, pgl_span_sink sink, void *user);

/* The same, keeping only the pixels the polygon stipple rows (span.h) draw: each span
 * is cut into the runs of its row's pattern, each run evaluated at its own first pixel
 * as any span is. */
void pgl_raster_fill_stippled(const pgl_raster_params *params, const int64_t *x,
                              const int64_t *y, int n, const pgl_raster_planes *planes,
                              const uint32_t *rows, pgl_span_sink sink, void *user);

/* The attribute planes of a filled triangle (and its texture planes, when
 * params->tex_planes is set), as pgl_raster_triangle fits them (triangle.c). */
void pgl_raster_triangle_planes(const pgl_raster_params *params, const pgl_wvertex *v0,
                                const pgl_wvertex *v1, const pgl_wvertex *v2,
                                pgl_raster_planes *out);

/* Applies coverage (in [0, 1]) to a one-pixel span: into its alpha, or, for a textured
 * primitive (whose colour the texture environment may replace), into its flags for the
 * texture stage (span.h, raster/smooth.c). */
void pgl_raster_cover(pgl_span *s, float coverage, int textured);

/* Evaluate the planes at pixel (px, py) into a span's start values and steps. */
void pgl_raster_eval(const pgl_raster_params *params, const pgl_raster_planes *planes,
                     int32_t px, int32_t py, pgl_span *span);

#endif
