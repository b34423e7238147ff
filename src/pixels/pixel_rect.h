/* Rasterization of pixel rectangles and bitmaps (GL 1.1 sections 3.6.3 and 3.7): a
 * recorded glBitmap or glDrawPixels (record/pixel_rect.h) into spans.
 *
 * Pure: a function of the command, the setup of the draw state it was recorded after
 * (its clip rectangle: framebuffer and scissor; its texture and fog) and the fragment
 * state of its segment (for the fog of pixel spans, whose colours are finished here).
 * Every span carries (segment, order). */
#ifndef PGL_PIXELS_PIXEL_RECT_H
#define PGL_PIXELS_PIXEL_RECT_H

#include "fragment/fragment.h"
#include "geometry/geometry.h"
#include "record/pixel_rect.h"

void pgl_pixel_rect_draw(const pgl_geometry_setup *setup, const pgl_frag_state *frag,
                         const pgl_cmd_pixels *cmd, uint32_t segment, uint32_t order,
                         pgl_span_sink sink, void *user);

#endif
