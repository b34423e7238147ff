/* Segments of a frame and the check that ranks agree on them (see segments.h).
 *
 * Segment records are zeroed before they are filled, so that they can be hashed and
 * compared as bytes. */
#include "frame/segments.h"

#include "fragment/color_ops.h"
#include "fragment/fog.h"
#include "fragment/stencil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "exchange/fault.h"

void pgl_coop_from_state(const pgl_draw_state *s, const pgl_band *band, pgl_coop_state *c)
{
    memset(c, 0, sizeof *c);
    c->frag.depth_test = s->depth.test && band->depth != NULL;
    c->frag.depth_func = (uint8_t)(s->depth.func - GL_NEVER);
    c->frag.depth_write = s->depth.mask;
    for (int i = 0; i < 4; i++)
        c->frag.color_write[i] = s->color_mask[i];
    pgl_frag_fog_setup(&c->frag, s->fog.enabled, s->fog.mode, s->fog.density, s->fog.start,
                       s->fog.end, s->fog.color);
    pgl_frag_stencil_setup(&c->frag, s->stencil.test, band->stencil != NULL, s->stencil.func,
                           s->stencil.ref, s->stencil.value_mask, s->stencil.write_mask,
                           s->stencil.fail, s->stencil.zfail, s->stencil.zpass);
    c->frag.stencil_draw_mask = (uint8_t)(s->stencil.write_mask & 0xFFu);
    c->viewport[0] = s->viewport.x;
    c->viewport[1] = s->viewport.y;
    c->viewport[2] = s->viewport.width;
    c->viewport[3] = s->viewport.height;
    c->depth_range[0] = (float)s->viewport.near_val;
    c->depth_range[1] = (float)s->viewport.far_val;
    /* Alpha test, blending, logic op, draw buffer (fragment/color_ops.h). GL_NONE writes
     * no colour (4.2.1); an OSMesa context has one colour buffer, which every other
     * accepted draw buffer names. */
    const pgl_color_ops_state *ops = &s->color_ops;
    c->frag.alpha_test = ops->alpha_test;
    c->frag.alpha_func = (uint8_t)(ops->alpha_func - GL_NEVER);
    c->frag.alpha_ref = pgl_frag_color_to_ubyte(ops->alpha_ref);
    if (ops->color_logic_op) {
        c->frag.logic_op = (uint8_t)(1 + (ops->logic_op - GL_CLEAR));
    } else if (ops->blend) {
        c->frag.blend = 1;
        c->frag.blend_src = pgl_frag_blend_factor(ops->blend_src);
        c->frag.blend_dst = pgl_frag_blend_factor(ops->blend_dst);
    }
    if (ops->draw_buffer == GL_NONE)
        for (int i = 0; i < 4; i++)
            c->frag.color_write[i] = 0;
}

static int32_t clamp_to(int64_t v, int32_t hi)
{
    return (int32_t)(v < 0 ? 0 : (v > hi ? hi : v));
}

void pgl_clear_from_command(const pgl_cmd_clear *cmd, const pgl_draw_state *s,
                            const pgl_band *band, pgl_frag_clear *c)
{
    memset(c, 0, sizeof *c);
    c->x1 = band->width;
    c->y1 = band->height;
    if (s->scissor.enabled) {
        int64_t x0 = s->scissor.x, y0 = s->scissor.y;
        c->x0 = clamp_to(x0, band->width);
        c->y0 = clamp_to(y0, band->height);
        c->x1 = clamp_to(x0 + s->scissor.width, band->width);
        c->y1 = clamp_to(y0 + s->scissor.height, band->height);
    }
    c->clear_color = (cmd->mask & GL_COLOR_BUFFER_BIT) != 0;
    /* The depth mask governs depth clears (GL 1.1 section 4.2.3). */
    c->clear_depth = (cmd->mask & GL_DEPTH_BUFFER_BIT) && s->depth.mask;
    for (int i = 0; i < 4; i++) {
        c->color[i] = pgl_frag_color_to_ubyte(cmd->color[i]);
        c->color_write[i] = s->color_mask[i];
    }
    c->depth = pgl_frag_depth_to_fixed(cmd->depth, band->depth_max);
    /* glDrawBuffer(GL_NONE): the colour buffer is not cleared (4.2.3). */
    if (s->color_ops.draw_buffer == GL_NONE)
        c->clear_color = 0;
    /* Stencil clears go through the stencil write mask (section 4.2.3), in 8 bits. */
    c->clear_stencil = (cmd->mask & GL_STENCIL_BUFFER_BIT) && band->stencil != NULL;
    c->stencil = (uint8_t)(cmd->stencil & 0xFF);
    c->stencil_write_mask = (uint8_t)(s->stencil.write_mask & 0xFFu);
    /* Accumulation clears: the scissor box, not the colour mask (4.2.3). */
    c->clear_accum = (cmd->mask & GL_ACCUM_BUFFER_BIT) && band->accum != NULL;
    for (int i = 0; i < 4 && c->clear_accum; i++)
        c->accum[i] = pgl_accum_clear_value(cmd->accum[i]);
}

void pgl_accum_from_command(const pgl_cmd_accum *cmd, const pgl_draw_state *s,
                            const pgl_band *band, pgl_frag_accum *a)
{
    /* The same rectangle a clear covers: the framebuffer, cut by the scissor box. */
    pgl_cmd_clear none;
    memset(&none, 0, sizeof none);
    pgl_frag_clear box;
    pgl_clear_from_command(&none, s, band, &box);
    memset(a, 0, sizeof *a);
    a->x0 = box.x0;
    a->y0 = box.y0;
    a->x1 = box.x1;
    a->y1 = box.y1;
    const int op = pgl_accum_op_of(cmd->op);
    a->op = (uint8_t)(op < 0 ? PGL_ACCUM_MULT : op);
    a->value = cmd->value;
    if (a->op == PGL_ACCUM_MULT && op < 0)
        a->value = 1.0f; /* not made by glAccum, which checks op: change nothing */
    a->read_color = !cmd->read_none;
    /* RETURN writes the draw buffer through the colour mask; GL_NONE writes nothing. */
    for (int i = 0; i < 4; i++)
        a->color_write[i] = s->color_ops.draw_buffer != GL_NONE && s->color_mask[i];
}

uint32_t pgl_segment_cursor_step(pgl_segment_cursor *cur, const pgl_cmd *cmd,
                                 const pgl_band *band)
{
    if (cmd->kind == PGL_CMD_STATE) {
        pgl_coop_state c;
        pgl_coop_from_state(&((const pgl_cmd_state *)cmd)->state, band, &c);
        if (!cur->started) {
            cur->started = 1;
            cur->coop = c;
        } else if (memcmp(&c, &cur->coop, sizeof c) != 0) {
            cur->coop = c;
            cur->segment++;
        }
    } else if (cmd->kind == PGL_CMD_CLEAR || cmd->kind == PGL_CMD_ACCUM) {
        cur->segment++;
    }
    return cur->segment;
}

static int push(pgl_segment_table *t, const pgl_segment *s)
{
    if (t->count == t->capacity) {
        size_t cap = t->capacity ? t->capacity * 2 : 16;
        pgl_segment *items = pgl_fault_hit(PGL_FAULT_SEGMENT_LIST)
                                 ? NULL
                                 : realloc(t->items, cap * sizeof *items);
        if (!items)
            return -1;
        t->items = items;
        t->capacity = cap;
    }
    t->items[t->count++] = *s;
    return 0;
}

int pgl_segments_build(pgl_segment_table *t, const pgl_stream *stream, const pgl_band *band)
{
    t->count = 0;
    t->drew = 0;
    for (const pgl_cmd *cmd = stream->head; cmd && !t->drew; cmd = cmd->next)
        t->drew = cmd->kind == PGL_CMD_PRIMITIVE || cmd->kind == PGL_CMD_CLEAR ||
                  cmd->kind == PGL_CMD_ACCUM || cmd->kind == PGL_CMD_PIXELS;
    pgl_segment_cursor cur = {0};
    const pgl_draw_state *state = NULL;
    pgl_segment seg;
    memset(&seg, 0, sizeof seg);
    seg.kind = PGL_SEGMENT_START;
    if (push(t, &seg) != 0)
        return -1;
    for (const pgl_cmd *cmd = stream->head; cmd; cmd = cmd->next) {
        uint32_t before = cur.segment;
        int was_started = cur.started;
        uint32_t k = pgl_segment_cursor_step(&cur, cmd, band);
        if (cmd->kind == PGL_CMD_STATE)
            state = &((const pgl_cmd_state *)cmd)->state;
        if (cmd->kind == PGL_CMD_STATE && !was_started) {
            t->items[0].coop = cur.coop;
            continue;
        }
        if (k == before)
            continue;
        memset(&seg, 0, sizeof seg);
        seg.coop = cur.coop;
        if (cmd->kind == PGL_CMD_CLEAR) {
            seg.kind = PGL_SEGMENT_CLEAR;
            if (state)
                pgl_clear_from_command((const pgl_cmd_clear *)cmd, state, band, &seg.clear);
        } else if (cmd->kind == PGL_CMD_ACCUM) {
            seg.kind = PGL_SEGMENT_ACCUM;
            if (state)
                pgl_accum_from_command((const pgl_cmd_accum *)cmd, state, band, &seg.accum);
        } else {
            seg.kind = PGL_SEGMENT_STATE;
        }
        if (push(t, &seg) != 0)
            return -1;
    }
    /* A rank that neither drew nor changed any state this frame holds no state command;
     * its frame ran under the state the frame started with, as its peers' did. */
    if (!cur.started && stream->has_start)
        pgl_coop_from_state(&stream->start, band, &t->items[0].coop);
    return 0;
}

void pgl_segments_free(pgl_segment_table *t)
{
    free(t->items);
    memset(t, 0, sizeof *t);
}

/* FNV-1a, 64 bits. */
static uint64_t hash_bytes(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

typedef struct summary {
    uint64_t hash;
    uint64_t count;
    int32_t width, height;
    int32_t drew, unused;       /* drew is not compared: ranks may draw nothing */
} summary;

/* A rank's first difference from rank 0, as text, for the message. */
typedef struct difference {
    int64_t segment;            /* -1: none */
    char field[48];
    char mine[64], root[64];
} difference;

static const char *depth_func_name(int f)
{
    static const char *names[] = {"GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL",
                                  "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"};
    return f >= 0 && f < 8 ? names[f] : "?";
}

static const char *kind_name(pgl_segment_kind k)
{
    return k == PGL_SEGMENT_CLEAR   ? "glClear"
           : k == PGL_SEGMENT_ACCUM ? "glAccum"
           : k == PGL_SEGMENT_STATE ? "state change"
                                    : "start";
}

/* The stencil part of first_field. */
static int stencil_field(const pgl_segment *a, const pgl_segment *b, difference *d)
{
    const pgl_frag_state *x = &a->coop.frag, *y = &b->coop.frag;
    if (x->stencil_test != y->stencil_test) {
        snprintf(d->field, sizeof d->field, "GL_STENCIL_TEST");
        snprintf(d->mine, sizeof d->mine, "%s", x->stencil_test ? "enabled" : "disabled");
        snprintf(d->root, sizeof d->root, "%s", y->stencil_test ? "enabled" : "disabled");
        return 1;
    }
    if (x->stencil_func != y->stencil_func || x->stencil_ref != y->stencil_ref ||
        x->stencil_value_mask != y->stencil_value_mask) {
        snprintf(d->field, sizeof d->field, "glStencilFunc");
        snprintf(d->mine, sizeof d->mine, "%s %d 0x%02x", depth_func_name(x->stencil_func),
                 x->stencil_ref, x->stencil_value_mask);
        snprintf(d->root, sizeof d->root, "%s %d 0x%02x", depth_func_name(y->stencil_func),
                 y->stencil_ref, y->stencil_value_mask);
        return 1;
    }
    if (memcmp(x->stencil_op, y->stencil_op, sizeof x->stencil_op) != 0) {
        snprintf(d->field, sizeof d->field, "glStencilOp");
        snprintf(d->mine, sizeof d->mine, "%d %d %d", x->stencil_op[0], x->stencil_op[1],
                 x->stencil_op[2]);
        snprintf(d->root, sizeof d->root, "%d %d %d", y->stencil_op[0], y->stencil_op[1],
                 y->stencil_op[2]);
        return 1;
    }
    const pgl_frag_clear *c = &a->clear, *e = &b->clear;
    if (x->stencil_write_mask != y->stencil_write_mask ||
        c->stencil_write_mask != e->stencil_write_mask) {
        snprintf(d->field, sizeof d->field, "glStencilMask");
        snprintf(d->mine, sizeof d->mine, "0x%02x", x->stencil_test ? x->stencil_write_mask
                                                                    : c->stencil_write_mask);
        snprintf(d->root, sizeof d->root, "0x%02x", y->stencil_test ? y->stencil_write_mask
                                                                    : e->stencil_write_mask);
        return 1;
    }
    if (c->clear_stencil != e->clear_stencil || c->stencil != e->stencil) {
        snprintf(d->field, sizeof d->field, "glClearStencil (or the glClear mask)");
        snprintf(d->mine, sizeof d->mine, "%d %d", c->clear_stencil, c->stencil);
        snprintf(d->root, sizeof d->root, "%d %d", e->clear_stencil, e->stencil);
        return 1;
    }
    return 0;
}

/* The accumulation part of first_field: a glAccum's operation, value and rectangle, and
 * a clear's accumulation value. */
static int accum_field(const pgl_segment *a, const pgl_segment *b, difference *d)
{
    const pgl_frag_accum *x = &a->accum, *y = &b->accum;
    if (memcmp(x, y, sizeof *x) != 0) {
        snprintf(d->field, sizeof d->field, "glAccum (or its scissor box or colour mask)");
        snprintf(d->mine, sizeof d->mine, "op %d value %g", x->op, x->value);
        snprintf(d->root, sizeof d->root, "op %d value %g", y->op, y->value);
        return 1;
    }
    const pgl_frag_clear *c = &a->clear, *e = &b->clear;
    if (c->clear_accum != e->clear_accum || memcmp(c->accum, e->accum, sizeof c->accum) != 0) {
        snprintf(d->field, sizeof d->field, "glClearAccum (or the glClear mask)");
        snprintf(d->mine, sizeof d->mine, "%d %d %d %d %d", c->clear_accum, c->accum[0],
                 c->accum[1], c->accum[2], c->accum[3]);
        snprintf(d->root, sizeof d->root, "%d %d %d %d %d", e->clear_accum, e->accum[0],
                 e->accum[1], e->accum[2], e->accum[3]);
        return 1;
    }
    return 0;
}

/* Fills d->field and d->mine/d->root for the first field where a and b differ. */
static int first_field(const pgl_segment *a, const pgl_segment *b, difference *d)
{
    const pgl_coop_state *x = &a->coop, *y = &b->coop;
    if (a->kind != b->kind) {
        snprintf(d->field, sizeof d->field, "segment kind");
        snprintf(d->mine, sizeof d->mine, "%s", kind_name(a->kind));
        snprintf(d->root, sizeof d->root, "%s", kind_name(b->kind));
        return 1;
    }
    if (x->frag.depth_test != y->frag.depth_test) {
        snprintf(d->field, sizeof d->field, "GL_DEPTH_TEST");
        snprintf(d->mine, sizeof d->mine, "%s", x->frag.depth_test ? "enabled" : "disabled");
        snprintf(d->root, sizeof d->root, "%s", y->frag.depth_test ? "enabled" : "disabled");
        return 1;
    }
    if (x->frag.depth_func != y->frag.depth_func) {
        snprintf(d->field, sizeof d->field, "glDepthFunc");
        snprintf(d->mine, sizeof d->mine, "%s", depth_func_name(x->frag.depth_func));
        snprintf(d->root, sizeof d->root, "%s", depth_func_name(y->frag.depth_func));
        return 1;
    }
    if (x->frag.depth_write != y->frag.depth_write) {
        snprintf(d->field, sizeof d->field, "glDepthMask");
        snprintf(d->mine, sizeof d->mine, "%s", x->frag.depth_write ? "GL_TRUE" : "GL_FALSE");
        snprintf(d->root, sizeof d->root, "%s", y->frag.depth_write ? "GL_TRUE" : "GL_FALSE");
        return 1;
    }
    if (memcmp(x->frag.color_write, y->frag.color_write, 4) != 0) {
        snprintf(d->field, sizeof d->field, "glColorMask");
        snprintf(d->mine, sizeof d->mine, "%d %d %d %d", x->frag.color_write[0],
                 x->frag.color_write[1], x->frag.color_write[2], x->frag.color_write[3]);
        snprintf(d->root, sizeof d->root, "%d %d %d %d", y->frag.color_write[0],
                 y->frag.color_write[1], y->frag.color_write[2], y->frag.color_write[3]);
        return 1;
    }
    if (memcmp(x->viewport, y->viewport, sizeof x->viewport) != 0) {
        snprintf(d->field, sizeof d->field, "glViewport");
        snprintf(d->mine, sizeof d->mine, "%d %d %d %d", x->viewport[0], x->viewport[1],
                 x->viewport[2], x->viewport[3]);
        snprintf(d->root, sizeof d->root, "%d %d %d %d", y->viewport[0], y->viewport[1],
                 y->viewport[2], y->viewport[3]);
        return 1;
    }
    if (memcmp(x->depth_range, y->depth_range, sizeof x->depth_range) != 0) {
        snprintf(d->field, sizeof d->field, "glDepthRange");
        snprintf(d->mine, sizeof d->mine, "%g %g", x->depth_range[0], x->depth_range[1]);
        snprintf(d->root, sizeof d->root, "%g %g", y->depth_range[0], y->depth_range[1]);
        return 1;
    }
    const pgl_frag_clear *c = &a->clear, *e = &b->clear;
    if (c->x0 != e->x0 || c->y0 != e->y0 || c->x1 != e->x1 || c->y1 != e->y1) {
        snprintf(d->field, sizeof d->field, "glScissor (of a glClear)");
        snprintf(d->mine, sizeof d->mine, "%d %d %d %d", c->x0, c->y0, c->x1 - c->x0,
                 c->y1 - c->y0);
        snprintf(d->root, sizeof d->root, "%d %d %d %d", e->x0, e->y0, e->x1 - e->x0,
                 e->y1 - e->y0);
        return 1;
    }
    if (c->clear_color != e->clear_color || c->clear_depth != e->clear_depth) {
        snprintf(d->field, sizeof d->field, "glClear mask");
        snprintf(d->mine, sizeof d->mine, "color %d depth %d", c->clear_color, c->clear_depth);
        snprintf(d->root, sizeof d->root, "color %d depth %d", e->clear_color, e->clear_depth);
        return 1;
    }
    if (memcmp(c->color, e->color, 4) != 0 || memcmp(c->color_write, e->color_write, 4) != 0) {
        snprintf(d->field, sizeof d->field, "glClearColor");
        snprintf(d->mine, sizeof d->mine, "%d %d %d %d", c->color[0], c->color[1],
                 c->color[2], c->color[3]);
        snprintf(d->root, sizeof d->root, "%d %d %d %d", e->color[0], e->color[1],
                 e->color[2], e->color[3]);
        return 1;
    }
    if (c->depth != e->depth) {
        snprintf(d->field, sizeof d->field, "glClearDepth");
        snprintf(d->mine, sizeof d->mine, "%u", c->depth);
        snprintf(d->root, sizeof d->root, "%u", e->depth);
        return 1;
    }
    if (stencil_field(a, b, d))
        return 1;
    return accum_field(a, b, d);
}

/* Summaries first, then differences: both have 8-byte alignment and sizes. */
size_t pgl_segments_agree_bytes(int p)
{
    return (size_t)p * (sizeof(summary) + sizeof(difference));
}

int pgl_segments_agree(const pgl_segment_table *t, int width, int height, void *scratch,
                       char *msg, size_t msg_size)
{
    const int p = pgl_comm_size(), rank = pgl_comm_rank();
    if (p == 1)
        return 0;
    summary mine = {hash_bytes(0xcbf29ce484222325ull, t->items, t->count * sizeof *t->items),
                    t->count, width, height, t->drew, 0};
    summary *all = scratch;
    difference *diffs = (difference *)(void *)(all + p);
    int agree = 1;
    pgl_comm_allgather(&mine, sizeof mine, all);
    /* A frame in which no rank drew or cleared anything shows nothing: no state of it
     * can be wrong (an empty frame ends at every rebinding with several ranks). */
    int any_drew = 0;
    for (int r = 0; r < p; r++)
        any_drew |= all[r].drew;
    for (int r = 1; r < p && any_drew; r++)
        if (all[r].hash != all[0].hash || all[r].count != all[0].count ||
            all[r].width != all[0].width || all[r].height != all[0].height)
            agree = 0;
    if (agree)
        return 0;

    /* Everyone compares itself with rank 0's segments and reports its first difference. */
    uint64_t root_count = all[0].count;
    pgl_segment *root = calloc(root_count ? root_count : 1, sizeof *root);
    /* The broadcast is collective: a rank without room for it would leave the others
     * waiting in it. Then no rank compares segments, and the message says so. */
    const int rootless = pgl_comm_any(root == NULL);
    if (!rootless && rank == 0)
        memcpy(root, t->items, root_count * sizeof *root);
    if (!rootless)
        pgl_comm_bcast(root, root_count * sizeof *root, 0);
    if (rootless) {
        free(root);
        root = NULL;
    }
    difference d;
    memset(&d, 0, sizeof d);
    d.segment = -1;
    if (all[rank].width != all[0].width || all[rank].height != all[0].height) {
        d.segment = 0;
        snprintf(d.field, sizeof d.field, "framebuffer size");
        snprintf(d.mine, sizeof d.mine, "%dx%d", width, height);
        snprintf(d.root, sizeof d.root, "%dx%d", all[0].width, all[0].height);
    } else if (root) {
        uint64_t n = t->count < root_count ? t->count : root_count;
        for (uint64_t k = 0; k < n && d.segment < 0; k++)
            if (first_field(&t->items[k], &root[k], &d))
                d.segment = (int64_t)k;
        /* One more segment than the other: a change of state only one of them made (or a
         * clear). Name the state by comparing the extra segment's with the other's last;
         * an extra clear falls through to the count below. */
        if (d.segment < 0 && t->count != root_count && n > 0) {
            pgl_segment a = t->count > n ? t->items[n] : t->items[n - 1];
            pgl_segment b = root_count > n ? root[n] : root[n - 1];
            b.kind = a.kind;
            b.clear = a.clear;
            b.accum = a.accum;
            if (first_field(&a, &b, &d))
                d.segment = (int64_t)n;
        }
        if (d.segment < 0 && t->count != root_count) {
            d.segment = (int64_t)n;
            snprintf(d.field, sizeof d.field, "number of glClear and state changes");
            snprintf(d.mine, sizeof d.mine, "%llu", (unsigned long long)t->count - 1);
            snprintf(d.root, sizeof d.root, "%llu", (unsigned long long)root_count - 1);
        }
    }
    free(root);
    pgl_comm_allgather(&d, sizeof d, diffs);
    int len = snprintf(msg, msg_size,
                       "pgl: every rank needs the same framebuffer and fragment state and "
                       "the same glClear calls in a frame (docs/parallel.md), but");
    for (int r = 0; r < p && len >= 0 && (size_t)len < msg_size; r++) {
        if (diffs[r].segment < 0)
            continue;
        len += snprintf(msg + len, msg_size - (size_t)len,
                        " rank %d has %s %s where rank 0 has %s (segment %lld);", r,
                        diffs[r].field, diffs[r].mine, diffs[r].root,
                        (long long)diffs[r].segment);
    }
    if (rootless && len >= 0 && (size_t)len < msg_size)
        snprintf(msg + len, msg_size - (size_t)len,
                 " (a rank ran out of memory comparing the segments themselves)");
    return -1;
}
