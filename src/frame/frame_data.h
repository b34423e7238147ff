/* What the frame stage keeps in a context between frames (ctx->frame). Private to
 * src/frame/. */
#ifndef PGL_FRAME_DATA_H
#define PGL_FRAME_DATA_H

#include <GL/pgl.h>

#include "context/context.h"
#include "exchange/exchange.h"
#include "frame/segments.h"
#include "frame/stats.h"
#include "stream/stream.h"

/* Assembly's chunk (frame/assemble.c): large enough that per-message latency does not
 * matter, small next to any framebuffer share worth distributing. With shared memory
 * each rank offers a p-th of it to the others (exchange.h, pgl_exchange_stage). */
#define PGL_ASSEMBLY_CHUNK ((size_t)4 << 20)

typedef struct pgl_frame_data {
    /* The exchange, made for a framebuffer height and the settings below. */
    pgl_exchange *exchange;
    int exchange_height;
    GLenum exchange_rows;
    int exchange_message_spans;
    size_t exchange_bytes;
    GLenum exchange_routing;
    GLenum exchange_transport;

    pgl_segment_table segments;

    /* Assembly's chunk buffers (frame/assemble.c: a send and a receive chunk, bounded);
     * image_valid: this rank's application buffer holds the last frame. */
    uint8_t *gather;
    size_t gather_bytes;
    int image_valid;

    /* The frame end's agreement buffers (the ranks' settings, their cooperative state),
     * made for agree_ranks ranks and kept, so that a frame end allocates nothing. */
    void *agree_settings, *agree_coop;
    int agree_ranks;

    PGLframestats stats;
    double last_frame_end;
} pgl_frame_data;

/* ctx->frame, made on first use; NULL when out of memory. */
pgl_frame_data *pgl_frame_data_get(pgl_context *ctx);

/* Gathers the bands, in bounded chunks, into the application's buffer (its format and
 * layout) on the ranks that receive the image: all with replicated streams (to_all), rank
 * 0 with partitioned ones. Collective. Returns 0, or -1 when memory was short (on any
 * rank; no buffer was then written). */
int pgl_assemble_color(pgl_context *ctx, pgl_frame_data *fd, int to_all);
/* The depth values of window rows [ya, yb) in the same bounded chunks: row(user, y,
 * values) is called on the receiving ranks once per row, with width values. Collective;
 * every rank passes the same range. Returns 0 or -1 as above. */
int pgl_assemble_depth(pgl_context *ctx, pgl_frame_data *fd, int to_all, int32_t ya,
                       int32_t yb, pgl_depth_row_fn row, void *user);
/* The RGBA8 colours of window rows [ya, yb) on every rank, in the same chunks:
 * row(user, y, rgba) once per row. Collective. Returns 0 or -1 as above. */
int pgl_assemble_color_rows(pgl_context *ctx, pgl_frame_data *fd, int32_t ya, int32_t yb,
                            pgl_color_row_fn row, void *user);
/* The stencil values of window rows [ya, yb), one byte each, as pgl_assemble_depth
 * delivers depth. */
int pgl_assemble_stencil(pgl_context *ctx, pgl_frame_data *fd, int to_all, int32_t ya,
                         int32_t yb, pgl_stencil_row_fn row, void *user);
/* One rank: writes its band, the whole RGBA8 image (row 0 at the bottom), into the
 * application's buffer in its format and layout. */
void pgl_write_app_buffer(pgl_context *ctx, const uint8_t *image);

/* Statistics, with PGL_STATS: the frame's (fd->stats, and the stream's share of the frame
 * end) gathered over the ranks, added to the run's and printed by rank 0. Collective. */
void pgl_stats_frame_end(pgl_run_stats *run, const pgl_stream_server *stream,
                         const pgl_frame_data *fd);

#endif
