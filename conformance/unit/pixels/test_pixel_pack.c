/* Tests of pgl_pack_pixels: where packed pixels go (row length, skips, alignment, the
 * region cut to the framebuffer), and what each format and type holds.
 *
 * Golden values were measured from Mesa 22.3.6's glReadPixels (OSMesa, llvmpipe) on
 * framebuffers holding every 8-bit colour value and a spread of 16- and 24-bit depths;
 * those readings matched pgl_pack_pixels byte for byte over every format, type and a set
 * of pack parameters, except luminance as GL_INT / GL_UNSIGNED_INT, where Mesa's float
 * path overflows at 1.0 and PGL returns the exact values that are tested here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/pixel_pack.h"

static int failures;

#define CHECK(cond, ...)                                                  \
    do {                                                                  \
        if (!(cond)) {                                                    \
            failures++;                                                   \
            fprintf(stderr, "%s:%d: %s: ", __FILE__, __LINE__, #cond);    \
            fprintf(stderr, __VA_ARGS__);                                 \
            fputc('\n', stderr);                                          \
        }                                                                 \
    } while (0)

static pgl_pixel_store store(GLint row_length, GLint skip_pixels, GLint skip_rows,
                             GLint alignment, GLboolean swap)
{
    pgl_pixel_store s = { swap, GL_FALSE, row_length, skip_rows, skip_pixels, alignment };
    return s;
}

/* A 1 x 1 colour framebuffer holding rgba, read as format/type into out. */
static void read_color(const uint8_t rgba[4], int has_alpha, GLenum format, GLenum type,
                       void *out)
{
    pgl_pack_source src = { .width = 1, .height = 1, .color = rgba, .color_has_alpha = has_alpha };
    pgl_pixel_store s = store(0, 0, 0, 1, GL_FALSE);
    pgl_pack_pixels(&src, 0, 0, 1, 1, format, type, &s, out);
}

static void read_depth(uint32_t z, uint32_t depth_max, GLenum type, GLboolean swap, void *out)
{
    pgl_pack_source src = { .width = 1, .height = 1, .color_has_alpha = 1, .depth = &z,
                            .depth_max = depth_max };
    pgl_pixel_store s = store(0, 0, 0, 1, swap);
    pgl_pack_pixels(&src, 0, 0, 1, 1, GL_DEPTH_COMPONENT, type, &s, out);
}

static void test_row_stride(void)
{
    pgl_pixel_store s = store(0, 0, 0, 4, GL_FALSE);
    CHECK(pgl_pack_row_stride(&s, 5, 3, 1) == 16, "RGB bytes, 5 wide, align 4");
    CHECK(pgl_pack_row_stride(&s, 4, 3, 1) == 12, "exact multiple needs no padding");
    s.alignment = 8;
    CHECK(pgl_pack_row_stride(&s, 3, 1, 2) == 8, "shorts padded to 8");
    /* A component at least as large as the alignment: no padding (GL 1.1 3.6.3). */
    s.alignment = 4;
    CHECK(pgl_pack_row_stride(&s, 3, 3, 4) == 36, "floats, align 4");
    s.alignment = 2;
    CHECK(pgl_pack_row_stride(&s, 3, 1, 4) == 12, "floats, align 2");
    s.alignment = 1;
    s.row_length = 7;
    CHECK(pgl_pack_row_stride(&s, 3, 2, 2) == 28, "row length overrides the width");
}

/* Rows, skips and the region cut to the framebuffer: only pixels inside are written. */
static void test_layout_and_clipping(void)
{
    enum { W = 4, H = 3 };
    uint8_t fb[W * H * 4];
    for (int i = 0; i < W * H; i++) {
        fb[4 * i + 0] = (uint8_t)i;            /* red = pixel index y * W + x */
        fb[4 * i + 1] = fb[4 * i + 2] = fb[4 * i + 3] = 0;
    }
    pgl_pack_source src = { .width = W, .height = H, .color = fb, .color_has_alpha = 1 };
    unsigned char out[256];

    /* Region (-1, -1) 3 x 3: only its top-right 2 x 2 lies inside. Row length 5, skip 1
     * pixel and 2 rows, alignment 8: stride 8 bytes, base at 2 * 8 + 1. */
    memset(out, 0xAB, sizeof out);
    pgl_pixel_store s = store(5, 1, 2, 8, GL_FALSE);
    pgl_pack_pixels(&src, -1, -1, 3, 3, GL_RED, GL_UNSIGNED_BYTE, &s, out);
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++) {
            unsigned char got = out[16 + 1 + j * 8 + i];
            int x = i - 1, y = j - 1;
            if (x < 0 || y < 0)
                CHECK(got == 0xAB, "outside pixel (%d,%d) written: %u", x, y, got);
            else
                CHECK(got == (unsigned char)(y * W + x), "pixel (%d,%d): %u", x, y, got);
        }
    int touched = 0;
    for (size_t k = 0; k < sizeof out; k++)
        if (out[k] != 0xAB)
            touched++;
    CHECK(touched == 4, "%d bytes written, 4 expected", touched);

    /* Beyond the top-right corner, and wholly outside. */
    memset(out, 0xAB, sizeof out);
    s = store(0, 0, 0, 1, GL_FALSE);
    pgl_pack_pixels(&src, W - 1, H - 1, 2, 2, GL_RED, GL_UNSIGNED_BYTE, &s, out);
    CHECK(out[0] == W * H - 1 && out[1] == 0xAB && out[2] == 0xAB && out[3] == 0xAB,
          "corner: %u %u %u %u", out[0], out[1], out[2], out[3]);
    memset(out, 0xAB, sizeof out);
    pgl_pack_pixels(&src, -10, 0, 5, 2, GL_RGBA, GL_FLOAT, &s, out);
    pgl_pack_pixels(&src, 2147483647 - 2, 0, 5, 2, GL_RGBA, GL_FLOAT, &s, out);
    for (size_t k = 0; k < sizeof out; k++)
        CHECK(out[k] == 0xAB, "byte %zu written for a region outside", k);
}

static void test_color_types(void)
{
    for (unsigned c = 0; c < 256; c++) {
        uint8_t px[4] = { (uint8_t)c, 0, 0, 0 };
        GLubyte ub; GLbyte b; GLushort us; GLshort sh; GLuint ui; GLint in; GLfloat f;
        read_color(px, 1, GL_RED, GL_UNSIGNED_BYTE, &ub);
        read_color(px, 1, GL_RED, GL_BYTE, &b);
        read_color(px, 1, GL_RED, GL_UNSIGNED_SHORT, &us);
        read_color(px, 1, GL_RED, GL_SHORT, &sh);
        read_color(px, 1, GL_RED, GL_UNSIGNED_INT, &ui);
        read_color(px, 1, GL_RED, GL_INT, &in);
        read_color(px, 1, GL_RED, GL_FLOAT, &f);
        CHECK(ub == c, "ubyte %u: %u", c, ub);
        CHECK(b == (GLbyte)(c >> 1), "byte %u: %d", c, b);
        CHECK(us == c * 257u, "ushort %u: %u", c, us);
        CHECK(sh == (GLshort)(c * 257u >> 1), "short %u: %d", c, sh);
        CHECK(ui == c * 0x01010101u, "uint %u: %u", c, ui);
        CHECK(in == (GLint)(c * 0x01010101u >> 1), "int %u: %d", c, in);
        CHECK(f == (float)c * (1.0f / 255.0f), "float %u: %.9g", c, f);
    }
    /* Mesa's readings at the ends and the middle. */
    uint8_t px[4] = { 1, 128, 255, 0 };
    GLshort s[3]; GLint i[3]; GLbyte b[3];
    read_color(px, 1, GL_RGB, GL_SHORT, s);
    read_color(px, 1, GL_RGB, GL_INT, i);
    read_color(px, 1, GL_RGB, GL_BYTE, b);
    CHECK(s[0] == 128 && s[1] == 16448 && s[2] == 32767, "%d %d %d", s[0], s[1], s[2]);
    CHECK(i[0] == 8421504 && i[1] == 1077952576 && i[2] == 2147483647, "%d %d %d", i[0], i[1], i[2]);
    CHECK(b[0] == 0 && b[1] == 64 && b[2] == 127, "%d %d %d", b[0], b[1], b[2]);
}

static void test_color_formats(void)
{
    uint8_t px[4] = { 10, 20, 30, 40 };
    GLubyte out[4];
    const struct { GLenum format; int n; GLubyte want[4]; } cases[] = {
        { GL_RED, 1, { 10 } }, { GL_GREEN, 1, { 20 } }, { GL_BLUE, 1, { 30 } },
        { GL_ALPHA, 1, { 40 } }, { GL_RGB, 3, { 10, 20, 30 } }, { GL_RGBA, 4, { 10, 20, 30, 40 } },
        { GL_LUMINANCE, 1, { 60 } }, { GL_LUMINANCE_ALPHA, 2, { 60, 40 } },
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        memset(out, 0xAB, sizeof out);
        read_color(px, 1, cases[k].format, GL_UNSIGNED_BYTE, out);
        CHECK(memcmp(out, cases[k].want, (size_t)cases[k].n) == 0, "format 0x%04x", cases[k].format);
        for (int c = cases[k].n; c < 4; c++)
            CHECK(out[c] == 0xAB, "format 0x%04x wrote past its %d components", cases[k].format,
                  cases[k].n);
    }
    /* Luminance clamps at 1 (GL 1.1 section 4.3.2), in every type. */
    uint8_t bright[4] = { 200, 100, 0, 7 };
    GLubyte ub; GLuint ui; GLint in; GLfloat f;
    read_color(bright, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &ub);
    read_color(bright, 1, GL_LUMINANCE, GL_UNSIGNED_INT, &ui);
    read_color(bright, 1, GL_LUMINANCE, GL_INT, &in);
    read_color(bright, 1, GL_LUMINANCE, GL_FLOAT, &f);
    CHECK(ub == 255 && ui == 0xFFFFFFFFu && in == 2147483647 && f == 1.0f,
          "%u %u %d %g", ub, ui, in, f);
    /* GL_FLOAT luminance is summed in float, as Mesa does (its readings). */
    uint8_t grey1[4] = { 1, 1, 1, 0 }, grey43[4] = { 43, 43, 43, 0 };
    read_color(grey1, 1, GL_LUMINANCE, GL_FLOAT, &f);
    CHECK(f == 0.011764707043766975f, "%.17g", f);
    read_color(grey43, 1, GL_LUMINANCE, GL_FLOAT, &f);
    CHECK(f == 0.5058823823928833f, "%.17g", f);
    /* A buffer without alpha reads alpha as 1. */
    GLfloat rgba[4];
    read_color(px, 0, GL_RGBA, GL_FLOAT, rgba);
    CHECK(rgba[3] == 1.0f, "%g", rgba[3]);
    read_color(px, 0, GL_ALPHA, GL_UNSIGNED_BYTE, &ub);
    CHECK(ub == 255, "%u", ub);
}

typedef struct depth_golden {
    uint32_t z;
    GLubyte ub; GLbyte b; GLushort us; GLshort s; GLuint ui, ui_swapped; GLint i; GLfloat f;
} depth_golden;

static GLuint swap32(GLuint v)
{
    return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24);
}

static void check_depth(const depth_golden *g, size_t count, uint32_t depth_max)
{
    for (size_t k = 0; k < count; k++) {
        GLubyte ub; GLbyte b; GLushort us; GLshort s; GLuint ui, uis; GLint i; GLfloat f;
        read_depth(g[k].z, depth_max, GL_UNSIGNED_BYTE, GL_FALSE, &ub);
        read_depth(g[k].z, depth_max, GL_BYTE, GL_FALSE, &b);
        read_depth(g[k].z, depth_max, GL_UNSIGNED_SHORT, GL_FALSE, &us);
        read_depth(g[k].z, depth_max, GL_SHORT, GL_FALSE, &s);
        read_depth(g[k].z, depth_max, GL_UNSIGNED_INT, GL_FALSE, &ui);
        read_depth(g[k].z, depth_max, GL_UNSIGNED_INT, GL_TRUE, &uis);
        read_depth(g[k].z, depth_max, GL_INT, GL_FALSE, &i);
        read_depth(g[k].z, depth_max, GL_FLOAT, GL_FALSE, &f);
        uint32_t z = g[k].z;
        CHECK(ub == g[k].ub, "z %u ubyte %u", z, ub);
        CHECK(b == g[k].b, "z %u byte %d", z, b);
        CHECK(us == g[k].us, "z %u ushort %u", z, us);
        CHECK(s == g[k].s, "z %u short %d", z, s);
        CHECK(ui == g[k].ui, "z %u uint %u", z, ui);
        CHECK(swap32(uis) == g[k].ui_swapped, "z %u swapped uint %u", z, swap32(uis));
        CHECK(i == g[k].i, "z %u int %d", z, i);
        CHECK(f == g[k].f, "z %u float %.9g", z, f);
    }
}

static void test_depth(void)
{
    /* Mesa's readings of a 24-bit depth buffer. */
    static const depth_golden d24[] = {
        { 0, 0, 0, 0, 0, 0, 0, 0, 0.0f },
        { 5033164, 76, 37, 19660, 9829, 1288490060, 1288490111, 644245055, 0.299999982f },
        { 8388608, 127, 63, 32768, 16383, 2147483776u, 2147483903u, 1073741951, 0.50000006f },
        { 16777198, 254, 126, 65535, 32766, 4294962943u, 4294962943u, 2147481471, 0.999998987f },
        { 16777215, 255, 127, 65535, 32767, 4294967295u, 4294967295u, 2147483647, 1.0f },
        { 4276544, 64, 31, 16705, 8351, 1094795329, 1094795391, 547397695, 0.2549019157886505f },
        { 8421375, 127, 63, 32896, 16447, 2155872128u, 2155872255u, 1077936127, 0.501953125f },
        { 16177014, 245, 122, 63190, 31594, 4141315830u, 4141315839u, 2070657919, 0.9642252326011658f },
    };
    /* And of a 16-bit one. */
    static const depth_golden d16[] = {
        { 257, 0, 0, 257, 127, 16843009, 16843007, 8421503, 0.003921568393707275f },
        { 514, 1, 0, 514, 256, 33686018, 33686015, 16843007, 0.00784313678741455f },
        { 1028, 3, 1, 1028, 513, 67372036, 67372031, 33686015, 0.0156862735748291f },
        { 32896, 127, 63, 32896, 16447, 2155905152u, 2155905023u, 1077952511, 0.5019607543945312f },
        { 63190, 245, 122, 63190, 31594, 4141283030u, 4141283071u, 2070641535, 0.9642176032066345f },
        { 65535, 255, 127, 65535, 32767, 4294967295u, 4294967295u, 2147483647, 1.0f },
    };
    check_depth(d24, sizeof d24 / sizeof d24[0], 0xFFFFFFu);
    check_depth(d16, sizeof d16 / sizeof d16[0], 0xFFFFu);
}

static void test_swap_bytes(void)
{
    uint8_t fb[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    pgl_pack_source src = { .width = 2, .height = 1, .color = fb, .color_has_alpha = 1 };
    pgl_pixel_store s = store(0, 0, 0, 1, GL_TRUE);
    GLushort us[2];
    unsigned char ub[2];
    pgl_pack_pixels(&src, 0, 0, 2, 1, GL_RED, GL_UNSIGNED_SHORT, &s, us);
    CHECK(us[0] == 0x0101 * 1 && us[1] == 0x0505, "swap of replicated values is itself");
    pgl_pack_pixels(&src, 0, 0, 2, 1, GL_RED, GL_UNSIGNED_BYTE, &s, ub);
    CHECK(ub[0] == 1 && ub[1] == 5, "bytes do not swap");
    GLfloat f, want = 5.0f / 255.0f;
    unsigned char w[4];
    memcpy(w, &want, 4);
    pgl_pack_pixels(&src, 1, 0, 1, 1, GL_RED, GL_FLOAT, &s, &f);
    unsigned char got[4];
    memcpy(got, &f, 4);
    CHECK(got[0] == w[3] && got[1] == w[2] && got[2] == w[1] && got[3] == w[0], "float swapped");
    GLshort sh;
    pgl_pack_pixels(&src, 0, 0, 1, 1, GL_RED, GL_SHORT, &s, &sh);
    CHECK(sh == (GLshort)0x8000, "short 128 (0x0080) swapped: 0x%04x", (unsigned)(GLushort)sh);
}

/* The application-buffer layouts glReadPixels reads: BGR, rows padded by a longer row
 * length, top row stored first (OSMESA_Y_UP false). */
static void test_buffer_layout(void)
{
    /* 2 x 2, row length 3 pixels: stored row 0 is window row 1. */
    uint8_t fb[2 * 3 * 3] = {
        30, 20, 10,  60, 50, 40,  0, 0, 0,     /* window row 1 (top) */
        90, 80, 70,  120, 110, 100,  0, 0, 0,  /* window row 0 */
    };
    pgl_pack_source src = { .width = 2, .height = 2, .color = fb, .color_has_alpha = 0,
                            .color_bytes = 3, .color_offset = {2, 1, 0, 0},
                            .color_row_bytes = 9, .color_top_first = 1 };
    pgl_pixel_store s = store(0, 0, 0, 1, GL_FALSE);
    uint8_t out[16];
    pgl_pack_pixels(&src, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, &s, out);
    static const uint8_t want[16] = { 70, 80, 90, 255, 100, 110, 120, 255,
                                      10, 20, 30, 255, 40, 50, 60, 255 };
    CHECK(memcmp(out, want, 16) == 0, "BGR, padded rows, top first, alpha 1");
}

int main(void)
{
    test_buffer_layout();
    test_row_stride();
    test_layout_and_clipping();
    test_color_types();
    test_color_formats();
    test_depth();
    test_swap_bytes();
    if (failures) {
        fprintf(stderr, "test_pixel_pack: %d failures\n", failures);
        return 1;
    }
    printf("test_pixel_pack: all passed\n");
    return 0;
}
