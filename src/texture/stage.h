/* The texture stage: textured spans into pixel spans, at the rank that rasterized them.
 *
 * The geometry stage puts this sink between the rasterizer and the span sink of the
 * frame (the exchange, or the local fragment stage) for a textured primitive. For each
 * span it evaluates the fragment colours as the fragment stage would, textures them
 * (texture/shade.h), applies fog (GL 1.1 orders fog after texturing, section 3.9), and
 * hands on pixel spans (raster/span.h) that carry the finished colours, so the rank
 * that owns the row needs no texture: docs/architecture.md, "Texturing". */
#ifndef PGL_TEXTURE_STAGE_H
#define PGL_TEXTURE_STAGE_H

#include "fragment/fragment.h"
#include "raster/span.h"
#include "record/stream.h"
#include "texture/sample.h"

/* Which pixels [first, first + n) of a span will pass the depth test when it is
 * applied (pgl_frag_depth_pass), where the frame can know it before: on one rank,
 * where each span is applied as soon as it is made and nothing comes between. The stage
 * then textures only those, as a renderer with early depth tests does; the pixels that
 * fail would write nothing. Elsewhere NULL: a rank cannot know what other ranks' spans
 * will have done to a row before its own span reaches it. */
typedef int32_t (*pgl_tex_visible_fn)(const void *user, const pgl_span *span, int32_t first,
                                      int32_t n, uint8_t *pass);

typedef struct pgl_tex_stage {
    const pgl_tex_unit *unit;
    pgl_tex_view view;          /* the texture, resolved once a primitive */
    pgl_tex_planes planes;      /* the primitive's, written by the rasterizer */
    pgl_frag_state fog;         /* only the fog fields */
    int32_t fb_height;
    pgl_span_sink next;
    void *next_user;
    pgl_tex_visible_fn visible;         /* NULL: every pixel is textured */
    const void *visible_user;
} pgl_tex_stage;

/* Sets up the stage for primitives drawn with state (whose texture is on) into a
 * framebuffer of fb_height rows, handing pixel spans to next. */
void pgl_tex_stage_init(pgl_tex_stage *stage, const pgl_draw_state *state, int32_t fb_height,
                        pgl_span_sink next, void *next_user, pgl_tex_visible_fn visible,
                        const void *visible_user);

/* The sink: user is the pgl_tex_stage. */
void pgl_tex_stage_sink(void *user, const pgl_span *span);

#endif
