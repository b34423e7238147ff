/* Two-step routing's set-up: which ranks a rank talks to and how, and the sizes of
 * its queues and buffers within the exchange's cap (the protocol is relay.c's).
 *
 * Memory (all allocated here, counted in x->buffer_bytes): half the cap for the p
 * inboxes, a quarter for the stages, a quarter for the send buffers and the receive
 * buffer. The message length is the same on every rank (each rank checks what it
 * receives against it), so the sizes come from the most links, stages and relayed
 * sources of any rank, counted in O(p^2) steps. Below a minimum (one span per queue,
 * two one-span buffers per link) the cap cannot be kept, as with direct routing. */
#include <stdlib.h>
#include <string.h>

#include "exchange/relay_impl.h"

/* ---- Creation: who talks to whom, and how big everything is ---- */

typedef struct link_plan {
    int sends_spans, sends_relay, gets_spans, gets_relay, relays_for_it, nsrc, nin;
} link_plan;

/* The links of rank me (plan[n] for every rank n). Returns the number of links. */
static int plan_links(const pgl_grid *g, int me, link_plan *plan)
{
    memset(plan, 0, (size_t)g->p * sizeof *plan);
    for (int d = 0; d < g->p; d++) {
        if (d == me)
            continue;
        int first = pgl_grid_first_hop(g, me, d);
        if (pgl_grid_relay(g, me, d) == me)
            plan[first].sends_relay = 1;
        else
            plan[first].sends_spans = 1;
    }
    for (int s = 0; s < g->p; s++) {
        for (int d = 0; d < g->p; d++) {
            if (s == d)
                continue;
            int m = pgl_grid_relay(g, s, d);
            /* We forward s's spans to d. */
            if (m == me && d != me)
                plan[d].nsrc++;
            /* s's spans for d pass through us: s sends us SPANS. */
            if (m == me && s != me && d != me)
                plan[s].relays_for_it = 1;
            /* Spans for us: from their last hop. */
            if (d == me) {
                int last = pgl_grid_last_hop(g, s, d);
                plan[last].nin++;
                if (last == s && m == me)
                    plan[s].gets_spans = 1;
                else
                    plan[last].gets_relay = 1;
            }
            if (m == me && s != me && d != me)
                plan[s].gets_spans = 1;
        }
    }
    int n = 0;
    for (int r = 0; r < g->p; r++)
        if (r != me && (plan[r].sends_spans || plan[r].sends_relay || plan[r].gets_spans ||
                        plan[r].gets_relay))
            n++;
    return n;
}

/* Over all ranks: the most ranks one sends to (its row's first hops, its column's
 * relays), the most sources one relays for, the most sources one relays to one owner. */
static int max_sizes(const pgl_grid *g, int *max_out, int *max_stages, int *max_src)
{
    const int p = g->p;
    int *mark = malloc((size_t)p * sizeof *mark);
    int *count = calloc((size_t)p, sizeof *count);
    int *stages = calloc((size_t)p, sizeof *stages);
    if (!mark || !count || !stages) {
        free(mark);
        free(count);
        free(stages);
        return -1;
    }
    for (int i = 0; i < p; i++)
        mark[i] = -1;
    for (int s = 0; s < p; s++) {
        int out = 0;
        for (int d = 0; d < p; d++) {
            if (d == s)
                continue;
            int first = pgl_grid_first_hop(g, s, d), m = pgl_grid_relay(g, s, d);
            if (mark[first] != s) {
                mark[first] = s;
                out++;
            }
            if (m != s && m != d && count[m] != s + 1) {
                count[m] = s + 1;
                stages[m]++;
            }
        }
        if (out > *max_out)
            *max_out = out;
    }
    for (int m = 0; m < p; m++)
        if (stages[m] > *max_stages)
            *max_stages = stages[m];
    for (int d = 0; d < p; d++) {
        memset(count, 0, (size_t)p * sizeof *count);
        for (int s = 0; s < p; s++)
            if (s != d)
                count[pgl_grid_relay(g, s, d)]++;
        for (int m = 0; m < p; m++)
            if (m != d && count[m] > *max_src)
                *max_src = count[m];
    }
    free(mark);
    free(count);
    free(stages);
    return 0;
}

static void *counted(pgl_exchange *x, size_t bytes)
{
    void *p = malloc(bytes ? bytes : 1);
    if (p)
        x->buffer_bytes += bytes;
    return p;
}

int pgl_relay_create(pgl_exchange *x)
{
    pgl_relay *r = calloc(1, sizeof *r);
    if (!r)
        return -1;
    x->relay = r;
    pgl_grid_init(&r->grid, x->p);
    const pgl_grid *g = &r->grid;
    link_plan *plan = calloc((size_t)x->p, sizeof *plan);
    r->link_of = malloc((size_t)x->p * sizeof *r->link_of);
    if (!plan || !r->link_of) {
        free(plan);
        return -1;
    }

    /* The sizes every rank agrees on: the most links, sources and stages of any rank,
     * counted in O(p^2) steps. */
    int max_out = 1, max_stages = 1, max_src = 1;
    if (max_sizes(g, &max_out, &max_stages, &max_src) != 0) {
        free(plan);
        return -1;
    }
    r->max_src = max_src;

    const size_t span = sizeof(pgl_span);
    const size_t cap = x->cfg.memory_bytes;
    size_t q = cap / 2 / ((size_t)x->p * span);
    size_t q1 = cap / 4 / ((size_t)max_stages * span);
    /* Per link a quarter of the cap shared by max_out links plus room for the receive
     * buffer; at least two buffers of L spans (and their source tags) each. */
    size_t per_link = cap / 4 / ((size_t)max_out + 2);
    size_t fixed = pgl_exchange_relay_bytes(0, (uint32_t)max_src);
    size_t per_span = span + sizeof(uint32_t) * 2; /* the span, its tag, and its tag's copy */
    size_t l = per_link / 2 > fixed ? (per_link / 2 - fixed) / per_span : 0;
    if (x->cfg.message_spans > 0 && (size_t)x->cfg.message_spans < l)
        l = (size_t)x->cfg.message_spans;
    /* A sender waits for credits covering a whole message: keep a message to half a
     * queue, so the credits handed back at a quarter always cover it. */
    if (l > q / 2)
        l = q / 2;
    if (l > q1 / 2)
        l = q1 / 2;
    x->Q = q > 0 ? (q > UINT32_MAX / 2 ? UINT32_MAX / 2 : (uint32_t)q) : 1;
    r->Q1 = q1 > 0 ? (q1 > UINT32_MAX / 2 ? UINT32_MAX / 2 : (uint32_t)q1) : 1;
    x->L = l > 0 ? (l > UINT32_MAX / 4 ? UINT32_MAX / 4 : (uint32_t)l) : 1;
    size_t buf_bytes = pgl_exchange_relay_bytes(x->L, (uint32_t)max_src);
    if (message_bytes(x->L) > buf_bytes)
        buf_bytes = message_bytes(x->L);
    size_t nb = per_link / (buf_bytes + x->L * sizeof(uint32_t));
    x->nbuf = nb < 2 ? 2 : (nb > 64 ? 64 : (int)nb);

    x->in = calloc((size_t)x->p, sizeof *x->in);
    x->scratch_bytes = buf_bytes;
    x->scratch = counted(x, buf_bytes);
    r->counts = calloc((size_t)max_src + 1, sizeof *r->counts);
    if (!x->in || !x->scratch || !r->counts)
        goto fail;
    for (int s = 0; s < x->p; s++) {
        x->in[s].ring = counted(x, (size_t)x->Q * span);
        if (!x->in[s].ring)
            goto fail;
    }

    r->nlinks = plan_links(g, x->rank, plan);
    r->links = calloc((size_t)(r->nlinks > 0 ? r->nlinks : 1), sizeof *r->links);
    if (!r->links)
        goto fail;
    int k = 0;
    for (int n = 0; n < x->p; n++) {
        r->link_of[n] = -1;
        const link_plan *pl = &plan[n];
        if (n == x->rank ||
            !(pl->sends_spans || pl->sends_relay || pl->gets_spans || pl->gets_relay))
            continue;
        r->link_of[n] = k;
        relay_link *lk = &r->links[k++];
        lk->rank = n;
        lk->sends_spans = pl->sends_spans;
        lk->sends_relay = pl->sends_relay;
        lk->gets_spans = pl->gets_spans;
        lk->gets_relay = pl->gets_relay;
        if (lk->sends_spans || lk->sends_relay) {
            lk->buf = calloc((size_t)x->nbuf, sizeof *lk->buf);
            lk->req = calloc((size_t)x->nbuf, sizeof *lk->req);
            if (!lk->buf || !lk->req)
                goto fail;
            for (int b = 0; b < x->nbuf; b++)
                if (!(lk->buf[b] = counted(x, buf_bytes)))
                    goto fail;
        }
        if (lk->sends_relay) {
            lk->nsrc = pl->nsrc;
            lk->src = malloc((size_t)lk->nsrc * sizeof *lk->src);
            lk->credit = malloc((size_t)lk->nsrc * sizeof *lk->credit);
            lk->told_src = malloc((size_t)lk->nsrc * sizeof *lk->told_src);
            lk->tags = counted(x, (size_t)x->L * sizeof *lk->tags);
            if (!lk->src || !lk->credit || !lk->told_src || !lk->tags)
                goto fail;
            int j = 0;
            for (int s = 0; s < x->p; s++)
                if (s != n && pgl_grid_relay(g, s, n) == x->rank)
                    lk->src[j++] = s;
        }
        if (pl->relays_for_it) {
            lk->stage = counted(x, (size_t)r->Q1 * span);
            if (!lk->stage)
                goto fail;
        }
        lk->nin = pl->nin;
        lk->in_src = malloc((size_t)(lk->nin > 0 ? lk->nin : 1) * sizeof *lk->in_src);
        lk->credit_msg = malloc((size_t)(lk->nin + 1) * sizeof *lk->credit_msg);
        if (!lk->in_src || !lk->credit_msg)
            goto fail;
        int j = 0;
        for (int s = 0; s < x->p; s++)
            if (s != x->rank && pgl_grid_last_hop(g, s, x->rank) == n)
                lk->in_src[j++] = s;
    }
    free(plan);
    return 0;
fail:
    free(plan);
    return -1;
}

void pgl_relay_destroy(pgl_exchange *x)
{
    pgl_relay *r = x->relay;
    if (!r)
        return;
    for (int i = 0; r->links && i < r->nlinks; i++) {
        relay_link *lk = &r->links[i];
        for (int b = 0; lk->buf && b < x->nbuf; b++)
            free(lk->buf[b]);
        free(lk->buf);
        free(lk->req);
        free(lk->src);
        free(lk->credit);
        free(lk->told_src);
        free(lk->tags);
        free(lk->stage);
        free(lk->in_src);
        free(lk->credit_msg);
    }
    free(r->links);
    free(r->link_of);
    free(r->counts);
    free(r);
    x->relay = NULL;
}

void pgl_relay_begin_frame(pgl_exchange *x)
{
    pgl_relay *r = x->relay;
    for (int i = 0; i < r->nlinks; i++) {
        relay_link *lk = &r->links[i];
        lk->cur = 0;
        lk->fill = lk->fill_in = lk->fill_stage = 0;
        lk->since_told = 0;
        lk->credit_in = x->Q;
        lk->credit_stage = r->Q1;
        lk->told = 0;
        for (int j = 0; j < lk->nsrc; j++) {
            lk->credit[j] = x->Q;
            lk->told_src[j] = 0;
        }
        lk->stage_head = lk->stage_count = lk->stage_uncredited = 0;
    }
}
