/* glDrawPixels' drawing, for glCopyPixels (api/copy_pixels.c), which draws what it read
 * as glDrawPixels draws a client image. */
#ifndef PGL_API_DRAW_PIXELS_H
#define PGL_API_DRAW_PIXELS_H

#include <GL/gl.h>

#include "context/context.h"

/* Draws a tightly packed (alignment 1) image at the current raster position with the
 * current zoom and pixel transfer, as glDrawPixels executed would, the errors of its
 * format that depend on the state included. */
void pgl_draw_pixels_image(pgl_context *ctx, GLsizei width, GLsizei height, GLenum format,
                           GLenum type, const void *pixels);

#endif
