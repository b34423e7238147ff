/* What the frame stage keeps in a context between frames (ctx->frame). Private to
 * src/frame/. */
#ifndef PGL_FRAME_DATA_H
#define PGL_FRAME_DATA_H

#include <GL/pgl.h>

#include "context/context.h"
#include "exchange/exchange.h"
#include "frame/segments.h"

typedef struct pgl_frame_data {
    /* The exchange, made for a framebuffer height and the settings below. */
    pgl_exchange *exchange;
    int exchange_height;
    GLenum exchange_rows;
    int exchange_message_spans;
    size_t exchange_bytes;

    pgl_segment_table segments;

    /* The assembled image (RGBA8, row 0 at the bottom) on ranks that receive it, when
     * the framebuffer is spread over ranks; and the gather buffer it is made from. */
    uint8_t *image;
    uint32_t *depth_image;
    uint8_t *gather;
    size_t image_pixels, gather_bytes;
    int image_valid, depth_valid;

    PGLframestats stats;
    double last_frame_end;
    char message[1024];
} pgl_frame_data;

/* ctx->frame, made on first use; NULL when out of memory. */
pgl_frame_data *pgl_frame_data_get(pgl_context *ctx);

/* Gathers the bands into fd->image on the ranks that receive the image (all with
 * replicated streams, rank 0 with partitioned ones). Collective. */
void pgl_assemble_color(pgl_context *ctx, pgl_frame_data *fd, int to_all);
/* The same for the depth buffer, on demand. Collective. */
void pgl_assemble_depth(pgl_context *ctx, pgl_frame_data *fd, int to_all);
/* Writes a whole RGBA8 image (row 0 at the bottom) into the application's buffer in
 * its format and layout. */
void pgl_write_app_buffer(pgl_context *ctx, const uint8_t *image);

/* Statistics: gathered at the frame's end, printed by rank 0 with PGL_STATS. */
void pgl_stats_frame_end(pgl_frame_data *fd);

#endif
