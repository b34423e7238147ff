/* Texturing one span: texture coordinates from planes, level of detail per 2x2 quad,
 * the sample (sample.h) and the environment (env.h), for the rasterizing rank before
 * the span exchange (docs/architecture.md, "Texturing").
 *
 * Level of detail follows Mesa's llvmpipe (facts in sample.h): one lambda per 2x2
 * pixel quad, from finite differences of the perspective-divided coordinates inside the
 * quad: d/dx is the quad's top-right minus top-left pixel, d/dy its lower-left minus
 * top-left, "top" and "lower" as llvmpipe sees them, y down. llvmpipe's quads are
 * aligned on even x and on even y_down = fb_height - 1 - y (its framebuffer rows run
 * from the top), so a span's pixel (x, y) belongs to the quad whose top-left pixel is
 * (x & ~1, fb_height - 1 - ((fb_height - 1 - y) & ~1)) in window coordinates. Every
 * pixel of a quad, inside the primitive or not, gets the same lambda, whichever span it
 * is textured in, so a row's result does not depend on how the primitive was cut.
 *
 * Workload: every textured fragment. Per span: the texture's view (levels resolved
 * once); then passes of up to 64 pixels with their coordinates, lods and texels on the
 * stack (no allocation). Per quad, four quads at a time in SSE2 lanes: three plane
 * evaluations, three divides, one log and the level choice (once per span for affine
 * planes). Per pixel, four at a time: one divide, the sample and the environment. */
#ifndef PGL_TEXTURE_SHADE_H
#define PGL_TEXTURE_SHADE_H

#include <stdint.h>

#include "raster/span.h"  /* pgl_tex_planes */
#include "texture/sample.h"
#include "texture/texture.h"

/* Textures pixels x .. x+n-1 of row y (window y up; fb_height is the framebuffer height,
 * for llvmpipe's y-down quads): rgba[i] holds pixel i's incoming colour and receives the
 * textured one. Level of detail from the planes' derivatives. A unit whose sampler has
 * level_count 0 (incomplete texture) leaves the colours as they are. */
void pgl_tex_shade_span(const pgl_tex_unit *unit, const pgl_tex_planes *planes, int32_t x,
                        int32_t y, int32_t n, int32_t fb_height, float (*rgba)[4]);

/* The same with the texture's view made once by the caller (pgl_tex_view_init of
 * unit->sampler): the texture stage makes it once a primitive. */
void pgl_tex_shade_span_view(const pgl_tex_unit *unit, const pgl_tex_view *view,
                             const pgl_tex_planes *planes, int32_t x, int32_t y, int32_t n,
                             int32_t fb_height, float (*rgba)[4]);

#endif
