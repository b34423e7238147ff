/* Pixel store and glReadPixels (GL 1.1 sections 3.6.1 and 4.3.2).
 *
 * glReadPixels observes pixels, so it ends the frame (collectively: every rank of the
 * context must make the same call, the frame-end rule of docs/parallel.md) and then
 * packs colour from the application's OSMesa buffer, which the frame's end has just
 * filled (in its format: RGB and BGR buffers have no alpha, which reads as 1.0), and
 * depth from rows the frame stage gathers a bounded chunk at a time (no whole-image copy
 * exists, docs/architecture.md, invariant 3); the conversion itself is in pixel_pack.c.
 * A call that raises an error has no effect, so it does not end the frame.
 *
 * Formats PGL cannot read answer as Mesa does where the reason is the same (no index
 * mode, no depth buffer, no stencil buffer: GL_INVALID_OPERATION). Stencil values are
 * gathered as depth is, a bounded chunk of rows at a time. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <string.h>

#include "api/pixel_pack.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"

/* The parameter pname names in ctx's pack or unpack set, with what kind it is. */
enum store_kind { STORE_BOOL, STORE_COUNT, STORE_ALIGNMENT };

static int store_param(pgl_context *ctx, GLenum pname, enum store_kind *kind,
                       GLboolean **flag, GLint **value)
{
    pgl_pixel_store *s = pname >= GL_PACK_SWAP_BYTES ? &ctx->pack : &ctx->unpack;
    *flag = NULL;
    *value = NULL;
    switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES:
        *kind = STORE_BOOL; *flag = &s->swap_bytes; return 1;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST:
        *kind = STORE_BOOL; *flag = &s->lsb_first; return 1;
    case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH:
        *kind = STORE_COUNT; *value = &s->row_length; return 1;
    case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS:
        *kind = STORE_COUNT; *value = &s->skip_rows; return 1;
    case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS:
        *kind = STORE_COUNT; *value = &s->skip_pixels; return 1;
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
        *kind = STORE_ALIGNMENT; *value = &s->alignment; return 1;
    default:
        return 0;
    }
}

PGL_API void glPixelStorei(GLenum pname, GLint param)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    enum store_kind kind;
    GLboolean *flag;
    GLint *value;
    if (!store_param(ctx, pname, &kind, &flag, &value)) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a pixel storage parameter (3.6.1)");
        return;
    }
    switch (kind) {
    case STORE_BOOL:
        *flag = param != 0 ? GL_TRUE : GL_FALSE;
        break;
    case STORE_COUNT:
        if (param < 0) {
            pgl_error_why(ctx, GL_INVALID_VALUE,
                          "a row length, skip or image count is negative (3.6.1)");
            return;
        }
        *value = param;
        break;
    case STORE_ALIGNMENT:
        if (param != 1 && param != 2 && param != 4 && param != 8) {
            pgl_error_why(ctx, GL_INVALID_VALUE, "the alignment is not 1, 2, 4 or 8 (3.6.1)");
            return;
        }
        *value = param;
        break;
    }
    /* Client state: read at the call that uses it, never recorded, so no draw state
     * changes. */
}

PGL_API void glPixelStoref(GLenum pname, GLfloat param)
{
    /* GL 1.1 section 3.6.1: a float becomes an integer by rounding, for the boolean
     * parameters too (Mesa: 0.25 sets GL_FALSE); out of range saturates. */
    glPixelStorei(pname, pgl_round_to_int(param));
}

/* A glReadPixels of depth in progress: each gathered window row is packed on its own,
 * as a one-row source placed so that only that row of the region is written. */
typedef struct depth_read {
    pgl_context *ctx;
    GLint x, y;
    GLsizei width, height;
    GLenum type;
    GLvoid *pixels;
} depth_read;

static void pack_depth_row(void *user, int32_t wy, const uint32_t *values)
{
    const depth_read *r = user;
    if (!r->pixels || r->width == 0)
        return;
    pgl_pack_source src = {
        .width = r->ctx->band.width,
        .height = 1,
        .depth = values,
        .depth_max = r->ctx->band.depth_max,
        .transfer = pgl_pack_transfer(&r->ctx->gl.pixel, GL_DEPTH_COMPONENT),
    };
    /* Region row j is source row (y - wy) + j: row 0 only for j = wy - y. */
    pgl_pack_pixels(&src, r->x, (GLint)((int64_t)r->y - wy), r->width, r->height,
                    GL_DEPTH_COMPONENT, r->type, &r->ctx->pack, r->pixels);
}

/* A glReadPixels of stencil indices in progress, row by row as depth_read. */
static void pack_stencil_row(void *user, int32_t wy, const uint8_t *values)
{
    const depth_read *r = user;
    if (!r->pixels || r->width == 0)
        return;
    pgl_pack_source src = {
        .width = r->ctx->band.width,
        .height = 1,
        .stencil = values,
        .transfer = pgl_pack_transfer(&r->ctx->gl.pixel, GL_STENCIL_INDEX),
        .maps = &r->ctx->gl.pixel_maps,
    };
    pgl_pack_stencil(&src, r->x, (GLint)((int64_t)r->y - wy), r->width, r->height, r->type,
                     &r->ctx->pack, r->pixels);
}

/* GL_INVALID_ENUM for a token glReadPixels does not take, else GL_NO_ERROR. */
static GLenum check_format_type(GLenum format, GLenum type)
{
    int index = 0;
    switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX:
        index = 1;
        break;
    case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA:
    case GL_RGB: case GL_RGBA: case GL_LUMINANCE: case GL_LUMINANCE_ALPHA:
        break;
    default:
        return GL_INVALID_ENUM;
    }
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT:
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT:
        return GL_NO_ERROR;
    case GL_BITMAP:
        return index ? GL_NO_ERROR : GL_INVALID_ENUM;
    default:
        return GL_INVALID_ENUM;
    }
}

PGL_API void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                          GLenum type, GLvoid *pixels)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    /* Mesa's order: sizes, then tokens, then what the framebuffer lacks. */
    if (width < 0 || height < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "width or height is negative (4.3.2)");
        return;
    }
    GLenum error = check_format_type(format, type);
    if (error != GL_NO_ERROR) {
        pgl_error_why(ctx, error,
                      "format or type is not one glReadPixels takes, or GL_BITMAP with a "
                      "format other than an index (4.3.2)");
        return;
    }
    const char *why = NULL;
    switch (format) {
    case GL_COLOR_INDEX:
        error = GL_INVALID_OPERATION;
        why = "GL_COLOR_INDEX from an RGBA framebuffer (4.3.2)";
        break;
    case GL_STENCIL_INDEX:
        if (ctx->stencil_bits == 0)
            error = GL_INVALID_OPERATION, why = "GL_STENCIL_INDEX without a stencil buffer (4.3.2)";
        break;
    case GL_DEPTH_COMPONENT:
        if (ctx->depth_bits == 0)
            error = GL_INVALID_OPERATION, why = "GL_DEPTH_COMPONENT without a depth buffer (4.3.2)";
        break;
    default:
        break;
    }
    /* glReadBuffer(GL_NONE): no colour buffer to read (Mesa's answer). */
    if (error == GL_NO_ERROR && ctx->gl.read_buffer == GL_NONE && format != GL_DEPTH_COMPONENT &&
        format != GL_STENCIL_INDEX)
        error = GL_INVALID_OPERATION, why = "the read buffer is GL_NONE (4.3.2)";
    if (error != GL_NO_ERROR) {
        pgl_error_why(ctx, error, why);
        return;
    }

    pgl_frame_finish(ctx);
    if (format == GL_DEPTH_COMPONENT) {
        /* Collective whatever this rank's pixels pointer: only the rows of the region
         * travel, a chunk at a time. */
        depth_read r = {ctx, x, y, width, height, type, pixels};
        int64_t yb = (int64_t)y + height;
        pgl_frame_read_depth(ctx, y, yb > INT32_MAX ? INT32_MAX : (int32_t)yb, pack_depth_row,
                             &r);
        return;
    }
    if (format == GL_STENCIL_INDEX) {
        depth_read r = {ctx, x, y, width, height, type, pixels};
        int64_t yb = (int64_t)y + height;
        pgl_frame_read_stencil(ctx, y, yb > INT32_MAX ? INT32_MAX : (int32_t)yb,
                               pack_stencil_row, &r);
        return;
    }
    /* Ranks that do not receive the image have nothing to read. */
    if (!pixels || width == 0 || height == 0 || !pgl_frame_color_in_buffer(ctx))
        return;
    pgl_pack_source src = {
        .width = ctx->width,
        .height = ctx->height,
        .color = ctx->buffer,
        .color_has_alpha = !(ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR),
        .color_top_first = !ctx->y_up,
        .transfer = pgl_pack_transfer(&ctx->gl.pixel, format),
        .maps = &ctx->gl.pixel_maps,
    };
    static const struct { GLenum format; int bytes; uint8_t offset[4]; } layouts[] = {
        {OSMESA_RGBA, 4, {0, 1, 2, 3}}, {OSMESA_BGRA, 4, {2, 1, 0, 3}},
        {OSMESA_ARGB, 4, {1, 2, 3, 0}}, {OSMESA_RGB, 3, {0, 1, 2, 0}},
        {OSMESA_BGR, 3, {2, 1, 0, 0}},
    };
    for (size_t i = 0; i < sizeof layouts / sizeof layouts[0]; i++)
        if (layouts[i].format == ctx->format) {
            src.color_bytes = layouts[i].bytes;
            memcpy(src.color_offset, layouts[i].offset, 4);
        }
    if (src.color_bytes == 0)
        return;
    size_t row_pixels = ctx->user_row_length > 0 ? (size_t)ctx->user_row_length
                                                 : (size_t)ctx->width;
    src.color_row_bytes = row_pixels * (size_t)src.color_bytes;
    pgl_pack_pixels(&src, x, y, width, height, format, type, &ctx->pack, pixels);
}
