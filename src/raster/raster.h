/* Rasterization setup: window-space points, lines and triangles into spans.
 *
 * Pure functions: no GL state, no context, no MPI. Each call emits every span of one
 * primitive, clipped to params->clip_*, through the sink, in increasing y and then x.
 * The rules follow GL 1.1 section 3 and, where GL leaves a choice, the choice Mesa's
 * llvmpipe makes, so that PGL's images agree with Mesa's (see raster/README.md). */
#ifndef PGL_RASTER_H
#define PGL_RASTER_H

#include "raster/span.h"

/* A filled triangle with GL's point-sampling rule: pixel centres inside it, and a tie
 * rule for centres exactly on an edge such that two triangles sharing an edge cover each
 * pixel along it exactly once. Either winding is accepted (culling is done before). */
void pgl_raster_triangle(const pgl_raster_params *params, const pgl_wvertex *v0,
                         const pgl_wvertex *v1, const pgl_wvertex *v2,
                         pgl_span_sink sink, void *user);

/* A line segment of width params->line_width (non-antialiased GL rules: diamond-exit
 * for width 1, x- or y-major runs of pixels for wider ones). Colour is interpolated
 * from v0 to v1 unless PGL_SPAN_FLAT is set. */
void pgl_raster_line(const pgl_raster_params *params, const pgl_wvertex *v0,
                     const pgl_wvertex *v1, pgl_span_sink sink, void *user);

/* The same, with the end points' y also given in llvmpipe's y-down window space of a
 * framebuffer of height rows: y_down = height - y in exact arithmetic, but as the
 * viewport transform rounded it, which decides the end pixels of segments whose ends lie
 * on pixel centres (see line.c). v0->y and v1->y still serve for the attributes. */
void pgl_raster_line_ydown(const pgl_raster_params *params, const pgl_wvertex *v0,
                           const pgl_wvertex *v1, int32_t height, float y0_down,
                           float y1_down, pgl_span_sink sink, void *user);

/* An antialiased line segment (raster/smooth.c): coverage in alpha. pgl_raster_line and
 * pgl_raster_line_ydown draw this one when params->smooth has PGL_RASTER_SMOOTH_LINES. */
void pgl_raster_line_smooth(const pgl_raster_params *params, const pgl_wvertex *v0,
                            const pgl_wvertex *v1, pgl_span_sink sink, void *user);

/* An antialiased point and filled triangle (raster/smooth_area.c): coverage in alpha,
 * drawn by pgl_raster_point and pgl_raster_triangle under PGL_RASTER_SMOOTH_POINTS and
 * PGL_RASTER_SMOOTH_POLYGONS. */
void pgl_raster_point_smooth(const pgl_raster_params *params, const pgl_wvertex *v,
                             pgl_span_sink sink, void *user);
void pgl_raster_triangle_smooth(const pgl_raster_params *params, const pgl_wvertex *v0,
                                const pgl_wvertex *v1, const pgl_wvertex *v2,
                                pgl_span_sink sink, void *user);

/* A non-antialiased point of size params->point_size. */
void pgl_raster_point(const pgl_raster_params *params, const pgl_wvertex *v,
                      pgl_span_sink sink, void *user);

#endif
