/* The exchange over shared memory (exchange.h, "Shared memory"; the channel's fields and
 * their ordering rules are in exchange_impl.h).
 *
 * A rank's segment: a header, one channel per source, then one queue of Q spans per
 * source, the rank's own slot unused (its own spans go to its private queue), then the
 * stage the frame's assembly gathers through (pgl_exchange_stage). A source
 * writes a span into the owner's queue for it, and every message length of spans, at
 * every step of progress and before it waits, publishes its tail and watermark; the
 * owner reads them when it polls and publishes its head after applying. A source may
 * have at most Q spans unapplied at an owner, as the credits allow with messages.
 *
 * Frames: counts run on from frame to frame. A source ends a frame by publishing its
 * tail, a watermark of 0 (the next frame's starting point, which the owner's merge
 * ignores as smaller than what it has) and then done = the frame's number; an owner
 * treats a source as finished when done is the current frame. Ranks cannot be a frame
 * apart in the exchange: the frame stage agrees on the cooperative state, collectively,
 * between one frame's end and the next one's spans. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "exchange/exchange_impl.h"
#include "exchange/fault.h"

#define SHM_MAGIC 0x4D48534C50ull /* "PLSHM" */

typedef struct shm_header {
    uint64_t magic, p, q;
} shm_header;

static size_t align64(size_t n)
{
    return (n + 63) & ~(size_t)63;
}

static size_t channels_offset(void)
{
    return align64(sizeof(shm_header));
}

static size_t rings_offset(int p)
{
    return channels_offset() + align64((size_t)p * sizeof(pgl_shm_channel));
}

static size_t ring_bytes(uint32_t q)
{
    return align64((size_t)q * sizeof(pgl_span));
}

static pgl_shm_channel *channel_of(void *segment, int source)
{
    return (pgl_shm_channel *)(void *)((unsigned char *)segment + channels_offset()) + source;
}

static pgl_span *ring_of(void *segment, int p, uint32_t q, int source)
{
    return (pgl_span *)(void *)((unsigned char *)segment + rings_offset(p) +
                                (size_t)source * ring_bytes(q));
}

/* After the queues: the stage for assembly. */
static size_t stage_offset(int p, uint32_t q)
{
    return rings_offset(p) + (size_t)p * ring_bytes(q);
}

void *pgl_exchange_stage(const pgl_exchange *x, int rank, size_t *bytes)
{
    if (!x->shm || x->cfg.stage_bytes == 0)
        return NULL;
    if (bytes)
        *bytes = x->cfg.stage_bytes;
    unsigned char *seg = pgl_comm_shared_base(x->shm, rank);
    return seg ? seg + stage_offset(x->p, x->Q) : NULL;
}

/* Gives back the shared segment, if any, and makes again whatever private queue or
 * message buffer is missing: pgl_exchange_create made them, shared memory replaced them,
 * or an earlier call here ran out of memory (this one then makes the rest). -1 while any
 * is missing. */
static int release(pgl_exchange *x)
{
    if (x->shm) {
        for (int r = 0; r < x->p; r++) {
            inbox *in = &x->in[r];
            if (in->ch) {
                in->ring = NULL; /* in the segment */
                in->ch = NULL;
                in->head = in->count = 0;
                in->consumed = 0;
                in->broken = 0;
            }
            if (r != x->rank) {
                free(x->shm_out[r].stage);
                x->buffer_bytes -= (size_t)x->L * sizeof(pgl_span);
            }
        }
        x->buffer_bytes -= rings_offset(x->p);
        pgl_comm_shared_free(x->shm);
        x->shm = NULL;
        free(x->shm_out);
        x->shm_out = NULL;
    }
    int ok = 1;
    for (int r = 0; r < x->p; r++) {
        inbox *in = &x->in[r];
        if (!in->ring) {
            in->ring = pgl_fault_hit(PGL_FAULT_SHM_RELEASE)
                           ? NULL
                           : malloc((size_t)x->Q * sizeof(pgl_span));
            ok &= in->ring != NULL;
        }
        for (int b = 0; r != x->rank && x->out[r].buf && b < x->nbuf; b++) {
            if (x->out[r].buf[b])
                continue;
            x->out[r].buf[b] = pgl_fault_hit(PGL_FAULT_SHM_RELEASE)
                                  ? NULL
                                  : malloc(message_bytes(x->L));
            if (x->out[r].buf[b])
                x->buffer_bytes += message_bytes(x->L);
            else
                ok = 0;
        }
    }
    return ok ? 0 : -1;
}

/* Shared memory is not to be had, on every rank alike: the spans go by messages, the
 * fallback the exchange has always had (a rank on another node, no segments). That needs
 * every rank's private queues and message buffers; a rank that could not make them again
 * (release) could not take part, and the others would wait for it forever. Then, rather
 * than end the program, no rank runs this frame (the caller gives GL_OUT_OF_MEMORY), and
 * the next frame sets up again from the start, shared memory first. Returns as
 * pgl_shm_setup. */
static int fall_back(pgl_exchange *x, int remade)
{
    double v = remade ? 0.0 : (double)(x->p - x->rank); /* the lowest short rank wins */
    pgl_comm_max(&v, 1);
    if (v <= 0.0)
        return 0;
    x->shm_tried = 0;
    return x->p - (int)v + 1;
}

/* Collective. A rank short of its private queues when shared memory works needs none:
 * the shared segments replace them, so only fall_back has to ask. */
int pgl_shm_setup(pgl_exchange *x)
{
    x->shm_tried = 1;
    if (x->relay || x->cfg.transport == PGL_TRANSPORT_MESSAGES || x->p < 2)
        return 0;
    /* Set up before (another rank made its exchange anew): start again from nothing. */
    const int remade = release(x) == 0;
    /* Every rank must size the queues alike, since a source writes into the owner's. */
    uint64_t mine[2] = {x->Q, x->L}, root[2] = {x->Q, x->L};
    pgl_comm_bcast(root, sizeof root, 0);
    if (pgl_comm_any(root[0] != mine[0] || root[1] != mine[1]))
        return fall_back(x, remade);
    const size_t bytes = stage_offset(x->p, x->Q) + align64(x->cfg.stage_bytes);
    /* The segments fail on every rank alike, so the fault does too (fault.h). */
    pgl_comm_shared *shm =
        pgl_fault_hit(PGL_FAULT_SHM_CREATE) ? NULL : pgl_comm_shared_create(bytes);
    if (!shm)
        return fall_back(x, remade);
    shm_out *out = calloc((size_t)x->p, sizeof *out);
    int ok = out != NULL;
    for (int r = 0; ok && r < x->p; r++)
        if (r != x->rank && !(out[r].stage = pgl_fault_hit(PGL_FAULT_SHM_STAGE)
                                                ? NULL
                                                : malloc((size_t)x->L * sizeof(pgl_span))))
            ok = 0;
    if (pgl_comm_any(!ok)) {
        for (int r = 0; out && r < x->p; r++)
            free(out[r].stage);
        free(out);
        pgl_comm_shared_free(shm);
        return fall_back(x, remade);
    }
    void *own = pgl_comm_shared_base(shm, x->rank);
    shm_header h = {SHM_MAGIC, (uint64_t)x->p, x->Q};
    memcpy(own, &h, sizeof h);
    for (int r = 0; r < x->p; r++) {
        if (r == x->rank)
            continue;
        void *seg = pgl_comm_shared_base(shm, r);
        out[r].ch = channel_of(seg, x->rank);
        out[r].ring = ring_of(seg, x->p, x->Q, x->rank);
        /* The owner's queue for source r replaces the private one. */
        inbox *in = &x->in[r];
        free(in->ring);
        in->ring = ring_of(own, x->p, x->Q, r);
        in->ch = channel_of(own, r);
        in->head = in->count = 0;
        in->consumed = 0;
    }
    /* The message buffers are not needed: the staging buffers take their place. */
    for (int r = 0; r < x->p; r++) {
        for (int b = 0; x->out[r].buf && b < x->nbuf; b++) {
            if (x->out[r].buf[b])
                x->buffer_bytes -= message_bytes(x->L);
            free(x->out[r].buf[b]);
            x->out[r].buf[b] = NULL;
        }
        if (r != x->rank)
            x->buffer_bytes += (size_t)x->L * sizeof(pgl_span);
    }
    x->shm = shm;
    x->shm_out = out;
    x->buffer_bytes += rings_offset(x->p);
    return 0;
}

void pgl_shm_free(pgl_exchange *x)
{
    if (!x->shm)
        return;
    for (int r = 0; r < x->p; r++)
        if (x->in[r].ch) {
            x->in[r].ring = NULL; /* in the segment, not ours to free */
            x->in[r].ch = NULL;
        }
    pgl_comm_shared_free(x->shm);
    x->shm = NULL;
    for (int r = 0; r < x->p; r++)
        free(x->shm_out[r].stage);
    free(x->shm_out);
    x->shm_out = NULL;
}

/* Copies the staged spans into the owner's queue (the caller has checked the room).
 * Writing each span straight into the other core's memory costs more than making it
 * here, where it stays in cache, and moving a block: the block copy streams. */
static void move_staged(pgl_exchange *x, shm_out *o)
{
    uint32_t n = o->staged;
    uint32_t first = n < x->Q - o->slot ? n : x->Q - o->slot;
    memcpy(&o->ring[o->slot], o->stage, (size_t)first * sizeof *o->stage);
    memcpy(&o->ring[0], o->stage + first, (size_t)(n - first) * sizeof *o->stage);
    o->slot = o->slot + n >= x->Q ? o->slot + n - x->Q : o->slot + n;
    o->written += n;
    o->staged = 0;
}

/* Waits until the owner's queue has room for n more spans, applying our own share
 * meanwhile; what was published stays visible so that the owner can make room. */
static void wait_for_room(pgl_exchange *x, shm_out *o, uint32_t n)
{
    if (o->written + n - o->head_seen <= x->Q)
        return;
    o->head_seen = atomic_load_explicit(&o->ch->head, memory_order_acquire);
    if (o->written + n - o->head_seen <= x->Q)
        return;
    double t0 = pgl_xchg_wait_start(x);
    while (o->written + n - o->head_seen > x->Q) {
        pgl_shm_publish_all(x);
        pgl_xchg_poll(x);
        o->head_seen = atomic_load_explicit(&o->ch->head, memory_order_acquire);
        pgl_comm_shared_idle();
    }
    pgl_xchg_wait_stop(x, t0);
}

/* Makes the spans made for dest visible, then the watermark wm: every span not yet
 * published has a key >= wm, since all are published. */
static void publish(pgl_exchange *x, int dest, uint64_t wm)
{
    shm_out *o = &x->shm_out[dest];
    if (o->staged > 0 && o->written + o->staged - o->head_seen <= x->Q)
        move_staged(x, o);
    if (o->staged > 0) {
        o->head_seen = atomic_load_explicit(&o->ch->head, memory_order_acquire);
        if (o->written + o->staged - o->head_seen <= x->Q)
            move_staged(x, o);
    }
    /* Spans still staged (no room yet) have keys >= the first of them. */
    if (o->staged > 0 && span_key(&o->stage[0]) < wm)
        wm = span_key(&o->stage[0]);
    if (o->written != o->published) {
        x->stats.messages_sent++;
        x->stats.bytes_sent += (o->written - o->published) * sizeof(pgl_span);
        x->talked[dest] = 1;
        o->published = o->written;
        atomic_store_explicit(&o->ch->tail, o->written, memory_order_release);
    }
    if (wm > o->wm_published) {
        o->wm_published = wm;
        atomic_store_explicit(&o->ch->watermark, wm, memory_order_release);
    }
}

void pgl_shm_publish_all(pgl_exchange *x)
{
    const uint64_t wm = own_watermark(x);
    for (int d = 0; d < x->p; d++)
        if (d != x->rank)
            publish(x, d, wm);
}

void pgl_shm_send(pgl_exchange *x, int dest, const pgl_span *span)
{
    shm_out *o = &x->shm_out[dest];
    o->stage[o->staged++] = *span;
    x->stats.spans_sent++;
    if (o->staged == x->L) {
        wait_for_room(x, o, o->staged);
        publish(x, dest, own_watermark(x));
    }
}

void pgl_shm_return(pgl_exchange *x)
{
    for (int s = 0; s < x->p; s++) {
        inbox *in = &x->in[s];
        if (!in->ch || in->uncredited == 0)
            continue;
        in->consumed += in->uncredited;
        in->uncredited = 0;
        atomic_store_explicit(&in->ch->head, in->consumed, memory_order_release);
    }
}

void pgl_shm_refresh(pgl_exchange *x)
{
    pgl_shm_return(x);
    for (int s = 0; s < x->p; s++) {
        inbox *in = &x->in[s];
        if (!in->ch)
            continue;
        if (in->broken) {
            in->watermark = KEY_DONE;
            continue;
        }
        const uint64_t done = atomic_load_explicit(&in->ch->done, memory_order_acquire);
        const uint64_t wm = done == x->frame
                                ? KEY_DONE
                                : atomic_load_explicit(&in->ch->watermark, memory_order_acquire);
        const uint64_t tail = atomic_load_explicit(&in->ch->tail, memory_order_acquire);
        /* A peer's counts are checked like a message: never behind what we applied,
         * never beyond the queue. */
        if (tail < in->consumed || tail - in->consumed > x->Q) {
            fprintf(stderr, "pgl[%d]: rank %d published an impossible queue position; "
                            "its spans are dropped\n", x->rank, s);
            in->broken = 1;
            in->count = 0;
            in->watermark = KEY_DONE;
            continue;
        }
        in->count = (uint32_t)(tail - in->consumed);
        if (wm > in->watermark)
            in->watermark = wm;
    }
}

void pgl_shm_end_frame(pgl_exchange *x)
{
    double t0 = pgl_xchg_wait_start(x);
    x->in[x->rank].watermark = KEY_DONE;
    /* Every span over first: waiting for room publishes to every owner, so no owner
     * may have been told the frame is done before this loop is through (a watermark
     * published after done would be read as the next frame's). */
    for (int d = 0; d < x->p; d++) {
        if (d == x->rank)
            continue;
        shm_out *o = &x->shm_out[d];
        wait_for_room(x, o, o->staged);
        publish(x, d, KEY_DONE);
    }
    /* Then the end, and nothing more is published in this frame. */
    for (int d = 0; d < x->p; d++) {
        if (d == x->rank)
            continue;
        shm_out *o = &x->shm_out[d];
        o->wm_published = 0;
        atomic_store_explicit(&o->ch->watermark, 0, memory_order_release);
        atomic_store_explicit(&o->ch->done, x->frame, memory_order_release);
        x->talked[d] = 1;
    }
    while (!pgl_xchg_finished_as_owner(x)) {
        pgl_xchg_poll(x);
        if (!pgl_xchg_finished_as_owner(x))
            pgl_comm_shared_idle();
    }
    pgl_shm_return(x);
    pgl_xchg_wait_stop(x, t0);
}
