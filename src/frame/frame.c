/* Ending a frame: replay of the command stream, the exchange, and assembly.
 *
 * This rank's rows of the framebuffer (ctx->band) persist from frame to frame, as GL's
 * framebuffer does. At the frame's end the command stream is replayed in order: a state
 * command derives the geometry setup once; primitives go through geometry and
 * rasterization, and their spans to the fragment stage; clears and changes of
 * cooperative state open segments (frame/segments.h).
 *
 * One rank: spans are applied as they are made, in stream order.
 * Several ranks: spans go through the exchange to the owners of their rows, which apply
 * them in (segment, order) order (exchange/exchange.h). The order key says which share of
 * the frame a primitive belongs to:
 *   replicated streams: every rank records the same stream; its primitives are cut into
 *     batches of a fixed number of units (triangles, segments, points...), numbered in
 *     stream order, and batch b is drawn by rank b mod p with order b + 1 (record/share.h
 *     says it for recording and replay alike). The order of application is then exactly
 *     the one-rank order: the image does not depend on p.
 *   partitioned streams: each rank draws all of its own primitives, cut into batches of
 *     the same size, numbered through this rank's frame; batch k of rank r has order
 *     k * p + r + 1. The ranks' work then interleaves finely at the owners: were the
 *     order per command, the spans of a rank whose whole share is one glBegin/glEnd
 *     could be applied only after all of the previous rank's, and with bounded queues
 *     the ranks would render one after the other. The image does not depend on timing,
 *     only on the data and the batch size. */
#include "frame/frame.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "context/process.h"
#include "exchange/fault.h"
#include "frame/config.h"
#include "frame/frame_data.h"
#include "geometry/geometry.h"
#include "output/output.h"
#include "pgl_visibility.h"
#include "pixels/pixel_rect.h"
#include "record/share.h"
#include "record/vsource.h"
#include "stream/stream.h"

static uint32_t depth_max_for_bits(int bits)
{
    return bits >= 32 ? 0xFFFFFFFFu : (uint32_t)((1ull << bits) - 1);
}


pgl_frame_data *pgl_frame_data_get(pgl_context *ctx)
{
    if (!ctx->frame)
        ctx->frame = calloc(1, sizeof *ctx->frame);
    return ctx->frame;
}

/* Makes (or remakes, when the height or the settings changed) the exchange, and gives
 * the band its rows. */
static int setup_rows(pgl_context *ctx, pgl_frame_data *fd, const pgl_config *cfg, int height,
                      int32_t *y0, int32_t *ystep, int32_t *rows)
{
    const int p = pgl_comm_size();
    if (p == 1) {
        *y0 = 0;
        *ystep = 1;
        *rows = height;
        return 0;
    }
    if (!fd->exchange || fd->exchange_height != height || fd->exchange_rows != cfg->rows ||
        fd->exchange_message_spans != cfg->message_spans ||
        fd->exchange_bytes != cfg->exchange_bytes || fd->exchange_routing != cfg->routing ||
        fd->exchange_transport != cfg->transport) {
        pgl_exchange_destroy(fd->exchange);
        pgl_exchange_config xc = {
            .rank = pgl_comm_rank(),
            .size = p,
            .height = height,
            .ownership = cfg->rows == PGL_STRIPS ? PGL_ROWS_STRIPS : PGL_ROWS_INTERLEAVED,
            .message_spans = cfg->message_spans,
            .memory_bytes = cfg->exchange_bytes,
            .routing = cfg->routing == PGL_TWO_STEP ? PGL_ROUTE_TWO_STEP : PGL_ROUTE_DIRECT,
            .transport = cfg->transport == PGL_MESSAGES ? PGL_TRANSPORT_MESSAGES
                                                        : PGL_TRANSPORT_AUTO,
            .stage_bytes = PGL_ASSEMBLY_CHUNK / (size_t)p,
        };
        fd->exchange = pgl_exchange_create(&xc);
        if (!fd->exchange)
            return -1;
        fd->exchange_height = height;
        fd->exchange_rows = cfg->rows;
        fd->exchange_message_spans = cfg->message_spans;
        fd->exchange_bytes = cfg->exchange_bytes;
        fd->exchange_routing = cfg->routing;
        fd->exchange_transport = cfg->transport;
    }
    (void)ctx;
    pgl_exchange_rows(fd->exchange, y0, ystep, rows);
    return 0;
}

int pgl_frame_bind(pgl_context *ctx, int width, int height)
{
    pgl_frame_data *fd = pgl_frame_data_get(ctx);
    if (!fd)
        return -1;
    pgl_band *b = &ctx->band;
    int32_t y0, ystep, rows;
    if (setup_rows(ctx, fd, pgl_config_of(ctx->process), height, &y0, &ystep, &rows) != 0)
        return -1;
    b->no_alpha = ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR;
    if (b->color && b->width == width && b->height == height && b->y0 == y0 &&
        b->ystep == ystep && b->rows == rows)
        return 0;
    size_t pixels = (size_t)width * (size_t)(rows > 0 ? rows : 0);
    uint8_t *color = calloc(pixels ? pixels : 1, 4);
    uint32_t *depth = ctx->depth_bits ? calloc(pixels ? pixels : 1, sizeof *depth) : NULL;
    /* The stencil plane: one byte a pixel of this rank's rows, like depth. */
    uint8_t *stencil = ctx->stencil_bits ? calloc(pixels ? pixels : 1, 1) : NULL;
    /* The accumulation plane: four 16-bit values a pixel of this rank's rows. */
    int16_t *accum = ctx->accum_bits ? calloc(pixels ? pixels : 1, 4 * sizeof *accum) : NULL;
    if (!color || (ctx->depth_bits && !depth) || (ctx->stencil_bits && !stencil) ||
        (ctx->accum_bits && !accum)) {
        free(color);
        free(depth);
        free(stencil);
        free(accum);
        return -1;
    }
    free(b->color);
    free(b->depth);
    free(b->stencil);
    free(b->accum);
    b->width = width;
    b->height = height;
    b->y0 = y0;
    b->ystep = ystep;
    b->rows = rows;
    b->color = color;
    b->depth = depth;
    b->stencil = stencil;
    b->accum = accum;
    b->depth_max = depth_max_for_bits(ctx->depth_bits);
    fd->image_valid = 0;
    return 0;
}

void pgl_frame_release(pgl_context *ctx)
{
    free(ctx->band.color);
    free(ctx->band.depth);
    free(ctx->band.stencil);
    free(ctx->band.accum);
    memset(&ctx->band, 0, sizeof ctx->band);
    free(ctx->depth_export);
    ctx->depth_export = NULL;
    ctx->depth_export_bytes = 0;
    pgl_frame_data *fd = ctx->frame;
    if (fd) {
        pgl_exchange_destroy(fd->exchange);
        pgl_segments_free(&fd->segments);
        free(fd->gather);
        free(fd->agree_settings);
        free(fd->agree_coop);
        free(fd);
        ctx->frame = NULL;
    }
}

/* Draws units [first, first + n) of a primitive, from its vertex source if it has one. */
static void draw_units(pgl_context *ctx, const pgl_geometry_setup *setup,
                       const pgl_cmd_primitive *p, uint32_t first, uint32_t n,
                       uint32_t segment, uint32_t order, pgl_span_sink sink, void *user)
{
    if (p->source)
        pgl_vsource_draw(&ctx->vscratch, setup, p, first, n, segment, order, sink, user);
    else
        pgl_geometry_primitive(setup, p->mode, p->vertices, p->count, first, n, segment,
                               order, sink, user);
}

/* One rank: spans and clears are applied as they come, in stream order. */
typedef struct local_sink {
    const pgl_band *band;
    pgl_frag_state frag;
    int wide;                   /* the fragment stage's eight-wide loops (fragment.h) */
} local_sink;

static void apply_local(void *user, const pgl_span *span)
{
    const local_sink *l = user;
    pgl_frag_apply_span(l->band, &l->frag, span, l->wide);
}

/* Early depth for the texture stage: on one rank a span is applied as soon as it is
 * made, so the band as it is now decides its depth test. */
static int32_t visible_local(const void *user, const pgl_span *span, int32_t first, int32_t n,
                             uint8_t *pass)
{
    const local_sink *l = user;
    return pgl_frag_depth_pass(l->band, &l->frag, span, first, n, pass);
}

static void replay_local(pgl_context *ctx, int wide, PGLframestats *st)
{
    const pgl_band *band = &ctx->band;
    pgl_geometry_setup setup;
    local_sink sink = {.band = band, .wide = wide};
    const pgl_draw_state *state = NULL;

    for (const pgl_cmd *cmd = ctx->stream.head; cmd; cmd = cmd->next) {
        switch (cmd->kind) {
        case PGL_CMD_STATE: {
            state = &((const pgl_cmd_state *)cmd)->state;
            pgl_geometry_setup_init(&setup, state, band->width, band->height);
            setup.tex_visible = visible_local;
            setup.tex_visible_user = &sink;
            pgl_coop_state coop;
            pgl_coop_from_state(state, band, &coop);
            sink.frag = coop.frag;
            break;
        }
        case PGL_CMD_PRIMITIVE: {
            const pgl_cmd_primitive *p = (const pgl_cmd_primitive *)cmd;
            if (!state)
                break;
            uint32_t units = pgl_geometry_units(p->mode, p->count);
            draw_units(ctx, &setup, p, 0, units, 0, 0, apply_local, &sink);
            st->primitives += units;
            break;
        }
        case PGL_CMD_PIXELS:
            /* A bitmap or pixel rectangle (record/pixel_rect.h). */
            if (state)
                pgl_pixel_rect_draw(&setup, &sink.frag, (const pgl_cmd_pixels *)cmd, 0, 0,
                                    apply_local, &sink);
            break;
        case PGL_CMD_CLEAR:
            if (state) {
                pgl_frag_clear c;
                pgl_clear_from_command((const pgl_cmd_clear *)cmd, state, band, &c);
                pgl_frag_apply_clear(band, &c);
            }
            break;
        case PGL_CMD_ACCUM:
            if (state) {
                pgl_frag_accum a;
                pgl_accum_from_command((const pgl_cmd_accum *)cmd, state, band, &a);
                pgl_frag_apply_accum(band, &a);
            }
            break;
        }
    }
}

/* Several ranks: this rank's share goes to the exchange; the owner side applies spans
 * with the fragment state of their segment, and segment events in order. */
typedef struct owner_ctx {
    const pgl_band *band;
    const pgl_segment_table *segments;
    int wide;                   /* the fragment stage's eight-wide loops (fragment.h) */
    uint32_t applied_segment;   /* the segment whose event the owner applied last */
} owner_ctx;

static void owner_apply(void *user, const pgl_span *spans, uint32_t n)
{
    const owner_ctx *o = user;
    for (uint32_t i = 0; i < n; i++) {
        const pgl_span *span = &spans[i];
        if (span->segment >= o->segments->count)
            continue; /* not a segment of this frame: a malformed span */
        pgl_frag_apply_span(o->band, &o->segments->items[span->segment].coop.frag, span,
                            o->wide);
    }
}

static void owner_event(void *user, uint32_t segment)
{
    owner_ctx *o = user;
    o->applied_segment = segment;
    if (segment >= o->segments->count)
        return;
    const pgl_segment *s = &o->segments->items[segment];
    if (s->kind == PGL_SEGMENT_CLEAR)
        pgl_frag_apply_clear(o->band, &s->clear);
    else if (s->kind == PGL_SEGMENT_ACCUM)
        pgl_frag_apply_accum(o->band, &s->accum);
}

/* Early depth for the texture stage on several ranks, for the rows this rank owns. The
 * owner applies spans in key order, so its rows hold exactly the spans of some prefix
 * of the frame's order, all before the span being textured; once the event of that
 * span's segment is applied, the prefix lies within its segment (same fragment state,
 * the clear done). Applying the rest of the prefix can only move a stored depth towards
 * what fails more (LESS, LEQUAL, GREATER, GEQUAL), or leave it (EQUAL writes what it
 * compared equal, and without depth writes nothing moves), so a pixel that fails now
 * fails at its turn. NOTEQUAL with writes is not so, nor another segment: there, and on
 * rows of other ranks, every pixel counts as passing. */
static int32_t visible_parallel(const void *user, const pgl_span *span, int32_t first,
                                int32_t n, uint8_t *pass)
{
    const owner_ctx *o = user;
    const pgl_frag_state *f = span->segment < o->segments->count
                                  ? &o->segments->items[span->segment].coop.frag
                                  : NULL;
    const int ordered = f && span->segment == o->applied_segment &&
                        !(f->depth_test && f->depth_write && f->depth_func == PGL_DEPTH_NOTEQUAL);
    if (ordered && pgl_band_row(o->band, span->y) >= 0)
        return pgl_frag_depth_pass(o->band, f, span, first, n, pass);
    memset(pass, 1, (size_t)(n > 0 ? n : 0));
    return n;
}

/* Returns 0; or, when the exchange could not be set up for this frame (on every rank
 * alike, before anything was drawn), 1 + the lowest rank that ran out of memory. */
static int replay_parallel(pgl_context *ctx, pgl_frame_data *fd, const pgl_config *cfg,
                           int wide, PGLframestats *st)
{
    const pgl_band *band = &ctx->band;
    const int p = pgl_comm_size(), rank = pgl_comm_rank();
    const int replicated = cfg->streams == PGL_REPLICATED;
    pgl_share share; /* which batches are this rank's; the cut is each primitive's own */
    pgl_share_current(&share, cfg);
    pgl_exchange *x = fd->exchange;
    owner_ctx owner = {.band = band, .segments = &fd->segments, .wide = wide};
    const int short_rank = pgl_exchange_begin_frame(x, owner_apply, owner_event, &owner);
    if (short_rank)
        return short_rank;

    pgl_geometry_setup setup;
    const pgl_draw_state *state = NULL;
    pgl_segment_cursor cursor = {0};
    uint32_t segment = 0;
    uint64_t batches = 0; /* partitioned: this rank's batches so far */

    for (const pgl_cmd *cmd = ctx->stream.head; cmd; cmd = cmd->next) {
        uint32_t k = pgl_segment_cursor_step(&cursor, cmd, band);
        if (k != segment) {
            segment = k;
            pgl_exchange_segment(x, segment);
        }
        if (cmd->kind == PGL_CMD_STATE) {
            state = &((const pgl_cmd_state *)cmd)->state;
            pgl_geometry_setup_init(&setup, state, band->width, band->height);
            setup.tex_visible = visible_parallel;
            setup.tex_visible_user = &owner;
            continue;
        }
        if (cmd->kind == PGL_CMD_PIXELS) {
            /* A bitmap or pixel rectangle is one batch (record/pixel_rect.h). */
            const pgl_cmd_pixels *px = (const pgl_cmd_pixels *)cmd;
            uint32_t order;
            if (replicated) {
                order = (uint32_t)(px->batch + 1);
            } else {
                order = (uint32_t)(batches * (uint64_t)p + (uint64_t)rank + 1);
                batches++;
            }
            pgl_exchange_progress(x, segment, order);
            if (state && segment < fd->segments.count &&
                (!replicated || pgl_share_mine(&share, px->batch)))
                pgl_pixel_rect_draw(&setup, &fd->segments.items[segment].coop.frag, px,
                                    segment, order, pgl_exchange_send, x);
            continue;
        }
        if (cmd->kind != PGL_CMD_PRIMITIVE || !state)
            continue;
        const pgl_cmd_primitive *prim = (const pgl_cmd_primitive *)cmd;
        uint32_t units = pgl_geometry_units(prim->mode, prim->count);
        if (replicated) {
            /* The batches recording numbered (record/share.h); a primitive that kept
             * only this rank's batches holds them one after the other. */
            const uint32_t batch = prim->batch;
            for (uint32_t first = 0, j = 0; first < prim->units; first += batch, j++) {
                const uint64_t b = prim->first_batch + j;
                uint32_t order = (uint32_t)(b + 1);
                pgl_exchange_progress(x, segment, order);
                if (!pgl_share_mine(&share, b))
                    continue;
                uint32_t n = prim->units - first < batch ? prim->units - first : batch;
                uint32_t at = prim->mine_only
                                  ? pgl_share_mine_before(&share, prim->first_batch, j) * batch
                                  : first;
                draw_units(ctx, &setup, prim, at, n, segment, order, pgl_exchange_send, x);
                st->primitives += n;
            }
        } else {
            for (uint32_t first = 0; first < units; first += share.batch) {
                uint32_t n = units - first < share.batch ? units - first : share.batch;
                uint32_t order = (uint32_t)(batches * (uint64_t)p + (uint64_t)rank + 1);
                batches++;
                pgl_exchange_progress(x, segment, order);
                draw_units(ctx, &setup, prim, first, n, segment, order, pgl_exchange_send, x);
                st->primitives += n;
            }
        }
    }
    pgl_exchange_end_frame(x);
    const pgl_exchange_stats *xs = pgl_exchange_frame_stats(x);
    st->spans_sent = xs->spans_sent;
    st->spans_local = xs->spans_local;
    st->messages_sent = xs->messages_sent;
    st->bytes_sent = xs->bytes_sent;
    st->exchange_wait = xs->wait_seconds;
    st->fragment = xs->apply_seconds;
    st->message_spans = pgl_exchange_message_spans(x);
    return 0;
}

void pgl_frame_finish_before_rebind(pgl_context *ctx)
{
    if (!ctx->buffer)
        return;
    int pending = ctx->stream.commands > 0;
    /* Else a rank that drew nothing would go on to its next frame while the ranks that
     * drew wait in this one. The framebuffer is cooperative, so every rank rebinds at
     * the same point of its program anyway. */
    if (pgl_comm_size() > 1) /* the first step of a frame end, so the ranks check they are in step */
        pending = pgl_comm_step("OSMesaMakeCurrent", pending) > 0.0;
    if (pending)
        pgl_frame_finish(ctx);
}

/* What a rank can run out of memory for before the first collective step of a frame
 * end; the message names it. */
enum { SHORT_NONE, SHORT_SETTINGS, SHORT_SEGMENTS, SHORT_SEGMENT_LIST, SHORT_KINDS };
static const char *const short_of[SHORT_KINDS] = {
    "", "for comparing settings", "for checking cooperative state", "for listing segments",
};

/* Collective: the lowest rank whose what is not SHORT_NONE, and in *what its kind, the
 * same on every rank; -1 when no rank is short. It rides on the frame end's step (one
 * allreduce, in which the ranks also check that they are in the same call, comm/step.c):
 * one double holds (p - rank) * SHORT_KINDS + kind exactly. */
static int lowest_short(const char *call, int *what)
{
    const int p = pgl_comm_size();
    double v = *what ? (double)(p - pgl_comm_rank()) * SHORT_KINDS + *what : 0.0;
    v = pgl_comm_step(call, v);
    if (v <= 0.0)
        return -1;
    const long k = (long)v;
    *what = (int)(k % SHORT_KINDS);
    return p - (int)(k / SHORT_KINDS);
}

/* Every rank skips the frame together, having run out of memory (GL 1.1 section 2.5:
 * GL_OUT_OF_MEMORY, and the command has no effect); the same text on every rank, which
 * rank 0 prints, as for disagreeing settings. */
static void skip_short(pgl_context *ctx, int rank, const char *what)
{
    char why[256];
    snprintf(why, sizeof why, "pgl: out of memory on rank %d %s; every rank skipped the frame",
             rank, what);
    if (pgl_comm_rank() == 0)
        fprintf(stderr, "%s\n", why);
    pgl_error_why(ctx, GL_OUT_OF_MEMORY, why);
}

/* The agreement buffers for p ranks, made once (again when p changes); a buffer that
 * could not be made stays NULL, for the frame end to agree on. */
static void agree_buffers(pgl_frame_data *fd, int p)
{
    if (fd->agree_ranks == p && fd->agree_settings && fd->agree_coop)
        return;
    free(fd->agree_settings);
    free(fd->agree_coop);
    fd->agree_settings = malloc(pgl_config_agree_bytes(p));
    fd->agree_coop = malloc(pgl_segments_agree_bytes(p));
    fd->agree_ranks = p;
}

static int receives_image(const pgl_config *cfg)
{
    return cfg->streams == PGL_REPLICATED || pgl_comm_rank() == 0;
}

void pgl_frame_finish(pgl_context *ctx)
{
    pgl_process *process = ctx->process;
    pgl_frame_data *fd = pgl_frame_data_get(ctx);
    const int ready = ctx->buffer && ctx->band.color && fd;
    /* Bound to a buffer, so the settings were read when it was bound. */
    const pgl_config *cfg = ready ? pgl_config_of(process) : NULL;
    const int p = pgl_comm_size();
    const double t0 = pgl_comm_time();
    PGLframestats st;
    memset(&st, 0, sizeof st);
    if (fd) {
        st.frame = fd->stats.frame + 1;
        st.record = fd->last_frame_end > 0.0 ? t0 - fd->last_frame_end : 0.0;
    }
    pgl_fault_frame(st.frame); /* tests only (exchange/fault.h) */
    st.stream_bytes = ctx->stream.bytes;
    st.texture_bytes = pgl_tex_table_bytes(&ctx->textures);
    const int drew = ctx->stream.commands > 0; /* before the stream is reset */
    int disagreed = 0; /* the ranks skip this frame together: disagreement or no memory */
    char why[sizeof ctx->debug.message]; /* what disagreed, when something did */

    if (ready && p == 1) {
        replay_local(ctx, process->frag_wide, &st);
        st.render = pgl_comm_time() - t0;
    } else if (ready) {
        /* Everything this rank needs for the collective steps below is made first (the
         * agreement buffers once, kept for later frames), and one allreduce tells every
         * rank whether every other has it: a rank that left a collective the others
         * entered would hang them. When one is short, every rank skips the frame
         * together; the next frame tries again. */
        int what = SHORT_NONE;
        agree_buffers(fd, p);
        void *settings = pgl_fault_hit(PGL_FAULT_SETTINGS) ? NULL : fd->agree_settings;
        void *coop = pgl_fault_hit(PGL_FAULT_SEGMENTS) ? NULL : fd->agree_coop;
        if (!settings)
            what = SHORT_SETTINGS;
        else if (!coop)
            what = SHORT_SEGMENTS;
        else if (pgl_segments_build(&fd->segments, &ctx->stream, &ctx->band) != 0)
            what = SHORT_SEGMENT_LIST;
        const int short_rank = lowest_short(ctx->entry, &what);
        int exchange_short = 0;
        if (short_rank >= 0) {
            disagreed = 1;
            skip_short(ctx, short_rank, short_of[what]);
        } else if (pgl_config_agree(cfg, settings, why, sizeof why) != 0) {
            /* Checked before anything else is compared: the exchange and the assembly
             * are collective in ways the settings decide. Every rank skips the frame,
             * as for cooperative state below. */
            disagreed = 1;
            if (pgl_comm_rank() == 0)
                fprintf(stderr, "%s\n", why);
            pgl_error_why(ctx, GL_INVALID_OPERATION, why);
        } else if (pgl_segments_agree(&fd->segments, ctx->band.width, ctx->band.height, coop,
                                      why, sizeof why) != 0) {
            /* Every rank learns the same and skips the frame together, assembly too:
             * with framebuffers of different sizes the ranks' gathers would not match. */
            disagreed = 1;
            if (pgl_comm_rank() == 0)
                fprintf(stderr, "%s\n", why);
            pgl_error_why(ctx, GL_INVALID_OPERATION, why);
        } else if ((exchange_short = replay_parallel(ctx, fd, cfg, process->frag_wide, &st)) != 0) {
            /* Neither shared memory nor private queues on some rank (exchange.h). */
            disagreed = 1;
            skip_short(ctx, exchange_short - 1,
                       "for the exchange's private queues and message buffers (shared "
                       "memory could not be set up)");
        } else {
            st.render = pgl_comm_time() - t0 - st.exchange_wait - st.fragment;
        }
    }
    pgl_stream_reset(&ctx->stream);
    pgl_context_trim_begin_buffer(ctx);
    /* The stream no longer holds a state command for the next primitive to refer to. */
    ctx->draw_state_dirty = 1;

    if (ready && !disagreed) {
        const double ta = pgl_comm_time();
        if (p == 1) {
            pgl_write_app_buffer(ctx, ctx->band.color);
            fd->image_valid = 1;
        } else {
            int to_all = cfg->streams == PGL_REPLICATED;
            fd->image_valid = pgl_assemble_color(ctx, fd, to_all) == 0 && receives_image(cfg);
            if (!fd->image_valid && receives_image(cfg))
                pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to assemble the image");
        }
        st.assembly = pgl_comm_time() - ta;
    }
    if (ready && !disagreed) /* PGL_OUTPUT: every frame to a file (output/output.h) */
        pgl_output_frame_end(ctx, &process->output, drew);
    if (ready) /* the live image stream, when one is open (stream/stream.h) */
        pgl_stream_frame_end(&process->stream, &ctx->band, st.frame);
    if (fd) {
        st.total = pgl_comm_time() - t0;
        st.exchange_bytes = fd->exchange ? pgl_config_of(process)->exchange_bytes : 0;
        st.framebuffer_bytes = (size_t)ctx->band.width * (size_t)ctx->band.rows *
                               (4 + (ctx->band.depth ? 4 : 0) + (ctx->band.stencil ? 1 : 0) +
                                (ctx->band.accum ? 8 : 0));
        fd->stats = st;
        fd->last_frame_end = pgl_comm_time();
        if (ready && cfg->stats)
            pgl_stats_frame_end(&process->stats, &process->stream, fd);
    }
}

int pgl_frame_color_in_buffer(pgl_context *ctx)
{
    return ctx->frame && ctx->frame->image_valid;
}

int pgl_frame_read_depth(pgl_context *ctx, int32_t ya, int32_t yb, pgl_depth_row_fn row,
                         void *user)
{
    pgl_frame_data *fd = ctx->frame;
    if (!fd || !ctx->band.depth)
        return -1;
    if (pgl_comm_size() == 1) {
        /* The band is the whole framebuffer. */
        if (ya < 0)
            ya = 0;
        for (int32_t y = ya; y < yb && y < ctx->band.height; y++)
            row(user, y, ctx->band.depth + (size_t)y * (size_t)ctx->band.width);
        return 0;
    }
    const pgl_config *cfg = pgl_config_of(ctx->process);
    return pgl_assemble_depth(ctx, fd, cfg->streams == PGL_REPLICATED, ya, yb, row, user);
}

int pgl_frame_read_stencil(pgl_context *ctx, int32_t ya, int32_t yb, pgl_stencil_row_fn row,
                           void *user)
{
    pgl_frame_data *fd = ctx->frame;
    if (!fd || !ctx->band.stencil)
        return -1;
    if (pgl_comm_size() == 1) {
        if (ya < 0)
            ya = 0;
        for (int32_t y = ya; y < yb && y < ctx->band.height; y++)
            row(user, y, ctx->band.stencil + (size_t)y * (size_t)ctx->band.width);
        return 0;
    }
    const pgl_config *cfg = pgl_config_of(ctx->process);
    return pgl_assemble_stencil(ctx, fd, cfg->streams == PGL_REPLICATED, ya, yb, row, user);
}

int pgl_frame_read_color(pgl_context *ctx, int32_t ya, int32_t yb, pgl_color_row_fn row,
                         void *user)
{
    pgl_frame_data *fd = ctx->frame;
    if (!fd || !ctx->band.color)
        return -1;
    if (pgl_comm_size() == 1) {
        if (ya < 0)
            ya = 0;
        for (int32_t y = ya; y < yb && y < ctx->band.height; y++)
            row(user, y, ctx->band.color + (size_t)y * (size_t)ctx->band.width * 4);
        return 0;
    }
    return pgl_assemble_color_rows(ctx, fd, ya, yb, row, user);
}

/* Depth rows into OSMesa's layout (2 bytes a value for 16 bits, else 4). */
static void export_depth_row(void *user, int32_t y, const uint32_t *values)
{
    pgl_context *ctx = user;
    const size_t w = (size_t)ctx->band.width;
    if (ctx->depth_bits <= 16) {
        uint16_t *d = (uint16_t *)ctx->depth_export + (size_t)y * w;
        for (size_t i = 0; i < w; i++)
            d[i] = (uint16_t)values[i];
    } else {
        memcpy((uint32_t *)ctx->depth_export + (size_t)y * w, values, w * 4);
    }
}

void *pgl_frame_export_depth(pgl_context *ctx)
{
    /* OSMesaGetDepthBuffer's contract is a pointer to the whole depth buffer, so this
     * one copy is whole-sized; it is made only when the application asks for it, and
     * only on the ranks that receive the image. */
    pgl_frame_finish(ctx);
    const int receiver = pgl_comm_size() == 1 || receives_image(pgl_config_of(ctx->process));
    size_t n = (size_t)ctx->band.width * (size_t)ctx->band.height;
    size_t bytes = n * (ctx->depth_bits <= 16 ? 2 : 4);
    int ok = 1;
    if (receiver && ctx->depth_export_bytes != bytes) {
        void *p = realloc(ctx->depth_export, bytes);
        if (p) {
            ctx->depth_export = p;
            ctx->depth_export_bytes = bytes;
        } else {
            ok = 0;
        }
    }
    /* Every rank learns whether all could allocate, and all skip the gather together. */
    if (pgl_comm_any(!ok))
        return NULL;
    if (pgl_frame_read_depth(ctx, 0, ctx->band.height, export_depth_row, ctx) != 0 || !receiver)
        return NULL;
    return ctx->depth_export;
}

PGL_API void pglGetFrameStats(PGLframestats *stats)
{
    pgl_context *ctx = pgl_current_context();
    if (!stats)
        return;
    memset(stats, 0, sizeof *stats);
    if (ctx && ctx->frame)
        *stats = ctx->frame->stats;
}

void pgl_frame_set_message(pgl_context *ctx, const char *text)
{
    pgl_debug_message(ctx, GL_NO_ERROR, text);
}

PGL_API const char *pglLastMessage(void)
{
    pgl_context *ctx = pgl_current_context();
    return ctx ? ctx->debug.message : "";
}
