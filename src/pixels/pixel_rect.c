/* Rasterization of pixel rectangles and bitmaps (see pixel_rect.h).
 *
 * Coverage: image pixel (i, j) makes the fragments of the window pixels whose centres
 * lie in its zoomed rectangle from x + zx i to x + zx (i + 1) (and likewise in y; with
 * a negative zoom the rectangle runs the other way), so the source column of window
 * column c is floor((c + 0.5 - x) / zx), when that is in [0, width). A centre on the
 * boundary of two source pixels goes to the one whose rectangle starts there (GL 1.1
 * leaves the boundary open; Mesa's choice there follows from its float rounding and is
 * not one rule: the scenes keep centres off the boundaries). Only columns and
 * rows of the clip rectangle are visited: the work is bounded by the framebuffer
 * whatever the image's size and zoom.
 *
 * Colour: the fragments of a bitmap and a depth image have the raster colour; those of
 * a colour image their own; a stencil image's are no fragments: its values are written
 * to the stencil buffer through the write mask alone (GL 1.1 section 4.3.1). Where the draw state textures, each is textured with the
 * raster texture coordinates (one texel lookup per rectangle: the coordinates do not
 * vary, and magnification applies as they have no derivatives). Fog: a bitmap's flat
 * spans and a depth image's spans carry the raster distance as their fog coordinate
 * and the owner fogs them; a colour image's pixel spans are finished here, fog
 * included, as the texture stage finishes its pixel spans.
 *
 * Workload: text code draws many small bitmaps (a glyph is some 8 x 13 bits); an image
 * is drawn once or a few times a frame. */
#include "pixels/pixel_rect.h"

#include <math.h>
#include <string.h>

#include "fragment/fog.h"
#include "texture/env.h"
#include "texture/sample.h"

/* The window columns (or rows) [*lo, *hi) within [clip0, clip1) that may take a source
 * pixel of an image of n pixels from origin o at zoom z. */
static void window_range(float o, float z, int32_t n, int32_t clip0, int32_t clip1,
                         int32_t *lo, int32_t *hi)
{
    const double a = o, b = (double)o + (double)z * (double)n;
    double first = floor(fmin(a, b)) - 1.0, last = ceil(fmax(a, b)) + 1.0;
    *lo = first > (double)clip0 ? (int32_t)first : clip0;
    *hi = last < (double)clip1 ? (int32_t)last : clip1;
    if (*hi < *lo)
        *hi = *lo;
}

/* The source index of window column (or row) c, or -1 outside the image. */
static int32_t source_index(int32_t c, float o, float z, int32_t n)
{
    if (z == 0.0f)
        return -1;
    const double s = floor(((double)c + 0.5 - (double)o) / (double)z);
    return s >= 0.0 && s < (double)n ? (int32_t)s : -1;
}

/* The texel the raster texture coordinates pick, or 0 when the state does not texture. */
static int raster_texel(const pgl_draw_state *s, const float tex[4], float texel[4])
{
    if (!s->texture.sampler.levels)
        return 0;
    const float q = tex[3] != 0.0f ? tex[3] : 1.0f;
    pgl_tex_sample(&s->texture.sampler, tex[0] / q, tex[1] / q, -128.0f, texel);
    return 1;
}

static void textured(const pgl_draw_state *s, const float texel[4], float rgba[4])
{
    const pgl_tex_base base = s->texture.sampler.levels->level[0].format.base;
    pgl_tex_env(s->texture.env_mode, base, s->texture.env_color, texel, rgba);
}

/* Bit (i, j) of a bitmap laid out by unpack (section 3.6.3: rows padded to the
 * alignment, skip rows and pixels, most significant bit first unless lsb_first). */
static int bitmap_bit(const pgl_cmd_pixels *cmd, size_t stride, int32_t i, int32_t j)
{
    const pgl_pixel_store *u = &cmd->unpack;
    const size_t bit = (size_t)u->skip_pixels + (size_t)i;
    const uint8_t byte = ((const uint8_t *)cmd->data)[((size_t)u->skip_rows + (size_t)j) * stride +
                                                      bit / 8];
    const unsigned shift = u->lsb_first ? (unsigned)(bit % 8) : 7u - (unsigned)(bit % 8);
    return (byte >> shift) & 1u;
}

static void flat_span(pgl_span *sp, const pgl_cmd_pixels *cmd, const float color[4], int fog)
{
    memset(sp, 0, sizeof *sp);
    sp->flags = PGL_SPAN_FLAT | (fog ? PGL_SPAN_FOG : 0u);
    sp->z = cmd->z;
    memcpy(sp->c, color, sizeof sp->c);
    sp->q = 1.0f;
    sp->f = cmd->distance;
}

static void draw_bitmap(const pgl_geometry_setup *g, const pgl_cmd_pixels *cmd,
                        const float color[4], uint32_t segment, uint32_t order,
                        pgl_span_sink sink, void *user)
{
    const pgl_raster_params *r = &g->raster;
    const pgl_pixel_store *u = &cmd->unpack;
    const size_t length = u->row_length > 0 ? (size_t)u->row_length : (size_t)cmd->width;
    const size_t align = u->alignment > 0 ? (size_t)u->alignment : 1;
    const size_t stride = ((length + 7) / 8 + align - 1) / align * align;
    const int32_t x0 = (int32_t)cmd->x, y0 = (int32_t)cmd->y;
    int32_t c0, c1, r0, r1;
    window_range(cmd->x, 1.0f, cmd->width, r->clip_x0, r->clip_x1, &c0, &c1);
    window_range(cmd->y, 1.0f, cmd->height, r->clip_y0, r->clip_y1, &r0, &r1);
    pgl_span sp;
    flat_span(&sp, cmd, color, g->fog);
    sp.segment = segment;
    sp.order = order;
    for (int32_t y = r0; y < r1; y++) {
        const int32_t j = y - y0;
        if (j < 0 || j >= cmd->height)
            continue;
        int32_t run = -1;
        for (int32_t x = c0; x <= c1; x++) {
            const int32_t i = x - x0;
            const int on = x < c1 && i >= 0 && i < cmd->width && bitmap_bit(cmd, stride, i, j);
            if (on && run < 0) {
                run = x;
            } else if (!on && run >= 0) {
                sp.y = y;
                sp.x = run;
                sp.n = x - run;
                sink(user, &sp);
                run = -1;
            }
        }
    }
}

/* A colour, depth or stencil image: each window row that takes a source row is cut into
 * pieces of at most 12 pixels, each one span (first 0) of its kind. */
static void draw_image(const pgl_geometry_setup *g, const pgl_frag_state *frag,
                       const pgl_cmd_pixels *cmd, const float raster_color[4],
                       uint32_t segment, uint32_t order, pgl_span_sink sink, void *user)
{
    const pgl_raster_params *r = &g->raster;
    const pgl_draw_state *s = g->state;
    float texel[4];
    const int tex = raster_texel(s, cmd->tex, texel);
    const int fog = frag->fog != PGL_FOG_OFF;
    int32_t c0, c1, r0, r1;
    window_range(cmd->x, cmd->zoom_x, cmd->width, r->clip_x0, r->clip_x1, &c0, &c1);
    window_range(cmd->y, cmd->zoom_y, cmd->height, r->clip_y0, r->clip_y1, &r0, &r1);
    pgl_span sp;
    memset(&sp, 0, sizeof sp);
    sp.segment = segment;
    sp.order = order;
    sp.z = cmd->z;
    uint8_t depth_color[4];
    switch (cmd->kind) {
    case PGL_PIXELS_DEPTH: {
        /* The raster colour, already textured; fogged here as pixel spans are. */
        sp.flags = PGL_SPAN_DEPTHS;
        float rgba[4];
        memcpy(rgba, raster_color, sizeof rgba);
        if (fog)
            pgl_frag_fog(frag, cmd->distance, rgba);
        for (int ch = 0; ch < 4; ch++)
            depth_color[ch] = pgl_frag_ubyte(rgba[ch]);
        break;
    }
    case PGL_PIXELS_STENCIL: sp.flags = PGL_SPAN_STENCILS; break;
    default: sp.flags = PGL_SPAN_PIXELS_FLAGS(0); break;
    }
    const int32_t piece = cmd->kind == PGL_PIXELS_DEPTH ? PGL_SPAN_MAX_DEPTHS : PGL_SPAN_MAX_PIXELS;
    for (int32_t y = r0; y < r1; y++) {
        const int32_t j = source_index(y, cmd->y, cmd->zoom_y, cmd->height);
        if (j < 0)
            continue;
        const size_t row = (size_t)j * (size_t)cmd->width;
        sp.y = y;
        sp.n = 0;
        for (int32_t x = c0; x <= c1; x++) {
            const int32_t i = x < c1 ? source_index(x, cmd->x, cmd->zoom_x, cmd->width) : -1;
            if (i >= 0) {
                if (sp.n == 0) {
                    sp.x = x;
                    if (cmd->kind == PGL_PIXELS_DEPTH)
                        memcpy(sp.zc, depth_color, sizeof sp.zc);
                }
                const size_t at = row + (size_t)i;
                if (cmd->kind == PGL_PIXELS_DEPTH) {
                    sp.zs[sp.n] = ((const float *)cmd->data)[at];
                } else if (cmd->kind == PGL_PIXELS_STENCIL) {
                    sp.sv[sp.n] = ((const uint8_t *)cmd->data)[at];
                } else {
                    const uint8_t *src = (const uint8_t *)cmd->data + at * 4;
                    uint8_t *px = sp.px[sp.n];
                    if (!tex && !fog) {
                        memcpy(px, src, 4);
                    } else {
                        float rgba[4];
                        for (int ch = 0; ch < 4; ch++)
                            rgba[ch] = (float)src[ch] / 255.0f;
                        if (tex)
                            textured(s, texel, rgba);
                        if (fog)
                            pgl_frag_fog(frag, cmd->distance, rgba);
                        for (int ch = 0; ch < 4; ch++)
                            px[ch] = pgl_frag_ubyte(rgba[ch]);
                    }
                }
                sp.n++;
            }
            if (sp.n > 0 && (i < 0 || sp.n == piece)) {
                sink(user, &sp);
                sp.n = 0;
            }
        }
    }
}

void pgl_pixel_rect_draw(const pgl_geometry_setup *setup, const pgl_frag_state *frag,
                         const pgl_cmd_pixels *cmd, uint32_t segment, uint32_t order,
                         pgl_span_sink sink, void *user)
{
    if (cmd->width <= 0 || cmd->height <= 0 || !cmd->data)
        return;
    float color[4];
    memcpy(color, cmd->color, sizeof color);
    float texel[4];
    if (raster_texel(setup->state, cmd->tex, texel))
        textured(setup->state, texel, color);
    switch (cmd->kind) {
    case PGL_PIXELS_BITMAP:
        draw_bitmap(setup, cmd, color, segment, order, sink, user);
        break;
    default:
        draw_image(setup, frag, cmd, color, segment, order, sink, user);
        break;
    }
}
