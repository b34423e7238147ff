/* The span exchange: the sort in the middle of rasterization (docs/architecture.md, stage 5).
 *
 * Every rank is a source (it rasterizes its share of the frame's primitives and hands
 * each span to pgl_exchange_send) and an owner (it applies the spans of the rows it owns,
 * from every source, through the apply callback). Spans are packed per destination into
 * messages of a tunable length and sent without blocking while rasterization goes on.
 *
 * Order. Each span carries a key, (segment, order): segments are the stretches of the
 * frame between cooperative events (a clear, a change of fragment state); order ranks
 * the primitives within the frame. Keys from different sources never tie, and each source
 * produces non-decreasing keys. The owner applies spans in increasing key order, which is
 * the order a serial GL would draw them in, whatever the order messages arrive in: it
 * merges its per-source queues and applies a span only once every other source has
 * announced (by a watermark carried in its messages) that it will produce no smaller
 * key. Equal-depth ties and, later, blending therefore resolve as in serial GL.
 *
 * Memory. The exchange owns a fixed number of bytes whatever the scene and the rank
 * count: half for per-destination send buffers, half for per-source receive queues.
 * Credits bound what a source may have unapplied at an owner to that owner's queue for
 * it, so a queue never overflows. A source out of credits keeps receiving and applying
 * while it waits; the source holding the smallest key can always make progress, so the
 * exchange cannot deadlock.
 *
 * Termination needs no global span count: a source ends with a DONE message to every
 * owner (after its last spans, in the same FIFO channel); an owner is finished when
 * every source is done and its queues are empty; a rank leaves the frame when, in
 * addition, every span it sent has been credited back, so no message is left in flight.
 *
 * Shared memory. When every rank is on one node, direct routing needs no messages at
 * all: the owner's queue for a source lives in memory both can reach, the source writes
 * spans straight into it and publishes how far it has written (a "message" is then one
 * such publication, at least every message length of spans and at every step of
 * progress), the owner publishes how far it has applied (the credits), and the
 * watermark and the end of the frame are published the same way (exchange_impl.h). The
 * order and the termination are as with messages. Memory: the queues move into the
 * shared segment and the message buffers give way to one staging buffer of a message
 * length per owner, so the total stays within the cap; the segment also holds the
 * assembly's stage (config.stage_bytes), which replaces the assembly's own buffers.
 *
 * Routing. Direct: every source sends to every owner, p - 1 partners. Two-step (paper
 * 4.7, exchange/route.h): a source sends to the ranks of its grid row, which forward the
 * spans down their columns; O(sqrt p) partners and fewer, fuller messages. The forwarding
 * rank (relay.c) keeps per-source order and carries each source's watermark on, so the
 * owner's merge, and so the image, is the same; credits are per hop, and a relay holds
 * what it forwards in its own bounded queues, counted in the cap. */
#ifndef PGL_EXCHANGE_H
#define PGL_EXCHANGE_H

#include <stddef.h>
#include <stdint.h>

#include "raster/span.h"

/* Rows to ranks. */
enum pgl_row_ownership { PGL_ROWS_INTERLEAVED, PGL_ROWS_STRIPS };
/* How spans travel to their owner (two-step falls back to direct at p <= 3). */
enum pgl_routing { PGL_ROUTE_DIRECT, PGL_ROUTE_TWO_STEP };
/* What carries them with direct routing: shared memory when every rank is on one node
 * (else messages), or messages always. Two-step routing always uses messages. */
enum pgl_transport { PGL_TRANSPORT_AUTO, PGL_TRANSPORT_MESSAGES };

typedef struct pgl_exchange_config {
    int rank, size;
    int height;                 /* framebuffer rows */
    int ownership;              /* enum pgl_row_ownership */
    int message_spans;          /* requested message length, in spans */
    size_t memory_bytes;        /* the cap on all exchange buffers */
    int routing;                /* enum pgl_routing */
    int transport;              /* enum pgl_transport */
    size_t stage_bytes;         /* shared memory each rank offers for assembly, 0: none */
} pgl_exchange_config;

/* Counters of one frame, for statistics. */
typedef struct pgl_exchange_stats {
    uint64_t spans_sent;        /* to other ranks */
    uint64_t spans_local;       /* applied where they were made */
    uint64_t messages_sent;
    uint64_t bytes_sent;
    uint32_t partners;          /* ranks this rank sent any message to */
    double wait_seconds;        /* blocked for credits, buffers or the frame's end */
    double apply_seconds;       /* in the apply and event callbacks */
} pgl_exchange_stats;

/* The owner's callbacks: apply n spans, in order (a run from one source: handing over
 * runs, not single spans, keeps the merge's cost per span small); start segment k
 * (apply the clear or fragment state that opens it). Segment 0 opens the frame and has
 * no event. */
typedef void (*pgl_exchange_apply_fn)(void *user, const pgl_span *spans, uint32_t n);
typedef void (*pgl_exchange_event_fn)(void *user, uint32_t segment);

typedef struct pgl_exchange pgl_exchange;

/* NULL when memory is short. */
pgl_exchange *pgl_exchange_create(const pgl_exchange_config *config);
void pgl_exchange_destroy(pgl_exchange *x);

/* The rows of rank r among p for a framebuffer of height rows: y0, y0 + ystep, ...
 * (rows of them). */
void pgl_rows_of(int ownership, int32_t height, int p, int r, int32_t *y0, int32_t *ystep,
                 int32_t *rows);

/* The rank owning window row y. */
int pgl_exchange_owner(const pgl_exchange *x, int32_t y);
/* This rank's rows: y0, y0 + ystep, ... (rows of them). */
void pgl_exchange_rows(const pgl_exchange *x, int32_t *y0, int32_t *ystep, int32_t *rows);
/* The message length in use after the memory cap is applied. */
int pgl_exchange_message_spans(const pgl_exchange *x);
/* The bytes allocated for spans and messages (queues, forwarding queues, send buffers,
 * the receive buffer): what the cap bounds. */
size_t pgl_exchange_buffer_bytes(const pgl_exchange *x);
/* Whether two-step routing is in use (asked for, and p > 3). */
int pgl_exchange_two_step(const pgl_exchange *x);
/* Whether spans travel through shared memory (known once a frame has begun). */
int pgl_exchange_shared(const pgl_exchange *x);
/* With shared memory: rank r's stage_bytes of it for assembly (frame/assemble.c), which
 * every rank can read, and its size in *bytes; else NULL. */
void *pgl_exchange_stage(const pgl_exchange *x, int rank, size_t *bytes);

/* Collective. Returns 0; or, on every rank alike, 1 + the lowest rank that ran out of
 * memory setting the transport up (neither shared memory nor its private queues and
 * message buffers): then the frame cannot run, nothing has begun, and the next
 * begin_frame tries again from the start. */
int pgl_exchange_begin_frame(pgl_exchange *x, pgl_exchange_apply_fn apply,
                             pgl_exchange_event_fn event, void *user);

/* Source progress: every span this rank sends from now on has a key >= (segment, order).
 * Also the moment to receive and apply what has arrived. */
void pgl_exchange_progress(pgl_exchange *x, uint32_t segment, uint32_t order);

/* Segment k has begun on this rank (its event exists and may be applied once every
 * source has passed it). Segments are announced in order, 1, 2, ... */
void pgl_exchange_segment(pgl_exchange *x, uint32_t segment);

/* Routes a span to the owner of its row. Suitable as a pgl_span_sink (user = x). */
void pgl_exchange_send(void *x, const pgl_span *span);

/* Ends the frame: flushes, terminates, applies everything; collective. */
void pgl_exchange_end_frame(pgl_exchange *x);

const pgl_exchange_stats *pgl_exchange_frame_stats(const pgl_exchange *x);

/* Messages as they travel: a header, then count spans. Exposed for the tests.
 * A forwarded message (PGL_MSG_RELAY, two-step routing) carries spans of several
 * sources: the header (reserved = the number of sources n), then n watermark entries
 * (pgl_exchange_relay_mark), then count spans, then count uint32 source ranks, one per
 * span. wm_segment and wm_order are 0. */
#define PGL_EXCHANGE_MAGIC 0x53474C50u /* "PLGS" little-endian */
#define PGL_EXCHANGE_VERSION 1u
enum { PGL_MSG_SPANS = 1, PGL_MSG_DONE = 2, PGL_MSG_RELAY = 3 };
typedef struct pgl_exchange_header {
    uint32_t magic;
    uint16_t version, kind;
    uint32_t count;             /* spans that follow */
    uint32_t wm_segment, wm_order; /* the source's watermark when it sent this */
    uint32_t reserved;
} pgl_exchange_header;

/* Checks a received message: 0 when well formed (magic, version, kind, and a count that
 * matches its size and fits max_spans), -1 otherwise. */
int pgl_exchange_check_message(const void *msg, size_t bytes, int max_spans);

/* One source's watermark in a forwarded message: its next key to this owner is at least
 * (segment, order); UINT32_MAX twice when it has finished. */
typedef struct pgl_exchange_relay_mark {
    uint32_t source, segment, order;
} pgl_exchange_relay_mark;

/* The same for a forwarded message: kind PGL_MSG_RELAY, at most max_sources sources and
 * max_spans spans, and a size that matches both. The sources' ranks are checked by the
 * receiver, which knows which it expects. */
int pgl_exchange_check_relay(const void *msg, size_t bytes, int max_spans, int max_sources);
/* The size of a forwarded message. */
size_t pgl_exchange_relay_bytes(uint32_t spans, uint32_t sources);

#endif
