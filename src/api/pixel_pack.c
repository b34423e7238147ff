/* Packing framebuffer pixels into client memory (see pixel_pack.h).
 *
 * Component conversions follow GL 1.1 table 4.7 (unsigned: (2^b - 1) c, signed:
 * ((2^b - 1) c - 1) / 2); the rounding, which GL leaves open, is Mesa 22's, measured
 * against its glReadPixels for every 8-bit colour value and for 16- and 24-bit depth:
 *   - colour comes from 8-bit channels, so every integer type is exact bit arithmetic
 *     (replication for unsigned, the unsigned value halved for signed); GL_FLOAT is
 *     c * (1 / 255) in float;
 *   - luminance is R + G + B clamped to 1 (section 4.3.2); in 8-bit units for the
 *     integer types, in float for GL_FLOAT as Mesa sums it (Mesa's own GL_INT and
 *     GL_UNSIGNED_INT luminance overflows at 1.0; PGL gives the exact values instead);
 *   - depth goes through a float first, then Mesa's conversion macros, except
 *     GL_UNSIGNED_INT which replicates the stored bits (unless bytes are swapped);
 *   - under a pixel transfer that changes values (scale, bias, GL_MAP_COLOR; depth scale
 *     and bias) everything goes through floats, rounded to nearest into the type.
 * Client memory may be unaligned (GL_PACK_ALIGNMENT 1 with shorts), so every value is
 * stored with memcpy.
 *
 * Workload: one call per glReadPixels, at most 16384^2 pixels; the per-pixel switch on
 * format and type is cheap next to the frame that precedes a read. */
#include "api/pixel_pack.h"

#include <math.h>
#include <string.h>

int pgl_pack_format_components(GLenum format)
{
    switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT:
        return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: return 3;
    case GL_RGBA: return 4;
    default: return 0;
    }
}

int pgl_pack_type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
    }
}

size_t pgl_pack_row_stride(const pgl_pixel_store *pack, GLsizei width, int components,
                           int type_size)
{
    size_t length = pack->row_length > 0 ? (size_t)pack->row_length : (size_t)width;
    size_t bytes = length * (size_t)components * (size_t)type_size;
    size_t align = pack->alignment > 0 ? (size_t)pack->alignment : 1;
    /* GL 1.1 section 3.6.3: rows are padded to the alignment only when a component is
     * smaller than it. */
    if ((size_t)type_size >= align)
        return bytes;
    return (bytes + align - 1) / align * align;
}

/* Stores one component of type_size bytes, swapping its bytes when asked. */
static void store(unsigned char *dst, const void *value, int type_size, int swap)
{
    if (!swap || type_size == 1) {
        memcpy(dst, value, (size_t)type_size);
        return;
    }
    const unsigned char *v = value;
    for (int k = 0; k < type_size; k++)
        dst[k] = v[type_size - 1 - k];
}

/* An 8-bit colour component c (0..255 stands for 0..1) as type. */
static void store_color(unsigned char *dst, GLenum type, unsigned c, int swap)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: { GLubyte v = (GLubyte)c; store(dst, &v, 1, swap); break; }
    case GL_BYTE: { GLbyte v = (GLbyte)(c >> 1); store(dst, &v, 1, swap); break; }
    case GL_UNSIGNED_SHORT: { GLushort v = (GLushort)(c * 257u); store(dst, &v, 2, swap); break; }
    case GL_SHORT: { GLshort v = (GLshort)((c * 257u) >> 1); store(dst, &v, 2, swap); break; }
    case GL_UNSIGNED_INT: { GLuint v = c * 0x01010101u; store(dst, &v, 4, swap); break; }
    case GL_INT: { GLint v = (GLint)((c * 0x01010101u) >> 1); store(dst, &v, 4, swap); break; }
    default: { GLfloat v = (float)c * (1.0f / 255.0f); store(dst, &v, 4, swap); break; }
    }
}

/* A stored depth value as a float in [0, 1], computed as Mesa unpacks its depth
 * buffers (16 bits: a float reciprocal; wider: in double). */
static float depth_to_float(uint32_t z, uint32_t depth_max)
{
    if (depth_max <= 0xFFFFu)
        return (float)z * (1.0f / (float)depth_max);
    return (float)((double)z * (1.0 / (double)depth_max));
}

/* A stored depth value as a 32-bit unsigned normalized integer: its bits repeated
 * downwards, the exact (2^32 - 1) z / depth_max to within one unit. */
static uint32_t depth_to_uint(uint32_t z, uint32_t depth_max)
{
    int bits = 0;
    while (bits < 32 && (depth_max >> bits) != 0)
        bits++;
    if (bits == 0)
        return 0;
    uint64_t r = 0;
    int filled = 0;
    while (filled < 32) {
        r = (r << bits) | z;
        filled += bits;
    }
    return (uint32_t)(r >> (filled - 32));
}

static void store_depth(unsigned char *dst, GLenum type, uint32_t z, uint32_t depth_max,
                        int swap)
{
    float f = depth_to_float(z, depth_max);
    switch (type) {
    case GL_UNSIGNED_BYTE: { GLubyte v = (GLubyte)(GLint)(f * 255.0f); store(dst, &v, 1, swap); break; }
    case GL_BYTE: { GLbyte v = (GLbyte)(((GLint)(f * 255.0f) - 1) / 2); store(dst, &v, 1, swap); break; }
    case GL_UNSIGNED_SHORT: { GLushort v = (GLushort)lrintf(f * 65535.0f); store(dst, &v, 2, swap); break; }
    case GL_SHORT: { GLshort v = (GLshort)(((GLint)(f * 65535.0f) - 1) / 2); store(dst, &v, 2, swap); break; }
    case GL_UNSIGNED_INT: {
        /* Mesa copies the stored bits only on its unswapped path; with GL_PACK_SWAP_BYTES
         * it goes through the float, a few units lower. Both are within GL's rounding. */
        GLuint v = swap ? (GLuint)((double)f * 4294967295.0) : depth_to_uint(z, depth_max);
        store(dst, &v, 4, swap);
        break;
    }
    case GL_INT: { GLint v = (GLint)(2147483647.0 * (double)f); store(dst, &v, 4, swap); break; }
    default: store(dst, &f, 4, swap); break;
    }
}

const pgl_pixel_state *pgl_pack_transfer(const pgl_pixel_state *t, GLenum format)
{
    if (format == GL_DEPTH_COMPONENT)
        return t->depth_scale != 1.0f || t->depth_bias != 0.0f ? t : NULL;
    if (format == GL_STENCIL_INDEX)
        return t->index_shift != 0 || t->index_offset != 0 || t->map_stencil ? t : NULL;
    if (t->map_color)
        return t;
    for (int k = 0; k < 4; k++)
        if (t->scale[k] != 1.0f || t->bias[k] != 0.0f)
            return t;
    return NULL;
}

static float clamp01(float f)
{
    return f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;
}

/* A colour component in [0, 1] as type, rounded to nearest (Mesa's float packing). */
static void store_color_float(unsigned char *dst, GLenum type, float f, int swap)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: { GLubyte v = (GLubyte)lrintf(f * 255.0f); store(dst, &v, 1, swap); break; }
    case GL_BYTE: { GLbyte v = (GLbyte)lrintf(f * 127.0f); store(dst, &v, 1, swap); break; }
    case GL_UNSIGNED_SHORT: { GLushort v = (GLushort)lrintf(f * 65535.0f); store(dst, &v, 2, swap); break; }
    case GL_SHORT: { GLshort v = (GLshort)lrintf(f * 32767.0f); store(dst, &v, 2, swap); break; }
    case GL_UNSIGNED_INT: { GLuint v = (GLuint)llrint((double)f * 4294967295.0); store(dst, &v, 4, swap); break; }
    case GL_INT: { GLint v = (GLint)llrint((double)f * 2147483647.0); store(dst, &v, 4, swap); break; }
    default: store(dst, &f, 4, swap); break;
    }
}

/* One colour pixel through the pixel transfer (section 4.3.2): scale and bias, the
 * RGBA-to-RGBA maps under GL_MAP_COLOR, clamping, then format's components as type. */
static void pack_transferred(unsigned char *dst, const unsigned rgba[4], const pgl_pixel_state *t,
                             const pgl_pixel_maps_state *m, GLenum format, GLenum type, int size,
                             int swap)
{
    float c[4];
    for (int k = 0; k < 4; k++) {
        c[k] = (float)rgba[k] * (1.0f / 255.0f) * t->scale[k] + t->bias[k];
        if (t->map_color && m) {
            const int map = (int)(GL_PIXEL_MAP_R_TO_R - GL_PIXEL_MAP_I_TO_I) + k;
            c[k] = m->map[map][lrintf(clamp01(c[k]) * (float)(m->size[map] - 1))];
        }
        c[k] = clamp01(c[k]);
    }
    float v[4];
    int n = 0;
    switch (format) {
    case GL_RED: v[n++] = c[0]; break;
    case GL_GREEN: v[n++] = c[1]; break;
    case GL_BLUE: v[n++] = c[2]; break;
    case GL_ALPHA: v[n++] = c[3]; break;
    case GL_RGB: v[n++] = c[0]; v[n++] = c[1]; v[n++] = c[2]; break;
    case GL_RGBA: v[n++] = c[0]; v[n++] = c[1]; v[n++] = c[2]; v[n++] = c[3]; break;
    case GL_LUMINANCE: case GL_LUMINANCE_ALPHA:
        v[n++] = clamp01(c[0] + c[1] + c[2]);
        if (format == GL_LUMINANCE_ALPHA)
            v[n++] = c[3];
        break;
    default: return;
    }
    for (int k = 0; k < n; k++)
        store_color_float(dst + k * size, type, v[k], swap);
}

/* Writes one colour pixel (at px, its channels at off[0..3]) in format as type. */
static void pack_color_pixel(unsigned char *dst, const uint8_t *px, const uint8_t off[4],
                             int has_alpha, GLenum format, GLenum type, int size, int swap,
                             const pgl_pack_source *src)
{
    unsigned r = px[off[0]], g = px[off[1]], b = px[off[2]], a = has_alpha ? px[off[3]] : 255u;
    if (src->transfer) {
        const unsigned rgba[4] = {r, g, b, a};
        pack_transferred(dst, rgba, src->transfer, src->maps, format, type, size, swap);
        return;
    }
    unsigned c[4];
    int n = 0;
    switch (format) {
    case GL_RED: c[n++] = r; break;
    case GL_GREEN: c[n++] = g; break;
    case GL_BLUE: c[n++] = b; break;
    case GL_ALPHA: c[n++] = a; break;
    case GL_RGB: c[n++] = r; c[n++] = g; c[n++] = b; break;
    case GL_RGBA: c[n++] = r; c[n++] = g; c[n++] = b; c[n++] = a; break;
    case GL_LUMINANCE: case GL_LUMINANCE_ALPHA:
        if (type == GL_FLOAT) {
            /* Summed in float, as Mesa does; differs from the 8-bit sum in the last bit. */
            float l = (float)r * (1.0f / 255.0f) + (float)g * (1.0f / 255.0f) +
                      (float)b * (1.0f / 255.0f);
            if (l > 1.0f)
                l = 1.0f;
            store(dst, &l, 4, swap);
            if (format == GL_LUMINANCE_ALPHA)
                store_color(dst + 4, type, a, swap);
            return;
        }
        c[n++] = r + g + b > 255u ? 255u : r + g + b;
        if (format == GL_LUMINANCE_ALPHA)
            c[n++] = a;
        break;
    default: return;
    }
    for (int k = 0; k < n; k++)
        store_color(dst + k * size, type, c[k], swap);
}

void pgl_pack_pixels(const pgl_pack_source *src, GLint x, GLint y, GLsizei width,
                     GLsizei height, GLenum format, GLenum type,
                     const pgl_pixel_store *pack, void *dst)
{
    if (format == GL_STENCIL_INDEX) {
        pgl_pack_stencil(src, x, y, width, height, type, pack, dst);
        return;
    }
    int n = pgl_pack_format_components(format), size = pgl_pack_type_size(type);
    int depth = format == GL_DEPTH_COMPONENT;
    if (!dst || n == 0 || size == 0 || width <= 0 || height <= 0)
        return;
    if (depth ? !src->depth : !src->color)
        return;
    /* The part of the region inside the framebuffer, as offsets into the region. In
     * 64 bits: x + width may pass INT_MAX. */
    int64_t i0 = x < 0 ? -(int64_t)x : 0, j0 = y < 0 ? -(int64_t)y : 0;
    int64_t i1 = (int64_t)width, j1 = (int64_t)height;
    if ((int64_t)x + i1 > src->width)
        i1 = (int64_t)src->width - x;
    if ((int64_t)y + j1 > src->height)
        j1 = (int64_t)src->height - y;
    if (i0 >= i1 || j0 >= j1)
        return;

    size_t group = (size_t)n * (size_t)size;
    size_t stride = pgl_pack_row_stride(pack, width, n, size);
    unsigned char *base = (unsigned char *)dst + (size_t)pack->skip_rows * stride +
                          (size_t)pack->skip_pixels * group;
    int swap = pack->swap_bytes != GL_FALSE;
    static const uint8_t rgba_offset[4] = {0, 1, 2, 3};
    const int custom = src->color_bytes != 0;
    const size_t cbytes = custom ? (size_t)src->color_bytes : 4;
    const uint8_t *off = custom ? src->color_offset : rgba_offset;
    const size_t crow = custom ? src->color_row_bytes : (size_t)src->width * 4;
    for (int64_t j = j0; j < j1; j++) {
        size_t row = (size_t)(y + j) * (size_t)src->width;
        size_t stored = custom && src->color_top_first ? (size_t)(src->height - 1 - (y + j))
                                                       : (size_t)(y + j);
        const uint8_t *crow_px = depth ? NULL : src->color + stored * crow;
        unsigned char *out = base + (size_t)j * stride + (size_t)i0 * group;
        for (int64_t i = i0; i < i1; i++, out += group) {
            if (depth && src->transfer) {
                const pgl_pixel_state *t = src->transfer;
                const float f = depth_to_float(src->depth[row + (size_t)(x + i)], src->depth_max);
                store_color_float(out, type, clamp01(f * t->depth_scale + t->depth_bias), swap);
            } else if (depth) {
                store_depth(out, type, src->depth[row + (size_t)(x + i)], src->depth_max,
                            swap);
            }
            else
                pack_color_pixel(out, crow_px + cbytes * (size_t)(x + i), off,
                                 src->color_has_alpha, format, type, size, swap, src);
        }
    }
}
