/* Texture images (GL 1.1 section 3.8.1) and their queries (6.1.4): glTexImage1D/2D,
 * glTexSubImage1D/2D, glGetTexImage, glGetTexLevelParameter*v.
 *
 * A glTexImage converts the application's pixels at the call (texture/unpack.h) into a
 * new texel block of the level, and a glTexSubImage writes into the level's block;
 * both go through texture/object.h's copy on write first, so that primitives recorded
 * earlier in the frame keep sampling the texels they were drawn with. Compiled into a
 * display list, either keeps a copy of the bytes the pixels occupy and the unpack
 * settings of the call, and converts them when the list is executed (the level's
 * format may have changed by then). A NULL pixel pointer gives a level of zeros
 * (contents undefined, 3.8.1) or, for a sub-image, changes nothing.
 *
 * Proxy targets check a size and format without texels: a level that could not be
 * held (larger than GL_MAX_TEXTURE_SIZE) makes the proxy's state all zero, without an
 * error. */
#include <GL/gl.h>

#include <stdlib.h>
#include <string.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"
#include "texture/format.h"
#include "texture/readback.h"
#include "texture/unpack.h"

/* Argument layout of the TEX_IMAGE and TEX_SUB_IMAGE operations (api/entries.def). */
enum {
    A_DIMS, A_TARGET, A_LEVEL,
    /* TEX_IMAGE */
    A_INTERNAL = 3, A_WIDTH, A_HEIGHT, A_BORDER, A_FORMAT, A_TYPE, A_PIXELS, A_UNPACK,
    IMAGE_ARGS = A_UNPACK + 6,
    /* TEX_SUB_IMAGE */
    S_XOFF = 3, S_YOFF, S_WIDTH, S_HEIGHT, S_FORMAT, S_TYPE, S_PIXELS, S_UNPACK,
    SUB_ARGS = S_UNPACK + 6,
};

static void put_unpack(pgl_list_arg *a, const pgl_pixel_store *u)
{
    a[0].i = u->swap_bytes;
    a[1].i = u->lsb_first;
    a[2].i = u->row_length;
    a[3].i = u->skip_rows;
    a[4].i = u->skip_pixels;
    a[5].i = u->alignment;
}

/* Colour indices become RGBA through the current I_TO_R ... I_TO_A maps (glPixelMap,
 * GL 1.1 section 3.6.3, which 3.8.1 applies to texture images). */
static pgl_tex_index_maps current_index_maps(const pgl_context *ctx)
{
    pgl_tex_index_maps m;
    const pgl_pixel_maps_state *p = &ctx->gl.pixel_maps;
    for (int k = 0; k < 4; k++) {
        const int map = (int)(GL_PIXEL_MAP_I_TO_R - GL_PIXEL_MAP_I_TO_I) + k;
        m.size[k] = p->size[map];
        m.map[k] = p->map[map];
    }
    return m;
}

static pgl_pixel_store get_unpack(const pgl_list_arg *a)
{
    return (pgl_pixel_store){
        .swap_bytes = (GLboolean)a[0].i, .lsb_first = (GLboolean)a[1].i,
        .row_length = a[2].i, .skip_rows = a[3].i, .skip_pixels = a[4].i,
        .alignment = a[5].i,
    };
}

static int is_proxy(GLenum target)
{
    return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D;
}

/* Whether target is one of dims's targets (the proxy one only when proxy_ok). */
static int target_ok(int dims, GLenum target, int proxy_ok)
{
    if (dims == 1)
        return target == GL_TEXTURE_1D || (proxy_ok && target == GL_PROXY_TEXTURE_1D);
    return target == GL_TEXTURE_2D || (proxy_ok && target == GL_PROXY_TEXTURE_2D);
}

/* A size with its border is 2^n + 2 border for some n >= 0, or 0 (3.8.1, as the
 * reference pages and Mesa read it: a level of no texels). */
static int size_ok(GLint size, GLint border)
{
    GLint n = size - 2 * border;
    return size == 0 || (n >= 1 && (n & (n - 1)) == 0);
}

/* A proxy level that could not be held: "all of the image state" is 0 (3.8.1), the
 * internal format included, where an unspecified level answers the initial 1. */
#define PROXY_REFUSED ((GLenum)0xFFFFFFFFu)

static const char *const WHY_LEVEL =
    "level is negative or above log2(GL_MAX_TEXTURE_SIZE) (3.8.1)";

GLenum pgl_check_tex_image(const pgl_list_arg *a, const char **why)
{
    const int dims = a[A_DIMS].i;
    if (!target_ok(dims, a[A_TARGET].u, 1))
        return pgl_reject(why, GL_INVALID_ENUM,
                          dims == 1 ? "target is not GL_TEXTURE_1D or GL_PROXY_TEXTURE_1D (3.8.1)"
                                    : "target is not GL_TEXTURE_2D or GL_PROXY_TEXTURE_2D (3.8.1)");
    /* The level, border and sizes before the format and type: GL 1.1 fixes no order
     * between two errors; this is Mesa's (probe.api_fuzz). */
    if (a[A_LEVEL].i < 0 || a[A_LEVEL].i >= PGL_MAX_TEXTURE_LEVELS)
        return pgl_reject(why, GL_INVALID_VALUE, WHY_LEVEL);
    const GLint border = a[A_BORDER].i;
    if (border != 0 && border != 1)
        return pgl_reject(why, GL_INVALID_VALUE, "border is not 0 or 1 (3.8.1)");
    if (!size_ok(a[A_WIDTH].i, border) || (dims == 2 && !size_ok(a[A_HEIGHT].i, border)))
        return pgl_reject(why, GL_INVALID_VALUE,
                          "a size is not 0 or 2^n + 2 border for an integer n >= 0 (3.8.1)");
    /* Larger than the implementation takes: an error, except for a proxy (below). */
    const GLint max = PGL_MAX_TEXTURE_SIZE + 2 * border;
    if (!is_proxy(a[A_TARGET].u) && (a[A_WIDTH].i > max || (dims == 2 && a[A_HEIGHT].i > max)))
        return pgl_reject(why, GL_INVALID_VALUE, "a size is above GL_MAX_TEXTURE_SIZE (3.8.1)");
    GLenum err = pgl_tex_check_format_type(a[A_FORMAT].u, a[A_TYPE].u, why);
    if (err != GL_NO_ERROR)
        return err;
    pgl_tex_format fmt;
    if (!pgl_tex_format_lookup(a[A_INTERNAL].i, &fmt))
        return pgl_reject(why, GL_INVALID_VALUE,
                          "internalformat is not 1, 2, 3, 4 or an internal format (3.8.1)");
    return GL_NO_ERROR;
}

void pgl_apply_tex_image(pgl_context *ctx, const pgl_list_arg *a)
{
    const int dims = a[A_DIMS].i;
    const GLint level = a[A_LEVEL].i, border = a[A_BORDER].i;
    const GLint width = a[A_WIDTH].i, height = dims == 2 ? a[A_HEIGHT].i : 1;
    pgl_tex_format fmt;
    pgl_tex_format_lookup(a[A_INTERNAL].i, &fmt);
    if (is_proxy(a[A_TARGET].u)) {
        pgl_tex_image *proxy =
            &(dims == 2 ? ctx->textures.proxy_2d : ctx->textures.proxy_1d)[level];
        const GLint max = PGL_MAX_TEXTURE_SIZE + 2 * border;
        if (width > max || height > max) {
            memset(proxy, 0, sizeof *proxy);
            proxy->format.internal = PROXY_REFUSED;
        } else
            *proxy = (pgl_tex_image){width, height, border, fmt, NULL};
        return;
    }
    pgl_tex_object *obj = pgl_tex_bound(ctx, dims);
    const size_t bytes = (size_t)width * (size_t)height * 4;
    /* A level of no texels holds no block. */
    pgl_tex_texels *texels = bytes ? pgl_tex_texels_new(bytes) : NULL;
    pgl_tex_levels *levels = texels || !bytes ? pgl_tex_writable_levels(obj) : NULL;
    if (!levels) {
        pgl_tex_texels_release(texels);
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the texture image");
        return;
    }
    if (!texels) {
        /* nothing to fill */
    } else if (a[A_PIXELS].p) {
        const pgl_pixel_store unpack = get_unpack(&a[A_UNPACK]);
        const pgl_tex_index_maps maps = current_index_maps(ctx);
        pgl_tex_unpack_mapped(&unpack, width, height, a[A_FORMAT].u, a[A_TYPE].u,
                              a[A_PIXELS].p, &fmt, &maps, texels->data);
    } else {
        memset(texels->data, 0, bytes);
    }
    pgl_tex_image *img = &levels->level[level];
    pgl_tex_texels_release(img->texels);
    *img = (pgl_tex_image){width, height, border, fmt, texels};
    pgl_draw_state_changed(ctx);
}

GLenum pgl_check_tex_sub_image(const pgl_list_arg *a, const char **why)
{
    const int dims = a[A_DIMS].i;
    if (!target_ok(dims, a[A_TARGET].u, 0))
        return pgl_reject(why, GL_INVALID_ENUM,
                          dims == 1 ? "target is not GL_TEXTURE_1D (3.8.2)"
                                    : "target is not GL_TEXTURE_2D (3.8.2)");
    if (a[A_LEVEL].i < 0 || a[A_LEVEL].i >= PGL_MAX_TEXTURE_LEVELS)
        return pgl_reject(why, GL_INVALID_VALUE, WHY_LEVEL);
    if (a[S_WIDTH].i < 0 || (dims == 2 && a[S_HEIGHT].i < 0))
        return pgl_reject(why, GL_INVALID_VALUE, "width or height is negative (3.8.2)");
    /* The format and type are checked when the command runs, after the level's image
     * and the region (pgl_apply_tex_sub_image): GL 1.1 fixes no order between two
     * errors; this is Mesa's (probe.api_fuzz). */
    return GL_NO_ERROR;
}

void pgl_apply_tex_sub_image(pgl_context *ctx, const pgl_list_arg *a)
{
    const int dims = a[A_DIMS].i;
    const GLint level = a[A_LEVEL].i;
    pgl_tex_object *obj = pgl_tex_bound(ctx, dims);
    const pgl_tex_image *img = obj->levels ? &obj->levels->level[level] : NULL;
    if (!img || img->format.internal == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "the level has no image to change (3.8.2)");
        return;
    }
    const GLint b = img->border;
    const GLint x = a[S_XOFF].i, y = dims == 2 ? a[S_YOFF].i : 0;
    const GLint w = a[S_WIDTH].i, h = dims == 2 ? a[S_HEIGHT].i : 1;
    /* Offsets count from the first texel inside the border (3.8.2). */
    if (x < -b || (int64_t)x + w > (int64_t)img->width - b ||
        (dims == 2 && (y < -b || (int64_t)y + h > (int64_t)img->height - b))) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "the region is not inside the level (3.8.2)");
        return;
    }
    const char *why;
    const GLenum err = pgl_tex_check_format_type(a[S_FORMAT].u, a[S_TYPE].u, &why);
    if (err != GL_NO_ERROR) {
        pgl_error_why(ctx, err, why);
        return;
    }
    if (w == 0 || h == 0 || !a[S_PIXELS].p)
        return;
    uint8_t *sub = malloc((size_t)w * (size_t)h * 4);
    pgl_tex_levels *levels = sub ? pgl_tex_writable_levels(obj) : NULL;
    pgl_tex_texels *texels = levels ? pgl_tex_writable_texels(levels, level) : NULL;
    if (!texels) {
        free(sub);
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to change the texture image");
        return;
    }
    const pgl_tex_image *dst = &levels->level[level];
    const pgl_pixel_store unpack = get_unpack(&a[S_UNPACK]);
    const pgl_tex_index_maps maps = current_index_maps(ctx);
    pgl_tex_unpack_mapped(&unpack, w, h, a[S_FORMAT].u, a[S_TYPE].u, a[S_PIXELS].p, &dst->format,
                          &maps, sub);
    const GLint row0 = dims == 2 ? y + b : 0;
    for (GLint r = 0; r < h; r++)
        memcpy(texels->data + (((size_t)(row0 + r) * (size_t)dst->width) + (size_t)(x + b)) * 4,
               sub + (size_t)r * (size_t)w * 4, (size_t)w * 4);
    free(sub);
    pgl_draw_state_changed(ctx);
}

/* The one path of both: check; compile (with a copy of the pixels the call reads);
 * execute unless the list is GL_COMPILE only. pixels_at, w, h, format, type: where
 * the pixel pointer is and what it holds. */
static void image_call(pgl_context *ctx, pgl_list_opcode code, pgl_list_arg *a, uint32_t n,
                       int pixels_at, GLsizei w, GLsizei h, GLenum format, GLenum type)
{
    const char *why;
    GLenum error = pgl_state_check(ctx, code, a, &why);
    /* A proxy's glTexImage is executed at once, never compiled (GL 1.1 section 5.4). */
    const int proxy = code == PGL_LOP_TEX_IMAGE && is_proxy(a[A_TARGET].u);
    if (ctx->lists.building && !proxy) {
        int go_on;
        if (error == GL_NO_ERROR) {
            pgl_list_arg saved[SUB_ARGS > IMAGE_ARGS ? SUB_ARGS : IMAGE_ARGS];
            memcpy(saved, a, n * sizeof *a);
            const char *format_why;
            /* Pixels of a format or type that is an error are not kept: the error
             * comes when the list runs (pgl_apply_tex_sub_image). */
            if (a[pixels_at].p &&
                pgl_tex_check_format_type(format, type, &format_why) == GL_NO_ERROR) {
                const pgl_pixel_store unpack = get_unpack(&a[pixels_at + 1]);
                size_t bytes = pgl_tex_unpack_bytes(&unpack, w, h, format, type);
                saved[pixels_at].p = pgl_list_keep_data(ctx, a[pixels_at].p, bytes);
                if (!saved[pixels_at].p)
                    return;
            } else {
                saved[pixels_at].p = NULL;
            }
            go_on = pgl_list_save(ctx, code, saved, n);
        } else {
            go_on = pgl_list_save_error(ctx, error, pgl_state_ops[code].outside_only, why);
        }
        if (!go_on)
            return;
    }
    pgl_state_execute(ctx, code, a, error, why);
}

static void tex_image(int dims, GLenum target, GLint level, GLint internal, GLsizei width,
                      GLsizei height, GLint border, GLenum format, GLenum type,
                      const GLvoid *pixels)
{
    PGL_GET_CONTEXT_FOR(ctx, dims == 1 ? "glTexImage1D" : "glTexImage2D");
    pgl_list_arg a[IMAGE_ARGS] = {{0}};
    a[A_DIMS].i = dims;
    a[A_TARGET].u = target;
    a[A_LEVEL].i = level;
    a[A_INTERNAL].i = internal;
    a[A_WIDTH].i = width;
    a[A_HEIGHT].i = height;
    a[A_BORDER].i = border;
    a[A_FORMAT].u = format;
    a[A_TYPE].u = type;
    /* A proxy reads no pixels. */
    a[A_PIXELS].p = is_proxy(target) ? NULL : pixels;
    put_unpack(&a[A_UNPACK], &ctx->unpack);
    image_call(ctx, PGL_LOP_TEX_IMAGE, a, IMAGE_ARGS, A_PIXELS, width, height, format, type);
}

PGL_API void glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                          GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_image(1, target, level, internalFormat, width, 1, border, format, type, pixels);
}

PGL_API void glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                          GLsizei height, GLint border, GLenum format, GLenum type,
                          const GLvoid *pixels)
{
    tex_image(2, target, level, internalFormat, width, height, border, format, type, pixels);
}

static void tex_sub_image(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                          GLsizei width, GLsizei height, GLenum format, GLenum type,
                          const GLvoid *pixels)
{
    PGL_GET_CONTEXT_FOR(ctx, dims == 1 ? "glTexSubImage1D" : "glTexSubImage2D");
    pgl_list_arg a[SUB_ARGS] = {{0}};
    a[A_DIMS].i = dims;
    a[A_TARGET].u = target;
    a[A_LEVEL].i = level;
    a[S_XOFF].i = xoffset;
    a[S_YOFF].i = yoffset;
    a[S_WIDTH].i = width;
    a[S_HEIGHT].i = height;
    a[S_FORMAT].u = format;
    a[S_TYPE].u = type;
    a[S_PIXELS].p = pixels;
    put_unpack(&a[S_UNPACK], &ctx->unpack);
    image_call(ctx, PGL_LOP_TEX_SUB_IMAGE, a, SUB_ARGS, S_PIXELS, width, height, format, type);
}

PGL_API void glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                             GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_sub_image(1, target, level, xoffset, 0, width, 1, format, type, pixels);
}

PGL_API void glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                             GLsizei width, GLsizei height, GLenum format, GLenum type,
                             const GLvoid *pixels)
{
    tex_sub_image(2, target, level, xoffset, yoffset, width, height, format, type, pixels);
}

/* The level a query names: a texture's or a proxy's; NULL with the error recorded. */
static const pgl_tex_image *query_level(pgl_context *ctx, GLenum target, GLint level,
                                        int proxy_ok)
{
    static const pgl_tex_image none = {0};
    int dims = target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D ? 1
             : target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D ? 2 : 0;
    if (!dims || (!proxy_ok && is_proxy(target))) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "target is not a texture target (6.1.4)");
        return NULL;
    }
    if (level < 0 || level >= PGL_MAX_TEXTURE_LEVELS) {
        pgl_error_why(ctx, GL_INVALID_VALUE, WHY_LEVEL);
        return NULL;
    }
    if (is_proxy(target))
        return &(dims == 2 ? ctx->textures.proxy_2d : ctx->textures.proxy_1d)[level];
    const pgl_tex_object *obj = pgl_tex_bound(ctx, dims);
    return obj->levels ? &obj->levels->level[level] : &none;
}

PGL_API void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                           GLvoid *pixels)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    const pgl_tex_image *img = query_level(ctx, target, level, 0);
    if (!img)
        return;
    if (format == GL_COLOR_INDEX || type == GL_BITMAP ||
        pgl_tex_check_format_type(format, type, &(const char *){NULL}) != GL_NO_ERROR) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "format or type is not one glGetTexImage takes (6.1.4)");
        return;
    }
    if (img->texels && pixels)
        pgl_tex_readback(img, format, type, &ctx->pack, pixels);
}

/* One level parameter as an integer; 0 with the error recorded for a bad pname. */
static int level_parameter(pgl_context *ctx, const pgl_tex_image *img, GLenum pname, GLint *v)
{
    const pgl_tex_format *f = &img->format;
    switch (pname) {
    case GL_TEXTURE_WIDTH: *v = img->width; return 1;
    case GL_TEXTURE_HEIGHT: *v = img->height; return 1;
    case GL_TEXTURE_BORDER: *v = img->border; return 1;
    /* An unspecified level's internal format is 1 (table 6.14), a refused proxy's 0. */
    case GL_TEXTURE_COMPONENTS:
        *v = f->internal == PROXY_REFUSED ? 0 : f->internal ? (GLint)f->internal : 1;
        return 1;
    case GL_TEXTURE_RED_SIZE: *v = f->red; return 1;
    case GL_TEXTURE_GREEN_SIZE: *v = f->green; return 1;
    case GL_TEXTURE_BLUE_SIZE: *v = f->blue; return 1;
    case GL_TEXTURE_ALPHA_SIZE: *v = f->alpha; return 1;
    case GL_TEXTURE_LUMINANCE_SIZE: *v = f->luminance; return 1;
    case GL_TEXTURE_INTENSITY_SIZE: *v = f->intensity; return 1;
    default:
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a texture level parameter (6.1.4)");
        return 0;
    }
}

PGL_API void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *params)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    const pgl_tex_image *img = query_level(ctx, target, level, 1);
    GLint v;
    if (img && level_parameter(ctx, img, pname, &v) && params)
        *params = v;
}

PGL_API void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                      GLfloat *params)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    const pgl_tex_image *img = query_level(ctx, target, level, 1);
    GLint v;
    if (img && level_parameter(ctx, img, pname, &v) && params)
        *params = (GLfloat)v;
}
