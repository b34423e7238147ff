/* Properties of GLU's pure image arithmetic (src/glu/mipmap.c), without a GL context:
 * box filters keep constant images constant and average 2x2 boxes with SGI's rounding,
 * unpacking and packing invert each other and honour the pixel-store modes, and sizes
 * round to powers of two as SGI's nearestPower defines it. Then the entry points on
 * PGL's own GL (compiled in under pgltest_ names, pgl_side_mipmap.c): gluScaleImage reads
 * PGL's pack and unpack modes, and the builders put the unpack modes back. Agreement
 * with Mesa's libGLU itself is test_glu_image_mesa's job. */
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "glu/mipmap.h"

static void test_powers(void)
{
    /* down to a power of two, but up when the two leading bits are set */
    static const unsigned in[] = { 1, 2, 3, 4, 5, 6, 7, 8, 11, 12, 13, 24, 95, 96, 1000 };
    static const int want[] = { 1, 2, 4, 4, 4, 8, 8, 8, 8, 16, 16, 32, 64, 128, 1024 };
    for (size_t i = 0; i < sizeof in / sizeof *in; i++)
        CHECK(pgl_glu_nearest_power(in[i]) == want[i], "nearest power of %u: %d, want %d",
              in[i], pgl_glu_nearest_power(in[i]), want[i]);
    CHECK(pgl_glu_log2_exact(64) == 6 && pgl_glu_log2_exact(1) == 0 &&
              pgl_glu_log2_exact(12) == -1 && pgl_glu_log2_exact(0) == -1,
          "log2 of powers of two");
}

static void test_scale16_constant(void)
{
    static GLushort in[40 * 40 * 4], out[64 * 64 * 4];
    for (size_t i = 0; i < sizeof in / sizeof *in; i++)
        in[i] = (GLushort)(i % 4 == 3 ? 65535 : 1000 * (i % 4));
    static const int sizes[][4] = { { 40, 40, 64, 64 }, { 40, 40, 7, 3 }, { 13, 5, 8, 8 },
                                    { 40, 40, 20, 20 }, { 3, 1, 1, 1 } };
    for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
        pgl_glu_scale16(4, sizes[s][0], sizes[s][1], in, sizes[s][2], sizes[s][3], out);
        for (int p = 0; p < sizes[s][2] * sizes[s][3]; p++)
            for (int k = 0; k < 4; k++) {
                const int want = k == 3 ? 65535 : 1000 * k, got = out[p * 4 + k];
                CHECK(abs(got - want) <= 1, "scale16 case %zu pixel %d.%d: %d, want %d", s, p,
                      k, got, want);
            }
    }
}

static void test_halve_typed(void)
{
    /* 2x2 ubyte boxes round to nearest ((sum + 2) / 4); pairs truncate */
    const unsigned char box[8] = { 1, 10, 2, 20, 3, 30, 4, 41 }; /* 2x2, 2 components */
    unsigned char out[2];
    const pgl_glu_typed im = { box, 2, 2, 2, GL_UNSIGNED_BYTE, 4, false };
    pgl_glu_halve_typed(&im, out);
    CHECK(out[0] == 3 && out[1] == 25, "2x2 ubyte halving: %d %d", out[0], out[1]);
    const unsigned char row[4] = { 1, 2, 7, 8 };
    const pgl_glu_typed line = { row, 4, 1, 1, GL_UNSIGNED_BYTE, 4, false };
    pgl_glu_halve_typed(&line, out);
    CHECK(out[0] == 1 && out[1] == 7, "pair halving truncates: %d %d", out[0], out[1]);
    /* SGI's typed halving "swaps" by reading little-endian: no swap on x86 */
    const unsigned char shorts[8] = { 0x01, 0x00, 0x03, 0x00, 0x05, 0x00, 0x07, 0x00 };
    GLushort h;
    const pgl_glu_typed sw = { shorts, 2, 2, 1, GL_UNSIGNED_SHORT, 4, true };
    pgl_glu_halve_typed(&sw, &h);
    CHECK(h == (1 + 3 + 5 + 7 + 2) / 4, "swapped ushort halving: %#x", h);
    /* floats average exactly */
    const float f[4] = { 0.25f, 0.5f, 0.75f, 1.0f };
    float fo;
    const pgl_glu_typed fi = { f, 2, 2, 1, GL_FLOAT, 8, false };
    pgl_glu_halve_typed(&fi, &fo);
    CHECK(fo == 0.625f, "float halving: %g", fo);
}

/* SGI's shrink clamps the last box's bottom edge to the last input row with the weight
 * of the edge's fraction, which is zero: that row drops out of the last output row, so
 * only the rows above it must stay constant. */
static void test_scale_typed_constant(void)
{
    static unsigned char in[30 * 17 * 3];
    static unsigned char out[64 * 64 * 3];
    for (size_t i = 0; i < sizeof in; i++)
        in[i] = (unsigned char)(i % 3 == 0 ? 200 : i % 3 == 1 ? 17 : 255);
    static const int sizes[][2] = { { 16, 16 }, { 8, 4 }, { 64, 32 }, { 7, 5 }, { 11, 6 } };
    for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
        const pgl_glu_typed im = { in, 30, 17, 3, GL_UNSIGNED_BYTE, 30 * 3, false };
        pgl_glu_scale_typed(&im, sizes[s][0], sizes[s][1], out);
        for (int p = 0; p < sizes[s][0] * (sizes[s][1] - 1); p++) {
            CHECK(abs(out[p * 3] - 200) <= 1 && abs(out[p * 3 + 1] - 17) <= 1 &&
                      out[p * 3 + 2] >= 254,
                  "typed scale to %dx%d pixel %d: %d %d %d", sizes[s][0], sizes[s][1], p,
                  out[p * 3], out[p * 3 + 1], out[p * 3 + 2]);
        }
    }
}

static void test_pack_roundtrip(void)
{
    /* skip rows and pixels, a row length and alignment 8 select the same elements both ways */
    const pgl_glu_store st = { .alignment = 8, .row_length = 7, .skip_rows = 2,
                               .skip_pixels = 3, .swap_bytes = 1 };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT,
                                    GL_FLOAT };
    for (size_t t = 0; t < sizeof types / sizeof *types; t++) {
        unsigned char buf[1024];
        GLushort in[4 * 3 * 2], back[4 * 3 * 2];
        for (size_t i = 0; i < sizeof in / sizeof *in; i++)
            in[i] = (GLushort)(types[t] == GL_UNSIGNED_BYTE ? (i * 37 % 256) * 257 : i * 2711);
        memset(buf, 0, sizeof buf);
        pgl_glu_pack16(&st, 4, 3, GL_LUMINANCE_ALPHA, types[t], in, buf);
        pgl_glu_unpack16(&st, 4, 3, GL_LUMINANCE_ALPHA, types[t], buf, back);
        for (size_t i = 0; i < sizeof in / sizeof *in; i++)
            CHECK(abs(in[i] - back[i]) <= 1, "type %#x element %zu: %d back as %d", types[t], i,
                  in[i], back[i]);
    }
    /* bitmaps: msb first by default, bits set above half intensity */
    const pgl_glu_store bits = { .alignment = 1 };
    const GLushort v[10] = { 65535, 0, 0, 40000, 0, 0, 0, 0, 65535, 1 };
    unsigned char b[2] = { 0, 0 };
    pgl_glu_pack16(&bits, 10, 1, GL_LUMINANCE, GL_BITMAP, v, b);
    CHECK(b[0] == 0x90 && (b[1] & 0xc0) == 0x80, "bitmap pack: %#x %#x", b[0], b[1]);
    GLushort w[10];
    pgl_glu_unpack16(&bits, 10, 1, GL_LUMINANCE, GL_BITMAP, b, w);
    CHECK(w[0] == 65535 && w[1] == 0 && w[3] == 65535 && w[8] == 65535 && w[9] == 0,
          "bitmap unpack");
    CHECK(pgl_glu_row_stride(&st, 4, GL_RGB, GL_UNSIGNED_BYTE) == 24,
          "row stride of 7 RGB bytes at alignment 8");
}

GLint pgltest_gluScaleImage(GLenum, GLsizei, GLsizei, GLenum, const void *, GLsizei, GLsizei,
                            GLenum, GLvoid *);
GLint pgltest_gluBuild2DMipmaps(GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, const void *);
GLint pgltest_gluBuild1DMipmaps(GLenum, GLint, GLsizei, GLenum, GLenum, const void *);

static void set_store(GLenum first, const pgl_glu_store *s)
{
    /* first: GL_PACK_SWAP_BYTES or GL_UNPACK_SWAP_BYTES, the modes follow in enum order */
    glPixelStorei(first + 0, s->swap_bytes);
    glPixelStorei(first + 1, s->lsb_first);
    glPixelStorei(first + 2, s->row_length);
    glPixelStorei(first + 3, s->skip_rows);
    glPixelStorei(first + 4, s->skip_pixels);
    glPixelStorei(first + 5, s->alignment);
}

static void test_on_pgl(void)
{
    static unsigned char color[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    CHECK(ctx && OSMesaMakeCurrent(ctx, color, GL_UNSIGNED_BYTE, 16, 16), "PGL context");
    if (!ctx)
        return;
    const pgl_glu_store unpack = { .alignment = 8, .row_length = 11, .skip_rows = 1,
                                   .skip_pixels = 2, .swap_bytes = 1 };
    const pgl_glu_store pack = { .alignment = 2, .row_length = 9, .skip_rows = 2,
                                 .skip_pixels = 1, .lsb_first = 1 };
    set_store(GL_UNPACK_SWAP_BYTES, &unpack);
    set_store(GL_PACK_SWAP_BYTES, &pack);
    static unsigned char in[4096], got[4096], want[4096];
    for (size_t i = 0; i < sizeof in; i++)
        in[i] = (unsigned char)(i * 131 + 7);
    static const GLenum types[][2] = { { GL_UNSIGNED_SHORT, GL_UNSIGNED_BYTE },
                                       { GL_UNSIGNED_BYTE, GL_BITMAP },
                                       { GL_SHORT, GL_UNSIGNED_INT } };
    for (size_t t = 0; t < sizeof types / sizeof *types; t++) {
        memset(got, 0x5a, sizeof got);
        memset(want, 0x5a, sizeof want);
        const GLint rc = pgltest_gluScaleImage(GL_RGB, 7, 5, types[t][0], in, 6, 3, types[t][1],
                                               got);
        GLushort a[7 * 5 * 3], b[6 * 3 * 3];
        pgl_glu_unpack16(&unpack, 7, 5, GL_RGB, types[t][0], in, a);
        pgl_glu_scale16(3, 7, 5, a, 6, 3, b);
        pgl_glu_pack16(&pack, 6, 3, GL_RGB, types[t][1], b, want);
        CHECK(rc == 0 && memcmp(got, want, sizeof got) == 0,
              "gluScaleImage on PGL (types %#x -> %#x) does not use PGL's pixel-store modes",
              types[t][0], types[t][1]);
    }
    /* the builders hand levels to the GL and put the caller's unpack modes back */
    CHECK(pgltest_gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 5, 3, GL_RGB, GL_UNSIGNED_BYTE, in) ==
              0, "gluBuild2DMipmaps on PGL");
    CHECK(pgltest_gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 6, GL_RGB, GL_SHORT, in) == 0,
          "gluBuild1DMipmaps on PGL");
    GLint v[6];
    for (int i = 0; i < 6; i++)
        glGetIntegerv(GL_UNPACK_SWAP_BYTES + (GLenum)i, &v[i]);
    CHECK(v[0] == 1 && v[1] == 0 && v[2] == 11 && v[3] == 1 && v[4] == 2 && v[5] == 8,
          "unpack modes after the builders: %d %d %d %d %d %d", v[0], v[1], v[2], v[3], v[4],
          v[5]);
    while (glGetError() != GL_NO_ERROR) {
    }
    OSMesaDestroyContext(ctx);
}

int main(void)
{
    test_powers();
    test_scale16_constant();
    test_halve_typed();
    test_scale_typed_constant();
    test_pack_roundtrip();
    test_on_pgl();
    return check_result("test_glu_image");
}
