/* Assembly (docs/architecture.md, stage 7): the bands of all ranks into the application's buffer,
 * and the depth buffer on demand, in bounded memory.
 *
 * Invariant 3 allows a rank its band plus bounded buffers, so no whole-image copy is
 * made: the bands travel in chunks. Chunk c holds band rows [c k, (c + 1) k) of every
 * rank (k rows per rank, k p rows in all, at most about PGL_ASSEMBLY_CHUNK bytes, never
 * fewer than one row per rank). Each rank first converts its rows to the destination's
 * layout (the application's pixel format, so RGB buffers send 3 bytes a pixel and the
 * conversion runs on every rank at once), then one gatherv brings the chunk to the ranks
 * that receive the image, which put each row in its place: band row i of rank r is
 * window row y0(r) + i * ystep(r). Memory: a send chunk of k rows and a receive chunk of
 * k p rows, kept between frames in fd->gather.
 *
 * Only the rows of a window range [ya, yb) travel, so a glReadPixels of depth over a few
 * rows gathers only those.
 *
 * With shared memory (every rank on one machine, exchange.h) a chunk needs no message:
 * each rank converts its rows into its stage, which every rank can read, and after a
 * barrier the receivers place every rank's rows from there; a second barrier keeps the
 * next chunk from overwriting a stage still being read. One copy fewer, and no buffer
 * of k p rows. */
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

#include "comm/comm.h"
#include "frame/frame_data.h"


/* The rows of rank r, by the ownership the band was laid out with. */
static void rows_of(const pgl_frame_data *fd, int r, int p, int32_t height, int32_t *y0,
                    int32_t *ystep, int32_t *rows)
{
    int ownership = fd->exchange_rows == PGL_STRIPS ? PGL_ROWS_STRIPS : PGL_ROWS_INTERLEAVED;
    pgl_rows_of(ownership, height, p, r, y0, ystep, rows);
}

/* The band rows [*lo, *hi) of a rank (rows y0 + i * ystep) that lie in [ya, yb). */
static void local_range(int32_t y0, int32_t ystep, int32_t rows, int32_t ya, int32_t yb,
                        int32_t *lo, int32_t *hi)
{
    int32_t a = ya <= y0 ? 0 : (ya - y0 + ystep - 1) / ystep;
    int32_t b = yb <= y0 ? 0 : (yb - y0 + ystep - 1) / ystep;
    *lo = a < rows ? a : rows;
    *hi = b < rows ? b : rows;
    if (*hi < *lo)
        *hi = *lo;
}

/* How a plane is converted and delivered. convert: one band row (width pixels of
 * in_bpp bytes: 4, or 1 for stencil; 0 means 4) into out_bpp-byte pixels; place: one
 * converted window row on a receiving rank. */
typedef struct gather_job {
    const uint8_t *plane;       /* the band's plane */
    size_t out_bpp;
    void (*convert)(const pgl_context *ctx, const uint8_t *src, uint8_t *dst, int32_t width);
    void (*place)(void *user, int32_t y, const uint8_t *row);
    void *user;
    size_t in_bpp;
} gather_job;

/* Gathers window rows [ya, yb) of a plane. Collective; every rank passes the same range.
 * Returns 0 on success, -1 when memory was short on some rank (every rank then knows it
 * and nothing was placed on any). */
static int gather_rows(pgl_context *ctx, pgl_frame_data *fd, int to_all, int32_t ya,
                       int32_t yb, const gather_job *job)
{
    const int p = pgl_comm_size(), rank = pgl_comm_rank();
    const int32_t width = ctx->band.width, height = ctx->band.height;
    const size_t row_bytes = (size_t)width * job->out_bpp;
    const size_t in_row_bytes = (size_t)width * (job->in_bpp ? job->in_bpp : 4);
    const int receiver = to_all || rank == 0;
    if (ya < 0)
        ya = 0;
    if (yb > height)
        yb = height;
    if (ya >= yb || width <= 0)
        return 0;

    size_t k = PGL_ASSEMBLY_CHUNK / ((size_t)p * row_bytes);
    if (k < 1)
        k = 1;
    int32_t longest = 0;
    for (int r = 0; r < p; r++) {
        int32_t y0, ystep, rows, lo, hi;
        rows_of(fd, r, p, height, &y0, &ystep, &rows);
        local_range(y0, ystep, rows, ya, yb, &lo, &hi);
        if (hi - lo > longest)
            longest = hi - lo;
    }
    const size_t send_bytes = k * row_bytes;
    size_t stage_bytes = 0;
    uint8_t *stage = fd->exchange ? pgl_exchange_stage(fd->exchange, rank, &stage_bytes) : NULL;
    /* Every rank must take the same way (an exchange made anew on one rank has no shared
     * memory until the next frame sets it up). */
    const int shared = !pgl_comm_any(!stage || send_bytes > stage_bytes);
    const size_t recv_bytes = receiver && !shared ? k * (size_t)p * row_bytes : 0;
    int *counts = malloc((size_t)p * 3 * sizeof *counts);
    int ok = counts != NULL;
    if (ok && !shared && fd->gather_bytes < send_bytes + recv_bytes) {
        uint8_t *g = realloc(fd->gather, send_bytes + recv_bytes);
        if (g) {
            fd->gather = g;
            fd->gather_bytes = send_bytes + recv_bytes;
        } else {
            ok = 0;
        }
    }
    /* All ranks must go through the same collectives; a rank short of memory makes
     * every rank stop here. */
    if (pgl_comm_any(!ok)) {
        free(counts);
        return -1;
    }
    int *displs = counts + p, *lo_of = counts + 2 * p;
    int32_t my_y0, my_step, my_rows, my_lo, my_hi;
    rows_of(fd, rank, p, height, &my_y0, &my_step, &my_rows);
    local_range(my_y0, my_step, my_rows, ya, yb, &my_lo, &my_hi);
    uint8_t *send = shared ? stage : fd->gather;
    uint8_t *recv = receiver && !shared ? fd->gather + send_bytes : NULL;

    for (size_t first = 0; first < (size_t)longest; first += k) {
        /* Every rank's rows in this chunk: band rows [lo + first, ... + k) of its range. */
        size_t total = 0;
        for (int r = 0; r < p; r++) {
            int32_t y0, ystep, rows, lo, hi;
            rows_of(fd, r, p, height, &y0, &ystep, &rows);
            local_range(y0, ystep, rows, ya, yb, &lo, &hi);
            size_t have = (size_t)(hi - lo) > first ? (size_t)(hi - lo) - first : 0;
            size_t n = have < k ? have : k;
            counts[r] = (int)(n * row_bytes);
            displs[r] = (int)total;
            lo_of[r] = (int)((size_t)lo + first);
            total += (size_t)counts[r];
        }
        size_t mine = (size_t)counts[rank] / row_bytes;
        for (size_t i = 0; i < mine; i++) {
            size_t band_row = (size_t)my_lo + first + i;
            job->convert(ctx, job->plane + band_row * in_row_bytes, send + i * row_bytes, width);
        }
        if (shared) {
            atomic_thread_fence(memory_order_seq_cst);
            pgl_comm_barrier();
            atomic_thread_fence(memory_order_seq_cst);
        } else {
            pgl_comm_gatherv(send, (size_t)counts[rank], recv, counts, displs, to_all ? -1 : 0);
        }
        for (int r = 0; receiver && r < p; r++) {
            int32_t y0, ystep, rows;
            rows_of(fd, r, p, height, &y0, &ystep, &rows);
            size_t n = (size_t)counts[r] / row_bytes;
            const uint8_t *from = shared ? (const uint8_t *)pgl_exchange_stage(fd->exchange, r, NULL)
                                         : recv + (size_t)displs[r];
            for (size_t i = 0; i < n; i++) {
                int32_t y = y0 + (int32_t)((size_t)lo_of[r] + i) * ystep;
                job->place(job->user, y, from + i * row_bytes);
            }
        }
        if (shared) /* every stage read before the next chunk is written */
            pgl_comm_barrier();
    }
    free(counts);
    return 0;
}

/* The byte of an RGBA8 pixel that goes to each byte of an application pixel (-1: none),
 * and the application's bytes per pixel. */
static int app_layout(const pgl_context *ctx, int order[4])
{
    switch (ctx->format) {
    case OSMESA_BGRA: order[0] = 2; order[1] = 1; order[2] = 0; order[3] = 3; return 4;
    case OSMESA_ARGB: order[0] = 3; order[1] = 0; order[2] = 1; order[3] = 2; return 4;
    case OSMESA_BGR: order[0] = 2; order[1] = 1; order[2] = 0; order[3] = -1; return 3;
    case OSMESA_RGB: order[0] = 0; order[1] = 1; order[2] = 2; order[3] = -1; return 3;
    default: order[0] = 0; order[1] = 1; order[2] = 2; order[3] = 3; return 4;
    }
}

static void convert_to_app(const pgl_context *ctx, const uint8_t *src, uint8_t *dst,
                           int32_t width)
{
    int order[4];
    const int bpp = app_layout(ctx, order);
    if (bpp == 4 && order[0] == 0 && order[3] == 3) {
        memcpy(dst, src, (size_t)width * 4);
        return;
    }
    for (int32_t x = 0; x < width; x++, src += 4, dst += bpp)
        for (int k = 0; k < bpp; k++)
            dst[k] = src[order[k]];
}

/* Where window row y starts in the application's buffer. */
static uint8_t *app_row(const pgl_context *ctx, int32_t y)
{
    int order[4];
    const size_t bpp = (size_t)app_layout(ctx, order);
    const size_t row_pixels = ctx->user_row_length > 0 ? (size_t)ctx->user_row_length
                                                       : (size_t)ctx->width;
    const int32_t out_row = ctx->y_up ? y : ctx->height - 1 - y;
    return (uint8_t *)ctx->buffer + (size_t)out_row * row_pixels * bpp;
}

static void place_in_app(void *user, int32_t y, const uint8_t *row)
{
    const pgl_context *ctx = user;
    int order[4];
    const size_t bpp = (size_t)app_layout(ctx, order);
    const int32_t width = ctx->width < ctx->band.width ? ctx->width : ctx->band.width;
    if (y < ctx->height)
        memcpy(app_row(ctx, y), row, (size_t)width * bpp);
}

int pgl_assemble_color(pgl_context *ctx, pgl_frame_data *fd, int to_all)
{
    gather_job job = {
        .plane = ctx->band.color,
        .out_bpp = (size_t)app_layout(ctx, (int[4]){0}),
        .convert = convert_to_app,
        .place = place_in_app,
        .user = ctx,
    };
    return gather_rows(ctx, fd, to_all, 0, ctx->band.height, &job);
}

/* Depth and RGBA8 colour planes are both 4 bytes a pixel, gathered as they are. */
static void copy_plane_row(const pgl_context *ctx, const uint8_t *src, uint8_t *dst,
                           int32_t width)
{
    (void)ctx;
    memcpy(dst, src, (size_t)width * 4);
}

typedef struct depth_user {
    pgl_depth_row_fn row;
    void *user;
} depth_user;

static void place_depth(void *user, int32_t y, const uint8_t *row)
{
    const depth_user *d = user;
    /* The receive chunk (malloc'd, or a stage at a 64-byte offset into a mapped segment)
     * holds rows of whole multiples of 4 bytes, so the values are aligned for uint32_t. */
    d->row(d->user, y, (const uint32_t *)(const void *)row);
}

int pgl_assemble_depth(pgl_context *ctx, pgl_frame_data *fd, int to_all, int32_t ya,
                       int32_t yb, pgl_depth_row_fn row, void *user)
{
    depth_user d = {row, user};
    gather_job job = {
        .plane = (const uint8_t *)ctx->band.depth,
        .out_bpp = 4,
        .convert = copy_plane_row,
        .place = place_depth,
        .user = &d,
    };
    return gather_rows(ctx, fd, to_all, ya, yb, &job);
}

/* Stencil rows travel as they are, a byte a value. */
static void copy_stencil_row(const pgl_context *ctx, const uint8_t *src, uint8_t *dst,
                             int32_t width)
{
    (void)ctx;
    memcpy(dst, src, (size_t)width);
}

typedef struct stencil_user {
    pgl_stencil_row_fn row;
    void *user;
} stencil_user;

static void place_stencil(void *user, int32_t y, const uint8_t *row)
{
    const stencil_user *s = user;
    s->row(s->user, y, row);
}

int pgl_assemble_stencil(pgl_context *ctx, pgl_frame_data *fd, int to_all, int32_t ya,
                         int32_t yb, pgl_stencil_row_fn row, void *user)
{
    stencil_user s = {row, user};
    gather_job job = {
        .plane = ctx->band.stencil,
        .out_bpp = 1,
        .convert = copy_stencil_row,
        .place = place_stencil,
        .user = &s,
        .in_bpp = 1,
    };
    return gather_rows(ctx, fd, to_all, ya, yb, &job);
}

typedef struct color_user {
    pgl_color_row_fn row;
    void *user;
} color_user;

static void place_color(void *user, int32_t y, const uint8_t *row)
{
    const color_user *c = user;
    c->row(c->user, y, row);
}

int pgl_assemble_color_rows(pgl_context *ctx, pgl_frame_data *fd, int32_t ya, int32_t yb,
                            pgl_color_row_fn row, void *user)
{
    color_user c = {row, user};
    gather_job job = {
        .plane = ctx->band.color,
        .out_bpp = 4,
        .convert = copy_plane_row,
        .place = place_color,
        .user = &c,
    };
    return gather_rows(ctx, fd, 1, ya, yb, &job);
}

void pgl_write_app_buffer(pgl_context *ctx, const uint8_t *image)
{
    const int32_t height = ctx->height < ctx->band.height ? ctx->height : ctx->band.height;
    const int32_t width = ctx->width < ctx->band.width ? ctx->width : ctx->band.width;
    for (int32_t y = 0; y < height; y++)
        convert_to_app(ctx, image + (size_t)y * (size_t)ctx->band.width * 4, app_row(ctx, y),
                       width);
}
