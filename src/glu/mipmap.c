/* GLU 1.3's image functions (sections 3.1-3.2): gluScaleImage and the 1D/2D mipmap
 * builders, on top of the GL entry points like any GLU library: they read the pixel-store
 * state with glGetIntegerv, ask proxy textures what fits, and hand every level to
 * glTexImage1D/2D.
 *
 * The arithmetic is the SGI sample implementation's (Mesa's libGLU), reproduced for the
 * comparison with it, including its oddities: the "rough" widenings of signed types
 * (x516 for bytes, x2 for shorts), truncating box filters, pair averages that do not
 * round, a 2D shrink whose side columns drift one pixel a row and whose last box loses
 * its last row, byte swapping that only swaps on big-endian hosts in the 2D builder's
 * typed path, and, for the 1D builder
 * and GL_BITMAP images, levels handed to the GL as GL_UNSIGNED_SHORT. What a C
 * conversion leaves undefined (a float out of an integer type's range) is done as the
 * x86-64 instructions SGI's code compiles to do it. Reads the filters make past the end
 * of an image (weighted zero or nearly so) read zero here instead of stray memory.
 *
 * Workload: one pass over each level per call, allocation proportional to the image;
 * nothing here is on a per-frame path. */
#include "glu/mipmap.h"

#include <GL/glu.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pgl_visibility.h"

int pgl_glu_format_components(GLenum format)
{
    switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT:
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
        return 1;
    case GL_LUMINANCE_ALPHA:
        return 2;
    case GL_RGB:
        return 3;
    case GL_RGBA:
        return 4;
    default:
        return 0;
    }
}

int pgl_glu_type_bytes(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE:
        return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT:
        return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT:
        return 4;
    default:
        return 0;
    }
}

bool pgl_glu_legal_type(GLenum type)
{
    return type == GL_BITMAP || pgl_glu_type_bytes(type) != 0;
}

bool pgl_glu_is_index_format(GLenum format)
{
    return format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX;
}

int pgl_glu_nearest_power(unsigned value)
{
    if (value == 0)
        return 0;
    unsigned long long power = 1;
    while (value != 1 && value != 3) {
        value >>= 1;
        power *= 2;
    }
    if (value == 3)
        power *= 4;
    return power > 1u << 30 ? 1 << 30 : (int)power; /* beyond any texture size anyway */
}

int pgl_glu_log2_exact(unsigned value)
{
    if (value == 0 || (value & (value - 1)) != 0)
        return -1;
    int log = 0;
    while (value > 1) {
        value >>= 1;
        log++;
    }
    return log;
}

static size_t pad_to(size_t bytes, GLint alignment)
{
    const size_t a = alignment > 0 ? (size_t)alignment : 1;
    return bytes % a ? bytes + a - bytes % a : bytes;
}

size_t pgl_glu_row_stride(const pgl_glu_store *store, int width, GLenum format, GLenum type)
{
    const size_t groups = store->row_length > 0 ? (size_t)store->row_length : (size_t)width;
    const size_t components = (size_t)pgl_glu_format_components(format);
    if (type == GL_BITMAP)
        return pad_to((groups * components + 7) / 8, store->alignment);
    return pad_to(groups * components * (size_t)pgl_glu_type_bytes(type), store->alignment);
}

/* --- Conversions as SGI's compiled code performs them ------------------------------- */

/* cvttsd2si: truncation toward zero, the "integer indefinite" INT32_MIN when out of range. */
static int32_t truncate_i32(double v)
{
    if (!(v > -2147483649.0 && v < 2147483648.0))
        return INT32_MIN;
    return (int32_t)v;
}

/* A float stored to a 32-bit unsigned goes through the 64-bit truncation. */
static uint32_t truncate_u32(double v)
{
    if (!(v > -9223372036854775808.0 && v < 9223372036854775808.0))
        return 0;
    return (uint32_t)(uint64_t)(int64_t)v;
}

/* The bytes of one element as a native-order integer, after the optional swap. */
static uint32_t load_bits(const unsigned char *p, int bytes, bool swap)
{
    unsigned char b[4] = { 0 };
    for (int i = 0; i < bytes; i++)
        b[i] = swap ? p[bytes - 1 - i] : p[i];
    if (bytes == 1)
        return b[0];
    if (bytes == 2) {
        uint16_t v;
        memcpy(&v, b, 2);
        return v;
    }
    uint32_t v;
    memcpy(&v, b, 4);
    return v;
}

static void store_bits(unsigned char *p, int bytes, bool swap, uint32_t bits)
{
    unsigned char b[4];
    if (bytes == 1) {
        b[0] = (unsigned char)bits;
    } else if (bytes == 2) {
        const uint16_t v = (uint16_t)bits;
        memcpy(b, &v, 2);
    } else {
        memcpy(b, &bits, 4);
    }
    for (int i = 0; i < bytes; i++)
        p[i] = swap ? b[bytes - 1 - i] : b[i];
}

static float bits_as_float(uint32_t bits)
{
    float f;
    memcpy(&f, &bits, 4);
    return f;
}

static uint32_t float_as_bits(float f)
{
    uint32_t bits;
    memcpy(&bits, &f, 4);
    return bits;
}

/* An element of a typed image. SGI's "swapped" reads there assemble the bytes
 * little-endian, a swap on the big-endian machines it was written for and none on x86. */
static uint32_t load_typed_bits(const unsigned char *p, int bytes, bool swap)
{
    if (!swap)
        return load_bits(p, bytes, false);
    uint32_t v = 0;
    for (int i = bytes - 1; i >= 0; i--)
        v = v << 8 | p[i];
    return v;
}

/* The value of one element of a typed image. */
static double element_value(const unsigned char *p, GLenum type, bool swap)
{
    const uint32_t bits = load_typed_bits(p, pgl_glu_type_bytes(type), swap);
    switch (type) {
    case GL_UNSIGNED_BYTE: return bits;
    case GL_BYTE: return (int8_t)bits;
    case GL_UNSIGNED_SHORT: return bits;
    case GL_SHORT: return (int16_t)bits;
    case GL_UNSIGNED_INT: return bits;
    case GL_INT: return (int32_t)bits;
    default: return bits_as_float(bits);
    }
}

/* Stores v as C's assignment to `type` does on x86-64 (unswapped: SGI's scratch images). */
static void store_element(unsigned char *p, GLenum type, double v)
{
    const int bytes = pgl_glu_type_bytes(type);
    uint32_t bits;
    switch (type) {
    case GL_UNSIGNED_INT: bits = truncate_u32(v); break;
    case GL_FLOAT: bits = float_as_bits((float)v); break;
    default: bits = (uint32_t)truncate_i32(v); break;
    }
    store_bits(p, bytes, false, bits);
}

/* --- 16-bit components: gluScaleImage, the 1D builder, bitmaps ---------------------- */

void pgl_glu_unpack16(const pgl_glu_store *store, int width, int height, GLenum format,
                      GLenum type, const void *src, GLushort *out)
{
    const int components = pgl_glu_format_components(format);
    const bool index = pgl_glu_is_index_format(format);
    const size_t row = pgl_glu_row_stride(store, width, format, type);
    const unsigned char *base = src;
    const size_t per_row = (size_t)width * (size_t)components;

    if (type == GL_BITMAP) {
        base += (size_t)store->skip_rows * row + (size_t)store->skip_pixels * components / 8;
        for (int i = 0; i < height; i++) {
            const unsigned char *byte = base + (size_t)i * row;
            int bit = (store->skip_pixels * components) % 8;
            for (size_t j = 0; j < per_row; j++) {
                const int mask = store->lsb_first ? 1 << bit : 1 << (7 - bit);
                *out++ = (*byte & mask) ? (index ? 1 : 65535) : 0;
                if (++bit == 8) {
                    bit = 0;
                    byte++;
                }
            }
        }
        return;
    }
    const int bytes = pgl_glu_type_bytes(type);
    const bool swap = store->swap_bytes && bytes > 1;
    base += (size_t)store->skip_rows * row + (size_t)store->skip_pixels * components * bytes;
    for (int i = 0; i < height; i++) {
        const unsigned char *p = base + (size_t)i * row;
        for (size_t j = 0; j < per_row; j++, p += bytes) {
            const uint32_t bits = load_bits(p, bytes, swap);
            uint32_t wide;
            switch (type) {
            case GL_UNSIGNED_BYTE: wide = index ? bits : bits * 257; break;
            case GL_BYTE: wide = (uint32_t)(index ? (int8_t)bits : (int8_t)bits * 516); break;
            case GL_UNSIGNED_SHORT: wide = bits; break;
            case GL_SHORT: wide = (uint32_t)(index ? (int16_t)bits : (int16_t)bits * 2); break;
            case GL_UNSIGNED_INT: wide = index ? bits : bits >> 16; break;
            case GL_INT:
                /* arithmetic shift of a negative value, as the compiler does it */
                wide = index ? bits : (uint32_t)((int32_t)bits < 0 ? ~(~bits >> 15) : bits >> 15);
                break;
            default: {
                const float f = bits_as_float(bits);
                wide = (uint32_t)truncate_i32(index ? f : 65535 * f);
                break;
            }
            }
            *out++ = (GLushort)wide;
        }
    }
}

void pgl_glu_pack16(const pgl_glu_store *store, int width, int height, GLenum format,
                    GLenum type, const GLushort *in, void *dst)
{
    const int components = pgl_glu_format_components(format);
    const bool index = pgl_glu_is_index_format(format);
    const size_t row = pgl_glu_row_stride(store, width, format, type);
    unsigned char *base = dst;
    const size_t per_row = (size_t)width * (size_t)components;

    if (type == GL_BITMAP) {
        base += (size_t)store->skip_rows * row + (size_t)store->skip_pixels * components / 8;
        for (int i = 0; i < height; i++) {
            unsigned char *byte = base + (size_t)i * row;
            int bit = (store->skip_pixels * components) % 8;
            for (size_t j = 0; j < per_row; j++) {
                const GLushort v = *in++;
                const bool set = index ? (v & 1) : v > 32767;
                const unsigned char mask =
                    (unsigned char)(store->lsb_first ? 1 << bit : 1 << (7 - bit));
                *byte = set ? (unsigned char)(*byte | mask) : (unsigned char)(*byte & ~mask);
                if (++bit == 8) {
                    bit = 0;
                    byte++;
                }
            }
        }
        return;
    }
    const int bytes = pgl_glu_type_bytes(type);
    const bool swap = store->swap_bytes && bytes > 1;
    base += (size_t)store->skip_rows * row + (size_t)store->skip_pixels * components * bytes;
    for (int i = 0; i < height; i++) {
        unsigned char *p = base + (size_t)i * row;
        for (size_t j = 0; j < per_row; j++, p += bytes) {
            const uint32_t v = *in++;
            uint32_t bits;
            switch (type) {
            case GL_UNSIGNED_BYTE: bits = index ? v : v >> 8; break;
            case GL_BYTE: bits = index ? v : v >> 9; break;
            case GL_UNSIGNED_SHORT: bits = v; break;
            case GL_SHORT: bits = index ? v : v >> 1; break;
            case GL_UNSIGNED_INT: bits = index ? v : v * 65537u; break;
            case GL_INT: bits = index ? v : v * 65537u / 2; break;
            default: bits = float_as_bits(index ? (float)v : v / 65535.0f); break;
            }
            store_bits(p, bytes, swap, bits);
        }
    }
}

static void halve16(int components, int width, int height, const GLushort *in, GLushort *out)
{
    const size_t row = (size_t)width * (size_t)components;
    for (int i = 0; i < height / 2; i++) {
        const GLushort *t = in + 2 * (size_t)i * row;
        for (int j = 0; j < width / 2; j++, t += components) {
            for (int k = 0; k < components; k++, t++)
                *out++ = (GLushort)((t[0] + t[components] + t[row] + t[row + components] + 2) / 4);
        }
    }
}

void pgl_glu_scale16(int components, int width_in, int height_in, const GLushort *in,
                     int width_out, int height_out, GLushort *out)
{
    if (width_in == width_out * 2 && height_in == height_out * 2) {
        halve16(components, width_in, height_in, in, out);
        return;
    }
    /* Each output pixel averages the input box it covers (at least one input pixel wide
     * when enlarging), weighting the pixels the box cuts by the part inside it. */
    const float conv_y = (float)height_in / height_out, conv_x = (float)width_in / width_out;
    const float half_y = conv_y / 2, half_x = conv_x / 2;
    for (int i = 0; i < height_out; i++) {
        const float cy = (float)(conv_y * (i + 0.5));
        const float low_y = height_in > height_out ? cy - half_y : (float)(cy - 0.5);
        const float high_y = height_in > height_out ? cy + half_y : (float)(cy + 0.5);
        for (int j = 0; j < width_out; j++) {
            const float cx = (float)(conv_x * (j + 0.5));
            const float low_x = width_in > width_out ? cx - half_x : (float)(cx - 0.5);
            const float high_x = width_in > width_out ? cx + half_x : (float)(cx + 0.5);
            float totals[4] = { 0, 0, 0, 0 }, area = 0;
            float y = low_y;
            int y_int = (int)floor(y);
            while (y < high_y) {
                const int y_index = (y_int + height_in) % height_in;
                const float y_part = high_y < y_int + 1 ? high_y - y : y_int + 1 - y;
                float x = low_x;
                int x_int = (int)floor(x);
                while (x < high_x) {
                    const int x_index = (x_int + width_in) % width_in;
                    const float x_part = high_x < x_int + 1 ? high_x - x : x_int + 1 - x;
                    const float part = x_part * y_part;
                    area += part;
                    const GLushort *p =
                        in + ((size_t)y_index * (size_t)width_in + (size_t)x_index) * components;
                    for (int k = 0; k < components; k++)
                        totals[k] += p[k] * part;
                    x_int++;
                    x = (float)x_int;
                }
                y_int++;
                y = (float)y_int;
            }
            for (int k = 0; k < components; k++)
                *out++ = (GLushort)truncate_i32((totals[k] + 0.5) / area);
        }
    }
}

/* --- Typed images: the 2D builder ------------------------------------------------- */

/* Averages of two and of four elements, per type, as SGI computes them. */
static double average2(GLenum type, const unsigned char *a, const unsigned char *b, bool swap)
{
    const int bytes = pgl_glu_type_bytes(type);
    switch (type) {
    case GL_UNSIGNED_INT:
        return (element_value(a, type, swap) + element_value(b, type, swap)) / 2.0;
    case GL_INT: /* read as unsigned, summed in float */
        return ((float)load_typed_bits(a, bytes, swap) + (float)load_typed_bits(b, bytes, swap)) /
               2.0;
    case GL_FLOAT:
        if (swap) /* the swapped bits are taken as an integer's value, not reinterpreted */
            return ((float)load_typed_bits(a, bytes, true) +
                    (float)load_typed_bits(b, bytes, true)) / 2.0;
        return ((float)element_value(a, type, false) + (float)element_value(b, type, false)) /
               2.0;
    default:
        return (double)(((int)element_value(a, type, swap) + (int)element_value(b, type, swap)) /
                        2);
    }
}

static double average4(GLenum type, const unsigned char *a, const unsigned char *b,
                       const unsigned char *c, const unsigned char *d, bool swap)
{
    switch (type) {
    case GL_UNSIGNED_INT:
        return (element_value(a, type, swap) + element_value(b, type, swap) +
                element_value(c, type, swap) + element_value(d, type, swap)) / 4 + 0.5;
    case GL_INT:
        return ((float)element_value(a, type, swap) + (float)element_value(b, type, swap) +
                (float)element_value(c, type, swap) + (float)element_value(d, type, swap)) / 4 +
               0.5;
    case GL_FLOAT:
        return ((float)element_value(a, type, swap) + (float)element_value(b, type, swap) +
                (float)element_value(c, type, swap) + (float)element_value(d, type, swap)) / 4;
    default:
        return (double)(((int)element_value(a, type, swap) + (int)element_value(b, type, swap) +
                         (int)element_value(c, type, swap) + (int)element_value(d, type, swap) +
                         2) / 4);
    }
}

void pgl_glu_halve_typed(const pgl_glu_typed *in, void *out)
{
    const int bytes = pgl_glu_type_bytes(in->type);
    const size_t group = (size_t)bytes * (size_t)in->components;
    const unsigned char *src = in->data;
    unsigned char *dst = out;

    if (in->width == 1 || in->height == 1) {
        /* one row or one column: pairs along it */
        const bool row = in->height == 1;
        const int pairs = row ? in->width / 2 : in->height / 2;
        const size_t step = row ? group : in->row_bytes;
        for (int i = 0; i < pairs; i++) {
            const unsigned char *p = src + 2 * (size_t)i * step;
            for (int k = 0; k < in->components; k++, p += bytes, dst += bytes)
                store_element(dst, in->type, average2(in->type, p, p + step, in->swap_bytes));
        }
        return;
    }
    for (int i = 0; i < in->height / 2; i++) {
        for (int j = 0; j < in->width / 2; j++) {
            const unsigned char *p = src + 2 * (size_t)i * in->row_bytes + 2 * (size_t)j * group;
            for (int k = 0; k < in->components; k++, p += bytes, dst += bytes) {
                const double v = average4(in->type, p, p + group, p + in->row_bytes,
                                          p + in->row_bytes + group, in->swap_bytes);
                store_element(dst, in->type, v);
            }
        }
    }
}

/* One element of a typed image at a byte offset, zero outside the image's bytes. */
static float typed_sample(const pgl_glu_typed *in, size_t extent, ptrdiff_t offset)
{
    const int bytes = pgl_glu_type_bytes(in->type);
    if (offset < 0 || (size_t)offset + (size_t)bytes > extent)
        return 0;
    return (float)element_value((const unsigned char *)in->data + offset, in->type,
                                in->swap_bytes);
}

void pgl_glu_scale_typed(const pgl_glu_typed *in, int width_out, int height_out, void *out)
{
    if (in->width == width_out * 2 && in->height == height_out * 2) {
        pgl_glu_halve_typed(in, out);
        return;
    }
    const int bytes = pgl_glu_type_bytes(in->type);
    const ptrdiff_t group = (ptrdiff_t)bytes * in->components;
    const ptrdiff_t row = (ptrdiff_t)in->row_bytes;
    const size_t extent = (size_t)(in->height - 1) * in->row_bytes + (size_t)in->width * group;
    unsigned char *dst = out;

    /* The box of output pixel (j, i) runs from (low_x, low_y) to (high_x, high_y) in input
     * pixels, each edge kept as a whole pixel plus a fraction and stepped by the scale
     * factor (so the fractions accumulate float error as SGI's do). Edge pixels weigh
     * the fraction of them inside the box, inner ones 1. */
    const float conv_y = (float)in->height / height_out, conv_x = (float)in->width / width_out;
    const int conv_y_int = (int)floor(conv_y), conv_x_int = (int)floor(conv_x);
    const float conv_y_frac = conv_y - conv_y_int, conv_x_frac = conv_x - conv_x_int;
    const float area = conv_x * conv_y;

    int low_y_int = 0, high_y_int = conv_y_int;
    float low_y_frac = 0, high_y_frac = conv_y_frac;
    for (int i = 0; i < height_out; i++) {
        if (high_y_int >= in->height)
            high_y_int = in->height - 1;
        int low_x_int = 0, high_x_int = conv_x_int;
        float low_x_frac = 0, high_x_frac = conv_x_frac;
        for (int j = 0; j < width_out; j++) {
            float totals[4] = { 0, 0, 0, 0 };
            const ptrdiff_t x0 = low_x_int * group;
            const ptrdiff_t first_row = x0 + low_y_int * row;
#define SAMPLE(off, k) typed_sample(in, extent, (off) + (ptrdiff_t)(k) * bytes)
            if (high_y_int > low_y_int && high_x_int > low_x_int) {
                /* first row, last row, then the side columns between them */
                const float top = 1 - low_y_frac, bottom = high_y_frac;
                const float rows_part[2] = { top, bottom };
                const ptrdiff_t rows_at[2] = { first_row, x0 + high_y_int * row };
                for (int r = 0; r < 2; r++) {
                    ptrdiff_t at = rows_at[r];
                    for (int k = 0; k < in->components; k++)
                        totals[k] += SAMPLE(at, k) * (rows_part[r] * (1 - low_x_frac));
                    for (int l = low_x_int + 1; l < high_x_int; l++) {
                        at += group;
                        for (int k = 0; k < in->components; k++)
                            totals[k] += SAMPLE(at, k) * rows_part[r];
                    }
                    at += group;
                    for (int k = 0; k < in->components; k++)
                        totals[k] += SAMPLE(at, k) * (rows_part[r] * high_x_frac);
                }
                /* SGI's side-column walk moves one pixel right each row as well as down */
                ptrdiff_t left = first_row;
                ptrdiff_t right = first_row + (high_x_int - low_x_int) * group;
                for (int m = low_y_int + 1; m < high_y_int; m++) {
                    left += row;
                    right += row;
                    for (int k = 0; k < in->components; k++, left += bytes, right += bytes)
                        totals[k] += SAMPLE(left, 0) * (1 - low_x_frac) +
                                     SAMPLE(right, 0) * high_x_frac;
                }
            } else if (high_y_int > low_y_int) {
                /* one column */
                const float x_part = high_x_frac - low_x_frac;
                ptrdiff_t at = first_row;
                for (int k = 0; k < in->components; k++)
                    totals[k] += SAMPLE(at, k) * ((1 - low_y_frac) * x_part);
                for (int m = low_y_int + 1; m < high_y_int; m++) {
                    at += row;
                    for (int k = 0; k < in->components; k++)
                        totals[k] += SAMPLE(at, k) * x_part;
                }
                at += row;
                for (int k = 0; k < in->components; k++)
                    totals[k] += SAMPLE(at, k) * (x_part * high_y_frac);
            } else if (high_x_int > low_x_int) {
                /* one row */
                const float y_part = high_y_frac - low_y_frac;
                ptrdiff_t at = first_row;
                for (int k = 0; k < in->components; k++)
                    totals[k] += SAMPLE(at, k) * ((1 - low_x_frac) * y_part);
                for (int l = low_x_int + 1; l < high_x_int; l++) {
                    at += group;
                    for (int k = 0; k < in->components; k++)
                        totals[k] += SAMPLE(at, k) * y_part;
                }
                at += group;
                for (int k = 0; k < in->components; k++)
                    totals[k] += SAMPLE(at, k) * (y_part * high_x_frac);
            } else {
                const float part = (high_y_frac - low_y_frac) * (high_x_frac - low_x_frac);
                for (int k = 0; k < in->components; k++)
                    totals[k] += SAMPLE(first_row, k) * part;
            }
            /* the inner pixels, weight 1 */
            for (int m = low_y_int + 1; m < high_y_int; m++) {
                ptrdiff_t at = x0 + group + m * row;
                for (int l = low_x_int + 1; l < high_x_int; l++, at += group)
                    for (int k = 0; k < in->components; k++)
                        totals[k] += SAMPLE(at, k);
            }
#undef SAMPLE
            for (int k = 0; k < in->components; k++, dst += bytes) {
                const float v = totals[k] / area;
                if (in->type == GL_UNSIGNED_INT && v >= (float)UINT_MAX)
                    store_element(dst, in->type, UINT_MAX);
                else
                    store_element(dst, in->type, v);
            }
            low_x_int = high_x_int;
            low_x_frac = high_x_frac;
            high_x_int += conv_x_int;
            high_x_frac += conv_x_frac;
            if (high_x_frac > 1) {
                high_x_frac -= 1.0f;
                high_x_int++;
            }
        }
        low_y_int = high_y_int;
        low_y_frac = high_y_frac;
        high_y_int += conv_y_int;
        high_y_frac += conv_y_frac;
        if (high_y_frac > 1) {
            high_y_frac -= 1.0f;
            high_y_int++;
        }
    }
}

/* --- The entry points --------------------------------------------------------------- */

static void read_store(pgl_glu_store *s, bool pack)
{
    /* the GL's initial modes stand when there is no context to ask */
    *s = (pgl_glu_store){ .alignment = 4 };
    glGetIntegerv(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, &s->alignment);
    glGetIntegerv(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, &s->row_length);
    glGetIntegerv(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, &s->skip_rows);
    glGetIntegerv(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, &s->skip_pixels);
    glGetIntegerv(pack ? GL_PACK_LSB_FIRST : GL_UNPACK_LSB_FIRST, &s->lsb_first);
    glGetIntegerv(pack ? GL_PACK_SWAP_BYTES : GL_UNPACK_SWAP_BYTES, &s->swap_bytes);
}

/* The levels GLU makes itself are handed over tightly packed; the caller's unpack modes
 * are put back afterwards. */
static void set_tight_unpack(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
}

static void restore_unpack(const pgl_glu_store *s)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, s->alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, s->row_length);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, s->skip_rows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, s->skip_pixels);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, s->swap_bytes);
}

/* Bytes of a tightly packed image, 0 when it would not fit in memory anyway. */
static size_t image_bytes(int width, int height, int components, int element_bytes)
{
    const double bytes = (double)width * height * components * element_bytes;
    return bytes > (double)(SIZE_MAX / 4) ? 0 : (size_t)bytes;
}

static bool legal_format(GLenum format)
{
    return pgl_glu_format_components(format) != 0;
}

/* Format and type checks shared by the builders; 0 when both are usable. */
static GLint check_mipmap_args(GLenum format, GLenum type)
{
    if (!legal_format(format) || !pgl_glu_legal_type(type) || format == GL_STENCIL_INDEX)
        return GLU_INVALID_ENUM;
    return 0;
}

static bool legal_levels(GLint level, GLint base, GLint max, GLint total)
{
    return !(base < 0 || base < level || max < base || total < max);
}

/* The level-0 size the builders scale to: SGI's power of two, halved while the proxy
 * texture of level 1 at half that size reports it does not fit; if even 1x1 does not,
 * the powers clamped to GL_MAX_TEXTURE_SIZE. */
static void closest_fit(GLenum target, GLint width, GLint height, GLint internal,
                        GLenum format, GLenum type, GLint *fit_width, GLint *fit_height)
{
    GLint w = pgl_glu_nearest_power((unsigned)width), h = pgl_glu_nearest_power((unsigned)height);
    const bool two_d = target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D;
    const GLenum proxy = two_d ? GL_PROXY_TEXTURE_2D : GL_PROXY_TEXTURE_1D;
    for (;;) {
        const GLint w1 = w > 1 ? w / 2 : w, h1 = h > 1 ? h / 2 : h;
        if (two_d)
            glTexImage2D(proxy, 1, internal, w1, h1, 0, format, type, NULL);
        else
            glTexImage1D(proxy, 1, internal, w1, 0, format, type, NULL);
        GLint fits = 0;
        glGetTexLevelParameteriv(proxy, 1, GL_TEXTURE_WIDTH, &fits);
        if (fits != 0) {
            *fit_width = w;
            *fit_height = h;
            return;
        }
        if (w == 1 && h == 1)
            break;
        w = w1;
        h = h1;
    }
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    w = pgl_glu_nearest_power((unsigned)width);
    h = pgl_glu_nearest_power((unsigned)height);
    if (max < 1) /* the GL did not answer: no limit to clamp to */
        max = INT_MAX;
    *fit_width = w > max ? max : w;
    *fit_height = h > max ? max : h;
}

PGL_API GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn,
                                       const void *dataIn, GLsizei wOut, GLsizei hOut,
                                       GLenum typeOut, GLvoid *dataOut)
{
    if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0)
        return 0;
    if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0)
        return GLU_INVALID_VALUE;
    if (!legal_format(format) || !pgl_glu_legal_type(typeIn) || !pgl_glu_legal_type(typeOut))
        return GLU_INVALID_ENUM;
    if (!dataIn || !dataOut) /* SGI's GLU would crash; nothing to read or write */
        return GLU_INVALID_VALUE;
    const int components = pgl_glu_format_components(format);
    const size_t in_bytes = image_bytes(wIn, hIn, components, 2);
    const size_t out_bytes = image_bytes(wOut, hOut, components, 2);
    GLushort *before = in_bytes ? malloc(in_bytes) : NULL;
    GLushort *after = out_bytes ? malloc(out_bytes) : NULL;
    if (!before || !after) {
        free(before);
        free(after);
        return GLU_OUT_OF_MEMORY;
    }
    pgl_glu_store unpack, pack;
    read_store(&unpack, false);
    read_store(&pack, true);
    pgl_glu_unpack16(&unpack, wIn, hIn, format, typeIn, dataIn, before);
    pgl_glu_scale16(components, wIn, hIn, before, wOut, hOut, after);
    pgl_glu_pack16(&pack, wOut, hOut, format, typeOut, after, dataOut);
    free(before);
    free(after);
    return 0;
}

/* The 16-bit builder (1D images, and 2D GL_BITMAP ones): the image widened once, each
 * level box-filtered from the previous one and handed over as GL_UNSIGNED_SHORT. */
static GLint build_from16(bool two_d, GLenum target, GLint internal, GLint width, GLint height,
                          GLint fit_width, GLint fit_height, GLenum format, GLenum type,
                          GLint first_level, GLint last_level, GLint base, GLint max,
                          const void *data)
{
    const int components = pgl_glu_format_components(format);
    const size_t bytes = image_bytes(width, height, components, 2);
    const size_t fit_bytes = image_bytes(fit_width, fit_height, components, 2);
    GLushort *image = bytes ? malloc(bytes) : NULL;
    GLushort *other = fit_bytes ? malloc(fit_bytes) : NULL;
    if (!image || !other) {
        free(image);
        free(other);
        return GLU_OUT_OF_MEMORY;
    }
    pgl_glu_store unpack;
    read_store(&unpack, false);
    pgl_glu_unpack16(&unpack, width, height, format, type, data, image);
    set_tight_unpack();
    GLint w = width, h = height, want_w = fit_width, want_h = fit_height;
    for (GLint level = first_level; level <= last_level; level++) {
        if (w != want_w || h != want_h) {
            pgl_glu_scale16(components, w, h, image, want_w, want_h, other);
            GLushort *t = image;
            image = other;
            other = t;
            w = want_w;
            h = want_h;
        }
        if (base <= level && level <= max) {
            if (two_d)
                glTexImage2D(target, level, internal, w, h, 0, format, GL_UNSIGNED_SHORT, image);
            else
                glTexImage1D(target, level, internal, w, 0, format, GL_UNSIGNED_SHORT, image);
        }
        if (want_w > 1)
            want_w /= 2;
        if (want_h > 1)
            want_h /= 2;
    }
    restore_unpack(&unpack);
    free(image);
    free(other);
    return 0;
}

static GLint build1d_core(GLenum target, GLint internal, GLint width, GLint fit_width,
                          GLenum format, GLenum type, GLint level, GLint base, GLint max,
                          const void *data)
{
    const GLint last = pgl_glu_log2_exact((unsigned)fit_width) + level;
    return build_from16(false, target, internal, width, 1, fit_width, 1, format, type, level,
                        last, base, max, data);
}

static GLint max_log2(GLint w, GLint h)
{
    const int a = pgl_glu_log2_exact((unsigned)w), b = pgl_glu_log2_exact((unsigned)h);
    return a > b ? a : b;
}

static GLint build2d_core(GLenum target, GLint internal, GLint width, GLint height,
                          GLint fit_width, GLint fit_height, GLenum format, GLenum type,
                          GLint first_level, GLint base, GLint max, const void *data)
{
    if (type == GL_BITMAP) {
        /* SGI's bitmap path fits the size itself and always builds from level 0 */
        GLint fw, fh;
        closest_fit(target, width, height, internal, format, type, &fw, &fh);
        return build_from16(true, target, internal, width, height, fw, fh, format, type, 0,
                            max_log2(fw, fh), 0, INT_MAX, data);
    }
    const GLint last = max_log2(fit_width, fit_height) + first_level;
    pgl_glu_store unpack;
    read_store(&unpack, false);
    const int components = pgl_glu_format_components(format);
    const int bytes = pgl_glu_type_bytes(type);
    const size_t row = pgl_glu_row_stride(&unpack, width, format, type);
    pgl_glu_typed user = {
        .data = (const unsigned char *)data + (size_t)unpack.skip_rows * row +
                (size_t)unpack.skip_pixels * components * bytes,
        .width = width, .height = height, .components = components, .type = type,
        .row_bytes = row, .swap_bytes = unpack.swap_bytes && bytes > 1,
    };
    const bool as_given = width == fit_width && height == fit_height;
    GLint level = first_level;
    if (as_given && base <= level && level <= max) {
        /* The GL unpacks the caller's image itself, from where its skips lead (as SGI's
         * GLU passes it: Mesa's GL mishandles skips when it also swaps bytes). */
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glTexImage2D(target, level, internal, width, height, 0, format, type, user.data);
        restore_unpack(&unpack);
    }
    if (as_given && level == last)
        return 0;

    GLint w = as_given ? (width > 1 ? width / 2 : 1) : fit_width;
    GLint h = as_given ? (height > 1 ? height / 2 : 1) : fit_height;
    const size_t level_bytes = image_bytes(w, h, components, bytes);
    const size_t next_bytes = image_bytes(w > 1 ? w / 2 : 1, h > 1 ? h / 2 : 1, components, bytes);
    unsigned char *image = level_bytes ? malloc(level_bytes) : NULL;
    unsigned char *other = next_bytes ? malloc(next_bytes) : NULL;
    if (!image || !other) {
        free(image);
        free(other);
        return GLU_OUT_OF_MEMORY;
    }
    if (as_given) {
        pgl_glu_halve_typed(&user, image);
        level++;
    } else {
        pgl_glu_scale_typed(&user, w, h, image);
    }
    set_tight_unpack();
    for (;; level++) {
        if (base <= level && level <= max)
            glTexImage2D(target, level, internal, w, h, 0, format, type, image);
        if (level >= last)
            break;
        const pgl_glu_typed current = {
            .data = image, .width = w, .height = h, .components = components, .type = type,
            .row_bytes = (size_t)w * components * bytes, .swap_bytes = false,
        };
        pgl_glu_halve_typed(&current, other);
        unsigned char *t = image;
        image = other;
        other = t;
        if (w > 1)
            w /= 2;
        if (h > 1)
            h /= 2;
    }
    restore_unpack(&unpack);
    free(image);
    free(other);
    return 0;
}

PGL_API GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat,
                                                GLsizei width, GLenum format, GLenum type,
                                                GLint level, GLint base, GLint max,
                                                const void *data)
{
    const GLint rc = check_mipmap_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1)
        return GLU_INVALID_VALUE;
    const GLint levels = pgl_glu_log2_exact((unsigned)width) + level;
    if (!legal_levels(level, base, max, levels) || !data)
        return GLU_INVALID_VALUE;
    return build1d_core(target, internalFormat, width, width, format, type, level, base, max,
                        data);
}

PGL_API GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                           GLenum format, GLenum type, const void *data)
{
    const GLint rc = check_mipmap_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1 || !data)
        return GLU_INVALID_VALUE;
    GLint fit_width, unused;
    closest_fit(target, width, 1, internalFormat, format, type, &fit_width, &unused);
    return build1d_core(target, internalFormat, width, fit_width, format, type, 0, 0,
                        pgl_glu_log2_exact((unsigned)fit_width), data);
}

PGL_API GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat,
                                                GLsizei width, GLsizei height, GLenum format,
                                                GLenum type, GLint level, GLint base,
                                                GLint max, const void *data)
{
    const GLint rc = check_mipmap_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1 || height < 1)
        return GLU_INVALID_VALUE;
    const int lw = pgl_glu_log2_exact((unsigned)width), lh = pgl_glu_log2_exact((unsigned)height);
    const GLint levels = (lw > lh ? lw : lh) + level;
    if (!legal_levels(level, base, max, levels) || !data)
        return GLU_INVALID_VALUE;
    return build2d_core(target, internalFormat, width, height, width, height, format, type,
                        level, base, max, data);
}

PGL_API GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                           GLsizei height, GLenum format, GLenum type,
                                           const void *data)
{
    const GLint rc = check_mipmap_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1 || height < 1 || !data)
        return GLU_INVALID_VALUE;
    GLint fit_width, fit_height;
    closest_fit(target, width, height, internalFormat, format, type, &fit_width, &fit_height);
    return build2d_core(target, internalFormat, width, height, fit_width, fit_height, format,
                        type, 0, 0, max_log2(fit_width, fit_height), data);
}

