/* The exchange's internals, shared by the direct protocol (exchange.c) and two-step
 * routing (relay.c). Private to src/exchange/.
 *
 * Keys are 64-bit: segment in the high half, order in the low half; KEY_DONE, the
 * largest, is the watermark of a source that has finished. */
#ifndef PGL_EXCHANGE_IMPL_H
#define PGL_EXCHANGE_IMPL_H

#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "comm/comm.h"
#include "exchange/exchange.h"

#define KEY_DONE UINT64_MAX
/* After this many steps of progress without a message to an owner, a source sends it
 * what it has (or a bare watermark), so the owner's merge is never held up for long by
 * a source that is busy elsewhere. */
#define TELL_EVERY 8

static inline uint64_t make_key(uint32_t segment, uint32_t order)
{
    return ((uint64_t)segment << 32) | order;
}

static inline uint64_t span_key(const pgl_span *s)
{
    return make_key(s->segment, s->order);
}

/* Direct routing: what this rank sends to one owner. */
typedef struct outbox {
    unsigned char **buf;        /* nbuf buffers of header + L spans, used in turn */
    uint32_t fill;              /* spans in buf[cur] */
    int cur;
    pgl_comm_request *req;      /* one per buffer */
    int64_t credits;            /* spans this owner can still take from us */
    pgl_exchange_header wm_msg; /* bare watermark or DONE */
    pgl_comm_request wm_req;
    uint64_t told;              /* the last watermark this owner has from us */
    int since_told;
} outbox;

/* Shared-memory transport (shared.c): when every rank is on one node, a source writes
 * its spans straight into the owner's queue for it, which lives in the owner's shared
 * segment, and publishes how far it has written; the owner publishes how far it has
 * applied. One channel per (source, owner), in the owner's segment. Every field has one
 * writer; counts only grow (across frames too), so a late reader never mistakes an old
 * value for a new one. Release stores and acquire loads order the spans with the counts:
 * the source writes spans, then tail, then watermark; the owner reads done, then
 * watermark, then tail, then the spans. */
typedef struct pgl_shm_channel {
    _Alignas(64) _Atomic uint64_t tail; /* source: spans published, ever */
    _Atomic uint64_t watermark;         /* source: every unpublished span's key is >= */
    _Atomic uint64_t done;              /* source: the number of the last frame it ended */
    _Alignas(64) _Atomic uint64_t head; /* owner: spans applied, ever */
} pgl_shm_channel;

/* This rank as a source, towards one owner over shared memory. */
typedef struct shm_out {
    pgl_shm_channel *ch;        /* in the owner's segment */
    pgl_span *ring;             /* the owner's queue for this rank, Q spans */
    uint64_t written, published;
    uint64_t head_seen;         /* the owner's head when last read */
    uint64_t wm_published;
    uint32_t slot;              /* ring index of the next span: written mod Q */
    pgl_span *stage;            /* L spans made here, copied over in one go */
    uint32_t staged;
} shm_out;

/* What this rank, as owner, holds from one source (the merge's queue for it). */
typedef struct inbox {
    pgl_span *ring;             /* Q spans (in the shared segment when ch is set) */
    uint32_t head, count;
    uint64_t watermark;         /* this source's next key is at least this */
    uint32_t uncredited;        /* applied spans not yet credited back */
    uint32_t credit_msg;        /* direct routing: the credit message to the source */
    pgl_comm_request credit_req;
    pgl_shm_channel *ch;        /* shared memory: the source's channel, else NULL */
    uint64_t consumed;          /* shared memory: spans applied, ever */
    int broken;                 /* shared memory: the source published nonsense */
} inbox;

typedef struct pgl_relay pgl_relay;

/* Division by a divisor fixed at creation, without a divide instruction (a 32-bit
 * idiv per span cost more than the rest of routing it): for d > 1, with
 * m = 2^64 / d rounded up, a / d is the high half of m * a and a % d the high half of
 * (m * a mod 2^64) * d, exact for every 32-bit a (Lemire, Kaser and Kurz, 2019). */
typedef struct pgl_divisor {
    uint32_t d;
    uint64_t m;                 /* unused when d == 1 */
} pgl_divisor;

static inline pgl_divisor pgl_divisor_make(uint32_t d)
{
    pgl_divisor v = {.d = d ? d : 1, .m = 0};
    if (v.d > 1)
        v.m = UINT64_MAX / v.d + 1;
    return v;
}

static inline uint32_t pgl_divisor_div(pgl_divisor v, uint32_t a)
{
    return v.d == 1 ? a : (uint32_t)(((unsigned __int128)v.m * a) >> 64);
}

static inline uint32_t pgl_divisor_mod(pgl_divisor v, uint32_t a)
{
    return v.d == 1 ? 0 : (uint32_t)(((unsigned __int128)(v.m * a) * v.d) >> 64);
}

struct pgl_exchange {
    pgl_exchange_config cfg;
    int p, rank;
    uint32_t L, Q;
    int nbuf;                   /* send buffers per destination */
    int32_t rows_per_strip;
    pgl_divisor owner_div;      /* rows_per_strip for strips, p for interleaved rows */
    outbox *out;                /* direct routing only */
    inbox *in;
    unsigned char *scratch;     /* one received message */
    size_t scratch_bytes;
    size_t buffer_bytes;        /* everything allocated for spans and messages */
    pgl_relay *relay;           /* two-step routing, else NULL */
    pgl_comm_shared *shm;       /* shared-memory transport, else NULL (messages) */
    shm_out *shm_out;           /* per owner, with shm */
    int shm_tried;              /* set up (or found impossible) at the first frame */
    uint64_t frame;             /* frames begun, counted alike on every rank */
    uint8_t *talked;            /* per rank: sent it anything this frame */
    uint32_t known_segments, applied_segment;
    pgl_exchange_apply_fn apply;
    pgl_exchange_event_fn event;
    void *user;
    pgl_exchange_stats stats;
    pgl_comm_request junk[2]; /* tests only: junk sent this frame (exchange/fault.h) */
};

static inline size_t message_bytes(uint32_t spans)
{
    return sizeof(pgl_exchange_header) + (size_t)spans * sizeof(pgl_span);
}

/* Every message of the exchange goes out here, so the frame's partners are counted. */
static inline int pgl_xchg_isend(pgl_exchange *x, const void *buf, size_t bytes, int dest,
                                 int tag, pgl_comm_request *req)
{
    x->talked[dest] = 1;
    return pgl_comm_isend(buf, bytes, dest, tag, req);
}

static inline uint64_t own_watermark(const pgl_exchange *x)
{
    return x->in[x->rank].watermark;
}

/* From exchange.c, for relay.c. */
void pgl_xchg_drain(pgl_exchange *x);
void pgl_xchg_fill_header(pgl_exchange_header *h, int kind, uint32_t count, uint64_t wm);
double pgl_xchg_wait_start(const pgl_exchange *x);
void pgl_xchg_wait_stop(pgl_exchange *x, double start);
int pgl_xchg_finished_as_owner(const pgl_exchange *x);

/* Shared memory (shared.c). pgl_shm_setup is collective, made at the first frame: it
 * moves the queues of every other source into the shared segment, or leaves everything
 * to messages (on every rank alike); returns 0, or as pgl_exchange_begin_frame when some
 * rank can do neither. */
int pgl_shm_setup(pgl_exchange *x);
void pgl_shm_free(pgl_exchange *x);
void pgl_shm_send(pgl_exchange *x, int dest, const pgl_span *span);
/* Publishes every owner's spans written so far, with this rank's watermark. */
void pgl_shm_publish_all(pgl_exchange *x);
/* Owner side: hands back what was applied, and reads what the sources published. */
void pgl_shm_refresh(pgl_exchange *x);
void pgl_shm_return(pgl_exchange *x);
void pgl_shm_end_frame(pgl_exchange *x);
/* From exchange.c, for shared.c: receive, apply, hand back (publishes nothing). */
void pgl_xchg_poll(pgl_exchange *x);

/* Two-step routing (relay.c): the same entry points as exchange.h's. pgl_relay_create
 * sets x->L, x->Q, allocates the inboxes' rings and everything else, and counts them in
 * x->buffer_bytes; -1 when memory is short. */
int pgl_relay_create(pgl_exchange *x);
void pgl_relay_destroy(pgl_exchange *x);
void pgl_relay_begin_frame(pgl_exchange *x);
void pgl_relay_send(pgl_exchange *x, const pgl_span *span);
void pgl_relay_progress(pgl_exchange *x);
void pgl_relay_end_frame(pgl_exchange *x);

#endif
