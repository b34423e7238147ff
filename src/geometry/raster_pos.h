/* The current raster position (GL 1.1 section 2.12): where glRasterPos puts it.
 *
 * Pure: a function of the GL state and the matrices current at the call, so the calling
 * rank computes it at once (glGet answers immediately) and every rank computes the same
 * value from the same calls. Also what selection and feedback need to report a
 * glBitmap, glDrawPixels or glCopyPixels as a position (their tokens carry it).
 *
 * The position is the vertex (x, y, z, w) transformed as a vertex would be: modelview,
 * projection, the clip test against the view volume and the enabled user clip planes
 * (a point is kept or dropped whole), the perspective division and the viewport. Its
 * associated data: the colour lit from the current normal, colour and material under
 * GL_LIGHTING (the front colour), otherwise the current colour clamped to [0, 1]; the
 * texture coordinates generated where texgen is on, then transformed by the texture
 * matrix; the distance from the eye. The arithmetic is that of the geometry stage
 * (geometry.c: float, Mesa's fused viewport mapping in llvmpipe's y-down window), so a
 * raster position lands on the pixel a point drawn there would. */
#ifndef PGL_GEOMETRY_RASTER_POS_H
#define PGL_GEOMETRY_RASTER_POS_H

#include "context/state.h"

/* What the raster position is computed from besides the GL state. */
typedef struct pgl_raster_pos_matrices {
    const float *modelview, *projection, *texture; /* column-major 4x4 */
    int fb_height;              /* framebuffer rows, for the y-down viewport mapping */
} pgl_raster_pos_matrices;

/* Transforms obj (object coordinates) into out, as section 2.12 says. When the point is
 * clipped, out->valid is GL_FALSE and the rest of out is left as it was (the position
 * and its data are then undefined by GL; PGL keeps the last valid ones). */
void pgl_raster_pos_compute(const pgl_gl_state *gl, const pgl_raster_pos_matrices *m,
                            const float obj[4], pgl_raster_state *out);

#endif
