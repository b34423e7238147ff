/* Segments: the frame cut at its cooperative events.
 *
 * Framebuffer and fragment state (viewport, scissor, depth and colour masks, depth
 * function, clear values) is cooperative (docs/architecture.md): every rank sets it the same. Each
 * change of it, and each glClear, opens a new segment of the frame. Segment k's
 * fragment state applies to every span of the segment, and its event (the clear, if it
 * is one) is applied by each owner after every span of segment k - 1 and before any of
 * segment k. Spans carry only the segment number; the table lives on every rank. */
#ifndef PGL_FRAME_SEGMENTS_H
#define PGL_FRAME_SEGMENTS_H

#include <stddef.h>
#include <stdint.h>

#include "fragment/accum.h"
#include "fragment/fragment.h"
#include "record/stream.h"

typedef enum pgl_segment_kind {
    PGL_SEGMENT_START,      /* the frame's first segment: no event */
    PGL_SEGMENT_STATE,      /* cooperative state changed */
    PGL_SEGMENT_CLEAR,      /* a glClear */
    PGL_SEGMENT_ACCUM,      /* a glAccum (fragment/accum.h) */
} pgl_segment_kind;

/* The cooperative state a span is drawn with, as compared between ranks. */
typedef struct pgl_coop_state {
    pgl_frag_state frag;
    int32_t viewport[4];
    float depth_range[2];
} pgl_coop_state;

typedef struct pgl_segment {
    pgl_segment_kind kind;
    pgl_coop_state coop;
    pgl_frag_clear clear;       /* for PGL_SEGMENT_CLEAR */
    pgl_frag_accum accum;       /* for PGL_SEGMENT_ACCUM */
} pgl_segment;

typedef struct pgl_segment_table {
    pgl_segment *items;
    size_t count, capacity;
    int drew;                   /* the stream holds a primitive or a clear */
} pgl_segment_table;

/* The cooperative part of a draw state, for a framebuffer band. */
void pgl_coop_from_state(const pgl_draw_state *s, const pgl_band *band, pgl_coop_state *c);

/* The clear a glClear command makes with draw state s. */
void pgl_clear_from_command(const pgl_cmd_clear *cmd, const pgl_draw_state *s,
                            const pgl_band *band, pgl_frag_clear *c);

/* The operation a glAccum command makes with draw state s. */
void pgl_accum_from_command(const pgl_cmd_accum *cmd, const pgl_draw_state *s,
                            const pgl_band *band, pgl_frag_accum *a);

/* Walks the stream and lists its segments. Returns 0, or -1 when out of memory. */
int pgl_segments_build(pgl_segment_table *t, const pgl_stream *stream, const pgl_band *band);
void pgl_segments_free(pgl_segment_table *t);

/* Tracks segments while the stream is replayed, in step with pgl_segments_build: feed
 * every command; returns the segment the command opens (> current), or the current one. */
typedef struct pgl_segment_cursor {
    uint32_t segment;
    int started;
    pgl_coop_state coop;
} pgl_segment_cursor;
uint32_t pgl_segment_cursor_step(pgl_segment_cursor *cur, const pgl_cmd *cmd,
                                 const pgl_band *band);

/* With more than one rank: checks that every rank has the same segments and the same
 * framebuffer size. Collective. Returns 0 when they agree; otherwise writes a message
 * naming the state and the ranks into msg and returns -1 on every rank. scratch holds
 * pgl_segments_agree_bytes(p) bytes (malloc's alignment), allocated by the caller so that
 * every rank knows beforehand that every other can take part (frame/frame.c). */
size_t pgl_segments_agree_bytes(int p);
int pgl_segments_agree(const pgl_segment_table *t, int width, int height, void *scratch,
                       char *msg, size_t msg_size);

#endif
