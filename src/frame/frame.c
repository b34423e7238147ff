/* Ending a frame: replay, then assembly into the application's buffer.
 *
 * This rank's rows of the framebuffer (ctx->band) persist from frame to frame, as GL's
 * framebuffer does. At the frame's end the command stream is replayed in order: a state
 * command derives the geometry setup and fragment state once; primitives go through
 * geometry and rasterization, and their spans to the fragment stage; clears go straight
 * to the fragment stage. Today every rank renders its whole stream into all rows (which
 * is the replicated-stream result on any number of ranks); the span exchange between
 * ranks replaces the local sink below without changing any stage. */
#include "frame/frame.h"

#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

#include "fragment/fog.h"
#include "geometry/geometry.h"
#include "record/vsource.h"

static uint32_t depth_max_for_bits(int bits)
{
    return bits >= 32 ? 0xFFFFFFFFu : (uint32_t)((1ull << bits) - 1);
}

int pgl_frame_bind(pgl_context *ctx, int width, int height)
{
    pgl_band *b = &ctx->band;
    if (b->color && b->width == width && b->height == height)
        return 0;
    size_t pixels = (size_t)width * (size_t)height;
    uint8_t *color = calloc(pixels, 4);
    uint32_t *depth = ctx->depth_bits ? calloc(pixels, sizeof *depth) : NULL;
    if (!color || (ctx->depth_bits && !depth)) {
        free(color);
        free(depth);
        return -1;
    }
    pgl_frame_release(ctx);
    b->width = width;
    b->height = height;
    b->y0 = 0;
    b->ystep = 1;
    b->rows = height;
    b->color = color;
    b->depth = depth;
    b->depth_max = depth_max_for_bits(ctx->depth_bits);
    return 0;
}

void pgl_frame_release(pgl_context *ctx)
{
    free(ctx->band.color);
    free(ctx->band.depth);
    memset(&ctx->band, 0, sizeof ctx->band);
    free(ctx->depth_export);
    ctx->depth_export = NULL;
    ctx->depth_export_bytes = 0;
}

static void fragment_state_from(const pgl_draw_state *s, const pgl_band *band,
                                pgl_frag_state *f)
{
    f->depth_test = s->depth.test && band->depth != NULL;
    f->depth_func = (uint8_t)(s->depth.func - GL_NEVER);
    f->depth_write = s->depth.mask;
    for (int i = 0; i < 4; i++)
        f->color_write[i] = s->color_mask[i];
    pgl_frag_fog_setup(f, s->fog.enabled, s->fog.mode, s->fog.density, s->fog.start,
                       s->fog.end, s->fog.color);
}

/* The sink of the one-rank frame: spans go straight to the fragment stage. */
typedef struct local_sink {
    const pgl_band *band;
    const pgl_frag_state *state;
} local_sink;

static void apply_local(void *user, const pgl_span *span)
{
    const local_sink *l = user;
    pgl_frag_apply_span(l->band, l->state, span);
}

static void clear_from(const pgl_cmd_clear *cmd, const pgl_draw_state *s, const pgl_band *band,
                       pgl_frag_clear *c)
{
    c->x0 = 0;
    c->y0 = 0;
    c->x1 = band->width;
    c->y1 = band->height;
    if (s->scissor.enabled) {
        int64_t x0 = s->scissor.x, y0 = s->scissor.y;
        int64_t x1 = x0 + s->scissor.width, y1 = y0 + s->scissor.height;
        c->x0 = (int32_t)(x0 > 0 ? (x0 < band->width ? x0 : band->width) : 0);
        c->y0 = (int32_t)(y0 > 0 ? (y0 < band->height ? y0 : band->height) : 0);
        c->x1 = (int32_t)(x1 < band->width ? (x1 > 0 ? x1 : 0) : band->width);
        c->y1 = (int32_t)(y1 < band->height ? (y1 > 0 ? y1 : 0) : band->height);
    }
    c->clear_color = (cmd->mask & GL_COLOR_BUFFER_BIT) != 0;
    /* The depth mask governs depth clears (GL 1.1 section 4.2.3). */
    c->clear_depth = (cmd->mask & GL_DEPTH_BUFFER_BIT) && s->depth.mask;
    for (int i = 0; i < 4; i++) {
        c->color[i] = pgl_frag_color_to_ubyte(cmd->color[i]);
        c->color_write[i] = s->color_mask[i];
    }
    c->depth = pgl_frag_depth_to_fixed(cmd->depth, band->depth_max);
}

static void replay(pgl_context *ctx)
{
    const pgl_band *band = &ctx->band;
    pgl_geometry_setup setup;
    pgl_frag_state frag = {0};
    local_sink sink = {.band = band, .state = &frag};
    const pgl_draw_state *state = NULL;
    uint32_t seq = 0;

    for (const pgl_cmd *cmd = ctx->stream.head; cmd; cmd = cmd->next) {
        switch (cmd->kind) {
        case PGL_CMD_STATE:
            state = &((const pgl_cmd_state *)cmd)->state;
            pgl_geometry_setup_init(&setup, state, band->width, band->height, 0);
            fragment_state_from(state, band, &frag);
            break;
        case PGL_CMD_PRIMITIVE: {
            const pgl_cmd_primitive *p = (const pgl_cmd_primitive *)cmd;
            if (state)
                pgl_vsource_draw(&ctx->vscratch, &setup, p, &seq, apply_local, &sink);
            break;
        }
        case PGL_CMD_CLEAR:
            if (state) {
                pgl_frag_clear c;
                clear_from((const pgl_cmd_clear *)cmd, state, band, &c);
                pgl_frag_apply_clear(band, &c);
            }
            break;
        }
    }
}

/* Writes the framebuffer into the application's buffer in its format and layout. */
static void assemble(pgl_context *ctx)
{
    const pgl_band *band = &ctx->band;
    int bpp = (ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR) ? 3 : 4;
    size_t row_pixels = ctx->user_row_length > 0 ? (size_t)ctx->user_row_length
                                                 : (size_t)ctx->width;
    int order[4];
    switch (ctx->format) {
    case OSMESA_BGRA: order[0] = 2; order[1] = 1; order[2] = 0; order[3] = 3; break;
    case OSMESA_ARGB: order[0] = 3; order[1] = 0; order[2] = 1; order[3] = 2; break;
    case OSMESA_BGR: order[0] = 2; order[1] = 1; order[2] = 0; order[3] = -1; break;
    default: order[0] = 0; order[1] = 1; order[2] = 2; order[3] = bpp == 4 ? 3 : -1; break;
    }
    uint8_t *out = ctx->buffer;
    int width = ctx->width < band->width ? ctx->width : band->width;
    for (int32_t row = 0; row < band->rows; row++) {
        int32_t y = band->y0 + row * band->ystep;
        int32_t out_row = ctx->y_up ? y : ctx->height - 1 - y;
        if (out_row < 0 || out_row >= ctx->height)
            continue;
        const uint8_t *src = band->color + (size_t)row * (size_t)band->width * 4;
        uint8_t *dst = out + (size_t)out_row * row_pixels * (size_t)bpp;
        if (bpp == 4 && order[0] == 0 && order[3] == 3) {
            memcpy(dst, src, (size_t)width * 4);
            continue;
        }
        for (int x = 0; x < width; x++, src += 4, dst += bpp)
            for (int k = 0; k < bpp; k++)
                dst[k] = src[order[k]];
    }
}

void pgl_frame_finish(pgl_context *ctx)
{
    if (ctx->buffer && ctx->band.color)
        replay(ctx);
    pgl_stream_reset(&ctx->stream);
    /* The stream no longer holds a state command for the next primitive to refer to. */
    ctx->draw_state_dirty = 1;
    if (ctx->buffer && ctx->band.color)
        assemble(ctx);
}

const uint8_t *pgl_frame_color_image(pgl_context *ctx)
{
    return ctx->band.color;
}

const uint32_t *pgl_frame_depth_image(pgl_context *ctx)
{
    return ctx->band.depth;
}

void *pgl_frame_export_depth(pgl_context *ctx)
{
    pgl_frame_finish(ctx);
    const uint32_t *depth = pgl_frame_depth_image(ctx);
    if (!depth)
        return NULL;
    size_t n = (size_t)ctx->band.width * (size_t)ctx->band.height;
    size_t bytes = n * (ctx->depth_bits <= 16 ? 2 : 4);
    if (ctx->depth_export_bytes != bytes) {
        void *p = realloc(ctx->depth_export, bytes);
        if (!p)
            return NULL;
        ctx->depth_export = p;
        ctx->depth_export_bytes = bytes;
    }
    if (ctx->depth_bits <= 16) {
        uint16_t *d = ctx->depth_export;
        for (size_t i = 0; i < n; i++)
            d[i] = (uint16_t)depth[i];
    } else {
        memcpy(ctx->depth_export, depth, bytes);
    }
    return ctx->depth_export;
}
