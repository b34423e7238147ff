/* test_texture_image's PGL side: the cases of cases.c through texture/format.c,
 * texture/unpack.c and texture/readback.c, with no GL context.
 *
 * Every upload first copies exactly pgl_tex_unpack_bytes bytes of the client image into
 * a buffer of that size and unpacks from the copy, so that a read beyond the bytes the
 * function claims is an AddressSanitizer error (the suite runs sanitized), and a
 * result that differs from Mesa's shows a claim too short. That the claim is not too
 * long is checked for every format and type on its own: changing the last element claimed
 * must change a texel. */
#include "cases.h"

#include "texture/format.h"
#include "texture/readback.h"
#include "texture/unpack.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pgl_tex_image current;

static pgl_pixel_store to_store(const case_store *s)
{
    pgl_pixel_store p;
    p.swap_bytes = (GLboolean)s->swap_bytes;
    p.lsb_first = (GLboolean)s->lsb_first;
    p.row_length = s->row_length;
    p.skip_rows = s->skip_rows;
    p.skip_pixels = s->skip_pixels;
    p.alignment = s->alignment;
    return p;
}

static pgl_tex_index_maps test_maps(void)
{
    pgl_tex_index_maps m;
    for (int k = 0; k < 4; k++) {
        m.size[k] = case_map_size[k];
        m.map[k] = case_map[k];
    }
    return m;
}

/* Unpacks from an exact-size copy of pixels into a new texel block. */
static pgl_tex_texels *unpack_exact(const pgl_pixel_store *store, int w, int h, GLenum format,
                                    GLenum type, const void *pixels, const pgl_tex_format *fmt)
{
    size_t bytes = pgl_tex_unpack_bytes(store, w, h, format, type);
    unsigned char *copy = malloc(bytes);
    pgl_tex_texels *t = pgl_tex_texels_new((size_t)w * (size_t)h * 4);
    if (!copy || !t) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    memcpy(copy, pixels, bytes);
    pgl_tex_index_maps maps = test_maps();
    pgl_tex_unpack_mapped(store, w, h, format, type, copy, fmt, &maps, t->data);
    free(copy);
    return t;
}

static GLenum upload(GLint internal, int w, int h, GLenum format, GLenum type,
                     const case_store *cs, const void *pixels)
{
    pgl_tex_format fmt;
    if (!pgl_tex_format_lookup(internal, &fmt))
        return GL_INVALID_VALUE;
    const char *why = NULL;
    GLenum err = pgl_tex_check_format_type(format, type, &why);
    if (err != GL_NO_ERROR) {
        if (!why || !*why) {
            fprintf(stderr, "error 0x%x without a reason\n", err);
            exit(1);
        }
        return err;
    }
    pgl_pixel_store store = to_store(cs);
    if (current.texels)
        pgl_tex_texels_release(current.texels);
    current.width = w;
    current.height = h;
    current.border = 0;
    current.format = fmt;
    current.texels = unpack_exact(&store, w, h, format, type, pixels, &fmt);
    return GL_NO_ERROR;
}

static void readback(GLenum format, GLenum type, const case_store *cs, void *dst)
{
    pgl_pixel_store store = to_store(cs);
    pgl_tex_readback(&current, format, type, &store, dst);
}

static void sizes(int out[7])
{
    const pgl_tex_format *f = &current.format;
    out[0] = f->red; out[1] = f->green; out[2] = f->blue; out[3] = f->alpha;
    out[4] = f->luminance; out[5] = f->intensity; out[6] = (int)f->internal;
}

/* The last element pgl_tex_unpack_bytes claims must be one the image reads: flipping
 * its bits (which moves any element across the middle of its range, or flips a
 * bitmap bit) changes a texel of an RGBA8 image. Colour indices go through the maps,
 * whose entries differ for 0 and 1 (and for any index and its complement). */
static int check_claims_tight(void)
{
    static const GLenum formats[] = {GL_COLOR_INDEX, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA,
                                     GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                   GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_BITMAP};
    static const pgl_pixel_store stores[] = {
        {GL_FALSE, GL_FALSE, 0, 0, 0, 4}, {GL_FALSE, GL_TRUE, 9, 2, 3, 8},
        {GL_FALSE, GL_FALSE, 0, 1, 5, 1}, {GL_FALSE, GL_TRUE, 0, 0, 7, 2}};
    pgl_tex_format fmt;
    pgl_tex_format_lookup(GL_RGBA8, &fmt);
    int failures = 0;
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
            const char *why;
            if (pgl_tex_check_format_type(formats[f], types[t], &why) != GL_NO_ERROR)
                continue;
            for (size_t s = 0; s < sizeof stores / sizeof stores[0]; s++) {
                const int w = 6, h = 3;
                size_t bytes = pgl_tex_unpack_bytes(&stores[s], w, h, formats[f], types[t]);
                unsigned char *a = calloc(bytes, 1);
                if (!a)
                    return 1;
                /* Values in the middle of every range: 0x40 bytes (floats 3.0..., and
                 * index 0x40...; the flip makes the float negative or its index odd). */
                memset(a, 0x40, bytes);
                if (types[t] == GL_FLOAT)
                    for (size_t k = 0; k + 4 <= bytes; k += 4) {
                        float v = formats[f] == GL_COLOR_INDEX ? 2.0f : 0.5f;
                        memcpy(a + k, &v, 4);
                    }
                pgl_tex_index_maps maps = test_maps();
                uint8_t t0[6 * 3 * 4], t1[6 * 3 * 4];
                pgl_tex_unpack_mapped(&stores[s], w, h, formats[f], types[t], a, &fmt, &maps, t0);
                size_t element = types[t] == GL_BITMAP ? 1
                                 : types[t] == GL_UNSIGNED_SHORT || types[t] == GL_SHORT ? 2
                                 : types[t] == GL_UNSIGNED_BYTE || types[t] == GL_BYTE ? 1 : 4;
                for (size_t k = bytes - element; k < bytes; k++)
                    a[k] ^= 0xFF;
                pgl_tex_unpack_mapped(&stores[s], w, h, formats[f], types[t], a, &fmt, &maps, t1);
                if (memcmp(t0, t1, sizeof t0) == 0) {
                    fprintf(stderr, "format 0x%x type 0x%x store %zu: the last of %zu bytes "
                            "claimed is not read\n", formats[f], types[t], s, bytes);
                    failures++;
                }
                free(a);
            }
        }
    }
    return failures;
}

/* Sets bit i of row j of a bitmap laid out by store (section 3.6.3: rows of
 * ceil(l / 8) bytes padded to the alignment, skip_pixels counted in bits). */
static void put_bit(unsigned char *buf, const pgl_pixel_store *store, int w, int i, int j,
                    int bit)
{
    size_t length = store->row_length > 0 ? (size_t)store->row_length : (size_t)w;
    size_t a = (size_t)store->alignment;
    size_t stride = ((length + 7) / 8 + a - 1) / a * a;
    size_t column = (size_t)store->skip_pixels + (size_t)i;
    size_t byte = ((size_t)store->skip_rows + (size_t)j) * stride + column / 8;
    unsigned shift = store->lsb_first ? (unsigned)(column % 8) : 7u - (unsigned)(column % 8);
    if (bit)
        buf[byte] |= (unsigned char)(1u << shift);
}

/* Bitmaps with skips, row lengths and padded rows, which Mesa's colour-index path gets
 * wrong (cases.c): the same bits laid out tightly (rows of 64 bits, which the
 * comparison with Mesa covers) and laid out by each store must give the same texels. */
static int check_bitmap_layout(void)
{
    static const pgl_pixel_store stores[] = {
        {GL_FALSE, GL_FALSE, 0, 0, 0, 1}, {GL_FALSE, GL_FALSE, 0, 0, 0, 2},
        {GL_FALSE, GL_TRUE, 0, 0, 0, 4}, {GL_FALSE, GL_FALSE, 13, 2, 5, 8},
        {GL_FALSE, GL_TRUE, 20, 1, 11, 2}, {GL_TRUE, GL_FALSE, 0, 3, 7, 4}};
    enum { W = 9, H = 3 };
    pgl_tex_format fmt;
    pgl_tex_format_lookup(GL_RGBA8, &fmt);
    pgl_tex_index_maps maps = test_maps();
    int failures = 0;
    for (size_t s = 0; s < sizeof stores / sizeof stores[0]; s++) {
        pgl_pixel_store tight = {GL_FALSE, stores[s].lsb_first, 64, 0, 0, 1};
        unsigned char tight_bits[8 * H] = {0}, laid_out[256] = {0};
        uint32_t seed = 777u + (uint32_t)s;
        for (int j = 0; j < H; j++)
            for (int i = 0; i < W; i++) {
                seed = seed * 1103515245u + 12345u;
                int bit = (int)((seed >> 16) & 1u);
                put_bit(tight_bits, &tight, W, i, j, bit);
                put_bit(laid_out, &stores[s], W, i, j, bit);
            }
        if (pgl_tex_unpack_bytes(&stores[s], W, H, GL_COLOR_INDEX, GL_BITMAP) > sizeof laid_out)
            return 1;
        uint8_t want[W * H * 4], got[W * H * 4];
        pgl_tex_unpack_mapped(&tight, W, H, GL_COLOR_INDEX, GL_BITMAP, tight_bits, &fmt, &maps,
                              want);
        pgl_tex_unpack_mapped(&stores[s], W, H, GL_COLOR_INDEX, GL_BITMAP, laid_out, &fmt,
                              &maps, got);
        if (memcmp(want, got, sizeof want) != 0) {
            fprintf(stderr, "bitmap store %zu: texels differ from the tight layout's\n", s);
            failures++;
        }
    }
    return failures;
}

/* An RGB texture read as GL_LUMINANCE is R + G + B clamped (section 4.3.2), which the
 * comparison leaves out because Mesa returns R. */
static int check_luminance_sum(void)
{
    pgl_tex_image image = {0};
    pgl_tex_format_lookup(GL_RGB8, &image.format);
    image.width = 2;
    image.height = 1;
    image.texels = pgl_tex_texels_new(8);
    if (!image.texels)
        return 1;
    static const uint8_t texels[8] = {10, 20, 30, 255, 100, 100, 100, 255};
    memcpy(image.texels->data, texels, 8);
    pgl_pixel_store pack = {GL_FALSE, GL_FALSE, 0, 0, 0, 1};
    uint8_t la[4];
    pgl_tex_readback(&image, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, &pack, la);
    pgl_tex_texels_release(image.texels);
    if (la[0] != 60 || la[1] != 255 || la[2] != 255 || la[3] != 255) {
        fprintf(stderr, "RGB as GL_LUMINANCE_ALPHA: %u %u %u %u, not 60 255 255 255\n", la[0],
                la[1], la[2], la[3]);
        return 1;
    }
    return 0;
}

int main(void)
{
    if (check_claims_tight() != 0 || check_bitmap_layout() != 0 || check_luminance_sum() != 0)
        return 1;
    static const side pgl = {upload, readback, sizes};
    int rc = run_cases(&pgl);
    if (current.texels)
        pgl_tex_texels_release(current.texels);
    return rc;
}
