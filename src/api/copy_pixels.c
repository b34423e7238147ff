/* glCopyPixels (GL 1.1 section 4.3.3): a framebuffer rectangle drawn at the raster
 * position as glDrawPixels would draw it.
 *
 * It observes pixels, so it ends the frame and is collective, as glReadPixels and
 * glCopyTexImage are (docs/parallel.md): every rank makes the call. The rectangle is
 * read, cut to the framebuffer (pixels outside it are undefined, GL 1.1 section 4.3.2),
 * through pgl_frame_read_color / _depth / _stencil in bounded chunks, then converted
 * with the pixel transfer and drawn with the zoom by pgl_draw_pixels_image: colours as
 * RGBA floats (so scale, bias and maps apply as to a GL_FLOAT image), depths as floats
 * of the buffer's values, stencil values as bytes. Who draws it: every rank with
 * replicated streams (one rank's share, as any pixel rectangle), rank 0 with
 * partitioned streams (record/pixel_rect.h).
 *
 * Errors: a negative size GL_INVALID_VALUE, a type other than GL_COLOR, GL_DEPTH or
 * GL_STENCIL GL_INVALID_ENUM, GL_DEPTH without a depth buffer, GL_STENCIL without a
 * stencil buffer or GL_COLOR with glReadBuffer(GL_NONE) GL_INVALID_OPERATION, all
 * before the frame ends; between glBegin and glEnd GL_INVALID_OPERATION. Compiled into a
 * display list it copies when the list runs. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

#include "api/draw_pixels.h"
#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"
#include "select/select.h"
#include "record/pixel_rect.h"

enum { P_X, P_Y, P_WIDTH, P_HEIGHT, P_TYPE, P_ARGS };

GLenum pgl_check_copy_pixels(const pgl_list_arg *a, const char **why)
{
    if (a[P_WIDTH].i < 0 || a[P_HEIGHT].i < 0)
        return pgl_reject(why, GL_INVALID_VALUE, "width or height is negative (4.3.3)");
    const GLenum type = a[P_TYPE].u;
    if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL)
        return pgl_reject(why, GL_INVALID_ENUM, "type is not GL_COLOR, GL_DEPTH or GL_STENCIL (4.3.3)");
    return GL_NO_ERROR;
}

/* The rectangle read, cut to the framebuffer: w x h values from window (x, y). */
typedef struct copy_region {
    int32_t x, y, w, h;
    GLenum type;
    int opaque;                 /* no alpha in the buffer: it reads as 1 */
    uint32_t depth_max;
    void *values;               /* RGBA floats, depth floats or stencil bytes */
} copy_region;

static void take_color(void *user, int32_t y, const uint8_t *rgba)
{
    copy_region *r = user;
    if (y < r->y || y >= r->y + r->h)
        return;
    float *dst = (float *)r->values + (size_t)(y - r->y) * (size_t)r->w * 4;
    const uint8_t *src = rgba + (size_t)r->x * 4;
    for (size_t k = 0; k < (size_t)r->w * 4; k++)
        dst[k] = (float)src[k] / 255.0f;
    if (r->opaque)
        for (int32_t i = 0; i < r->w; i++)
            dst[(size_t)i * 4 + 3] = 1.0f;
}

static void take_depth(void *user, int32_t y, const uint32_t *values)
{
    copy_region *r = user;
    if (y < r->y || y >= r->y + r->h)
        return;
    float *dst = (float *)r->values + (size_t)(y - r->y) * (size_t)r->w;
    for (int32_t i = 0; i < r->w; i++)
        dst[i] = (float)((double)values[r->x + i] / (double)r->depth_max);
}

static void take_stencil(void *user, int32_t y, const uint8_t *values)
{
    copy_region *r = user;
    if (y < r->y || y >= r->y + r->h)
        return;
    memcpy((uint8_t *)r->values + (size_t)(y - r->y) * (size_t)r->w, values + r->x, (size_t)r->w);
}

void pgl_apply_copy_pixels(pgl_context *ctx, const pgl_list_arg *a)
{
    const GLenum type = a[P_TYPE].u;
    if (type == GL_DEPTH && ctx->depth_bits == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "GL_DEPTH without a depth buffer (4.3.3)");
        return;
    }
    if (type == GL_STENCIL && ctx->stencil_bits == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "GL_STENCIL without a stencil buffer (4.3.3)");
        return;
    }
    if (type == GL_COLOR && ctx->gl.read_buffer == GL_NONE) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "the read buffer is GL_NONE (4.3.2)");
        return;
    }
    if (pgl_select_active(&ctx->select)) {
        /* Nothing read or drawn, and no frame end: a GL_COPY_PIXEL_TOKEN in GL_FEEDBACK
         * (5.3). Every rank is in the same render mode (glRenderMode is collective). */
        const pgl_raster_state *rs = &ctx->gl.raster;
        pgl_select_pixel_token(ctx, GL_COPY_PIXEL_TOKEN, rs->valid, rs->window, rs->color,
                               rs->tex);
        return;
    }
    /* Cut to the framebuffer; what is left may be empty, but the frame still ends on
     * every rank alike. */
    int64_t x0 = a[P_X].i, y0 = a[P_Y].i;
    int64_t x1 = x0 + a[P_WIDTH].i, y1 = y0 + a[P_HEIGHT].i;
    const int64_t dx = x0 < 0 ? -x0 : 0, dy = y0 < 0 ? -y0 : 0;
    x0 += dx;
    y0 += dy;
    if (x1 > ctx->width)
        x1 = ctx->width;
    if (y1 > ctx->height)
        y1 = ctx->height;
    pgl_frame_finish(ctx);
    if (x1 <= x0 || y1 <= y0)
        return;
    copy_region r = {(int32_t)x0, (int32_t)y0, (int32_t)(x1 - x0), (int32_t)(y1 - y0), type,
                     ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR, ctx->band.depth_max,
                     NULL};
    const size_t per = type == GL_COLOR ? 4 * sizeof(float) : type == GL_DEPTH ? sizeof(float) : 1;
    r.values = calloc((size_t)r.w * (size_t)r.h, per);
    int failed;
    if (type == GL_COLOR)
        failed = pgl_frame_read_color(ctx, r.y, r.y + r.h, take_color, &r) != 0;
    else if (type == GL_DEPTH)
        failed = pgl_frame_read_depth(ctx, r.y, r.y + r.h, take_depth, &r) != 0;
    else
        failed = pgl_frame_read_stencil(ctx, r.y, r.y + r.h, take_stencil, &r) != 0;
    if (failed || !r.values) {
        free(r.values);
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to copy the framebuffer's pixels");
        return;
    }
    if (pgl_record_collective_drawer(ctx)) {
        /* The raster position moves to where the cut rectangle's corner lands. */
        pgl_raster_state *rs = &ctx->gl.raster;
        const pgl_raster_state saved = *rs;
        rs->window[0] += (float)((double)ctx->gl.pixel.zoom_x * (double)dx);
        rs->window[1] += (float)((double)ctx->gl.pixel.zoom_y * (double)dy);
        if (type == GL_COLOR)
            pgl_draw_pixels_image(ctx, r.w, r.h, GL_RGBA, GL_FLOAT, r.values);
        else if (type == GL_DEPTH)
            pgl_draw_pixels_image(ctx, r.w, r.h, GL_DEPTH_COMPONENT, GL_FLOAT, r.values);
        else
            pgl_draw_pixels_image(ctx, r.w, r.h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r.values);
        *rs = saved;
    }
    free(r.values);
}

PGL_API void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type)
{
    PGL_GET_CONTEXT(ctx);
    const pgl_list_arg a[P_ARGS] = {{.i = x}, {.i = y}, {.i = width}, {.i = height}, {.u = type}};
    pgl_state_call(ctx, PGL_LOP_COPY_PIXELS, a, P_ARGS);
}
