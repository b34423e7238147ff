/* Packing stencil indices into client memory (GL 1.1 section 4.3.2, see pixel_pack.h).
 *
 * A stencil value is an index: shifted and offset by GL_INDEX_SHIFT and GL_INDEX_OFFSET
 * and looked up in S_TO_S under GL_MAP_STENCIL (src->transfer, when any of them is
 * set), then the final conversion masks it to the type's largest index (table 4.8: 2^8 - 1 for
 * GL_UNSIGNED_BYTE, 2^7 - 1 for GL_BYTE, ...; 8-bit values are changed only by GL_BYTE)
 * or, for GL_FLOAT, converts it to a float. GL_BITMAP takes each index's low bit, packed
 * eight to a byte from the most significant bit (least significant with
 * GL_PACK_LSB_FIRST); its rows are whole bytes padded to the alignment and
 * GL_PACK_SKIP_PIXELS counts bits (section 3.6.3, applied to packing).
 *
 * Workload: one call per row gathered for a glReadPixels (pixels.c). */
#include "api/pixel_pack.h"

#include <string.h>

static void store_swapped(unsigned char *dst, const void *value, int size, int swap)
{
    const unsigned char *v = value;
    for (int k = 0; k < size; k++)
        dst[k] = v[swap ? size - 1 - k : k];
}

static void store_index(unsigned char *dst, GLenum type, unsigned s, int swap)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: *dst = (unsigned char)s; break;
    case GL_BYTE: *dst = (unsigned char)(s & 0x7Fu); break;
    case GL_UNSIGNED_SHORT: { GLushort v = (GLushort)s; store_swapped(dst, &v, 2, swap); break; }
    case GL_SHORT: { GLshort v = (GLshort)s; store_swapped(dst, &v, 2, swap); break; }
    case GL_UNSIGNED_INT: { GLuint v = s; store_swapped(dst, &v, 4, swap); break; }
    case GL_INT: { GLint v = (GLint)s; store_swapped(dst, &v, 4, swap); break; }
    default: { GLfloat v = (GLfloat)s; store_swapped(dst, &v, 4, swap); break; }
    }
}

/* A stencil value through the index arithmetic and S_TO_S (section 3.6.3), as the
 * final conversion takes it (masked by the caller's type). */
static unsigned transferred(const pgl_pack_source *src, uint8_t stencil)
{
    const pgl_pixel_state *t = src->transfer;
    if (!t)
        return stencil;
    int64_t v = stencil;
    if (t->index_shift > 0)
        v = t->index_shift < 32 ? v * ((int64_t)1 << t->index_shift) : 0;
    else if (t->index_shift < 0)
        v = t->index_shift > -63 ? v >> -t->index_shift : 0;
    v += t->index_offset;
    if (t->map_stencil && src->maps) {
        const int k = (int)(GL_PIXEL_MAP_S_TO_S - GL_PIXEL_MAP_I_TO_I);
        v = (int64_t)src->maps->map[k][(uint64_t)v & (uint64_t)(src->maps->size[k] - 1)];
    }
    return (unsigned)(uint64_t)v;
}

/* Bytes from one GL_BITMAP row to the next (section 3.6.3: a ceil(l / 8a)). */
static size_t bitmap_stride(const pgl_pixel_store *pack, GLsizei width)
{
    size_t length = pack->row_length > 0 ? (size_t)pack->row_length : (size_t)width;
    size_t align = pack->alignment > 0 ? (size_t)pack->alignment : 1;
    return (length + 8 * align - 1) / (8 * align) * align;
}

void pgl_pack_stencil(const pgl_pack_source *src, GLint x, GLint y, GLsizei width,
                      GLsizei height, GLenum type, const pgl_pixel_store *pack, void *dst)
{
    const int bitmap = type == GL_BITMAP;
    const int size = bitmap ? 0 : pgl_pack_type_size(type);
    if (!dst || !src->stencil || (!bitmap && size == 0) || width <= 0 || height <= 0)
        return;
    /* The part of the region inside the framebuffer, in 64 bits as pgl_pack_pixels. */
    int64_t i0 = x < 0 ? -(int64_t)x : 0, j0 = y < 0 ? -(int64_t)y : 0;
    int64_t i1 = (int64_t)width, j1 = (int64_t)height;
    if ((int64_t)x + i1 > src->width)
        i1 = (int64_t)src->width - x;
    if ((int64_t)y + j1 > src->height)
        j1 = (int64_t)src->height - y;
    if (i0 >= i1 || j0 >= j1)
        return;
    const int swap = pack->swap_bytes != GL_FALSE;
    const size_t stride = bitmap ? bitmap_stride(pack, width)
                                 : pgl_pack_row_stride(pack, width, 1, size);
    unsigned char *base = (unsigned char *)dst + (size_t)pack->skip_rows * stride;
    for (int64_t j = j0; j < j1; j++) {
        const uint8_t *row = src->stencil + (size_t)(y + j) * (size_t)src->width;
        unsigned char *out = base + (size_t)j * stride;
        for (int64_t i = i0; i < i1; i++) {
            if (bitmap) {
                const unsigned value = transferred(src, row[x + i]);
                const size_t bit = (size_t)pack->skip_pixels + (size_t)i;
                const unsigned in_byte = (unsigned)(bit % 8);
                const unsigned shift = pack->lsb_first ? in_byte : 7u - in_byte;
                unsigned char *b = out + bit / 8;
                *b = (unsigned char)((*b & ~(1u << shift)) | ((value & 1u) << shift));
            } else {
                store_index(out + ((size_t)pack->skip_pixels + (size_t)i) * (size_t)size, type,
                            transferred(src, row[x + i]), swap);
            }
        }
    }
}
