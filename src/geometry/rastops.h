/* Polygon offset and line stipple, the per-primitive parts of GL 1.1 sections 3.5.5 and
 * 3.4.2, as the geometry stage applies them (geometry.c), in window space, after
 * clipping: pure functions of window coordinates.
 *
 * Polygon offset: offset = m * factor + r * units, m = max(|dz/dx|, |dz/dy|) of the
 * triangle's plane (the maximum-slope choice GL 1.1 allows, which is Mesa's: its draw
 * module's offset stage and llvmpipe's triangle setup both take the larger absolute
 * partial derivative), r the depth buffer's resolution (stream.h offset_r). Filled
 * triangles add it to every fragment's depth, which the fragment stage clamps to [0, 1];
 * outlines and vertices of polygons in GL_LINE / GL_POINT mode add it to their vertices'
 * depth, clamped there, as Mesa's offset stage does before its unfilled stage.
 *
 * Line stipple: as Mesa 22's draw module (llvmpipe's path) does it, a stippled segment
 * of window length l = max(|dx|, |dy|) takes ceil(l) steps of the stipple counter, one a
 * pixel along its major axis; each run of steps whose pattern bits are 1 is drawn as a
 * segment of its own, from t = first step / l to t = end step / l of the original (the
 * last run to 1), rasterized with the ordinary line rules. Wide lines are stippled the
 * same way, each run drawn wide. The counter is (number of steps taken) mod 16 factor,
 * so it is a function of the lengths of the segments before this one since the last
 * reset: a rank drawing a later part of a strip recomputes it from the strip's earlier
 * segments (geometry.c) and gets the value one rank would have carried. */
#ifndef PGL_GEOMETRY_RASTOPS_H
#define PGL_GEOMETRY_RASTOPS_H

#include <stdint.h>

#include "context/state.h"

/* The depth offset of the triangle with window vertices (x[i], y[i], z[i]) (y in either
 * direction: only absolute slopes count); 0 for a degenerate one. */
float pgl_polygon_offset(const pgl_polygon_state *polygon, float r, const float x[3],
                         const float y[3], const float z[3]);

/* The number of counter steps a segment from (x0, y0) to (x1, y1) takes. */
uint32_t pgl_stipple_steps(float x0, float y0, float x1, float y1);

/* The counter after steps more steps from counter. */
static inline uint32_t pgl_stipple_advance(const pgl_line_state *line, uint32_t counter,
                                           uint32_t steps)
{
    const uint32_t period = 16u * (uint32_t)line->stipple_factor;
    return (uint32_t)(((uint64_t)counter + steps) % period);
}

/* Cuts the segment (x0, y0) - (x1, y1) into its drawn runs: calls run(user, t0, t1) for
 * each, t the parameter along the segment. Returns the counter after it. */
uint32_t pgl_stipple_runs(const pgl_line_state *line, uint32_t counter, float x0, float y0,
                          float x1, float y1, void (*run)(void *user, float t0, float t1),
                          void *user);

#endif
