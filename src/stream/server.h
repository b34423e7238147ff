/* The image stream's state (stream/server.c's): one per process, held in pgl_process
 * (context/process.h), since PGL_LISTEN names one address for the program and a viewer
 * watches the program's frames whichever context drew them. Private to src/stream/ and
 * the process structure. */
#ifndef PGL_STREAM_SERVER_H
#define PGL_STREAM_SERVER_H

#include <stddef.h>
#include <stdint.h>

#include <GL/pgl.h>

#include "codec/codec.h"
#include "stream/protocol.h"
#include "stream/stream.h"

#define PGL_STREAM_MAX_VIEWERS 4
#define PGL_STREAM_ROOT_QUEUE 1024 /* events rank 0 holds for the coming frame ends */
#define PGL_STREAM_RANK_QUEUE 4096 /* events a rank holds for pglPollEvent */

typedef struct pgl_stream_viewer {
    int fd;
    char name[64];
    pgl_msg_reader reader;
    int greeted;                 /* its HELLO arrived */
    double connected_at;         /* when it was accepted (the greeting's deadline) */
    int need_key;                /* has not got the frame the ranks' references hold */
    uint8_t *out;                /* what is still to be written to it */
    size_t out_len, out_sent, out_cap;
    double last_progress;
    uint64_t frames_sent, frames_missed; /* this viewer's, said when it goes */
} pgl_stream_viewer;

struct pgl_stream_server {
    /* Every rank, alike. */
    int decided;                 /* the first frame end settled PGL_LISTEN */
    int active;
    char address[256];
    int codec;                   /* PGL_CODEC_ID_* requested */
    int port;
    PGLstreamstats stats;
    /* Every rank: its rows of the last frame sent, and coding buffers. */
    uint8_t *prev;
    size_t prev_cap;
    int prev_valid;
    int32_t prev_w, prev_h, prev_y0, prev_ystep, prev_rows;
    uint8_t *seg, *scratch;
    size_t seg_cap, scratch_cap;
    PGLevent events[PGL_STREAM_RANK_QUEUE];
    int ev_head, ev_count;
    /* Rank 0. */
    int listen_fd;
    int listen_failed;           /* for the current address: not retried every frame */
    pgl_stream_viewer viewers[PGL_STREAM_MAX_VIEWERS];
    int nviewers;
    pgl_msg_event queue[PGL_STREAM_ROOT_QUEUE];
    int q_head, q_count;
    uint8_t *msg;
    size_t msg_cap;
    int32_t *sizes;
    int sizes_cap;
    int32_t *all;                /* every rank: every rank's segment size, this frame */
    int all_cap;
};

/* Before the first frame end: no socket, the default codec. */
#define PGL_STREAM_SERVER_INIT {.listen_fd = -1, .codec = PGL_CODEC_ID_RLE}

#endif
