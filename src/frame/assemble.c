/* Assembly (DESIGN.md stage 7): the bands of all ranks into one image, and the image
 * into the application's buffer.
 *
 * Every rank's band goes, in rank order, into a gather buffer on the ranks that receive
 * the image (MPI gatherv); its rows are then put in their places: band row i of rank r
 * is window row y0(r) + i * ystep(r). The depth buffer takes the same way, on demand. */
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

/* Gathers one per-pixel plane of bpp bytes (colour: 4, depth: 4) into out. Returns 0. */
static int gather_plane(pgl_context *ctx, pgl_frame_data *fd, const void *band_plane,
                        uint8_t *out, int to_all)
{
    const int p = pgl_comm_size(), rank = pgl_comm_rank();
    const size_t row_bytes = (size_t)ctx->band.width * 4;
    const int receiver = to_all || rank == 0;
    int *counts = malloc((size_t)p * 2 * sizeof *counts);
    if (!counts)
        return -1;
    int *displs = counts + p;
    size_t total = 0;
    for (int r = 0; r < p; r++) {
        int32_t y0, ystep, rows;
        rows_of(fd, r, p, ctx->band.height, &y0, &ystep, &rows);
        counts[r] = (int)((size_t)rows * row_bytes);
        displs[r] = (int)total;
        total += (size_t)counts[r];
    }
    if (receiver && fd->gather_bytes < total) {
        uint8_t *g = realloc(fd->gather, total);
        if (!g) {
            free(counts);
            return -1;
        }
        fd->gather = g;
        fd->gather_bytes = total;
    }
    pgl_comm_gatherv(band_plane, (size_t)counts[rank], receiver ? fd->gather : NULL, counts,
                     displs, to_all ? -1 : 0);
    if (receiver && out) {
        for (int r = 0; r < p; r++) {
            int32_t y0, ystep, rows;
            rows_of(fd, r, p, ctx->band.height, &y0, &ystep, &rows);
            const uint8_t *src = fd->gather + displs[r];
            for (int32_t i = 0; i < rows; i++)
                memcpy(out + (size_t)(y0 + i * ystep) * row_bytes, src + (size_t)i * row_bytes,
                       row_bytes);
        }
    }
    free(counts);
    return 0;
}

static int ensure_image(pgl_context *ctx, pgl_frame_data *fd)
{
    size_t pixels = (size_t)ctx->band.width * (size_t)ctx->band.height;
    if (fd->image && fd->image_pixels == pixels)
        return 0;
    free(fd->image);
    free(fd->depth_image);
    fd->image = malloc(pixels * 4);
    fd->depth_image = NULL;
    fd->image_pixels = fd->image ? pixels : 0;
    return fd->image ? 0 : -1;
}

void pgl_assemble_color(pgl_context *ctx, pgl_frame_data *fd, int to_all)
{
    const int receiver = to_all || pgl_comm_rank() == 0;
    /* A rank short of memory still takes part in the collective, receiving nothing. */
    int ok = !receiver || ensure_image(ctx, fd) == 0;
    fd->image_valid = 0;
    if (gather_plane(ctx, fd, ctx->band.color, ok ? fd->image : NULL, to_all) == 0 && ok &&
        receiver)
        fd->image_valid = 1;
}

void pgl_assemble_depth(pgl_context *ctx, pgl_frame_data *fd, int to_all)
{
    const int receiver = to_all || pgl_comm_rank() == 0;
    size_t pixels = (size_t)ctx->band.width * (size_t)ctx->band.height;
    if (receiver && !fd->depth_image)
        fd->depth_image = malloc(pixels * sizeof *fd->depth_image);
    int ok = !receiver || fd->depth_image != NULL;
    fd->depth_valid = 0;
    if (gather_plane(ctx, fd, ctx->band.depth, ok ? (uint8_t *)fd->depth_image : NULL,
                     to_all) == 0 && ok && receiver)
        fd->depth_valid = 1;
}

void pgl_write_app_buffer(pgl_context *ctx, const uint8_t *image)
{
    const int bpp = (ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR) ? 3 : 4;
    const size_t row_pixels = ctx->user_row_length > 0 ? (size_t)ctx->user_row_length
                                                       : (size_t)ctx->width;
    int order[4];
    switch (ctx->format) {
    case OSMESA_BGRA: order[0] = 2; order[1] = 1; order[2] = 0; order[3] = 3; break;
    case OSMESA_ARGB: order[0] = 3; order[1] = 0; order[2] = 1; order[3] = 2; break;
    case OSMESA_BGR: order[0] = 2; order[1] = 1; order[2] = 0; order[3] = -1; break;
    default: order[0] = 0; order[1] = 1; order[2] = 2; order[3] = bpp == 4 ? 3 : -1; break;
    }
    uint8_t *out = ctx->buffer;
    const int width = ctx->width < ctx->band.width ? ctx->width : ctx->band.width;
    const int height = ctx->height < ctx->band.height ? ctx->height : ctx->band.height;
    for (int32_t y = 0; y < height; y++) {
        const int32_t out_row = ctx->y_up ? y : ctx->height - 1 - y;
        const uint8_t *src = image + (size_t)y * (size_t)ctx->band.width * 4;
        uint8_t *dst = out + (size_t)out_row * row_pixels * (size_t)bpp;
        if (bpp == 4 && order[0] == 0 && order[3] == 3) {
            memcpy(dst, src, (size_t)width * 4);
            continue;
        }
        for (int x = 0; x < width; x++, src += 4, dst += bpp)
            for (int k = 0; k < bpp; k++)
                dst[k] = src[order[k]];
    }
}
