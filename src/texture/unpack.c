/* Client images into texels (see unpack.h).
 *
 * The steps are section 3.6.3's for glDrawPixels and glTexImage: unpack the groups,
 * convert each element to float (or to an integer index), colour indices through the
 * index-to-RGBA maps, RGBA completion (missing R, G, B = 0, A = 1; luminance copied to
 * R, G, B), then the internal format takes its components (table 3.15: L and I from R,
 * A from A), clamped to [0, 1], and quantized.
 *
 * The conversions GL leaves open are Mesa 22's (llvmpipe), measured with glTexImage2D
 * and glGetTexImage over ramps of every type into every internal format (the test
 * conformance/unit/texture_image compares the two at every run):
 *   - unsigned integers map to c / (2^b - 1), signed ones to max(c / (2^(b-1) - 1), -1)
 *     (Mesa does not use GL 1.1's (2c + 1) / (2^b - 1)), computed in double and rounded
 *     to float; negative values clamp to 0;
 *   - colour indices: a float index is truncated towards zero, a signed one taken as
 *     its two's-complement bits, then masked by the map size;
 *   - into 8-bit storage a float rounds to nearest, ties to even, as f * 255 in float;
 *   - into Mesa's other storage the rounding depends on the way the data takes
 *     (Mesa converts GL_RGBA client data straight into the texture and every other
 *     format through a temporary RGBA image, colour indices through the maps):
 *       packed formats of up to 5 bits a component: from GL_RGBA floats
 *         (int)(f * (2^b - 1) + 0.5) in float; from anything else through 8 bits: u
 *         rounded as above, then (u * (2^b - 1) + 127) / 255;
 *       10-10-10-2 (its 2-bit alpha too): (int)(f * (2^b - 1) + 0.5) in float; from
 *         colour indices through 8 bits;
 *       16 bits: (int)(f * (2^b - 1) + 0.5) from GL_RGBA, f * (2^b - 1) rounded to
 *         nearest even from every other format and from indices;
 *   - a b-bit texel reads back as 8 bits by repeating its bits when b < 8, and as
 *     (q * 255 + (2^b - 1) / 2) / (2^b - 1) when b > 8; PGL stores that 8-bit value.
 *
 * Client memory may be unaligned (GL_UNPACK_ALIGNMENT 1 with shorts): every element is
 * read with memcpy. Workload: one call per glTexImage, up to 4096^2 texels, a switch
 * per element; texture uploads are rare next to the frames that sample them. */
#include "texture/unpack.h"

#include "api/pixel_pack.h" /* pgl_pack_row_stride, pgl_pack_type_size */
#include "texture/format.h"

#include <math.h>
#include <string.h>

static const float zero_map[1] = {0.0f};
const pgl_tex_index_maps pgl_tex_initial_index_maps = {
    {1, 1, 1, 1}, {zero_map, zero_map, zero_map, zero_map}};

static int format_components(GLenum format)
{
    switch (format) {
    case GL_COLOR_INDEX: case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA:
    case GL_LUMINANCE:
        return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: return 3;
    case GL_RGBA: return 4;
    default: return 0;
    }
}

GLenum pgl_tex_check_format_type(GLenum format, GLenum type, const char **why)
{
    if (format_components(format) == 0) {
        *why = "format is not GL_COLOR_INDEX, GL_RED ... GL_RGBA, GL_LUMINANCE or "
               "GL_LUMINANCE_ALPHA (3.8.1, table 3.5)";
        return GL_INVALID_ENUM;
    }
    if (type == GL_BITMAP) {
        if (format != GL_COLOR_INDEX) {
            *why = "type is GL_BITMAP but format is not GL_COLOR_INDEX (3.6.3)";
            return GL_INVALID_ENUM;
        }
        return GL_NO_ERROR;
    }
    if (pgl_pack_type_size(type) == 0) {
        *why = "type is not GL_UNSIGNED_BYTE ... GL_FLOAT or GL_BITMAP (3.6.3, table 3.4)";
        return GL_INVALID_ENUM;
    }
    return GL_NO_ERROR;
}

/* Bytes from one client row to the next. */
static size_t row_stride(const pgl_pixel_store *unpack, GLsizei w, GLenum format, GLenum type)
{
    if (type != GL_BITMAP)
        return pgl_pack_row_stride(unpack, w, format_components(format),
                                   pgl_pack_type_size(type));
    /* A bitmap row is ceil(l / 8) bytes padded to the alignment (section 3.6.3). */
    size_t length = unpack->row_length > 0 ? (size_t)unpack->row_length : (size_t)w;
    size_t align = unpack->alignment > 0 ? (size_t)unpack->alignment : 1;
    size_t bytes = (length + 7) / 8;
    return (bytes + align - 1) / align * align;
}

size_t pgl_tex_unpack_bytes(const pgl_pixel_store *unpack, GLsizei w, GLsizei h, GLenum format,
                            GLenum type)
{
    if (w <= 0 || h <= 0)
        return 0;
    size_t stride = row_stride(unpack, w, format, type);
    size_t last_row = ((size_t)unpack->skip_rows + (size_t)h - 1) * stride;
    if (type == GL_BITMAP)
        return last_row + ((size_t)unpack->skip_pixels + (size_t)w + 7) / 8;
    size_t group = (size_t)format_components(format) * (size_t)pgl_pack_type_size(type);
    return last_row + ((size_t)unpack->skip_pixels + (size_t)w) * group;
}

/* One element of size bytes at p, its bytes reversed when swap, as raw bits. */
static uint32_t element_bits(const unsigned char *p, int size, int swap)
{
    unsigned char b[4];
    for (int k = 0; k < size; k++)
        b[k] = swap ? p[size - 1 - k] : p[k];
    switch (size) {
    case 1: return b[0];
    case 2: { uint16_t v; memcpy(&v, b, 2); return v; }
    default: { uint32_t v; memcpy(&v, b, 4); return v; }
    }
}

/* An element as a colour component in float (before clamping). */
static float element_color(uint32_t bits, GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: return (float)((double)bits / 255.0);
    case GL_BYTE: return (float)fmax((double)(int8_t)bits / 127.0, -1.0);
    case GL_UNSIGNED_SHORT: return (float)((double)bits / 65535.0);
    case GL_SHORT: return (float)fmax((double)(int16_t)bits / 32767.0, -1.0);
    case GL_UNSIGNED_INT: return (float)((double)bits / 4294967295.0);
    case GL_INT: return (float)fmax((double)(int32_t)bits / 2147483647.0, -1.0);
    default: { float f; memcpy(&f, &bits, 4); return f; }
    }
}

/* An element as a colour index, before masking: integers keep their bits, a float is
 * truncated towards zero (NaN and values beyond 32 bits saturate). */
static uint32_t element_index(uint32_t bits, GLenum type)
{
    switch (type) {
    case GL_BYTE: return (uint32_t)(int32_t)(int8_t)bits;
    case GL_SHORT: return (uint32_t)(int32_t)(int16_t)bits;
    case GL_FLOAT: {
        float f;
        memcpy(&f, &bits, 4);
        double d = f;
        if (!(d > -2147483648.0))
            d = d != d ? 0.0 : -2147483648.0;
        if (d > 2147483647.0)
            d = 2147483647.0;
        return (uint32_t)(int32_t)d;
    }
    default: return bits;
    }
}

static float clamp01(float f)
{
    f = f > 0.0f ? f : 0.0f;
    return f < 1.0f ? f : 1.0f;
}

/* A b-bit value with its bits repeated into 8 bits (b < 8). */
static uint8_t replicate(uint32_t q, int bits)
{
    uint32_t r = 0;
    int filled = 0;
    while (filled < 8) {
        r = (r << bits) | q;
        filled += bits;
    }
    return (uint8_t)(r >> (filled - 8));
}

/* Mesa's ways into a texel: straight from GL_RGBA client data of an integer type or of
 * GL_FLOAT, or through a temporary RGBA image (every other format), or from colour
 * indices. They round differently (see the top of the file). */
enum { PATH_DIRECT_INTEGER, PATH_DIRECT_FLOAT, PATH_TEMPORARY, PATH_INDEX };

/* f (clamped) rounded to nearest, ties to even, in units of 1 / max, in float. */
static uint32_t round_even(float f, uint32_t max)
{
    return (uint32_t)nearbyintf(f * (float)max);
}

/* f (clamped) rounded half up in units of 1 / max, in float. */
static uint32_t round_half_up(float f, uint32_t max)
{
    return (uint32_t)(f * (float)max + 0.5f);
}

/* A clamped component as Mesa stores it in bits (packed or not) and reads it back in
 * 8 bits (see the top of the file). */
static uint8_t quantize(float f, int bits, pgl_tex_layout layout, int path)
{
    if (bits == 8 && layout == PGL_TEX_LAYOUT_ARRAY)
        return (uint8_t)round_even(f, 255u);
    uint32_t max = (1u << bits) - 1u;
    uint32_t q;
    int through_8_bits = layout == PGL_TEX_LAYOUT_PACKED_SMALL ? path != PATH_DIRECT_FLOAT
                         : layout == PGL_TEX_LAYOUT_PACKED_10 ? path == PATH_INDEX : 0;
    if (through_8_bits)
        q = (round_even(f, 255u) * max + 127u) / 255u;
    else if (layout == PGL_TEX_LAYOUT_ARRAY && (path == PATH_TEMPORARY || path == PATH_INDEX))
        q = round_even(f, max);
    else
        q = round_half_up(f, max);
    if (bits < 8)
        return replicate(q, bits);
    if (bits == 8)
        return (uint8_t)q;
    return (uint8_t)((q * 255u + max / 2u) / max);
}

/* What a client image's layout and types make of each group. */
typedef struct unpack_layout {
    const pgl_pixel_store *store;
    GLenum format, type;
    int components, size, swap;
    size_t stride, group;
} unpack_layout;

/* Group i of row j as RGBA in float, before clamping (colour indices through maps). */
static void fetch_group(const unpack_layout *l, const unsigned char *pixels, GLsizei i,
                        GLsizei j, const pgl_tex_index_maps *maps, float c[4])
{
    const unsigned char *row = pixels + ((size_t)l->store->skip_rows + (size_t)j) * l->stride;
    size_t column = (size_t)l->store->skip_pixels + (size_t)i;
    c[0] = c[1] = c[2] = 0.0f;
    c[3] = 1.0f;
    if (l->format == GL_COLOR_INDEX) {
        uint32_t index;
        if (l->type == GL_BITMAP) {
            unsigned bit = (unsigned)(column % 8);
            unsigned shift = l->store->lsb_first ? bit : 7u - bit;
            index = (row[column / 8] >> shift) & 1u;
        } else {
            index = element_index(element_bits(row + column * l->group, l->size, l->swap),
                                  l->type);
        }
        for (int k = 0; k < 4; k++) {
            const float *map = maps->map[k];
            c[k] = map ? map[index & (uint32_t)(maps->size[k] - 1)] : 0.0f;
        }
        return;
    }
    const unsigned char *p = row + column * l->group;
    float e[4];
    for (int k = 0; k < l->components; k++)
        e[k] = element_color(element_bits(p + (size_t)k * (size_t)l->size, l->size, l->swap),
                             l->type);
    switch (l->format) {
    case GL_RED: c[0] = e[0]; break;
    case GL_GREEN: c[1] = e[0]; break;
    case GL_BLUE: c[2] = e[0]; break;
    case GL_ALPHA: c[3] = e[0]; break;
    case GL_RGB: c[0] = e[0]; c[1] = e[1]; c[2] = e[2]; break;
    case GL_RGBA: c[0] = e[0]; c[1] = e[1]; c[2] = e[2]; c[3] = e[3]; break;
    case GL_LUMINANCE: c[0] = c[1] = c[2] = e[0]; break;
    default: c[0] = c[1] = c[2] = e[0]; c[3] = e[1]; break; /* GL_LUMINANCE_ALPHA */
    }
}

/* The internal format's components of c (table 3.15), quantized, stored as
 * texture/texture.h says. */
static void store_texel(const float c[4], pgl_tex_base base, const pgl_tex_storage *st,
                        int path, uint8_t t[4])
{
    uint8_t r = 0, g = 0, b = 0, a = 255;
    switch (base) {
    case PGL_TEX_ALPHA:
        a = quantize(clamp01(c[3]), st->alpha, st->layout, path);
        break;
    case PGL_TEX_LUMINANCE:
        r = g = b = quantize(clamp01(c[0]), st->red, st->layout, path);
        break;
    case PGL_TEX_LUMINANCE_ALPHA:
        r = g = b = quantize(clamp01(c[0]), st->red, st->layout, path);
        a = quantize(clamp01(c[3]), st->alpha, st->layout, path);
        break;
    case PGL_TEX_INTENSITY:
        r = g = b = a = quantize(clamp01(c[0]), st->red, st->layout, path);
        break;
    case PGL_TEX_RGB: case PGL_TEX_RGBA:
        r = quantize(clamp01(c[0]), st->red, st->layout, path);
        g = quantize(clamp01(c[1]), st->green, st->layout, path);
        b = quantize(clamp01(c[2]), st->blue, st->layout, path);
        if (base == PGL_TEX_RGBA)
            a = quantize(clamp01(c[3]), st->alpha, st->layout, path);
        break;
    }
    t[0] = r;
    t[1] = g;
    t[2] = b;
    t[3] = a;
}

void pgl_tex_unpack_mapped(const pgl_pixel_store *unpack, GLsizei w, GLsizei h, GLenum format,
                           GLenum type, const void *pixels, const pgl_tex_format *fmt,
                           const pgl_tex_index_maps *maps, uint8_t *dst)
{
    if (w <= 0 || h <= 0)
        return;
    unpack_layout l;
    l.store = unpack;
    l.format = format;
    l.type = type;
    l.components = format_components(format);
    l.size = type == GL_BITMAP ? 0 : pgl_pack_type_size(type);
    l.swap = unpack->swap_bytes != GL_FALSE;
    l.stride = row_stride(unpack, w, format, type);
    l.group = (size_t)l.components * (size_t)l.size;
    const int path = format == GL_COLOR_INDEX ? PATH_INDEX
                     : format != GL_RGBA ? PATH_TEMPORARY
                     : type == GL_FLOAT ? PATH_DIRECT_FLOAT : PATH_DIRECT_INTEGER;
    const pgl_tex_storage st = pgl_tex_format_storage(fmt);
    for (GLsizei j = 0; j < h; j++) {
        for (GLsizei i = 0; i < w; i++) {
            float c[4];
            fetch_group(&l, pixels, i, j, maps, c);
            store_texel(c, fmt->base, &st, path, dst + ((size_t)j * (size_t)w + (size_t)i) * 4);
        }
    }
}

void pgl_tex_unpack(const pgl_pixel_store *unpack, GLsizei w, GLsizei h, GLenum format,
                    GLenum type, const void *pixels, const pgl_tex_format *fmt, uint8_t *dst)
{
    pgl_tex_unpack_mapped(unpack, w, h, format, type, pixels, fmt, &pgl_tex_initial_index_maps,
                          dst);
}

/* glDrawPixels' unpacking (see unpack.h): the groups read as above, without the
 * texture's storage; the formats a texture cannot take (GL_STENCIL_INDEX,
 * GL_DEPTH_COMPONENT) are one element a group. */
static int draw_components(GLenum format)
{
    return format == GL_STENCIL_INDEX || format == GL_DEPTH_COMPONENT ? 1
                                                                      : format_components(format);
}

static size_t draw_stride(const pgl_pixel_store *unpack, GLsizei w, GLenum format, GLenum type)
{
    if (type == GL_BITMAP)
        return row_stride(unpack, w, format, type);
    return pgl_pack_row_stride(unpack, w, draw_components(format), pgl_pack_type_size(type));
}

size_t pgl_tex_unpack_draw_bytes(const pgl_pixel_store *unpack, GLsizei w, GLsizei h,
                                 GLenum format, GLenum type)
{
    if (w <= 0 || h <= 0)
        return 0;
    const size_t stride = draw_stride(unpack, w, format, type);
    const size_t last_row = ((size_t)unpack->skip_rows + (size_t)h - 1) * stride;
    if (type == GL_BITMAP)
        return last_row + ((size_t)unpack->skip_pixels + (size_t)w + 7) / 8;
    const size_t group = (size_t)draw_components(format) * (size_t)pgl_pack_type_size(type);
    return last_row + ((size_t)unpack->skip_pixels + (size_t)w) * group;
}

static void draw_layout(const pgl_pixel_store *unpack, GLsizei w, GLenum format, GLenum type,
                        unpack_layout *l)
{
    l->store = unpack;
    l->format = format;
    l->type = type;
    l->components = draw_components(format);
    l->size = type == GL_BITMAP ? 0 : pgl_pack_type_size(type);
    l->swap = unpack->swap_bytes != GL_FALSE;
    l->stride = draw_stride(unpack, w, format, type);
    l->group = (size_t)l->components * (size_t)l->size;
}

void pgl_tex_unpack_draw_color(const pgl_pixel_store *unpack, GLsizei w, GLenum format,
                               GLenum type, const void *pixels, GLsizei j, float (*out)[4])
{
    unpack_layout l;
    draw_layout(unpack, w, format == GL_DEPTH_COMPONENT ? GL_RED : format, type, &l);
    l.stride = draw_stride(unpack, w, format, type);
    for (GLsizei i = 0; i < w; i++)
        fetch_group(&l, pixels, i, j, &pgl_tex_initial_index_maps, out[i]);
}

void pgl_tex_unpack_draw_index(const pgl_pixel_store *unpack, GLsizei w, GLenum format,
                               GLenum type, const void *pixels, GLsizei j, uint32_t *out)
{
    unpack_layout l;
    draw_layout(unpack, w, format, type, &l);
    const unsigned char *row = (const unsigned char *)pixels +
                               ((size_t)unpack->skip_rows + (size_t)j) * l.stride;
    for (GLsizei i = 0; i < w; i++) {
        const size_t column = (size_t)unpack->skip_pixels + (size_t)i;
        if (type == GL_BITMAP) {
            const unsigned bit = (unsigned)(column % 8);
            out[i] = (row[column / 8] >> (unpack->lsb_first ? bit : 7u - bit)) & 1u;
        } else {
            out[i] = element_index(element_bits(row + column * l.group, l.size, l.swap), type);
        }
    }
}
