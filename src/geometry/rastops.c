/* Polygon offset and line stipple in window space (see rastops.h).
 *
 * Workload: one offset per offset triangle; one pass over a stippled segment's pixels
 * (a handful of operations each), which is small beside rasterizing them. */
#include "geometry/rastops.h"

#include <math.h>

float pgl_polygon_offset(const pgl_polygon_state *polygon, float r, const float x[3],
                         const float y[3], const float z[3])
{
    /* Edges from the third vertex; the plane's normal from their cross product. */
    const float ex = x[0] - x[2], ey = y[0] - y[2], ez = z[0] - z[2];
    const float fx = x[1] - x[2], fy = y[1] - y[2], fz = z[1] - z[2];
    const float det = ex * fy - ey * fx;
    if (det == 0.0f || !isfinite(det))
        return 0.0f;
    const float inv_det = 1.0f / det;
    const float a = ey * fz - ez * fy;
    const float b = ez * fx - ex * fz;
    const float dzdx = fabsf(a * inv_det);
    const float dzdy = fabsf(b * inv_det);
    const float m = dzdx > dzdy ? dzdx : dzdy;
    return polygon->offset_units * r + m * polygon->offset_factor;
}

uint32_t pgl_stipple_steps(float x0, float y0, float x1, float y1)
{
    const float dx = fabsf(x1 - x0), dy = fabsf(y1 - y0);
    const float length = dx > dy ? dx : dy;
    if (!isfinite(length) || length > 1e9f)
        return 0;
    return (uint32_t)ceilf(length);
}

static inline int stipple_on(const pgl_line_state *line, uint32_t counter)
{
    const uint32_t bit = (counter / (uint32_t)line->stipple_factor) & 15u;
    return ((uint32_t)line->stipple_pattern >> bit) & 1u;
}

uint32_t pgl_stipple_runs(const pgl_line_state *line, uint32_t counter, float x0, float y0,
                          float x1, float y1, void (*run)(void *user, float t0, float t1),
                          void *user)
{
    const float dx = fabsf(x1 - x0), dy = fabsf(y1 - y0);
    const float length = dx > dy ? dx : dy;
    const uint32_t steps = pgl_stipple_steps(x0, y0, x1, y1);
    int on = 0;
    uint32_t start = 0;
    for (uint32_t i = 0; i < steps; i++) {
        const int bit = stipple_on(line, counter);
        if (bit != on) {
            if (on) {
                if (start != i)
                    run(user, (float)start / length, (float)i / length);
            } else {
                start = i;
            }
            on = bit;
        }
        counter = pgl_stipple_advance(line, counter, 1);
    }
    if (on && (float)start < length)
        run(user, (float)start / length, 1.0f);
    return counter;
}
