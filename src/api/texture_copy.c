/* Texture images from the framebuffer (GL 1.1 section 3.8.2): glCopyTexImage1D/2D and
 * glCopyTexSubImage1D/2D.
 *
 * A copy observes pixels, so, like glReadPixels, it ends the frame first: collectively,
 * every rank of the context makes the same call (docs/parallel.md). The region then
 * reaches every rank, whatever the stream mode, in the bounded chunks of
 * pgl_frame_read_color: each rank's texture is its own state and takes the whole
 * framebuffer's pixels, which with partitioned streams hold every rank's primitives.
 * The pixels become a texture as a glTexImage / glTexSubImage of GL_RGBA,
 * GL_UNSIGNED_BYTE pixels would, through the same apply functions. Pixels outside the
 * framebuffer are undefined (3.8.2): PGL gives zeros. A buffer without alpha gives 1.
 * A call that raises an error has no effect, and so does not end the frame. */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdlib.h>
#include <string.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"

/* Argument layouts: COPY_TEX_IMAGE and COPY_TEX_SUB_IMAGE (api/entries.def), and the
 * TEX_IMAGE / TEX_SUB_IMAGE ones they are turned into (api/texture_image.c). */
enum { C_DIMS, C_TARGET, C_LEVEL, C_INTERNAL, C_X, C_Y, C_WIDTH, C_HEIGHT, C_BORDER,
       COPY_ARGS };
enum { CS_XOFF = 3, CS_YOFF, CS_X, CS_Y, CS_WIDTH, CS_HEIGHT, COPY_SUB_ARGS };
enum { T_INTERNAL = 3, T_WIDTH, T_HEIGHT, T_BORDER, T_FORMAT, T_TYPE, T_PIXELS, T_UNPACK,
       TEX_IMAGE_ARGS = T_UNPACK + 6 };
enum { TS_XOFF = 3, TS_YOFF, TS_WIDTH, TS_HEIGHT, TS_FORMAT, TS_TYPE, TS_PIXELS, TS_UNPACK,
       TEX_SUB_ARGS = TS_UNPACK + 6 };

/* The TEX_IMAGE arguments of a copy, pixels tightly packed RGBA8. */
static void as_tex_image(const pgl_list_arg *c, const void *pixels, pgl_list_arg *t)
{
    memset(t, 0, TEX_IMAGE_ARGS * sizeof *t);
    t[C_DIMS] = c[C_DIMS];
    t[C_TARGET] = c[C_TARGET];
    t[C_LEVEL] = c[C_LEVEL];
    t[T_INTERNAL] = c[C_INTERNAL];
    t[T_WIDTH] = c[C_WIDTH];
    t[T_HEIGHT].i = c[C_DIMS].i == 2 ? c[C_HEIGHT].i : 1;
    t[T_BORDER] = c[C_BORDER];
    t[T_FORMAT].u = GL_RGBA;
    t[T_TYPE].u = GL_UNSIGNED_BYTE;
    t[T_PIXELS].p = pixels;
    t[T_UNPACK + 5].i = 1; /* alignment */
}

GLenum pgl_check_copy_tex_image(const pgl_list_arg *a, const char **why)
{
    const int dims = a[C_DIMS].i;
    const GLenum target = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    if (a[C_TARGET].u != target)
        return pgl_reject(why, GL_INVALID_ENUM,
                          dims == 1 ? "target is not GL_TEXTURE_1D (3.8.2)"
                                    : "target is not GL_TEXTURE_2D (3.8.2)");
    /* The copies take only the named internal formats, not 1 ... 4 (3.8.2). */
    if (a[C_INTERNAL].i >= 1 && a[C_INTERNAL].i <= 4)
        return pgl_reject(why, GL_INVALID_VALUE,
                          "internalformat is a component count, which the copies do not take "
                          "(3.8.2)");
    pgl_list_arg t[TEX_IMAGE_ARGS];
    as_tex_image(a, NULL, t);
    return pgl_check_tex_image(t, why);
}

/* The region being read: w x h RGBA8 pixels, row 0 the lowest. */
typedef struct region {
    GLint x, y, w, h;
    int32_t fb_width;
    int opaque;                 /* the buffer has no alpha: it reads as 1 */
    uint8_t *pixels;
} region;

static void take_row(void *user, int32_t y, const uint8_t *rgba)
{
    const region *r = user;
    if (!r->pixels || y < r->y || (int64_t)y >= (int64_t)r->y + r->h)
        return;
    uint8_t *dst = r->pixels + (size_t)(y - r->y) * (size_t)r->w * 4;
    for (GLint i = 0; i < r->w; i++) {
        const int64_t fx = (int64_t)r->x + i;
        if (fx < 0 || fx >= r->fb_width)
            continue;
        memcpy(dst + (size_t)i * 4, rgba + (size_t)fx * 4, 4);
        if (r->opaque)
            dst[(size_t)i * 4 + 3] = 255;
    }
}

/* Ends the frame and reads the region; NULL (with the error recorded) when memory is
 * short. Collective: a rank short of memory still takes part in the gather. */
static uint8_t *read_region(pgl_context *ctx, GLint x, GLint y, GLint w, GLint h)
{
    pgl_frame_finish(ctx);
    region r = {x, y, w, h, ctx->band.width, ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR,
                calloc((size_t)w * (size_t)h * 4 + 1, 1)};
    const int64_t yb = (int64_t)y + h;
    const int failed = pgl_frame_read_color(ctx, y, yb > INT32_MAX ? INT32_MAX : (int32_t)yb,
                                            take_row, &r) != 0;
    if (failed || !r.pixels) {
        free(r.pixels);
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to copy the framebuffer's pixels");
        return NULL;
    }
    return r.pixels;
}

/* glReadBuffer(GL_NONE) leaves nothing to copy: GL_INVALID_OPERATION, as glReadPixels
 * (Mesa 22 crashes; docs/differences.md). Before anything ends the frame. */
static int no_read_buffer(pgl_context *ctx)
{
    if (ctx->gl.read_buffer != GL_NONE)
        return 0;
    pgl_error_why(ctx, GL_INVALID_OPERATION, "the read buffer is GL_NONE (4.3.2)");
    return 1;
}

void pgl_apply_copy_tex_image(pgl_context *ctx, const pgl_list_arg *a)
{
    if (no_read_buffer(ctx))
        return;
    const GLint h = a[C_DIMS].i == 2 ? a[C_HEIGHT].i : 1;
    uint8_t *pixels = read_region(ctx, a[C_X].i, a[C_Y].i, a[C_WIDTH].i, h);
    if (!pixels)
        return;
    pgl_list_arg t[TEX_IMAGE_ARGS];
    as_tex_image(a, pixels, t);
    pgl_apply_tex_image(ctx, t);
    free(pixels);
}

GLenum pgl_check_copy_tex_sub_image(const pgl_list_arg *a, const char **why)
{
    const int dims = a[C_DIMS].i;
    if (a[C_TARGET].u != (dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D))
        return pgl_reject(why, GL_INVALID_ENUM,
                          dims == 1 ? "target is not GL_TEXTURE_1D (3.8.2)"
                                    : "target is not GL_TEXTURE_2D (3.8.2)");
    if (a[C_LEVEL].i < 0 || a[C_LEVEL].i >= PGL_MAX_TEXTURE_LEVELS)
        return pgl_reject(why, GL_INVALID_VALUE,
                          "level is negative or above log2(GL_MAX_TEXTURE_SIZE) (3.8.2)");
    if (a[CS_WIDTH].i < 0 || (dims == 2 && a[CS_HEIGHT].i < 0))
        return pgl_reject(why, GL_INVALID_VALUE, "width or height is negative (3.8.2)");
    return GL_NO_ERROR;
}

void pgl_apply_copy_tex_sub_image(pgl_context *ctx, const pgl_list_arg *a)
{
    const int dims = a[C_DIMS].i;
    const pgl_tex_object *obj = pgl_tex_bound(ctx, dims);
    const pgl_tex_image *img = obj->levels ? &obj->levels->level[a[C_LEVEL].i] : NULL;
    const GLint w = a[CS_WIDTH].i, h = dims == 2 ? a[CS_HEIGHT].i : 1;
    const GLint xoff = a[CS_XOFF].i, yoff = dims == 2 ? a[CS_YOFF].i : 0;
    /* The state's errors first: a call that fails must not end the frame. */
    if (no_read_buffer(ctx))
        return;
    if (!img || img->format.internal == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "the level has no image to change (3.8.2)");
        return;
    }
    const GLint b = img->border;
    if (xoff < -b || (int64_t)xoff + w > (int64_t)img->width - b ||
        (dims == 2 && (yoff < -b || (int64_t)yoff + h > (int64_t)img->height - b))) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "the region is not inside the level (3.8.2)");
        return;
    }
    if (w == 0 || h == 0)
        return;
    uint8_t *pixels = read_region(ctx, a[CS_X].i, a[CS_Y].i, w, h);
    if (!pixels)
        return;
    pgl_list_arg t[TEX_SUB_ARGS] = {{0}};
    t[C_DIMS] = a[C_DIMS];
    t[C_TARGET] = a[C_TARGET];
    t[C_LEVEL] = a[C_LEVEL];
    t[TS_XOFF].i = xoff;
    t[TS_YOFF].i = yoff;
    t[TS_WIDTH].i = w;
    t[TS_HEIGHT].i = h;
    t[TS_FORMAT].u = GL_RGBA;
    t[TS_TYPE].u = GL_UNSIGNED_BYTE;
    t[TS_PIXELS].p = pixels;
    t[TS_UNPACK + 5].i = 1; /* alignment */
    pgl_apply_tex_sub_image(ctx, t);
    free(pixels);
}

PGL_API void glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x,
                              GLint y, GLsizei width, GLint border)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_COPY_TEX_IMAGE, {.i = 1}, {.u = target}, {.i = level},
                   {.i = (GLint)internalformat}, {.i = x}, {.i = y}, {.i = width}, {.i = 1},
                   {.i = border});
}

PGL_API void glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x,
                              GLint y, GLsizei width, GLsizei height, GLint border)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_COPY_TEX_IMAGE, {.i = 2}, {.u = target}, {.i = level},
                   {.i = (GLint)internalformat}, {.i = x}, {.i = y}, {.i = width},
                   {.i = height}, {.i = border});
}

PGL_API void glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                                 GLsizei width)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_COPY_TEX_SUB_IMAGE, {.i = 1}, {.u = target}, {.i = level},
                   {.i = xoffset}, {.i = 0}, {.i = x}, {.i = y}, {.i = width}, {.i = 1});
}

PGL_API void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                 GLint x, GLint y, GLsizei width, GLsizei height)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_COPY_TEX_SUB_IMAGE, {.i = 2}, {.u = target}, {.i = level},
                   {.i = xoffset}, {.i = yoffset}, {.i = x}, {.i = y}, {.i = width},
                   {.i = height});
}
