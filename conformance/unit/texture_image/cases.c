/* The cases of test_texture_image (see cases.h).
 *
 * Every internal format of tables 3.15/3.16 is uploaded from every format and type
 * (GL_BITMAP with GL_COLOR_INDEX) under several unpack settings, then read back as
 * GL_RGBA/GL_UNSIGNED_BYTE: that is the stored texels, each component as Mesa keeps it.
 * The client images are pseudo-random with a fixed seed: integer types take random
 * bits, floats and float indices random values around [0, 1] (and a few exact ties
 * k + 0.5 of 255ths), so every component range and rounding case comes up. Then a
 * float image in each internal format is read back in every format, type and pack
 * setting. Sizes above 8 bits print as 8: PGL stores 8 (docs/differences.md).
 *
 * Left out of the comparison, because Mesa 22 gets them wrong (measured, see unpacks
 * and index_unpacks below): colour-index images with skips, row lengths or padded
 * rows, and swapped bytes with skips or a row length; pgl_side.c checks PGL's
 * layout of those on its own.
 *
 * Known differences, left out of the comparison and listed in docs/differences.md:
 *   - where Mesa stores more than 8 bits (10-, 12- and 16-bit formats) or components
 *     of 3 or 5 bits, only the GL_UNSIGNED_BYTE readback is compared (other types
 *     would show bits PGL does not keep); its 4-bit packed formats are not compared
 *     as GL_INT or GL_UNSIGNED_INT (Mesa converts them through a float);
 *   - GL_LUMINANCE and GL_LUMINANCE_ALPHA as GL_UNSIGNED_INT: Mesa's sum overflows (as
 *     in its glReadPixels, see src/api/pixel_pack.c);
 *   - RGB and RGBA textures read back as GL_LUMINANCE or GL_LUMINANCE_ALPHA: PGL gives
 *     R + G + B (section 4.3.2), Mesa gives R. */
#include "cases.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

enum { W = 5, H = 3, INDEX_W = 64, CLIENT_BYTES = 4096 };

static const float map_r[16] = {0.0f, 1.0f, 0.5f, 0.25f, 0.75f, 0.125f, 0.875f, 0.3f,
                                0.6f, 0.9f, 0.1f, 0.45f, 0.55f, 0.2f, 0.8f, 0.95f};
static const float map_g[4] = {0.0f, 0.4f, 1.0f, 0.7f};
static const float map_b[8] = {1.0f, 0.0f, 0.33f, 0.66f, 0.15f, 0.85f, 0.5f, 0.05f};
static const float map_a[2] = {0.2f, 1.0f};
const int case_map_size[4] = {16, 4, 8, 2};
const float *const case_map[4] = {map_r, map_g, map_b, map_a};

static const GLint internals[] = {
    1, 2, 3, 4,
    GL_ALPHA, GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16,
    GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE8, GL_LUMINANCE12, GL_LUMINANCE16,
    GL_LUMINANCE_ALPHA, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8_ALPHA8,
    GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12, GL_LUMINANCE16_ALPHA16,
    GL_INTENSITY, GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16,
    GL_RGB, GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16,
    GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12, GL_RGBA16,
};
/* Readbacks of other types than GL_UNSIGNED_BYTE would show bits PGL does not keep:
 * Mesa keeps more than 8 bits of these, or (R3_G3_B2, RGB5, RGB5_A1) components whose
 * 8-bit reading is not their exact value (3/7 reads as 109/255). */
static const GLint wide[] = {
    GL_R3_G3_B2, GL_RGB5, GL_RGB5_A1,
    GL_ALPHA12, GL_ALPHA16, GL_LUMINANCE12, GL_LUMINANCE16, GL_LUMINANCE12_ALPHA4,
    GL_LUMINANCE12_ALPHA12, GL_LUMINANCE16_ALPHA16, GL_INTENSITY12, GL_INTENSITY16,
    GL_RGB10, GL_RGB12, GL_RGB16, GL_RGB10_A2, GL_RGBA12, GL_RGBA16,
};
/* Mesa reads its 4-bit packed formats as GL_INT and GL_UNSIGNED_INT through a float
 * (0.3 as 0x4ccccd00); PGL repeats the bits (0x4ccccccc). */
static const GLint packed_4[] = {GL_LUMINANCE4_ALPHA4, GL_RGB4, GL_RGBA2, GL_RGBA4};
static const GLint rgb_based[] = {
    3, 4, GL_RGB, GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16,
    GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12, GL_RGBA16,
};
static const GLenum formats[] = {GL_COLOR_INDEX, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA,
                                 GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA};
static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                               GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_BITMAP};
/* Swapped bytes only without skips or a row length: with them Mesa 22 swaps part of
 * the image and reads the rest from memory it never wrote (measured: zeros and
 * garbage after the first row). */
static const case_store unpacks[] = {
    {0, 0, 0, 0, 0, 4},
    {0, 0, 0, 0, 0, 1},
    {0, 1, 8, 1, 2, 2},
    {0, 0, 7, 2, 1, 8},
    {1, 0, 0, 0, 0, 8},
    {1, 1, 0, 0, 0, 1},
};
/* Colour indices are 64 texels wide and never skipped: Mesa 22 packs colour-index rows
 * (and bitmap rows, bit after bit) without the alignment's padding, applies
 * GL_UNPACK_SKIP_ROWS and GL_UNPACK_SKIP_PIXELS twice and reads past the image with a
 * row length (measured: skip_rows 1 starts two rows in, then garbage). A row of 64
 * texels needs no padding at any alignment, as bits or as elements. PGL lays indices
 * out as section 3.6.3 says, as it does every other format; pgl_side.c checks a
 * bitmap's layout with skips, row lengths and padding on its own. */
static const case_store index_unpacks[] = {
    {0, 0, 0, 0, 0, 1},
    {1, 0, 0, 0, 0, 2},
    {0, 1, 0, 0, 0, 4},
    {1, 1, 0, 0, 0, 8},
};
static const case_store packs[] = {
    {0, 0, 0, 0, 0, 4},
    {0, 0, 8, 1, 2, 1},
    {1, 0, 7, 2, 1, 8},
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static int listed(GLint v, const GLint *list, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (list[k] == v)
            return 1;
    return 0;
}

static int type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_BITMAP: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    default: return 4;
    }
}

static uint32_t seed;
static uint32_t next_random(void)
{
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
}

/* A float for a colour component: mostly in [-0.2, 1.2], sometimes an exact tie
 * (k + 0.5) / 255 or (k + 0.5) / 15 of the conversions. */
static float random_color(void)
{
    uint32_t r = next_random();
    switch (r % 4) {
    case 0: return (float)((r >> 2) % 256 + 0.5) / 255.0f;
    case 1: return (float)((r >> 2) % 16 + 0.5) / 15.0f;
    default: return (float)((double)((r >> 2) % 14001) / 10000.0 - 0.2);
    }
}

/* A client image of CLIENT_BYTES bytes, all of it elements of type (aligned from the
 * start, as every element a layout reads is), byte-swapped when swap. */
static void fill_client(unsigned char *buf, GLenum format, GLenum type, int swap)
{
    int size = type_size(type);
    for (int off = 0; off + size <= CLIENT_BYTES; off += size) {
        uint32_t bits = next_random() ^ (next_random() << 16);
        if (type == GL_FLOAT) {
            float f = format == GL_COLOR_INDEX
                          ? (float)((double)(int)(next_random() % 8001) / 100.0 - 20.0)
                          : random_color();
            memcpy(&bits, &f, 4);
        }
        unsigned char e[4];
        if (size == 1) {
            e[0] = (unsigned char)bits;
        } else if (size == 2) {
            uint16_t v = (uint16_t)bits;
            memcpy(e, &v, 2);
        } else {
            memcpy(e, &bits, 4);
        }
        for (int k = 0; k < size; k++)
            buf[off + k] = swap && size > 1 ? e[size - 1 - k] : e[k];
    }
}

static void print_store(const case_store *s)
{
    printf("swap%d lsb%d rl%d sr%d sp%d al%d", s->swap_bytes, s->lsb_first, s->row_length,
           s->skip_rows, s->skip_pixels, s->alignment);
}

static void print_texels(const side *s, int w)
{
    unsigned char out[INDEX_W * H * 4];
    static const case_store tight = {0, 0, 0, 0, 0, 1};
    memset(out, 0xCD, sizeof out);
    s->readback(GL_RGBA, GL_UNSIGNED_BYTE, &tight, out);
    for (int k = 0; k < w * H; k++)
        printf(" %02x%02x%02x%02x", out[4 * k], out[4 * k + 1], out[4 * k + 2], out[4 * k + 3]);
    printf("\n");
}

/* Prints a packed readback buffer element by element: unswapped, floats to 4
 * decimals, untouched elements (still 0xCD...) as "--", the untouched ones at the end
 * left out. */
static void print_packed(const unsigned char *buf, size_t bytes, GLenum type, int swap)
{
    int size = type_size(type);
    while (bytes > 0 && buf[bytes - 1] == 0xCD)
        bytes--;
    bytes = (bytes + (size_t)size - 1) / (size_t)size * (size_t)size;
    for (size_t off = 0; off + (size_t)size <= bytes; off += (size_t)size) {
        unsigned char e[4];
        for (int k = 0; k < size; k++)
            e[k] = swap && size > 1 ? buf[off + (size_t)(size - 1 - k)] : buf[off + (size_t)k];
        uint32_t bits = 0;
        if (size == 1) {
            bits = e[0];
        } else if (size == 2) {
            uint16_t v;
            memcpy(&v, e, 2);
            bits = v;
        } else {
            memcpy(&bits, e, 4);
        }
        uint32_t fill = size == 1 ? 0xCDu : size == 2 ? 0xCDCDu : 0xCDCDCDCDu;
        if (bits == fill) {
            printf(" --");
        } else if (type == GL_FLOAT) {
            float f;
            memcpy(&f, &bits, 4);
            printf(" %.4f", (double)f);
        } else {
            printf(" %x", bits);
        }
    }
    printf("\n");
}

int run_cases(const side *s)
{
    static unsigned char client[CLIENT_BYTES];
    seed = 12345u;

    /* Invalid internal formats, formats and types. */
    static const GLint bad_internal[] = {0, 5, 0x1234};
    for (size_t k = 0; k < COUNT(bad_internal); k++) {
        fill_client(client, GL_RGBA, GL_UNSIGNED_BYTE, 0);
        printf("internal 0x%x: error 0x%x\n", (unsigned)bad_internal[k],
               s->upload(bad_internal[k], W, H, GL_RGBA, GL_UNSIGNED_BYTE, &unpacks[0], client));
    }
    static const GLenum bad_format_type[][2] = {
        {GL_RGBA, GL_BITMAP}, {GL_LUMINANCE, GL_BITMAP}, {0x1234, GL_UNSIGNED_BYTE},
        {GL_RGBA, 0x1234}, {GL_RGBA, 0x140A /* GL_DOUBLE */}};
    for (size_t k = 0; k < COUNT(bad_format_type); k++)
        printf("format 0x%x type 0x%x: error 0x%x\n", bad_format_type[k][0],
               bad_format_type[k][1],
               s->upload(GL_RGBA, W, H, bad_format_type[k][0], bad_format_type[k][1],
                         &unpacks[0], client));

    /* Uploads: what each internal format stores. */
    for (size_t i = 0; i < COUNT(internals); i++) {
        for (size_t f = 0; f < COUNT(formats); f++) {
            for (size_t t = 0; t < COUNT(types); t++) {
                if ((types[t] == GL_BITMAP) != 0 && formats[f] != GL_COLOR_INDEX)
                    continue;
                int index = formats[f] == GL_COLOR_INDEX;
                const case_store *stores = index ? index_unpacks : unpacks;
                size_t count = index ? COUNT(index_unpacks) : COUNT(unpacks);
                for (size_t u = 0; u < count; u++) {
                    fill_client(client, formats[f], types[t], stores[u].swap_bytes);
                    int w = index ? INDEX_W : W;
                    GLenum err = s->upload(internals[i], w, H, formats[f], types[t], &stores[u],
                                           client);
                    printf("internal 0x%x format 0x%x type 0x%x ", (unsigned)internals[i],
                           formats[f], types[t]);
                    print_store(&stores[u]);
                    if (err != GL_NO_ERROR) {
                        printf(": error 0x%x\n", err);
                        continue;
                    }
                    printf(":");
                    print_texels(s, w);
                }
            }
        }
        int sz[7];
        s->sizes(sz);
        printf("internal 0x%x sizes", (unsigned)internals[i]);
        for (int k = 0; k < 6; k++)
            printf(" %d", sz[k] > 8 ? 8 : sz[k]);
        printf(" internal 0x%x\n", (unsigned)sz[6]);
    }

    /* Readbacks: every format, type and pack setting of a float image. */
    static const GLenum read_formats[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB,
                                          GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA};
    static const GLenum read_types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT,
                                        GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    for (size_t i = 0; i < COUNT(internals); i++) {
        fill_client(client, GL_RGBA, GL_FLOAT, 0);
        GLenum err = s->upload(internals[i], W, H, GL_RGBA, GL_FLOAT, &unpacks[0], client);
        if (err != GL_NO_ERROR) {
            printf("internal 0x%x: upload failed\n", (unsigned)internals[i]);
            continue;
        }
        int is_wide = listed(internals[i], wide, COUNT(wide));
        int is_rgb = listed(internals[i], rgb_based, COUNT(rgb_based));
        int is_packed_4 = listed(internals[i], packed_4, COUNT(packed_4));
        for (size_t f = 0; f < COUNT(read_formats); f++) {
            GLenum rf = read_formats[f];
            if (is_rgb && (rf == GL_LUMINANCE || rf == GL_LUMINANCE_ALPHA))
                continue;
            for (size_t t = 0; t < COUNT(read_types); t++) {
                GLenum rt = read_types[t];
                if (is_wide && rt != GL_UNSIGNED_BYTE)
                    continue;
                if (is_packed_4 && (rt == GL_INT || rt == GL_UNSIGNED_INT))
                    continue;
                if (rt == GL_UNSIGNED_INT && (rf == GL_LUMINANCE || rf == GL_LUMINANCE_ALPHA))
                    continue;
                for (size_t p = 0; p < COUNT(packs); p++) {
                    static unsigned char dst[2048];
                    memset(dst, 0xCD, sizeof dst);
                    s->readback(read_formats[f], read_types[t], &packs[p], dst);
                    /* Rows of at most 9 pixels of 4 components of 4 bytes, padded to 8,
                     * skip_rows + H of them: well inside dst. */
                    size_t bytes = (size_t)(packs[p].skip_rows + H) * 9 * 16 + 64;
                    printf("read 0x%x format 0x%x type 0x%x ", (unsigned)internals[i],
                           read_formats[f], read_types[t]);
                    print_store(&packs[p]);
                    printf(":");
                    print_packed(dst, bytes, read_types[t], packs[p].swap_bytes);
                }
            }
        }
    }
    return 0;
}
