/* glBitmap (GL 1.1 section 3.7).
 *
 * A bitmap is drawn at the current raster position and then moves it by (xmove, ymove);
 * with an invalid raster position it is ignored, the move included, and that is no
 * error. Width or height 0 draws nothing but still moves (the idiom text code uses to
 * move the raster position in window coordinates; the bitmap may then be NULL, and a
 * NULL bitmap of any size draws nothing). A negative width or height is
 * GL_INVALID_VALUE, and glBitmap between glBegin and glEnd GL_INVALID_OPERATION.
 *
 * Recording: the lower left corner is (floor(xr - xorig), floor(yr - yorig)) (see
 * pgl_apply_bitmap for the rounding); the part
 * of the bitmap that lands in the framebuffer is repacked, one bit a pixel, most
 * significant bit first, rows of ceil(w / 8) bytes, into the command's own copy
 * (record/pixel_rect.h), so the stream holds at most one bit per framebuffer pixel
 * whatever size the application gives, and the application may change its bytes after
 * the call. Compiled into a display list, the client bytes the call reads are copied
 * into the list with the unpack settings of the call (GL 1.1 section 5.4: pixel store
 * state is client state, used when the list is compiled). */
#include <GL/gl.h>
#include <math.h>
#include <string.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"
#include "select/select.h"
#include "record/pixel_rect.h"
#include "texture/unpack.h"

enum { B_WIDTH, B_HEIGHT, B_XORIG, B_YORIG, B_XMOVE, B_YMOVE, B_BITS, B_UNPACK, B_ARGS = B_UNPACK + 6 };

static pgl_pixel_store unpack_of(const pgl_list_arg *a)
{
    return (pgl_pixel_store){
        .swap_bytes = (GLboolean)a[0].i, .lsb_first = (GLboolean)a[1].i,
        .row_length = a[2].i, .skip_rows = a[3].i, .skip_pixels = a[4].i,
        .alignment = a[5].i,
    };
}

GLenum pgl_check_bitmap(const pgl_list_arg *a, const char **why)
{
    if (a[B_WIDTH].i < 0 || a[B_HEIGHT].i < 0)
        return pgl_reject(why, GL_INVALID_VALUE, "width or height is negative (3.7)");
    return GL_NO_ERROR;
}

/* Bit (i, j) of the client bitmap (section 3.6.3's layout for GL_BITMAP). */
static int client_bit(const uint8_t *bits, const pgl_pixel_store *u, size_t stride, int64_t i,
                      int64_t j)
{
    const size_t bit = (size_t)u->skip_pixels + (size_t)i;
    const uint8_t byte = bits[((size_t)u->skip_rows + (size_t)j) * stride + bit / 8];
    return (byte >> (u->lsb_first ? bit % 8 : 7 - bit % 8)) & 1;
}

/* Records the part of the bitmap inside the framebuffer, its corner at (x0, y0). */
static void record_bitmap(pgl_context *ctx, const pgl_list_arg *a, int64_t x0, int64_t y0)
{
    const int64_t w = a[B_WIDTH].i, h = a[B_HEIGHT].i;
    const int64_t i0 = x0 < 0 ? -x0 : 0, j0 = y0 < 0 ? -y0 : 0;
    const int64_t i1 = x0 + w > ctx->width ? ctx->width - x0 : w;
    const int64_t j1 = y0 + h > ctx->height ? ctx->height - y0 : h;
    if (i1 <= i0 || j1 <= j0)
        return;
    const pgl_pixel_store u = unpack_of(&a[B_UNPACK]);
    const size_t length = u.row_length > 0 ? (size_t)u.row_length : (size_t)w;
    const size_t align = u.alignment > 0 ? (size_t)u.alignment : 1;
    const size_t stride = ((length + 7) / 8 + align - 1) / align * align;
    const int32_t cw = (int32_t)(i1 - i0), ch = (int32_t)(j1 - j0);
    const size_t row_bytes = ((size_t)cw + 7) / 8;
    pgl_cmd_pixels *cmd = pgl_stream_alloc(&ctx->stream, sizeof *cmd + row_bytes * (size_t)ch);
    if (!cmd) {
        ctx->stream.out_of_memory = 1;
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to record the bitmap into the frame");
        return;
    }
    uint8_t *out = (uint8_t *)(cmd + 1);
    memset(out, 0, row_bytes * (size_t)ch);
    const uint8_t *bits = a[B_BITS].p;
    for (int32_t j = 0; j < ch; j++)
        for (int32_t i = 0; i < cw; i++)
            if (client_bit(bits, &u, stride, i0 + i, j0 + j))
                out[(size_t)j * row_bytes + (size_t)i / 8] |= (uint8_t)(0x80u >> (i % 8));
    const pgl_raster_state *r = &ctx->gl.raster;
    cmd->kind = PGL_PIXELS_BITMAP;
    cmd->width = cw;
    cmd->height = ch;
    cmd->x = (float)(x0 + i0);
    cmd->y = (float)(y0 + j0);
    cmd->zoom_x = cmd->zoom_y = 1.0f;
    cmd->z = r->window[2];
    memcpy(cmd->color, r->color, sizeof cmd->color);
    memcpy(cmd->tex, r->tex, sizeof cmd->tex);
    cmd->distance = r->distance;
    cmd->unpack = (pgl_pixel_store){.alignment = 1, .row_length = cw};
    cmd->data = out;
    pgl_record_pixels(ctx, cmd);
}

void pgl_apply_bitmap(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_raster_state *r = &ctx->gl.raster;
    if (!r->valid)
        return;
    if (pgl_select_active(&ctx->select)) {
        /* Nothing drawn: in GL_FEEDBACK a GL_BITMAP_TOKEN at the position before the
         * move (5.3), in GL_SELECT nothing (Mesa 22 too); the move happens in both. */
        pgl_select_pixel_token(ctx, GL_BITMAP_TOKEN, r->valid, r->window, r->color, r->tex);
    } else if (a[B_WIDTH].i > 0 && a[B_HEIGHT].i > 0 && a[B_BITS].p) {
        /* floor(xr - xorig), the raster position taken 1e-4 up first as Mesa does: a
         * position meant to be an integer often comes out of the viewport mapping a few
         * ulps below it (measured: scene.bitmaps_text). */
        const double x = floor((double)(r->window[0] + 1e-4f - a[B_XORIG].f));
        const double y = floor((double)(r->window[1] + 1e-4f - a[B_YORIG].f));
        /* Far outside the framebuffer (or not finite): nothing to draw. */
        if (x > -4.0e9 && x < 4.0e9 && y > -4.0e9 && y < 4.0e9)
            record_bitmap(ctx, a, (int64_t)x, (int64_t)y);
    }
    r->window[0] += a[B_XMOVE].f;
    r->window[1] += a[B_YMOVE].f;
}

PGL_API void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                      GLfloat ymove, const GLubyte *bitmap)
{
    PGL_GET_CONTEXT(ctx);
    pgl_list_arg a[B_ARGS] = {{0}};
    a[B_WIDTH].i = width;
    a[B_HEIGHT].i = height;
    a[B_XORIG].f = xorig;
    a[B_YORIG].f = yorig;
    a[B_XMOVE].f = xmove;
    a[B_YMOVE].f = ymove;
    a[B_BITS].p = bitmap;
    const pgl_pixel_store *u = &ctx->unpack;
    a[B_UNPACK + 0].i = u->swap_bytes;
    a[B_UNPACK + 1].i = u->lsb_first;
    a[B_UNPACK + 2].i = u->row_length;
    a[B_UNPACK + 3].i = u->skip_rows;
    a[B_UNPACK + 4].i = u->skip_pixels;
    a[B_UNPACK + 5].i = u->alignment;
    const char *why;
    GLenum error = pgl_state_check(ctx, PGL_LOP_BITMAP, a, &why);
    if (ctx->lists.building) {
        int go_on;
        if (error == GL_NO_ERROR) {
            pgl_list_arg saved[B_ARGS];
            memcpy(saved, a, sizeof saved);
            if (bitmap && width > 0 && height > 0) {
                size_t bytes = pgl_tex_unpack_bytes(u, width, height, GL_COLOR_INDEX, GL_BITMAP);
                saved[B_BITS].p = pgl_list_keep_data(ctx, bitmap, bytes);
                if (!saved[B_BITS].p)
                    return;
            } else {
                saved[B_BITS].p = NULL;
            }
            go_on = pgl_list_save(ctx, PGL_LOP_BITMAP, saved, B_ARGS);
        } else {
            go_on = pgl_list_save_error(ctx, error, 1, why);
        }
        if (!go_on)
            return;
    }
    pgl_state_execute(ctx, PGL_LOP_BITMAP, a, error, why);
}
