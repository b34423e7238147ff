/* Capturing draw state and appending commands (see record.h, stream.h). */
#include "record/record.h"

#include <string.h>

#include "geometry/geometry.h"
#include "texture/sample.h"

static void capture(const pgl_context *ctx, pgl_draw_state *d)
{
    const pgl_gl_state *gl = &ctx->gl;
    memcpy(d->modelview, ctx->modelview.m[ctx->modelview.depth - 1], sizeof d->modelview);
    memcpy(d->projection, ctx->projection.m[ctx->projection.depth - 1], sizeof d->projection);
    d->viewport = gl->viewport;
    for (int i = 0; i < PGL_MAX_CLIP_PLANES; i++)
        for (int k = 0; k < 4; k++)
            d->clip_plane[i][k] = (float)gl->transform.clip_plane[i][k];
    d->clip_enabled = gl->transform.clip_enabled;
    d->point = gl->point;
    d->line = gl->line;
    d->polygon = gl->polygon;
    d->shading = gl->shading;
    d->scissor = gl->scissor;
    d->depth = gl->depth;
    memcpy(d->color_mask, gl->color.mask, sizeof d->color_mask);
    d->perspective_hint = gl->hint.perspective_correction;
    d->lighting = gl->lighting;
    d->normalize = gl->transform.normalize;
    d->rescale_normal = gl->transform.rescale_normal;
    d->fog = gl->fog;
    d->materials = NULL;
    d->material_count = 0;
    d->texture.sampler.levels = NULL;
    d->texgen = gl->texture.gen;
    memcpy(d->texture_matrix, ctx->texture.m[ctx->texture.depth - 1], sizeof d->texture_matrix);
    d->color_ops = gl->color.ops;
    d->stencil = gl->stencil;
    const int depth_bits = ctx->depth_bits ? ctx->depth_bits : 24;
    d->offset_r = (float)(2.0 / (double)((1ull << depth_bits) - 1));
    d->polygon_stipple = gl->polygon_stipple;
}

static void release_levels(void *levels)
{
    pgl_tex_levels_release(levels);
}

/* The texture a primitive is drawn with (GL 1.1 section 3.8.10: the 2D texture when
 * GL_TEXTURE_2D is enabled, else the 1D one), referenced until the frame ends; none when
 * texturing is off or the texture is not complete. -1 when out of memory. */
static int capture_texture(pgl_context *ctx, pgl_draw_state *d)
{
    const pgl_texture_state *ts = &ctx->gl.texture;
    const pgl_tex_object *obj = NULL;
    int dims = 0;
    if (ts->enabled_2d) {
        obj = pgl_tex_bound(ctx, 2);
        dims = 2;
    } else if (ts->enabled_1d) {
        obj = pgl_tex_bound(ctx, 1);
        dims = 1;
    }
    int count = 0;
    if (!obj || !obj->levels || !pgl_tex_complete(obj->levels, dims, obj->params.min_filter, &count))
        return 0;
    if (pgl_stream_defer(&ctx->stream, release_levels, obj->levels) != 0)
        return -1;
    pgl_tex_levels_ref(obj->levels);
    d->texture.sampler.levels = obj->levels;
    d->texture.sampler.dims = dims;
    d->texture.sampler.level_count = count;
    d->texture.sampler.params = obj->params;
    d->texture.env_mode = ts->env_mode;
    memcpy(d->texture.env_color, ts->env_color, sizeof d->texture.env_color);
    return 0;
}

static void out_of_memory(pgl_context *ctx)
{
    ctx->stream.out_of_memory = 1;
    pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to record the command into the frame");
}

int pgl_record_draw_state(pgl_context *ctx)
{
    if (!ctx->draw_state_dirty)
        return 0;
    pgl_cmd_state *cmd = pgl_stream_alloc(&ctx->stream, sizeof *cmd);
    if (!cmd) {
        out_of_memory(ctx);
        return -1;
    }
    capture(ctx, &cmd->state);
    if (capture_texture(ctx, &cmd->state) != 0) {
        out_of_memory(ctx);
        return -1;
    }
    pgl_stream_append(&ctx->stream, &cmd->hdr, PGL_CMD_STATE);
    ctx->draw_state_dirty = 0;
    return 0;
}

/* The stencil state is cooperative as a whole but for the clear value, which travels
 * with each glClear. */
static int same_stencil(const pgl_stencil_state *a, const pgl_stencil_state *b)
{
    return a->test == b->test && a->func == b->func && a->ref == b->ref &&
           a->value_mask == b->value_mask && a->write_mask == b->write_mask &&
           a->fail == b->fail && a->zfail == b->zfail && a->zpass == b->zpass;
}

/* Whether d holds the cooperative part of gl: what frame/segments.c derives a segment's
 * fragment state and viewport from (the clear values travel with each glClear). */
static int same_cooperative(const pgl_gl_state *gl, const pgl_draw_state *d)
{
    const pgl_viewport_state *v = &gl->viewport, *w = &d->viewport;
    const pgl_fog_state *f = &gl->fog, *g = &d->fog;
    return v->x == w->x && v->y == w->y && v->width == w->width && v->height == w->height &&
           v->near_val == w->near_val && v->far_val == w->far_val &&
           gl->depth.test == d->depth.test && gl->depth.func == d->depth.func &&
           gl->depth.mask == d->depth.mask &&
           memcmp(gl->color.mask, d->color_mask, sizeof d->color_mask) == 0 &&
           f->enabled == g->enabled && f->mode == g->mode && f->density == g->density &&
           f->start == g->start && f->end == g->end &&
           memcmp(f->color, g->color, sizeof f->color) == 0 &&
           /* alpha test, blending, logic op, draw buffer: a struct without padding */
           memcmp(&gl->color.ops, &d->color_ops, sizeof d->color_ops) == 0 &&
           same_stencil(&gl->stencil, &d->stencil);
}

void pgl_record_cooperative(pgl_context *ctx)
{
    pgl_stream *s = &ctx->stream;
    /* Cooperative state cannot change between glBegin and glEnd. */
    if (ctx->begin_mode != PGL_NO_PRIMITIVE)
        return;
    /* Before the frame's first primitive or clear nothing has been drawn under the
     * state, and ranks compare it from that first command on (the state left by a
     * frame whose ranks disagreed is set again by then). */
    if (!s->last_state || same_cooperative(&ctx->gl, &s->last_state->state))
        return;
    ctx->draw_state_dirty = 1;
    pgl_record_draw_state(ctx);
}

void pgl_record_number_batches(pgl_context *ctx, pgl_cmd_primitive *cmd,
                               const pgl_share *share)
{
    cmd->units = pgl_geometry_units(cmd->mode, cmd->count);
    cmd->batch = share->batch;
    cmd->first_batch = ctx->stream.next_batch;
    ctx->stream.next_batch += pgl_share_batches(share, cmd->units);
}

/* Vertices of this rank's batches of a primitive of units units, k vertices each. */
static size_t mine_vertices(const pgl_share *share, uint64_t first_batch, uint32_t units,
                            uint32_t k)
{
    size_t n = 0;
    for (uint32_t u = 0, j = 0; u < units; u += share->batch, j++)
        if (pgl_share_mine(share, first_batch + j))
            n += (size_t)(units - u < share->batch ? units - u : share->batch) * k;
    return n;
}

void pgl_record_begin_end(pgl_context *ctx, GLenum mode)
{
    const size_t count = ctx->begin_count;
    if (count == 0 || count > UINT32_MAX)
        return;
    if (pgl_record_draw_state(ctx) != 0)
        return;
    pgl_cmd_primitive *cmd = pgl_stream_alloc(&ctx->stream, sizeof *cmd);
    if (!cmd) {
        out_of_memory(ctx);
        return;
    }
    /* The batches glBegin cut by (the same on every rank, as every rank makes the same
     * calls; a frame cannot end inside glBegin/glEnd, so this is normally where the
     * stream's numbering stands anyway). */
    const pgl_share share = ctx->begin_cut.share;
    const uint64_t next = ctx->stream.next_batch;
    ctx->stream.next_batch = ctx->begin_cut.first_batch;
    cmd->mode = mode;
    cmd->count = (uint32_t)count;
    cmd->source = NULL;
    /* Numbered only once it is sure to be appended: the replay numbers what it finds. */
    pgl_record_number_batches(ctx, cmd, &share);

    /* Other ranks draw most of a shared primitive: the context stored only this rank's
     * batches, in order; of them the whole units are kept (a last, partial unit has no
     * effect). */
    const uint32_t k = pgl_geometry_unit_vertices(mode);
    cmd->mine_only = ctx->begin_cut.active;
    size_t kept = cmd->mine_only ? mine_vertices(&share, cmd->first_batch, cmd->units, k) : count;
    if (kept > ctx->begin_kept)
        kept = ctx->begin_kept; /* never: what the cut stored covers them */
    pgl_rvertex *copy = kept ? pgl_stream_alloc(&ctx->stream, kept * sizeof *copy) : NULL;
    if (kept && !copy) {
        ctx->stream.next_batch = next;
        out_of_memory(ctx);
        return;
    }
    if (kept)
        memcpy(copy, ctx->begin_vertices, kept * sizeof *copy);
    cmd->count = (uint32_t)kept;
    cmd->vertices = copy;
    pgl_stream_append(&ctx->stream, &cmd->hdr, PGL_CMD_PRIMITIVE);
}

void pgl_record_clear(pgl_context *ctx, GLbitfield mask)
{
    if (pgl_record_draw_state(ctx) != 0)
        return;
    pgl_cmd_clear *cmd = pgl_stream_alloc(&ctx->stream, sizeof *cmd);
    if (!cmd) {
        out_of_memory(ctx);
        return;
    }
    cmd->mask = mask;
    memcpy(cmd->color, ctx->gl.color.clear, sizeof cmd->color);
    cmd->depth = ctx->gl.depth.clear;
    cmd->stencil = ctx->gl.stencil.clear;
    memcpy(cmd->accum, ctx->gl.accum_clear, sizeof cmd->accum);
    pgl_stream_append(&ctx->stream, &cmd->hdr, PGL_CMD_CLEAR);
}

void pgl_record_accum(pgl_context *ctx, GLenum op, float value)
{
    if (pgl_record_draw_state(ctx) != 0)
        return;
    pgl_cmd_accum *cmd = pgl_stream_alloc(&ctx->stream, sizeof *cmd);
    if (!cmd) {
        out_of_memory(ctx);
        return;
    }
    cmd->op = op;
    cmd->value = value;
    cmd->read_none = ctx->gl.read_buffer == GL_NONE;
    pgl_stream_append(&ctx->stream, &cmd->hdr, PGL_CMD_ACCUM);
}
