/* Polygon offset and the stipples (GL 1.1 sections 3.5.5, 3.4.2, 3.5.2): glPolygonOffset,
 * glLineStipple, glPolygonStipple, glGetPolygonStipple.
 *
 * None of them has an argument error: glLineStipple clamps its factor to [1, 256] when
 * given (the clamped value is what GL_LINE_STIPPLE_REPEAT answers, as in Mesa), and the
 * only error of all four is GL_INVALID_OPERATION between glBegin and glEnd. The three
 * setters are compiled into display lists. The polygon stipple is a 32 x 32 bitmap read
 * with the unpack settings of the moment of the call (for a list: when it is compiled,
 * so the list keeps the pattern, not the application's pointer) and written back by
 * glGetPolygonStipple with the pack settings, as GL_BITMAP images are (3.6.3, 4.3.2).
 *
 * The pattern is kept as rows of 32 bits in window x order (state.h), the form the
 * rasterizer cuts spans with (raster/fill.c). Workload: a few calls per frame. */
#include <GL/gl.h>

#include <stddef.h>
#include <stdint.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"

enum { STIPPLE_SIZE = 32 };

void pgl_apply_polygon_offset(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_polygon_state *p = &ctx->gl.polygon;
    if (p->offset_factor == a[0].f && p->offset_units == a[1].f)
        return;
    p->offset_factor = a[0].f;
    p->offset_units = a[1].f;
    pgl_draw_state_changed(ctx);
}

PGL_API void glPolygonOffset(GLfloat factor, GLfloat units)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_POLYGON_OFFSET, PGL_LF(factor), PGL_LF(units));
}

void pgl_apply_line_stipple(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_line_state *l = &ctx->gl.line;
    const GLint factor = a[0].i < 1 ? 1 : a[0].i > 256 ? 256 : a[0].i;
    const GLint pattern = (GLint)(a[1].u & 0xFFFFu);
    if (l->stipple_factor == factor && l->stipple_pattern == pattern)
        return;
    l->stipple_factor = factor;
    l->stipple_pattern = pattern;
    pgl_draw_state_changed(ctx);
}

PGL_API void glLineStipple(GLint factor, GLushort pattern)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_LINE_STIPPLE, PGL_LI(factor), PGL_LU(pattern));
}

/* Where row j of a 32 x 32 GL_BITMAP image starts in client memory under store, and the
 * bit offset of its first pixel (3.6.3: rows of ceil(row length / 8) bytes padded to the
 * alignment; skip rows and skip pixels count in rows and pixels). */
static size_t bitmap_row(const pgl_pixel_store *store, int j, size_t *first_bit)
{
    const size_t length = store->row_length > 0 ? (size_t)store->row_length : STIPPLE_SIZE;
    const size_t align = store->alignment > 0 ? (size_t)store->alignment : 1;
    const size_t stride = ((length + 7) / 8 + align - 1) / align * align;
    *first_bit = store->skip_pixels > 0 ? (size_t)store->skip_pixels : 0;
    const size_t skip_rows = store->skip_rows > 0 ? (size_t)store->skip_rows : 0;
    return (skip_rows + (size_t)j) * stride;
}

/* The bit of a byte that holds pixel k of it: the most significant first, unless
 * GL_*_LSB_FIRST (swap bytes does not apply to bitmaps). */
static unsigned bit_of(const pgl_pixel_store *store, size_t k)
{
    return store->lsb_first ? (unsigned)(k % 8) : 7u - (unsigned)(k % 8);
}

void pgl_apply_polygon_stipple(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_polygon_stipple_state *ps = &ctx->gl.polygon_stipple;
    int changed = 0;
    for (int r = 0; r < STIPPLE_SIZE; r++) {
        changed |= ps->rows[r] != a[r].u;
        ps->rows[r] = a[r].u;
    }
    if (changed)
        pgl_draw_state_changed(ctx);
}

PGL_API void glPolygonStipple(const GLubyte *mask)
{
    PGL_GET_CONTEXT(ctx);
    pgl_list_arg rows[STIPPLE_SIZE];
    for (int j = 0; j < STIPPLE_SIZE; j++) {
        uint32_t row = 0;
        if (mask) {
            size_t first;
            const GLubyte *p = mask + bitmap_row(&ctx->unpack, j, &first);
            for (int i = 0; i < STIPPLE_SIZE; i++) {
                const size_t k = first + (size_t)i;
                row |= (uint32_t)((p[k / 8] >> bit_of(&ctx->unpack, k)) & 1u) << i;
            }
        }
        rows[j].u = row;
    }
    /* NULL holds no pattern: nothing to read, nothing set (where Mesa reads through it). */
    if (!mask) {
        PGL_OUTSIDE_BEGIN_END(ctx);
        return;
    }
    pgl_state_call(ctx, PGL_LOP_POLYGON_STIPPLE, rows, STIPPLE_SIZE);
}

/* Each client byte a row touches is written whole: bits outside the 32 pixels (before
 * skip pixels, after the last) become 0, as Mesa writes them. */
PGL_API void glGetPolygonStipple(GLubyte *mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (!mask)
        return;
    const pgl_polygon_stipple_state *ps = &ctx->gl.polygon_stipple;
    for (int j = 0; j < STIPPLE_SIZE; j++) {
        size_t first;
        GLubyte *p = mask + bitmap_row(&ctx->pack, j, &first);
        for (size_t b = first / 8; b <= (first + STIPPLE_SIZE - 1) / 8; b++)
            p[b] = 0;
        for (int i = 0; i < STIPPLE_SIZE; i++) {
            const size_t k = first + (size_t)i;
            if ((ps->rows[j] >> i) & 1u)
                p[k / 8] |= (GLubyte)(1u << bit_of(&ctx->pack, k));
        }
    }
}
