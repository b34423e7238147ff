/* glDrawPixels (GL 1.1 sections 3.6.3, 4.3.1).
 *
 * The client's image is read at the call, through the unpack settings, and converted
 * at once (deferred rendering: the program may change its buffer, the raster position,
 * the transfer state and the maps after the call): colour formats to RGBA with the
 * pixel transfer (scale and bias, then GL_MAP_COLOR's R_TO_R ... A_TO_A lookups,
 * clamped) into RGBA8; colour indices by index shift and offset, then I_TO_R ... I_TO_A
 * (an RGBA context always converts them; the RGBA transfer does not apply to them, as
 * in Mesa); stencil indices by shift, offset and, under GL_MAP_STENCIL, S_TO_S, into the
 * 8 bits of the stencil buffer; depth values scaled, biased and clamped to [0, 1]. The
 * result is the command's own copy (record/pixel_rect.h), rasterized at the frame's end
 * with glPixelZoom's factors into spans (pixels/pixel_rect.c).
 *
 * Only the part of the image that can land in the framebuffer is read and kept (the
 * source rows and columns some window pixel centre takes under the zoom; below a zoom
 * of 1 just the one source pixel each window pixel takes, the image resampled to the
 * window's pixels), so a huge image costs at most a framebuffer's pixels (and one
 * client row at a time), or GL_OUT_OF_MEMORY when even that cannot be had.
 *
 * Errors: a negative size is GL_INVALID_VALUE; a format or type not of GL 1.1's lists,
 * or GL_BITMAP with a format other than GL_COLOR_INDEX or GL_STENCIL_INDEX,
 * GL_INVALID_ENUM; GL_STENCIL_INDEX without a stencil buffer or GL_DEPTH_COMPONENT
 * without a depth buffer GL_INVALID_OPERATION (the buffers are state, so that is found
 * at execution); between glBegin and glEnd GL_INVALID_OPERATION. An invalid raster
 * position draws nothing, without an error. Compiled into a display list, the bytes the
 * call reads are copied into the list with the unpack settings of the call. */
#include <GL/gl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api/draw_pixels.h"
#include "api/pixel_pack.h"
#include "api/state_ops.h"
#include "context/context.h"
#include "fragment/fragment.h"
#include "pgl_visibility.h"
#include "select/select.h"
#include "record/pixel_rect.h"
#include "texture/unpack.h"

enum { D_WIDTH, D_HEIGHT, D_FORMAT, D_TYPE, D_PIXELS, D_UNPACK, D_ARGS = D_UNPACK + 6 };

static pgl_pixel_store unpack_of(const pgl_list_arg *a)
{
    return (pgl_pixel_store){
        .swap_bytes = (GLboolean)a[0].i, .lsb_first = (GLboolean)a[1].i,
        .row_length = a[2].i, .skip_rows = a[3].i, .skip_pixels = a[4].i,
        .alignment = a[5].i,
    };
}

static int is_color_format(GLenum format)
{
    switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_RGB: case GL_RGBA:
    case GL_LUMINANCE: case GL_LUMINANCE_ALPHA:
        return 1;
    default: return 0;
    }
}

GLenum pgl_check_draw_pixels(const pgl_list_arg *a, const char **why)
{
    if (a[D_WIDTH].i < 0 || a[D_HEIGHT].i < 0)
        return pgl_reject(why, GL_INVALID_VALUE, "width or height is negative (3.6.3)");
    const GLenum format = a[D_FORMAT].u, type = a[D_TYPE].u;
    if (!is_color_format(format) && format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX &&
        format != GL_DEPTH_COMPONENT)
        return pgl_reject(why, GL_INVALID_ENUM, "format is not one of table 3.5 (3.6.3)");
    if (type == GL_BITMAP) {
        if (format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "type is GL_BITMAP but format is not an index format (3.6.3)");
    } else if (pgl_pack_type_size(type) == 0) {
        return pgl_reject(why, GL_INVALID_ENUM, "type is not one of table 3.4 (3.6.3)");
    }
    return GL_NO_ERROR;
}

/* The source indices [*lo, *hi] that window pixels [0, size) take from an image of n
 * pixels at o with zoom z (pixels/pixel_rect.c's rule); *lo > *hi when none. */
static void visible(double o, double z, int64_t n, int64_t size, int64_t *lo, int64_t *hi)
{
    *lo = 1;
    *hi = 0;
    if (z == 0.0 || n <= 0 || size <= 0)
        return;
    const double ta = (0.5 - o) / z, tb = ((double)size - 0.5 - o) / z;
    const double a = floor(ta), b = floor(tb);
    double first = fmax(fmin(a, b), 0.0), last = fmin(fmax(a, b), (double)(n - 1));
    if (!(first <= last))
        return;
    *lo = (int64_t)first;
    *hi = (int64_t)last;
}

static int64_t shifted(int64_t v, GLint shift, GLint offset)
{
    if (shift > 0)
        v = shift < 32 ? v * ((int64_t)1 << shift) : 0;
    else if (shift < 0)
        v = shift > -63 ? v >> -shift : (v < 0 ? -1 : 0);
    return v + offset;
}

/* A map looked up by index v (masked by its size, a power of two). */
static float by_index(const pgl_pixel_maps_state *m, int k, int64_t v)
{
    return m->map[k][(uint64_t)v & (uint64_t)(m->size[k] - 1)];
}

/* A colour component's lookup under GL_MAP_COLOR: the clamped value times the map's
 * size - 1, rounded. */
static float by_value(const pgl_pixel_maps_state *m, int k, float c)
{
    const float v = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
    const int32_t i = (int32_t)lrintf(v * (float)(m->size[k] - 1));
    return m->map[k][i];
}

enum { MAP_S_TO_S = 1, MAP_I_TO_R = 2, MAP_R_TO_R = 6 };

/* Which source pixels the command keeps along one axis: count of them, source index
 * first + k for k < count (contiguous), or map[k] when map is not NULL (a zoom below 1:
 * one source pixel per window pixel, the window's own order). */
typedef struct axis_pick {
    int64_t first, count;
    int32_t *map;
} axis_pick;

/* Converts the kept source pixels (rows by rows, columns by cols) into out, w = the
 * columns kept; unpack reads source column cols->first as its column 0. */
static int convert(pgl_context *ctx, GLenum format, GLenum type, const pgl_pixel_store *unpack,
                   const void *pixels, const axis_pick *cols, int64_t fetch, const axis_pick *rows,
                   pgl_cmd_pixels *cmd, void *out)
{
    const pgl_pixel_state *t = &ctx->gl.pixel;
    const pgl_pixel_maps_state *m = &ctx->gl.pixel_maps;
    const int index = format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX;
    const int32_t w = (int32_t)cols->count, fw = (int32_t)fetch;
    void *row = malloc((size_t)fw * (index ? sizeof(uint32_t) : sizeof(float[4])));
    if (!row)
        return -1;
    for (int64_t v = 0; v < rows->count; v++) {
        const GLsizei j = (GLsizei)(rows->map ? rows->map[v] : rows->first + v);
        const size_t at = (size_t)v * (size_t)w;
        if (index)
            pgl_tex_unpack_draw_index(unpack, fw, format, type, pixels, j, row);
        else
            pgl_tex_unpack_draw_color(unpack, fw, format, type, pixels, j, row);
        for (int32_t u = 0; u < w; u++) {
            const int32_t i = cols->map ? cols->map[u] - (int32_t)cols->first : u;
            if (format == GL_STENCIL_INDEX) {
                int64_t val = shifted((int32_t)((uint32_t *)row)[i], t->index_shift, t->index_offset);
                if (t->map_stencil)
                    val = (int64_t)by_index(m, MAP_S_TO_S, val);
                ((uint8_t *)out)[at + (size_t)u] = (uint8_t)((uint64_t)val & 0xFFu);
            } else if (format == GL_DEPTH_COMPONENT) {
                const float d = ((float (*)[4])row)[i][0] * t->depth_scale + t->depth_bias;
                ((float *)out)[at + (size_t)u] = d > 0.0f ? (d < 1.0f ? d : 1.0f) : 0.0f;
            } else {
                float c[4];
                if (format == GL_COLOR_INDEX) {
                    const int64_t val = shifted((int32_t)((uint32_t *)row)[i], t->index_shift,
                                                t->index_offset);
                    for (int k = 0; k < 4; k++)
                        c[k] = by_index(m, MAP_I_TO_R + k, val);
                } else {
                    memcpy(c, ((float (*)[4])row)[i], sizeof c);
                    for (int k = 0; k < 4; k++)
                        c[k] = c[k] * t->scale[k] + t->bias[k];
                    if (t->map_color)
                        for (int k = 0; k < 4; k++)
                            c[k] = by_value(m, MAP_R_TO_R + k, c[k]);
                }
                uint8_t *px = (uint8_t *)out + (at + (size_t)u) * 4;
                for (int k = 0; k < 4; k++)
                    px[k] = pgl_frag_ubyte(c[k]);
            }
        }
    }
    free(row);
    cmd->kind = format == GL_STENCIL_INDEX     ? PGL_PIXELS_STENCIL
                : format == GL_DEPTH_COMPONENT ? PGL_PIXELS_DEPTH
                                               : PGL_PIXELS_COLOR;
    return 0;
}

/* The source pixels kept along an axis of n pixels at origin o, zoom z, over window
 * pixels [0, size): *start is the window pixel the first kept one starts at when the
 * zoom is below 1 (the image is then resampled to the window's pixels and drawn at zoom
 * 1 there), and the map is allocated (freed by the caller). count 0: none, or -1 without
 * memory. */
static int pick_axis(double o, double z, int64_t n, int64_t size, axis_pick *p,
                     int64_t *start)
{
    p->first = 0;
    p->count = 0;
    p->map = NULL;
    if (!isfinite(z) || z == 0.0 || !isfinite(o))
        return 0;
    int64_t lo, hi;
    visible(o, z, n, size, &lo, &hi);
    if (lo > hi)
        return 0;
    p->first = lo;
    if (fabs(z) >= 1.0) {
        p->count = hi - lo + 1;
        return 0;
    }
    p->map = malloc((size_t)size * sizeof *p->map);
    if (!p->map)
        return -1;
    for (int64_t c = 0; c < size; c++) {
        const double s = floor(((double)c + 0.5 - o) / z);
        if (!(s >= 0.0 && s < (double)n))
            continue;
        if (p->count == 0)
            *start = c;
        p->map[p->count++] = (int32_t)s;
    }
    return 0;
}

void pgl_apply_draw_pixels(pgl_context *ctx, const pgl_list_arg *a)
{
    const GLenum format = a[D_FORMAT].u, type = a[D_TYPE].u;
    if (format == GL_STENCIL_INDEX && ctx->stencil_bits == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "GL_STENCIL_INDEX without a stencil buffer (4.3.1)");
        return;
    }
    if (format == GL_DEPTH_COMPONENT && ctx->depth_bits == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "GL_DEPTH_COMPONENT without a depth buffer (4.3.1)");
        return;
    }
    const pgl_raster_state *r = &ctx->gl.raster;
    const int64_t width = a[D_WIDTH].i, height = a[D_HEIGHT].i;
    if (pgl_select_active(&ctx->select)) {
        /* Nothing drawn: a GL_DRAW_PIXEL_TOKEN in GL_FEEDBACK (5.3). */
        pgl_select_pixel_token(ctx, GL_DRAW_PIXEL_TOKEN, r->valid, r->window, r->color, r->tex);
        return;
    }
    if (!r->valid || width == 0 || height == 0 || !a[D_PIXELS].p)
        return;
    const float zx = ctx->gl.pixel.zoom_x, zy = ctx->gl.pixel.zoom_y;
    axis_pick cols, rows;
    int64_t cx = 0, cy = 0;
    const int short_x = pick_axis(r->window[0], zx, width, ctx->width, &cols, &cx) != 0;
    const int short_y = pick_axis(r->window[1], zy, height, ctx->height, &rows, &cy) != 0;
    pgl_cmd_pixels *cmd = NULL;
    int failed = short_x || short_y;
    if (!failed && cols.count > 0 && rows.count > 0) {
        /* The source columns read: from the least kept to the greatest (a negative zoom
         * keeps them greatest first). */
        int64_t fetched = cols.count;
        if (cols.map) {
            const int64_t a0 = cols.map[0], a1 = cols.map[cols.count - 1];
            cols.first = a0 < a1 ? a0 : a1;
            fetched = (a0 < a1 ? a1 - a0 : a0 - a1) + 1;
        }
        pgl_pixel_store unpack = unpack_of(&a[D_UNPACK]);
        if (unpack.row_length <= 0)
            unpack.row_length = (GLint)width;
        unpack.skip_pixels += (GLint)cols.first;
        const size_t per_pixel = format == GL_STENCIL_INDEX ? 1 : 4; /* RGBA8 or a float */
        const size_t bytes = (size_t)cols.count * (size_t)rows.count * per_pixel;
        cmd = pgl_stream_alloc(&ctx->stream, sizeof *cmd + bytes);
        failed = !cmd || convert(ctx, format, type, &unpack, a[D_PIXELS].p, &cols, fetched,
                                 &rows, cmd, cmd + 1) != 0;
    }
    if (failed) {
        free(cols.map);
        free(rows.map);
        ctx->stream.out_of_memory = 1;
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to record the image into the frame");
        return;
    }
    if (!cmd) {
        free(cols.map);
        free(rows.map);
        return;
    }
    cmd->width = (int32_t)cols.count;
    cmd->height = (int32_t)rows.count;
    cmd->x = cols.map ? (float)cx : (float)((double)r->window[0] + (double)zx * (double)cols.first);
    cmd->y = rows.map ? (float)cy : (float)((double)r->window[1] + (double)zy * (double)rows.first);
    cmd->zoom_x = cols.map ? 1.0f : zx;
    cmd->zoom_y = rows.map ? 1.0f : zy;
    free(cols.map);
    free(rows.map);
    cmd->z = r->window[2];
    memcpy(cmd->color, r->color, sizeof cmd->color);
    memcpy(cmd->tex, r->tex, sizeof cmd->tex);
    cmd->distance = r->distance;
    memset(&cmd->unpack, 0, sizeof cmd->unpack);
    cmd->data = cmd + 1;
    pgl_record_pixels(ctx, cmd);
}

PGL_API void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                          const GLvoid *pixels)
{
    PGL_GET_CONTEXT(ctx);
    pgl_list_arg a[D_ARGS] = {{0}};
    a[D_WIDTH].i = width;
    a[D_HEIGHT].i = height;
    a[D_FORMAT].u = format;
    a[D_TYPE].u = type;
    a[D_PIXELS].p = pixels;
    const pgl_pixel_store *u = &ctx->unpack;
    a[D_UNPACK + 0].i = u->swap_bytes;
    a[D_UNPACK + 1].i = u->lsb_first;
    a[D_UNPACK + 2].i = u->row_length;
    a[D_UNPACK + 3].i = u->skip_rows;
    a[D_UNPACK + 4].i = u->skip_pixels;
    a[D_UNPACK + 5].i = u->alignment;
    const char *why;
    GLenum error = pgl_state_check(ctx, PGL_LOP_DRAW_PIXELS, a, &why);
    if (ctx->lists.building) {
        int go_on;
        if (error == GL_NO_ERROR) {
            pgl_list_arg saved[D_ARGS];
            memcpy(saved, a, sizeof saved);
            if (pixels && width > 0 && height > 0) {
                size_t bytes = pgl_tex_unpack_draw_bytes(u, width, height, format, type);
                saved[D_PIXELS].p = pgl_list_keep_data(ctx, pixels, bytes);
                if (!saved[D_PIXELS].p)
                    return;
            } else {
                saved[D_PIXELS].p = NULL;
            }
            go_on = pgl_list_save(ctx, PGL_LOP_DRAW_PIXELS, saved, D_ARGS);
        } else {
            go_on = pgl_list_save_error(ctx, error, 1, why);
        }
        if (!go_on)
            return;
    }
    pgl_state_execute(ctx, PGL_LOP_DRAW_PIXELS, a, error, why);
}

void pgl_draw_pixels_image(pgl_context *ctx, GLsizei width, GLsizei height, GLenum format,
                           GLenum type, const void *pixels)
{
    pgl_list_arg a[D_ARGS] = {{0}};
    a[D_WIDTH].i = width;
    a[D_HEIGHT].i = height;
    a[D_FORMAT].u = format;
    a[D_TYPE].u = type;
    a[D_PIXELS].p = pixels;
    a[D_UNPACK + 5].i = 1; /* tightly packed rows */
    pgl_apply_draw_pixels(ctx, a);
}
