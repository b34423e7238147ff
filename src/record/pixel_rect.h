/* Pixel rectangles in the command stream: what glBitmap and glDrawPixels (and
 * glCopyPixels, which draws what it read as glDrawPixels does) record, and how the
 * frame's replay turns them into spans (pixels/pixel_rect.c).
 *
 * Deferred rendering keeps GL's meaning: everything a rectangle draws with is captured
 * when it is called. The raster position and its data by value, the image as this
 * command's own copy (a bitmap's client bytes with the unpack settings they are read
 * with; a colour image already unpacked, transferred and mapped to RGBA8; depth values
 * already scaled, biased and clamped), so the program may change its buffer, the raster
 * position and the transfer state after the call.
 *
 * Who draws it. A rectangle is one batch: with replicated streams every rank records
 * it, batch b is drawn by rank b mod p with order b + 1, as primitives are
 * (record/share.h), so the image is the one-rank image for any p; with partitioned
 * streams the rank that recorded it draws it, in its own order. Its fragments reach the
 * rows' owners as spans: a run of set bits of a bitmap row is one flat span (its colour
 * the raster colour, textured once where texturing is on, fogged at the owner like any
 * span); a colour image's rows are pixel spans of 12 finished pixels; a depth image's
 * are depth spans, a stencil image's stencil spans (raster/span.h), 12 values each. Only the part inside the framebuffer and the
 * scissor rectangle is cut into spans, so a huge zoomed rectangle costs what it covers. */
#ifndef PGL_RECORD_PIXEL_RECT_H
#define PGL_RECORD_PIXEL_RECT_H

#include <stdint.h>

#include "context/state.h"
#include "record/stream.h"

typedef enum pgl_pixels_kind {
    PGL_PIXELS_BITMAP,  /* data: client bits, read by unpack (GL_COLOR_INDEX, GL_BITMAP) */
    PGL_PIXELS_COLOR,   /* data: width * height RGBA8, row 0 the bottom */
    PGL_PIXELS_DEPTH,   /* data: width * height floats in [0, 1], row 0 the bottom */
    PGL_PIXELS_STENCIL, /* data: width * height 8-bit stencil values, row 0 the bottom */
} pgl_pixels_kind;

typedef struct pgl_cmd_pixels {
    pgl_cmd hdr;
    pgl_pixels_kind kind;
    int32_t width, height;      /* the image, >= 1 each */
    /* Where image pixel (i, j) goes: the window rectangle from x + zoom_x * i,
     * y + zoom_y * j to x + zoom_x * (i + 1), y + zoom_y * (j + 1), whose pixel centres
     * it covers (GL 1.1 section 3.6.3, 3.7). A bitmap has zoom 1 and integer x, y. */
    float x, y, zoom_x, zoom_y;
    float z;                    /* window depth of the raster position */
    float color[4];             /* the raster colour */
    float tex[4];               /* the raster texture coordinates */
    float distance;             /* the raster distance, the fog coordinate */
    uint64_t batch;             /* replicated streams: the frame's batch number */
    pgl_pixel_store unpack;     /* PGL_PIXELS_BITMAP: how data is laid out */
    const void *data;           /* the stream's copy */
} pgl_cmd_pixels;

struct osmesa_context;
/* Appends cmd, allocated with pgl_stream_alloc and filled in but for its batch, after
 * the draw state it is drawn with. Returns -1 when out of memory (GL_OUT_OF_MEMORY
 * recorded, nothing appended). */
int pgl_record_pixels(struct osmesa_context *ctx, pgl_cmd_pixels *cmd);

/* Whether this rank records what a collective call (glCopyPixels, made on every rank)
 * draws: every rank with replicated streams (the batch's rank draws it), rank 0 alone
 * with partitioned streams (each rank draws all it records, and the image must be drawn
 * once; rank 0 receives the depth and stencil values read). */
int pgl_record_collective_drawer(struct osmesa_context *ctx);

#endif
