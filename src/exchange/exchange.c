/* The span exchange (see exchange.h for the protocol and its guarantees).
 *
 * Layout of the memory: per destination a few send buffers of L spans (one filling while
 * the others are in flight) and a header-only buffer for watermarks; per source a ring of
 * Q spans. L and Q come from the memory cap and the rank count, so the total stays under
 * the cap for any p (at least one span each). Everything is allocated once, at creation.
 * With two-step routing (relay.c) the owner's side, the merge of drain(), is the same;
 * the entry points hand the sending and forwarding over to relay.c. */
#include "exchange/exchange.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "exchange/exchange_impl.h"
#include "exchange/fault.h"

pgl_exchange *pgl_exchange_create(const pgl_exchange_config *cfg)
{
    pgl_exchange *x = calloc(1, sizeof *x);
    if (!x)
        return NULL;
    x->cfg = *cfg;
    x->p = cfg->size > 0 ? cfg->size : 1;
    x->rank = cfg->rank;
    x->rows_per_strip = (cfg->height + x->p - 1) / x->p;
    if (x->rows_per_strip < 1)
        x->rows_per_strip = 1;
    x->owner_div = pgl_divisor_make(cfg->ownership == PGL_ROWS_STRIPS
                                        ? (uint32_t)x->rows_per_strip
                                        : (uint32_t)x->p);
    x->talked = calloc((size_t)x->p, 1);
    if (!x->talked)
        goto fail;
    /* Two-step routing pays off only when a rank has more than a few partners. */
    if (cfg->routing == PGL_ROUTE_TWO_STEP && x->p > 3) {
        if (pgl_relay_create(x) != 0)
            goto fail;
        return x;
    }
    size_t total = cfg->memory_bytes / sizeof(pgl_span);
    size_t q = total / (2 * (size_t)x->p);
    size_t l = total / (4 * (size_t)x->p);
    if (cfg->message_spans > 0 && (size_t)cfg->message_spans < l)
        l = (size_t)cfg->message_spans;
    if (l > q)
        l = q;
    x->Q = q > 0 ? (q > UINT32_MAX / 2 ? UINT32_MAX / 2 : (uint32_t)q) : 1;
    x->L = l > 0 ? (uint32_t)l : 1;
    /* Send buffers per destination: as many as the owner's queue for us can take (a
     * message in flight waits for the receiver to pick it up, so with only two a
     * sender would stall on every message), at least 2 and at most 64 so that polling
     * their completion stays cheap. nbuf * L <= max(2 L, Q) keeps the send side within
     * half the cap. */
    size_t nb = (size_t)x->Q / x->L;
    x->nbuf = nb < 2 ? 2 : (nb > 64 ? 64 : (int)nb);

    x->out = calloc((size_t)x->p, sizeof *x->out);
    x->in = calloc((size_t)x->p, sizeof *x->in);
    x->scratch_bytes = message_bytes(x->L);
    x->scratch = malloc(x->scratch_bytes);
    if (!x->out || !x->in || !x->scratch)
        goto fail;
    x->buffer_bytes = x->scratch_bytes;
    for (int r = 0; r < x->p; r++) {
        x->in[r].ring = malloc((size_t)x->Q * sizeof(pgl_span));
        if (!x->in[r].ring)
            goto fail;
        x->buffer_bytes += (size_t)x->Q * sizeof(pgl_span);
        if (r == x->rank)
            continue;
        x->out[r].buf = calloc((size_t)x->nbuf, sizeof *x->out[r].buf);
        x->out[r].req = calloc((size_t)x->nbuf, sizeof *x->out[r].req);
        if (!x->out[r].buf || !x->out[r].req)
            goto fail;
        for (int b = 0; b < x->nbuf; b++) {
            x->out[r].buf[b] = malloc(message_bytes(x->L));
            if (!x->out[r].buf[b])
                goto fail;
            x->buffer_bytes += message_bytes(x->L);
        }
    }
    return x;
fail:
    pgl_exchange_destroy(x);
    return NULL;
}

void pgl_exchange_destroy(pgl_exchange *x)
{
    if (!x)
        return;
    pgl_shm_free(x);
    pgl_relay_destroy(x);
    free(x->talked);
    for (int r = 0; x->out && r < x->p; r++) {
        for (int b = 0; x->out[r].buf && b < x->nbuf; b++)
            free(x->out[r].buf[b]);
        free(x->out[r].buf);
        free(x->out[r].req);
    }
    for (int r = 0; x->in && r < x->p; r++)
        free(x->in[r].ring);
    free(x->out);
    free(x->in);
    free(x->scratch);
    free(x);
}

int pgl_exchange_owner(const pgl_exchange *x, int32_t y)
{
    /* Callers have checked 0 <= y < height. */
    if (x->cfg.ownership == PGL_ROWS_STRIPS)
        return (int)pgl_divisor_div(x->owner_div, (uint32_t)y);
    return (int)pgl_divisor_mod(x->owner_div, (uint32_t)y);
}

void pgl_rows_of(int ownership, int32_t height, int p, int r, int32_t *y0, int32_t *ystep,
                 int32_t *rows)
{
    if (ownership == PGL_ROWS_STRIPS) {
        int32_t per = (height + p - 1) / p;
        if (per < 1)
            per = 1;
        *y0 = r * per;
        *ystep = 1;
        int32_t n = height - *y0;
        *rows = n < 0 ? 0 : (n < per ? n : per);
    } else {
        *y0 = r;
        *ystep = p;
        *rows = r < height ? (height - r + p - 1) / p : 0;
    }
}

void pgl_exchange_rows(const pgl_exchange *x, int32_t *y0, int32_t *ystep, int32_t *rows)
{
    pgl_rows_of(x->cfg.ownership, x->cfg.height, x->p, x->rank, y0, ystep, rows);
}

int pgl_exchange_message_spans(const pgl_exchange *x)
{
    return (int)x->L;
}

size_t pgl_exchange_buffer_bytes(const pgl_exchange *x)
{
    return x->buffer_bytes;
}

int pgl_exchange_two_step(const pgl_exchange *x)
{
    return x->relay != NULL;
}

const pgl_exchange_stats *pgl_exchange_frame_stats(const pgl_exchange *x)
{
    return &x->stats;
}

int pgl_exchange_check_message(const void *msg, size_t bytes, int max_spans)
{
    pgl_exchange_header h;
    if (bytes < sizeof h)
        return -1;
    memcpy(&h, msg, sizeof h);
    if (h.magic != PGL_EXCHANGE_MAGIC || h.version != PGL_EXCHANGE_VERSION)
        return -1;
    if (h.kind != PGL_MSG_SPANS && h.kind != PGL_MSG_DONE)
        return -1;
    if (max_spans < 0 || h.count > (uint32_t)max_spans)
        return -1;
    if (bytes != message_bytes(h.count))
        return -1;
    if (h.kind == PGL_MSG_DONE && h.count != 0)
        return -1;
    return 0;
}

size_t pgl_exchange_relay_bytes(uint32_t spans, uint32_t sources)
{
    return sizeof(pgl_exchange_header) + (size_t)sources * sizeof(pgl_exchange_relay_mark) +
           (size_t)spans * (sizeof(pgl_span) + sizeof(uint32_t));
}

int pgl_exchange_check_relay(const void *msg, size_t bytes, int max_spans, int max_sources)
{
    pgl_exchange_header h;
    if (bytes < sizeof h)
        return -1;
    memcpy(&h, msg, sizeof h);
    if (h.magic != PGL_EXCHANGE_MAGIC || h.version != PGL_EXCHANGE_VERSION ||
        h.kind != PGL_MSG_RELAY || h.wm_segment != 0 || h.wm_order != 0)
        return -1;
    if (max_spans < 0 || max_sources < 0 || h.count > (uint32_t)max_spans ||
        h.reserved > (uint32_t)max_sources)
        return -1;
    if (bytes != pgl_exchange_relay_bytes(h.count, h.reserved))
        return -1;
    return 0;
}

/* Tests only (exchange/fault.h): what a hostile or broken peer might send, small enough
 * to go out at once (an eager send), so the frame's end can wait for it. */
static void send_junk(pgl_exchange *x)
{
    static const unsigned char junk[1024];
    if (x->shm || x->relay || x->p < 2)
        return;
    const int to = (x->rank + 1) % x->p;
    if (pgl_fault_hit(PGL_FAULT_JUNK_CREDIT))
        pgl_comm_isend(junk, sizeof junk, to, PGL_TAG_CREDIT, &x->junk[0]);
    if (pgl_fault_hit(PGL_FAULT_JUNK_SPANS))
        pgl_comm_isend(junk, sizeof junk, to, PGL_TAG_SPANS, &x->junk[1]);
}

int pgl_exchange_begin_frame(pgl_exchange *x, pgl_exchange_apply_fn apply,
                             pgl_exchange_event_fn event, void *user)
{
    x->apply = apply;
    x->event = event;
    x->user = user;
    x->known_segments = 0;
    x->applied_segment = 0;
    /* Shared memory is set up at the first frame, collectively. A rank whose exchange
     * was made anew since (its context rebound at another height while the others kept
     * theirs) has not: then every rank sets up again, together, counting from zero. */
    if (!x->relay && x->cfg.transport != PGL_TRANSPORT_MESSAGES && x->p > 1 &&
        pgl_comm_any(!x->shm_tried)) {
        x->frame = 0;
        const int short_rank = pgl_shm_setup(x);
        if (short_rank)
            return short_rank;
    }
    x->frame++;
    memset(&x->stats, 0, sizeof x->stats);
    send_junk(x);
    memset(x->talked, 0, (size_t)x->p);
    for (int r = 0; r < x->p; r++) {
        if (!x->in[r].ch) /* a shared queue's position runs on from frame to frame */
            x->in[r].head = 0;
        x->in[r].count = 0;
        x->in[r].watermark = 0;
        x->in[r].uncredited = 0;
        if (x->relay)
            continue;
        outbox *o = &x->out[r];
        o->fill = 0;
        o->cur = 0;
        o->credits = x->Q;
        o->told = 0;
        o->since_told = 0;
    }
    if (x->relay)
        pgl_relay_begin_frame(x);
    return 0;
}

static uint64_t frontier(const pgl_exchange *x)
{
    uint64_t f = KEY_DONE;
    for (int r = 0; r < x->p; r++)
        if (x->in[r].watermark < f)
            f = x->in[r].watermark;
    return f;
}

static void return_credits(pgl_exchange *x, int source, int force)
{
    inbox *in = &x->in[source];
    if (in->uncredited == 0 || !pgl_comm_test(&in->credit_req))
        return;
    if (!force && in->uncredited < (x->Q + 3) / 4)
        return;
    in->credit_msg = in->uncredited;
    in->uncredited = 0;
    pgl_xchg_isend(x, &in->credit_msg, sizeof in->credit_msg, source, PGL_TAG_CREDIT,
                   &in->credit_req);
}

/* Applies, in key order, everything no source can precede any more. */
void pgl_xchg_drain(pgl_exchange *x)
{
    double t0 = pgl_comm_time();
    int applied = 0;
    const uint64_t f = frontier(x);
    for (;;) {
        uint64_t event_key = x->applied_segment < x->known_segments
                                 ? make_key(x->applied_segment + 1, 0)
                                 : KEY_DONE;
        int best = -1;
        uint64_t best_key = KEY_DONE, second_key = KEY_DONE;
        for (int r = 0; r < x->p; r++) {
            const inbox *in = &x->in[r];
            if (in->count == 0)
                continue;
            uint64_t k = span_key(&in->ring[in->head]);
            if (best < 0 || k < best_key) {
                second_key = best_key;
                best_key = k;
                best = r;
            } else if (k < second_key) {
                second_key = k;
            }
        }
        if (event_key < best_key) {
            /* The event of segment k waits until every source has moved past it. */
            if (event_key >= f)
                break;
            x->applied_segment++;
            if (x->event)
                x->event(x->user, x->applied_segment);
            applied = 1;
            continue;
        }
        if (best < 0 || best_key > f)
            break;
        /* Apply a run from one source while it stays the smallest key. */
        uint64_t limit = second_key < event_key ? second_key : event_key;
        if (limit > f)
            limit = f;
        inbox *in = &x->in[best];
        while (in->count > 0) {
            /* The run up to the ring's end, or to the first span that must wait. */
            const uint32_t room = x->Q - in->head < in->count ? x->Q - in->head : in->count;
            const pgl_span *run = &in->ring[in->head];
            uint32_t n = 0;
            while (n < room) {
                uint64_t k = span_key(&run[n]);
                if (k > limit && k != best_key)
                    break;
                n++;
            }
            if (n == 0)
                break;
            x->apply(x->user, run, n);
            in->head = in->head + n == x->Q ? 0 : in->head + n;
            in->count -= n;
            if (best != x->rank)
                in->uncredited += n;
            if (n < room)
                break;
        }
        applied = 1;
    }
    if (applied)
        x->stats.apply_seconds += pgl_comm_time() - t0;
}

static void receive_spans(pgl_exchange *x, int source, size_t bytes)
{
    unsigned char *buf = x->scratch;
    inbox *in = &x->in[source];
    if (bytes > x->scratch_bytes) {
        /* Never larger for a well-behaved peer: off the wire, allocating nothing. */
        pgl_comm_discard(source, PGL_TAG_SPANS);
        fprintf(stderr, "pgl[%d]: dropped a malformed exchange message from rank %d\n",
                x->rank, source);
        return;
    }
    long got = pgl_comm_recv(buf, bytes, source, PGL_TAG_SPANS);
    if (got < 0 || source == x->rank ||
        pgl_exchange_check_message(buf, (size_t)got, (int)x->L) != 0) {
        fprintf(stderr, "pgl[%d]: dropped a malformed exchange message from rank %d\n",
                x->rank, source);
        return;
    }
    pgl_exchange_header h;
    memcpy(&h, buf, sizeof h);
    if (h.count > x->Q - in->count) {
        fprintf(stderr, "pgl[%d]: rank %d sent %u spans beyond its credit; dropped\n",
                x->rank, source, h.count);
        return;
    }
    const pgl_span *spans = (const pgl_span *)(const void *)(buf + sizeof h);
    uint32_t tail = in->head + in->count;
    if (tail >= x->Q)
        tail -= x->Q;
    uint32_t first = h.count < x->Q - tail ? h.count : x->Q - tail;
    memcpy(&in->ring[tail], spans, (size_t)first * sizeof *spans);
    memcpy(&in->ring[0], spans + first, (size_t)(h.count - first) * sizeof *spans);
    in->count += h.count;
    uint64_t wm = h.kind == PGL_MSG_DONE ? KEY_DONE : make_key(h.wm_segment, h.wm_order);
    if (wm > in->watermark)
        in->watermark = wm;
}

static void receive_credit(pgl_exchange *x, int source, size_t bytes)
{
    uint32_t n = 0;
    if (bytes != sizeof n || source == x->rank) {
        /* Take it off the wire whatever it is, allocating nothing, and ignore it. */
        pgl_comm_discard(source, PGL_TAG_CREDIT);
        fprintf(stderr, "pgl[%d]: dropped a malformed credit message from rank %d\n",
                x->rank, source);
        return;
    }
    if (pgl_comm_recv(&n, sizeof n, source, PGL_TAG_CREDIT) == (long)sizeof n)
        x->out[source].credits += n;
}

/* Receives whatever has arrived, applies what can be applied, and hands back credits
 * that have piled up (a source may be waiting for them). */
static void poll(pgl_exchange *x)
{
    if (x->shm) {
        pgl_shm_refresh(x);
        pgl_xchg_drain(x);
        pgl_shm_return(x);
        return;
    }
    int source;
    size_t bytes;
    while (pgl_comm_probe(PGL_TAG_CREDIT, &source, &bytes))
        receive_credit(x, source, bytes);
    while (pgl_comm_probe(PGL_TAG_SPANS, &source, &bytes))
        receive_spans(x, source, bytes);
    pgl_xchg_drain(x);
    for (int s = 0; s < x->p; s++)
        if (s != x->rank)
            return_credits(x, s, 0);
}

void pgl_xchg_fill_header(pgl_exchange_header *h, int kind, uint32_t count, uint64_t wm)
{
    h->magic = PGL_EXCHANGE_MAGIC;
    h->version = PGL_EXCHANGE_VERSION;
    h->kind = (uint16_t)kind;
    h->count = count;
    h->wm_segment = (uint32_t)(wm >> 32);
    h->wm_order = (uint32_t)wm;
    h->reserved = 0;
}

/* A header-only message carrying our watermark, when the owner's copy is stale and the
 * channel is free. Spans still waiting in the outbox would arrive after it, so while
 * there are any the watermark told is the first of their keys, not our progress. */
static void tell(pgl_exchange *x, int dest)
{
    outbox *o = &x->out[dest];
    uint64_t wm = own_watermark(x);
    if (o->fill > 0) {
        const pgl_span *unsent =
            (const pgl_span *)(const void *)(o->buf[o->cur] + sizeof(pgl_exchange_header));
        uint64_t k = span_key(&unsent[0]);
        if (k < wm)
            wm = k;
    }
    if (o->told >= wm || wm == KEY_DONE || !pgl_comm_test(&o->wm_req))
        return;
    pgl_xchg_fill_header(&o->wm_msg, PGL_MSG_SPANS, 0, wm);
    if (pgl_xchg_isend(x, &o->wm_msg, sizeof o->wm_msg, dest, PGL_TAG_SPANS, &o->wm_req) == 0) {
        o->told = wm;
        o->since_told = 0;
        x->stats.messages_sent++;
        x->stats.bytes_sent += sizeof o->wm_msg;
    }
}

/* Time spent waiting, without the applying done meanwhile (counted as apply time). */
double pgl_xchg_wait_start(const pgl_exchange *x)
{
    return pgl_comm_time() - x->stats.apply_seconds;
}

void pgl_xchg_wait_stop(pgl_exchange *x, double start)
{
    x->stats.wait_seconds += pgl_comm_time() - x->stats.apply_seconds - start;
}

static int next_buffer(const pgl_exchange *x, int b)
{
    return b + 1 == x->nbuf ? 0 : b + 1;
}

/* Sends what the outbox for dest holds; the caller has checked the credits. */
static void send_outbox(pgl_exchange *x, int dest)
{
    outbox *o = &x->out[dest];
    uint32_t n = o->fill;
    uint64_t wm = own_watermark(x);
    pgl_xchg_fill_header((pgl_exchange_header *)(void *)o->buf[o->cur], PGL_MSG_SPANS, n, wm);
    size_t bytes = message_bytes(n);
    pgl_xchg_isend(x, o->buf[o->cur], bytes, dest, PGL_TAG_SPANS, &o->req[o->cur]);
    o->credits -= n;
    o->told = wm;
    o->since_told = 0;
    x->stats.messages_sent++;
    x->stats.bytes_sent += bytes;
    x->stats.spans_sent += n;
    o->cur = next_buffer(x, o->cur);
    o->fill = 0;
}

/* Sends a partly filled outbox if that needs no waiting. While a rank waits, spans it
 * has made must not sit in its outboxes: an owner may need them (they carry small keys)
 * before it can apply anything else. */
static void try_flush(pgl_exchange *x, int dest)
{
    outbox *o = &x->out[dest];
    if (o->fill == 0 || o->credits < (int64_t)o->fill ||
        !pgl_comm_test(&o->req[next_buffer(x, o->cur)]))
        return;
    send_outbox(x, dest);
}

/* One step of waiting: send what can be sent, let every owner know where we are,
 * receive, apply. */
static void wait_step(pgl_exchange *x)
{
    if (x->shm) {
        pgl_shm_publish_all(x);
        poll(x);
        pgl_comm_shared_idle();
        return;
    }
    for (int d = 0; d < x->p; d++) {
        if (d == x->rank)
            continue;
        try_flush(x, d);
        tell(x, d);
    }
    poll(x);
}

/* Sends the outbox for dest, waiting for credits, and for the buffer it fills next. */
static void flush(pgl_exchange *x, int dest)
{
    outbox *o = &x->out[dest];
    if (o->fill == 0)
        return;
    double t0 = pgl_xchg_wait_start(x);
    int waited = 0;
    while (o->fill > 0 && o->credits < (int64_t)o->fill) {
        wait_step(x); /* may send this very outbox through try_flush */
        waited = 1;
    }
    if (o->fill > 0)
        send_outbox(x, dest);
    while (!pgl_comm_test(&o->req[o->cur])) {
        wait_step(x);
        waited = 1;
    }
    if (waited)
        pgl_xchg_wait_stop(x, t0);
}

void pgl_exchange_send(void *user, const pgl_span *span)
{
    pgl_exchange *x = user;
    if (span->y < 0 || span->y >= x->cfg.height)
        return;
    if (x->relay) {
        pgl_relay_send(x, span);
        return;
    }
    int dest = pgl_exchange_owner(x, span->y);
    if (dest == x->rank) {
        inbox *in = &x->in[dest];
        if (in->count == x->Q) {
            double t0 = pgl_xchg_wait_start(x);
            poll(x);
            while (in->count == x->Q)
                wait_step(x);
            pgl_xchg_wait_stop(x, t0);
        }
        uint32_t tail = in->head + in->count;
        if (tail >= x->Q)
            tail -= x->Q;
        in->ring[tail] = *span;
        in->count++;
        x->stats.spans_local++;
        return;
    }
    if (x->shm) {
        pgl_shm_send(x, dest, span);
        return;
    }
    outbox *o = &x->out[dest];
    pgl_span *slots = (pgl_span *)(void *)(o->buf[o->cur] + sizeof(pgl_exchange_header));
    slots[o->fill++] = *span;
    if (o->fill == x->L)
        flush(x, dest);
}

void pgl_exchange_progress(pgl_exchange *x, uint32_t segment, uint32_t order)
{
    uint64_t wm = make_key(segment, order);
    if (wm > x->in[x->rank].watermark)
        x->in[x->rank].watermark = wm;
    if (x->relay) {
        pgl_relay_progress(x);
        return;
    }
    if (x->shm) {
        pgl_shm_publish_all(x);
        poll(x);
        return;
    }
    for (int d = 0; d < x->p; d++) {
        if (d == x->rank)
            continue;
        outbox *o = &x->out[d];
        if (++o->since_told < TELL_EVERY)
            continue;
        if (o->fill > 0)
            flush(x, d);
        else
            tell(x, d);
    }
    poll(x);
}

void pgl_exchange_segment(pgl_exchange *x, uint32_t segment)
{
    if (segment > x->known_segments)
        x->known_segments = segment;
}

int pgl_xchg_finished_as_owner(const pgl_exchange *x)
{
    if (x->applied_segment < x->known_segments)
        return 0;
    for (int r = 0; r < x->p; r++)
        if (x->in[r].watermark != KEY_DONE || x->in[r].count != 0)
            return 0;
    return 1;
}

static int finished_as_source(pgl_exchange *x)
{
    for (int d = 0; d < x->p; d++) {
        if (d == x->rank)
            continue;
        outbox *o = &x->out[d];
        if (o->credits != (int64_t)x->Q || !pgl_comm_test(&o->wm_req))
            return 0;
        for (int b = 0; b < x->nbuf; b++)
            if (!pgl_comm_test(&o->req[b]))
                return 0;
        if (!pgl_comm_test(&x->in[d].credit_req) || x->in[d].uncredited != 0)
            return 0;
    }
    return 1;
}

static void count_partners(pgl_exchange *x)
{
    x->stats.partners = 0;
    for (int r = 0; r < x->p; r++)
        x->stats.partners += x->talked[r];
}

void pgl_exchange_end_frame(pgl_exchange *x)
{
    if (x->relay) {
        pgl_relay_end_frame(x);
        count_partners(x);
        return;
    }
    if (x->shm) {
        pgl_shm_end_frame(x);
        count_partners(x);
        return;
    }
    pgl_comm_wait(&x->junk[0]);
    pgl_comm_wait(&x->junk[1]);
    for (int d = 0; d < x->p; d++)
        if (d != x->rank)
            flush(x, d); /* counts its own waiting */
    double t0 = pgl_xchg_wait_start(x);
    x->in[x->rank].watermark = KEY_DONE;
    for (int d = 0; d < x->p; d++) {
        if (d == x->rank)
            continue;
        outbox *o = &x->out[d];
        while (!pgl_comm_test(&o->wm_req))
            poll(x);
        pgl_xchg_fill_header(&o->wm_msg, PGL_MSG_DONE, 0, KEY_DONE);
        pgl_xchg_isend(x, &o->wm_msg, sizeof o->wm_msg, d, PGL_TAG_SPANS, &o->wm_req);
        o->told = KEY_DONE;
        x->stats.messages_sent++;
        x->stats.bytes_sent += sizeof o->wm_msg;
    }
    while (!pgl_xchg_finished_as_owner(x))
        poll(x);
    /* Every span applied: hand back the last credits, and wait for ours. */
    while (!finished_as_source(x)) {
        for (int s = 0; s < x->p; s++)
            if (s != x->rank)
                return_credits(x, s, 1);
        poll(x);
    }
    pgl_xchg_wait_stop(x, t0);
    count_partners(x);
}

void pgl_xchg_poll(pgl_exchange *x)
{
    poll(x);
}

int pgl_exchange_shared(const pgl_exchange *x)
{
    return x->shm != NULL;
}
