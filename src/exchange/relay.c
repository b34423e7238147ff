/* Two-step routing of spans (paper section 4.7; the grid is exchange/route.h).
 *
 * A rank talks only to its links: the ranks its own spans go to first (its row: they own
 * the spans, or forward them), and the ranks it forwards to (its column). Two kinds of
 * message travel:
 *   SPANS from a source to a rank of its row: the source's own spans, as in direct
 *     routing, with the source's watermark; the receiver keeps those of its own rows in
 *     its inbox for the source and queues the others in a forwarding queue for that
 *     source (a "stage"), in arrival order.
 *   RELAY from a relay down its column: spans of several sources, each tagged with its
 *     source, and one watermark per source relayed. The owner puts each span in its
 *     inbox for the span's source, so the merge (exchange.c) is the same as direct.
 *
 * Order and watermarks. Every queue is FIFO per source and a source's keys never
 * decrease, so the owner sees each source's spans in order. The watermark a relay
 * forwards for source s is the least of what s told it and the first key still in s's
 * stage: no span of s can reach the owner later with a smaller key.
 *
 * Credits, per hop and per queue, so nothing waits on a queue its own input fills:
 *   - a source holds credits for the inbox and for the stage of each rank it sends
 *     SPANS to, and sends a message only when both cover what it holds;
 *   - a relay holds credits for every (owner, source) inbox it feeds, and takes a span
 *     off a stage only when that inbox has room: the RELAY messages it then sends are
 *     always accepted in full, so no buffer ever waits for another.
 * Deadlock: the smallest key anywhere in flight waits only on queues holding spans of its
 * own source with no larger key, that is, with the same key; those are at the head of
 * their queues and move (the owner applies the smallest key; a relay forwards it as
 * soon as its owner applies), so the smallest key always moves on.
 *
 * Termination: a source sends DONE to the ranks of its row; a relay forwards DONE for a
 * source (its watermark KEY_DONE) once that source's stage is empty. A rank leaves when
 * it is finished as owner, its stages are empty, its credits are all back and every
 * message it sent has completed.
 *
 * Set-up and sizes: relay_setup.c. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exchange/relay_impl.h"

static int next_buffer(const pgl_exchange *x, int b)
{
    return b + 1 == x->nbuf ? 0 : b + 1;
}

/* ---- Sending our own spans along the row (SPANS) ---- */

/* The spans of the buffer being filled: after the header (and the marks, forwarding). */
static pgl_span *slots(const relay_link *lk)
{
    size_t offset = lk->sends_relay
                        ? pgl_exchange_relay_bytes(0, (uint32_t)lk->nsrc)
                        : sizeof(pgl_exchange_header);
    return (pgl_span *)(void *)(lk->buf[lk->cur] + offset);
}

static void send_spans(pgl_exchange *x, relay_link *lk)
{
    uint64_t wm = own_watermark(x);
    pgl_xchg_fill_header((pgl_exchange_header *)(void *)lk->buf[lk->cur], PGL_MSG_SPANS,
                         lk->fill, wm);
    size_t bytes = message_bytes(lk->fill);
    pgl_xchg_isend(x, lk->buf[lk->cur], bytes, lk->rank, PGL_TAG_SPANS, &lk->req[lk->cur]);
    lk->credit_in -= lk->fill_in;
    lk->credit_stage -= lk->fill_stage;
    lk->told = wm;
    lk->since_told = 0;
    x->stats.messages_sent++;
    x->stats.bytes_sent += bytes;
    x->stats.spans_sent += lk->fill;
    lk->cur = next_buffer(x, lk->cur);
    lk->fill = lk->fill_in = lk->fill_stage = 0;
}

static int spans_sendable(const pgl_exchange *x, relay_link *lk)
{
    return lk->credit_in >= (int64_t)lk->fill_in && lk->credit_stage >= (int64_t)lk->fill_stage &&
           pgl_comm_test(&lk->req[next_buffer(x, lk->cur)]);
}

/* A bare watermark, when the link's copy is stale and the channel is free; spans still
 * in the buffer would arrive after it, so it says no more than their first key. */
static void tell_spans(pgl_exchange *x, relay_link *lk)
{
    uint64_t wm = own_watermark(x);
    if (lk->fill > 0) {
        uint64_t k = span_key(&slots(lk)[0]);
        if (k < wm)
            wm = k;
    }
    if (lk->told >= wm || wm == KEY_DONE || !pgl_comm_test(&lk->wm_req))
        return;
    pgl_xchg_fill_header(&lk->wm_msg, PGL_MSG_SPANS, 0, wm);
    if (pgl_xchg_isend(x, &lk->wm_msg, sizeof lk->wm_msg, lk->rank, PGL_TAG_SPANS, &lk->wm_req) ==
        0) {
        lk->told = wm;
        lk->since_told = 0;
        x->stats.messages_sent++;
        x->stats.bytes_sent += sizeof lk->wm_msg;
    }
}

/* ---- Forwarding down the column (RELAY) ---- */

/* What we may tell owner-bound link lk about source s: no span of s reaches it later
 * with a smaller key. */
static uint64_t relayed_watermark(const pgl_exchange *x, int s)
{
    if (s == x->rank)
        return own_watermark(x);
    uint64_t wm = x->in[s].watermark;
    const relay_link *from = pgl_relay_link_to(x, s);
    if (from && from->stage_count > 0) {
        uint64_t k = span_key(&from->stage[from->stage_head]);
        if (k < wm)
            wm = k;
    }
    return wm;
}

/* Whether a RELAY message would tell the link anything new. */
static int relay_has_news(const pgl_exchange *x, const relay_link *lk)
{
    if (lk->fill > 0)
        return 1;
    for (int j = 0; j < lk->nsrc; j++)
        if (relayed_watermark(x, lk->src[j]) > lk->told_src[j])
            return 1;
    return 0;
}

/* Sends buf[cur] (whatever it holds, with every source's watermark) if the next buffer
 * is free. Credits were taken as spans went in, so the owner takes all of it. */
static int try_send_relay(pgl_exchange *x, relay_link *lk)
{
    if (!pgl_comm_test(&lk->req[next_buffer(x, lk->cur)]))
        return 0;
    unsigned char *msg = lk->buf[lk->cur];
    pgl_exchange_header h;
    pgl_xchg_fill_header(&h, PGL_MSG_RELAY, lk->fill, 0);
    h.reserved = (uint32_t)lk->nsrc;
    memcpy(msg, &h, sizeof h);
    pgl_exchange_relay_mark *marks = (pgl_exchange_relay_mark *)(void *)(msg + sizeof h);
    for (int j = 0; j < lk->nsrc; j++) {
        uint64_t wm = relayed_watermark(x, lk->src[j]);
        marks[j].source = (uint32_t)lk->src[j];
        marks[j].segment = (uint32_t)(wm >> 32);
        marks[j].order = (uint32_t)wm;
        lk->told_src[j] = wm;
    }
    size_t head = pgl_exchange_relay_bytes(0, (uint32_t)lk->nsrc);
    memcpy(msg + head + (size_t)lk->fill * sizeof(pgl_span), lk->tags,
           (size_t)lk->fill * sizeof *lk->tags);
    size_t bytes = pgl_exchange_relay_bytes(lk->fill, (uint32_t)lk->nsrc);
    pgl_xchg_isend(x, msg, bytes, lk->rank, PGL_TAG_SPANS, &lk->req[lk->cur]);
    lk->since_told = 0;
    x->stats.messages_sent++;
    x->stats.bytes_sent += bytes;
    x->stats.spans_sent += lk->fill;
    lk->cur = next_buffer(x, lk->cur);
    lk->fill = 0;
    return 1;
}

/* Puts span (of source index j of lk) into lk's buffer if the owner's inbox for that
 * source has room and the buffer too (sending a full one first). */
static int relay_put(pgl_exchange *x, relay_link *lk, int j, const pgl_span *span)
{
    if (lk->credit[j] <= 0)
        return 0;
    if (lk->fill == x->L && !try_send_relay(x, lk))
        return 0;
    slots(lk)[lk->fill] = *span;
    lk->tags[lk->fill] = (uint32_t)lk->src[j];
    lk->fill++;
    lk->credit[j]--;
    if (lk->fill == x->L)
        try_send_relay(x, lk);
    return 1;
}

/* Moves spans off the stages while their owners have room for them. */
static void pump(pgl_exchange *x)
{
    pgl_relay *r = x->relay;
    for (int i = 0; i < r->nlinks; i++) {
        relay_link *from = &r->links[i];
        while (from->stage_count > 0) {
            const pgl_span *s = &from->stage[from->stage_head];
            relay_link *to = pgl_relay_link_to(x, pgl_exchange_owner(x, s->y));
            int j = to && to->sends_relay ? pgl_relay_index_of(to->src, to->nsrc, from->rank) : -1;
            if (j < 0) {
                /* Checked on receipt; cannot happen. Drop it rather than stall. */
                from->stage_head = from->stage_head + 1 == r->Q1 ? 0 : from->stage_head + 1;
                from->stage_count--;
                from->stage_uncredited++;
                continue;
            }
            if (!relay_put(x, to, j, s))
                break;
            from->stage_head = from->stage_head + 1 == r->Q1 ? 0 : from->stage_head + 1;
            from->stage_count--;
            from->stage_uncredited++;
        }
    }
}

/* ---- Receiving ---- */

static void drop(pgl_exchange *x, int source, const char *what)
{
    fprintf(stderr, "pgl[%d]: dropped a malformed exchange message from rank %d (%s)\n",
            x->rank, source, what);
}

static void ring_push(pgl_span *ring, uint32_t size, uint32_t head, uint32_t *count,
                      const pgl_span *s)
{
    uint32_t tail = head + *count;
    if (tail >= size)
        tail -= size;
    ring[tail] = *s;
    (*count)++;
}

static void receive_spans_msg(pgl_exchange *x, relay_link *lk, const unsigned char *buf,
                              size_t got)
{
    pgl_relay *r = x->relay;
    if (!lk->gets_spans || pgl_exchange_check_message(buf, got, (int)x->L) != 0) {
        drop(x, lk->rank, "spans");
        return;
    }
    pgl_exchange_header h;
    memcpy(&h, buf, sizeof h);
    const pgl_span *spans = (const pgl_span *)(const void *)(buf + sizeof h);
    inbox *in = &x->in[lk->rank];
    uint32_t mine = 0, staged = 0;
    for (uint32_t i = 0; i < h.count; i++) {
        if (spans[i].y < 0 || spans[i].y >= x->cfg.height) {
            drop(x, lk->rank, "row");
            return;
        }
        int d = pgl_exchange_owner(x, spans[i].y);
        if (d == x->rank)
            mine++;
        else if (lk->stage && pgl_grid_relay(&r->grid, lk->rank, d) == x->rank && d != lk->rank)
            staged++;
        else {
            drop(x, lk->rank, "route");
            return;
        }
    }
    if (mine > x->Q - in->count || staged > r->Q1 - lk->stage_count) {
        drop(x, lk->rank, "beyond its credit");
        return;
    }
    for (uint32_t i = 0; i < h.count; i++) {
        if (pgl_exchange_owner(x, spans[i].y) == x->rank)
            ring_push(in->ring, x->Q, in->head, &in->count, &spans[i]);
        else
            ring_push(lk->stage, r->Q1, lk->stage_head, &lk->stage_count, &spans[i]);
    }
    uint64_t wm = h.kind == PGL_MSG_DONE ? KEY_DONE : make_key(h.wm_segment, h.wm_order);
    if (wm > in->watermark)
        in->watermark = wm;
}

static void receive_relay_msg(pgl_exchange *x, relay_link *lk, const unsigned char *buf,
                              size_t got)
{
    pgl_relay *r = x->relay;
    if (!lk->gets_relay || pgl_exchange_check_relay(buf, got, (int)x->L, r->max_src) != 0) {
        drop(x, lk->rank, "relay");
        return;
    }
    pgl_exchange_header h;
    memcpy(&h, buf, sizeof h);
    const unsigned char *p = buf + sizeof h;
    size_t head = pgl_exchange_relay_bytes(0, h.reserved);
    const pgl_span *spans = (const pgl_span *)(const void *)(buf + head);
    const unsigned char *tags = buf + head + (size_t)h.count * sizeof(pgl_span);
    /* Every source must be one whose spans come to us through this link, every span for
     * our rows, and each inbox must have room for its share. */
    memset(r->counts, 0, (size_t)(lk->nin + 1) * sizeof *r->counts);
    for (uint32_t i = 0; i < h.reserved; i++) {
        pgl_exchange_relay_mark m;
        memcpy(&m, p + i * sizeof m, sizeof m);
        if (pgl_relay_index_of(lk->in_src, lk->nin, (int)m.source) < 0) {
            drop(x, lk->rank, "source");
            return;
        }
    }
    for (uint32_t i = 0; i < h.count; i++) {
        uint32_t s;
        memcpy(&s, tags + i * sizeof s, sizeof s);
        int j = s < (uint32_t)x->p ? pgl_relay_index_of(lk->in_src, lk->nin, (int)s) : -1;
        if (j < 0 || spans[i].y < 0 || spans[i].y >= x->cfg.height ||
            pgl_exchange_owner(x, spans[i].y) != x->rank) {
            drop(x, lk->rank, "span");
            return;
        }
        r->counts[j]++;
    }
    for (int j = 0; j < lk->nin; j++)
        if (r->counts[j] > x->Q - x->in[lk->in_src[j]].count) {
            drop(x, lk->rank, "beyond its credit");
            return;
        }
    for (uint32_t i = 0; i < h.count; i++) {
        uint32_t s;
        memcpy(&s, tags + i * sizeof s, sizeof s);
        inbox *in = &x->in[s];
        ring_push(in->ring, x->Q, in->head, &in->count, &spans[i]);
    }
    for (uint32_t i = 0; i < h.reserved; i++) {
        pgl_exchange_relay_mark m;
        memcpy(&m, p + i * sizeof m, sizeof m);
        uint64_t wm = make_key(m.segment, m.order);
        if (wm > x->in[m.source].watermark)
            x->in[m.source].watermark = wm;
    }
}

static void receive_message(pgl_exchange *x, int source, size_t bytes)
{
    relay_link *lk = pgl_relay_link_to(x, source);
    unsigned char *buf = x->scratch;
    if (bytes > x->scratch_bytes) {
        /* Never larger for a well-behaved peer: off the wire, allocating nothing. */
        pgl_comm_discard(source, PGL_TAG_SPANS);
        drop(x, source, "too large");
        return;
    }
    long got = pgl_comm_recv(buf, bytes, source, PGL_TAG_SPANS);
    pgl_exchange_header h;
    if (got < (long)sizeof h || !lk) {
        drop(x, source, "size or sender");
        return;
    }
    memcpy(&h, buf, sizeof h);
    if (h.kind == PGL_MSG_RELAY)
        receive_relay_msg(x, lk, buf, (size_t)got);
    else
        receive_spans_msg(x, lk, buf, (size_t)got);
}

static void receive_credit(pgl_exchange *x, int source, size_t bytes)
{
    relay_link *lk = pgl_relay_link_to(x, source);
    credit_entry e[64];
    size_t cap = sizeof e;
    unsigned char *junk = NULL;
    void *buf = e;
    if (bytes > cap) {
        junk = malloc(bytes);
        buf = junk;
    }
    long got = buf ? pgl_comm_recv(buf, bytes, source, PGL_TAG_CREDIT) : -1;
    if (!buf) /* out of memory: off the wire all the same, and no truncation error */
        pgl_comm_discard(source, PGL_TAG_CREDIT);
    if (got < 0 || !lk || (size_t)got % sizeof(credit_entry) != 0) {
        free(junk);
        drop(x, source, "credit");
        return;
    }
    const credit_entry *ent = buf;
    for (size_t i = 0; i < (size_t)got / sizeof(credit_entry); i++) {
        credit_entry c;
        memcpy(&c, &ent[i], sizeof c);
        int j;
        if (c.id == STAGE_ID && lk->sends_spans)
            lk->credit_stage += c.count;
        else if (c.id == (uint32_t)x->rank && lk->sends_spans)
            lk->credit_in += c.count;
        else if (lk->sends_relay && c.id < (uint32_t)x->p &&
                 (j = pgl_relay_index_of(lk->src, lk->nsrc, (int)c.id)) >= 0)
            lk->credit[j] += c.count;
        else
            drop(x, source, "credit entry");
    }
    free(junk);
}

/* Hands back to each link the credits for what we applied or forwarded: when a queue has
 * a quarter of its size piled up, or always (force) at the frame's end. */
static void return_credits(pgl_exchange *x, int force)
{
    pgl_relay *r = x->relay;
    for (int i = 0; i < r->nlinks; i++) {
        relay_link *lk = &r->links[i];
        if (!pgl_comm_test(&lk->credit_req))
            continue;
        int due = force;
        if (lk->stage_uncredited >= (r->Q1 + 3) / 4)
            due = 1;
        for (int j = 0; j < lk->nin && !due; j++)
            if (x->in[lk->in_src[j]].uncredited >= (x->Q + 3) / 4)
                due = 1;
        if (!due)
            continue;
        int n = 0;
        for (int j = 0; j < lk->nin; j++) {
            inbox *in = &x->in[lk->in_src[j]];
            if (in->uncredited == 0)
                continue;
            lk->credit_msg[n].id = (uint32_t)lk->in_src[j];
            lk->credit_msg[n++].count = in->uncredited;
            in->uncredited = 0;
        }
        if (lk->stage_uncredited > 0) {
            lk->credit_msg[n].id = STAGE_ID;
            lk->credit_msg[n++].count = lk->stage_uncredited;
            lk->stage_uncredited = 0;
        }
        if (n > 0)
            pgl_xchg_isend(x, lk->credit_msg, (size_t)n * sizeof *lk->credit_msg, lk->rank,
                           PGL_TAG_CREDIT, &lk->credit_req);
    }
}

static void poll(pgl_exchange *x)
{
    int source;
    size_t bytes;
    while (pgl_comm_probe(PGL_TAG_CREDIT, &source, &bytes))
        receive_credit(x, source, bytes);
    while (pgl_comm_probe(PGL_TAG_SPANS, &source, &bytes))
        receive_message(x, source, bytes);
    pump(x);
    pgl_xchg_drain(x);
    return_credits(x, 0);
}

/* One step of waiting: send what can go, tell every link where we and the sources we
 * forward are, receive, forward, apply. */
static void wait_step(pgl_exchange *x)
{
    pgl_relay *r = x->relay;
    for (int i = 0; i < r->nlinks; i++) {
        relay_link *lk = &r->links[i];
        if (lk->sends_spans) {
            if (lk->fill > 0 && spans_sendable(x, lk))
                send_spans(x, lk);
            tell_spans(x, lk);
        } else if (lk->sends_relay && (lk->fill > 0 || ++lk->since_told >= TELL_EVERY) &&
                   relay_has_news(x, lk)) {
            /* Spans go at once; bare watermarks every few steps: the sources' marks move
             * all the time while we wait, and each would otherwise be a message. */
            try_send_relay(x, lk);
        }
    }
    poll(x);
}

/* Sends lk's SPANS buffer, waiting for credits and for the buffer it fills next. */
static void flush_spans(pgl_exchange *x, relay_link *lk)
{
    if (lk->fill == 0)
        return;
    double t0 = pgl_xchg_wait_start(x);
    int waited = 0;
    while (lk->fill > 0 && !spans_sendable(x, lk)) {
        wait_step(x); /* may send this very buffer */
        waited = 1;
    }
    if (lk->fill > 0)
        send_spans(x, lk);
    while (!pgl_comm_test(&lk->req[lk->cur])) {
        wait_step(x);
        waited = 1;
    }
    if (waited)
        pgl_xchg_wait_stop(x, t0);
}

void pgl_relay_send(pgl_exchange *x, const pgl_span *span)
{
    pgl_relay *r = x->relay;
    int dest = pgl_exchange_owner(x, span->y);
    if (dest == x->rank) {
        inbox *in = &x->in[dest];
        if (in->count == x->Q) {
            double t0 = pgl_xchg_wait_start(x);
            while (in->count == x->Q)
                wait_step(x);
            pgl_xchg_wait_stop(x, t0);
        }
        ring_push(in->ring, x->Q, in->head, &in->count, span);
        x->stats.spans_local++;
        return;
    }
    if (pgl_grid_relay(&r->grid, x->rank, dest) == x->rank) {
        /* Down our own column: we are our own relay. */
        relay_link *lk = pgl_relay_link_to(x, dest);
        int j = pgl_relay_index_of(lk->src, lk->nsrc, x->rank);
        if (!relay_put(x, lk, j, span)) {
            double t0 = pgl_xchg_wait_start(x);
            do
                wait_step(x);
            while (!relay_put(x, lk, j, span));
            pgl_xchg_wait_stop(x, t0);
        }
        return;
    }
    relay_link *lk = pgl_relay_link_to(x, pgl_grid_first_hop(&r->grid, x->rank, dest));
    slots(lk)[lk->fill++] = *span;
    if (lk->rank == dest)
        lk->fill_in++;
    else
        lk->fill_stage++;
    if (lk->fill == x->L)
        flush_spans(x, lk);
}

void pgl_relay_progress(pgl_exchange *x)
{
    pgl_relay *r = x->relay;
    for (int i = 0; i < r->nlinks; i++) {
        relay_link *lk = &r->links[i];
        if (!(lk->sends_spans || lk->sends_relay) || ++lk->since_told < TELL_EVERY)
            continue;
        if (lk->sends_spans) {
            if (lk->fill > 0)
                flush_spans(x, lk);
            else
                tell_spans(x, lk);
        } else if (relay_has_news(x, lk)) {
            try_send_relay(x, lk);
        }
    }
    poll(x);
}

static int finished_as_source(pgl_exchange *x)
{
    pgl_relay *r = x->relay;
    for (int i = 0; i < r->nlinks; i++) {
        relay_link *lk = &r->links[i];
        if (lk->sends_spans &&
            (lk->fill > 0 || lk->told != KEY_DONE || lk->credit_in != (int64_t)x->Q ||
             lk->credit_stage != (int64_t)r->Q1 || !pgl_comm_test(&lk->wm_req)))
            return 0;
        if (lk->sends_relay) {
            if (lk->fill > 0)
                return 0;
            for (int j = 0; j < lk->nsrc; j++)
                if (lk->told_src[j] != KEY_DONE || lk->credit[j] != (int64_t)x->Q)
                    return 0;
        }
        for (int b = 0; lk->req && b < x->nbuf; b++)
            if (!pgl_comm_test(&lk->req[b]))
                return 0;
        if (lk->stage_count > 0 || lk->stage_uncredited > 0 || !pgl_comm_test(&lk->credit_req))
            return 0;
        for (int j = 0; j < lk->nin; j++)
            if (x->in[lk->in_src[j]].uncredited != 0)
                return 0;
    }
    return 1;
}

void pgl_relay_end_frame(pgl_exchange *x)
{
    pgl_relay *r = x->relay;
    for (int i = 0; i < r->nlinks; i++)
        if (r->links[i].sends_spans)
            flush_spans(x, &r->links[i]);
    double t0 = pgl_xchg_wait_start(x);
    x->in[x->rank].watermark = KEY_DONE;
    for (int i = 0; i < r->nlinks; i++) {
        relay_link *lk = &r->links[i];
        if (!lk->sends_spans)
            continue;
        while (!pgl_comm_test(&lk->wm_req))
            poll(x);
        pgl_xchg_fill_header(&lk->wm_msg, PGL_MSG_DONE, 0, KEY_DONE);
        pgl_xchg_isend(x, &lk->wm_msg, sizeof lk->wm_msg, lk->rank, PGL_TAG_SPANS, &lk->wm_req);
        lk->told = KEY_DONE;
        x->stats.messages_sent++;
        x->stats.bytes_sent += sizeof lk->wm_msg;
    }
    /* Our forwarded sources finish as their stages empty: wait_step tells the owners. */
    while (!pgl_xchg_finished_as_owner(x))
        wait_step(x);
    while (!finished_as_source(x)) {
        return_credits(x, 1);
        wait_step(x);
    }
    pgl_xchg_wait_stop(x, t0);
}
