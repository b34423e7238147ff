/* Two-step routing's state, shared by its set-up (relay_setup.c) and its protocol
 * (relay.c). Private to src/exchange/. */
#ifndef PGL_EXCHANGE_RELAY_IMPL_H
#define PGL_EXCHANGE_RELAY_IMPL_H

#include "exchange/exchange_impl.h"
#include "exchange/route.h"

#define STAGE_ID UINT32_MAX /* in a credit message: credits for the sender's stage */

typedef struct credit_entry {
    uint32_t id;                /* a source rank (its inbox), or STAGE_ID */
    uint32_t count;
} credit_entry;

typedef struct relay_link {
    int rank;
    /* Sending: either our own spans (SPANS) or forwarded ones (RELAY), never both. */
    int sends_spans, sends_relay;
    unsigned char **buf;        /* nbuf message buffers, used in turn */
    pgl_comm_request *req;
    int cur;
    uint32_t fill;              /* spans in buf[cur] */
    int since_told;
    /* SPANS: spans in buf[cur] for the link's inbox and for its stage, the credits we
     * hold for each, a header-only buffer for bare watermarks and DONE. */
    uint32_t fill_in, fill_stage;
    int64_t credit_in, credit_stage;
    pgl_exchange_header wm_msg;
    pgl_comm_request wm_req;
    uint64_t told;
    /* RELAY: the sources whose spans we forward to the link, the credits we hold for
     * its inbox of each, the watermark last told for each, and the source of each span
     * in buf[cur]. */
    int nsrc;
    int *src;
    int64_t *credit;
    uint64_t *told_src;
    uint32_t *tags;
    /* Receiving: the link's spans we forward (its stage), and the sources whose spans
     * reach us through it (credits for their inboxes go back to it). */
    int gets_spans, gets_relay;
    pgl_span *stage;
    uint32_t stage_head, stage_count, stage_uncredited;
    int nin;
    int *in_src;
    credit_entry *credit_msg;
    pgl_comm_request credit_req;
} relay_link;

struct pgl_relay {
    pgl_grid grid;
    int nlinks;
    relay_link *links;
    int *link_of;               /* rank -> index in links, or -1 */
    uint32_t Q1;                /* spans in a stage */
    int max_src;                /* the most sources any relay forwards to one owner */
    uint32_t *counts;           /* scratch: spans per source of one received message */
};

static inline relay_link *pgl_relay_link_to(const pgl_exchange *x, int rank)
{
    int i = rank >= 0 && rank < x->p ? x->relay->link_of[rank] : -1;
    return i < 0 ? NULL : &x->relay->links[i];
}

static inline int pgl_relay_index_of(const int *list, int n, int v)
{
    for (int i = 0; i < n; i++)
        if (list[i] == v)
            return i;
    return -1;
}

#endif
