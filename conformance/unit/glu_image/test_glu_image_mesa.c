/* PGL's gluScaleImage and gluBuild*Mipmap* against Mesa's libGLU (the SGI sample
 * implementation), both called in this process on one Mesa (OSMesa) context:
 *   - gluScaleImage: outputs for many sizes, formats, type pairs and pixel-store modes,
 *     element by element within one 16-bit step, and the error returns;
 *   - the builders: each side fills its own texture object, then every level's size and
 *     texels (glGetTexImage as RGBA bytes) must agree within 1, the return codes must be
 *     equal, and the caller's unpack modes must be back afterwards.
 * Built against the system headers only; PGL's side is pgl_side_mipmap.c. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "glu/mipmap.h"

#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif
#ifndef UNDER_ASAN
#define UNDER_ASAN 0
#endif

GLint pgltest_gluScaleImage(GLenum, GLsizei, GLsizei, GLenum, const void *, GLsizei, GLsizei,
                            GLenum, GLvoid *);
GLint pgltest_gluBuild1DMipmaps(GLenum, GLint, GLsizei, GLenum, GLenum, const void *);
GLint pgltest_gluBuild2DMipmaps(GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, const void *);
GLint pgltest_gluBuild1DMipmapLevels(GLenum, GLint, GLsizei, GLenum, GLenum, GLint, GLint,
                                     GLint, const void *);
GLint pgltest_gluBuild2DMipmapLevels(GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, GLint,
                                     GLint, GLint, const void *);

static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_BITMAP };
static const GLenum formats[] = { GL_COLOR_INDEX, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA,
                                  GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA };

static int components(GLenum f)
{
    return f == GL_RGBA ? 4 : f == GL_RGB ? 3 : f == GL_LUMINANCE_ALPHA ? 2 : 1;
}

static int type_bytes(GLenum t)
{
    return t == GL_UNSIGNED_BYTE || t == GL_BYTE ? 1
           : t == GL_UNSIGNED_SHORT || t == GL_SHORT ? 2
           : t == GL_BITMAP ? 0 : 4;
}

static unsigned rng(void)
{
    return (unsigned)(check_rand(0, 4294967296.0));
}

/* A client image of random elements; floats in [0, 1] (GLU converts them unclamped). */
static void fill_random(unsigned char *p, size_t bytes, GLenum type)
{
    if (type == GL_FLOAT) {
        for (size_t i = 0; i + 4 <= bytes; i += 4) {
            const float f = (float)check_rand(0, 1);
            memcpy(p + i, &f, 4);
        }
        for (size_t i = bytes & ~(size_t)3; i < bytes; i++)
            p[i] = 0;
        return;
    }
    for (size_t i = 0; i < bytes; i++)
        p[i] = (unsigned char)rng();
}

typedef struct store_case {
    GLint alignment, row_length, skip_rows, skip_pixels, lsb_first, swap_bytes;
} store_case;

static const store_case stores[] = {
    { 4, 0, 0, 0, 0, 0 },
    { 1, 0, 0, 0, 0, 0 },
    { 8, 23, 2, 3, 1, 1 },
    { 2, 0, 1, 5, 0, 1 },
};

static void set_store(bool pack, const store_case *s)
{
    glPixelStorei(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, s->alignment);
    glPixelStorei(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, s->row_length);
    glPixelStorei(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, s->skip_rows);
    glPixelStorei(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, s->skip_pixels);
    glPixelStorei(pack ? GL_PACK_LSB_FIRST : GL_UNPACK_LSB_FIRST, s->lsb_first);
    glPixelStorei(pack ? GL_PACK_SWAP_BYTES : GL_UNPACK_SWAP_BYTES, s->swap_bytes);
}

/* Generous room for an image under any of the store cases. */
static size_t room(int w, int h, GLenum format, GLenum type)
{
    const size_t groups = (size_t)(w > 23 ? w : 23) + 8;
    const size_t eb = type == GL_BITMAP ? 1 : (size_t)type_bytes(type);
    return (groups * (size_t)components(format) * eb + 16) * (size_t)(h + 4);
}

/* One element of an output buffer as a number, in the swapped order when pack swaps. */
static double element(const unsigned char *p, GLenum type, bool swap)
{
    unsigned char b[4];
    const int n = type_bytes(type);
    for (int i = 0; i < n; i++)
        b[i] = swap ? p[n - 1 - i] : p[i];
    switch (type) {
    case GL_UNSIGNED_BYTE: return b[0];
    case GL_BYTE: return (int8_t)b[0];
    case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, b, 2); return v; }
    case GL_SHORT: { int16_t v; memcpy(&v, b, 2); return v; }
    case GL_UNSIGNED_INT: { uint32_t v; memcpy(&v, b, 4); return v; }
    case GL_INT: { int32_t v; memcpy(&v, b, 4); return v; }
    default: { float v; memcpy(&v, b, 4); return v; }
    }
}

/* One 16-bit step of GLU's internal image, in the output type's units. */
static double tolerance(GLenum type, bool index)
{
    if (index)
        return 1;
    switch (type) {
    case GL_UNSIGNED_INT: return 65537 * 1.01;
    case GL_INT: return 32769 * 1.01;
    case GL_FLOAT: return 1.01 / 65535;
    default: return 1;
    }
}

static int scale_cases;
static long scale_elements, scale_inexact;

static void compare_scale(GLenum format, GLenum tin, GLenum tout, int wi, int hi, int wo, int ho,
                          const store_case *unpack, const store_case *pack)
{
    const size_t in_bytes = room(wi, hi, format, tin), out_bytes = room(wo, ho, format, tout);
    unsigned char *in = malloc(in_bytes), *a = malloc(out_bytes), *b = malloc(out_bytes);
    fill_random(in, in_bytes, tin);
    memset(a, 0xcd, out_bytes);
    memset(b, 0xcd, out_bytes);
    set_store(false, unpack);
    set_store(true, pack);
    const GLint ra = gluScaleImage(format, wi, hi, tin, in, wo, ho, tout, a);
    const GLint rb = pgltest_gluScaleImage(format, wi, hi, tin, in, wo, ho, tout, b);
    CHECK(ra == rb, "gluScaleImage %#x %#x->%#x %dx%d->%dx%d returns %d, Mesa %d", format, tin,
          tout, wi, hi, wo, ho, rb, ra);
    scale_cases++;
    int bad = 0;
    if (tout == GL_BITMAP) {
        for (size_t i = 0; i < out_bytes; i++)
            bad += a[i] != b[i];
    } else {
        const int n = type_bytes(tout);
        const bool swap = pack->swap_bytes && n > 1;
        const double tol = tolerance(tout, format == GL_COLOR_INDEX);
        for (size_t i = 0; i + (size_t)n <= out_bytes; i += (size_t)n) {
            const double va = element(a + i, tout, swap), vb = element(b + i, tout, swap);
            scale_elements++;
            scale_inexact += va != vb;
            if (!(va - vb <= tol && vb - va <= tol)) {
                if (bad++ == 0)
                    CHECK(0, "gluScaleImage %#x %#x->%#x %dx%d->%dx%d store %d/%d: byte %zu "
                          "is %g, Mesa %g", format, tin, tout, wi, hi, wo, ho,
                          (int)(unpack - stores), (int)(pack - stores), i, vb, va);
            }
        }
    }
    if (bad && tout == GL_BITMAP)
        CHECK(0, "gluScaleImage bitmap %#x %#x %dx%d->%dx%d: %d bytes differ", format, tin, wi,
              hi, wo, ho, bad);
    free(in);
    free(a);
    free(b);
}

static void test_scale_image(void)
{
    static const int sizes[][4] = { { 1, 1, 1, 1 }, { 3, 5, 4, 4 }, { 7, 2, 6, 3 },
                                    { 8, 8, 16, 16 }, { 16, 4, 2, 9 }, { 5, 17, 32, 8 },
                                    { 13, 9, 13, 9 }, { 8, 6, 4, 3 }, { 30, 1, 7, 1 } };
    for (size_t f = 0; f < sizeof formats / sizeof *formats; f++)
        for (size_t ti = 0; ti < sizeof types / sizeof *types; ti++)
            for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
                const GLenum tin = types[ti];
                const GLenum tout = types[(ti + s) % (sizeof types / sizeof *types)];
                const store_case *u = &stores[s % 4], *p = &stores[(s + f) % 4];
                compare_scale(formats[f], tin, tout, sizes[s][0], sizes[s][1], sizes[s][2],
                              sizes[s][3], u, p);
            }
    set_store(false, &stores[0]);
    set_store(true, &stores[0]);
    /* the error returns, in SGI's order of checks */
    unsigned char buf[64] = { 0 };
    static const int bad[][4] = { { -1, 2, 2, 2 }, { 2, 2, 0, 2 }, { 2, -3, 2, 2 },
                                  { 0, -1, 2, 2 } };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        const GLint ra = gluScaleImage(GL_RGB, bad[i][0], bad[i][1], GL_UNSIGNED_BYTE, buf,
                                       bad[i][2], bad[i][3], GL_UNSIGNED_BYTE, buf);
        const GLint rb = pgltest_gluScaleImage(GL_RGB, bad[i][0], bad[i][1], GL_UNSIGNED_BYTE,
                                               buf, bad[i][2], bad[i][3], GL_UNSIGNED_BYTE, buf);
        CHECK(ra == rb, "gluScaleImage sizes %d %d %d %d: %d, Mesa %d", bad[i][0], bad[i][1],
              bad[i][2], bad[i][3], rb, ra);
    }
    const GLenum bad_enums[][3] = { { GL_RGBA, GL_DOUBLE, GL_UNSIGNED_BYTE },
                                    { GL_RGBA, GL_UNSIGNED_BYTE, 0x1234 },
                                    { GL_TEXTURE_2D, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE } };
    for (size_t i = 0; i < sizeof bad_enums / sizeof *bad_enums; i++) {
        const GLint ra = gluScaleImage(bad_enums[i][0], 2, 2, bad_enums[i][1], buf, 2, 2,
                                       bad_enums[i][2], buf);
        const GLint rb = pgltest_gluScaleImage(bad_enums[i][0], 2, 2, bad_enums[i][1], buf, 2,
                                               2, bad_enums[i][2], buf);
        CHECK(ra == rb && ra == GLU_INVALID_ENUM, "gluScaleImage enums %zu: %d, Mesa %d", i, rb,
              ra);
    }
}

/* The texture each side built, level by level: sizes equal, texels within 1. */
static int levels_compared;
static long texels_compared, texels_off_by_one;

static void compare_textures(GLenum target, GLuint ta, GLuint tb, const char *what,
                             int unreliable_level)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
    for (int level = 0; level < 16; level++) {
        GLint wa = 0, ha = 0, wb = 0, hb = 0;
        glBindTexture(target, ta);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &wa);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &ha);
        glBindTexture(target, tb);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &wb);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &hb);
        CHECK(wa == wb && ha == hb, "%s level %d: %dx%d, Mesa %dx%d", what, level, wb, hb, wa,
              ha);
        if (wa == 0 || wa != wb || ha != hb || level == unreliable_level)
            continue;
        const size_t n = (size_t)wa * (size_t)ha * 4;
        unsigned char *a = malloc(n), *b = malloc(n);
        glBindTexture(target, ta);
        glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, a);
        glBindTexture(target, tb);
        glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, b);
        levels_compared++;
        texels_compared += (long)n;
        for (size_t i = 0; i < n; i++) {
            texels_off_by_one += abs(a[i] - b[i]) == 1;
            if (abs(a[i] - b[i]) > 1) {
                CHECK(0, "%s level %d (%dx%d): byte %zu is %d, Mesa %d", what, level, wa, ha, i,
                      b[i], a[i]);
                break;
            }
        }
        free(a);
        free(b);
    }
}

static void check_unpack_restored(const store_case *s, const char *what)
{
    GLint v[6];
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[0]);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[1]);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[2]);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[3]);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &v[4]);
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v[5]);
    CHECK(v[0] == s->alignment && v[1] == s->row_length && v[2] == s->skip_rows &&
              v[3] == s->skip_pixels && v[4] == s->lsb_first && v[5] == s->swap_bytes,
          "%s: unpack modes not restored", what);
}

static GLenum internal_of(GLenum format)
{
    return format == GL_COLOR_INDEX ? GL_LUMINANCE : format;
}

typedef enum { BUILD_MIPMAPS, BUILD_LEVELS } build_kind;

static void compare_build(bool two_d, build_kind kind, GLenum format, GLenum type, int w, int h,
                          int level, int base, int max, const store_case *s)
{
    char what[160];
    snprintf(what, sizeof what, "gluBuild%dDMipmap%s %#x %#x %dx%d levels %d %d %d store %d",
             two_d ? 2 : 1, kind == BUILD_LEVELS ? "Levels" : "s", format, type, w, h, level,
             base, max, (int)(s - stores));
    const GLenum target = two_d ? GL_TEXTURE_2D : GL_TEXTURE_1D;
    const size_t bytes = room(w, h, format, type);
    unsigned char *data = malloc(bytes);
    fill_random(data, bytes, type);
    /* The first level SGI's GLU makes itself (the halved caller's image when that is
     * level 0 as it is, else the scaled level 0) goes to the GL with the caller's unpack
     * alignment but unpadded rows, so where rows needed padding Mesa reads the wrong
     * bytes, past its buffer: that level is not comparable. */
    const bool as_given = kind == BUILD_LEVELS || ((w & (w - 1)) == 0 && (h & (h - 1)) == 0);
    const int made_w = as_given ? (w > 1 ? w / 2 : 1)
                                : w > 0 ? pgl_glu_nearest_power((unsigned)w) : 1;
    const bool unpadded = type != GL_BITMAP &&
                          (size_t)made_w * components(format) * type_bytes(type) %
                                  (size_t)s->alignment != 0;
    const int made_level = (kind == BUILD_LEVELS ? level : 0) + (as_given ? 1 : 0);
    const int unreliable = two_d && unpadded ? made_level : -1;
    /* Under AddressSanitizer, Mesa's overread would stop the test: where it would happen
     * (the call succeeds and a made level needs padding) Mesa's side is skipped. PGL's
     * side runs first to tell. */
    const bool overread = unreliable >= 0 && UNDER_ASAN;
    bool mesa_ran = false;
    GLuint tex[2];
    glGenTextures(2, tex);
    GLint rc[2] = { 0, 0 };
    for (int side = 1; side >= 0; side--) {
        if (side == 0 && overread && rc[1] == 0)
            break;
        mesa_ran = side == 0;
        glBindTexture(target, tex[side]);
        set_store(false, s);
        const GLint internal = (GLint)internal_of(format);
        if (two_d && kind == BUILD_MIPMAPS)
            rc[side] = (side ? pgltest_gluBuild2DMipmaps : gluBuild2DMipmaps)(
                target, internal, w, h, format, type, data);
        else if (two_d)
            rc[side] = (side ? pgltest_gluBuild2DMipmapLevels : gluBuild2DMipmapLevels)(
                target, internal, w, h, format, type, level, base, max, data);
        else if (kind == BUILD_MIPMAPS)
            rc[side] = (side ? pgltest_gluBuild1DMipmaps : gluBuild1DMipmaps)(
                target, internal, w, format, type, data);
        else
            rc[side] = (side ? pgltest_gluBuild1DMipmapLevels : gluBuild1DMipmapLevels)(
                target, internal, w, format, type, level, base, max, data);
        check_unpack_restored(s, what);
        while (glGetError() != GL_NO_ERROR) {
        }
    }
    set_store(false, &stores[0]);
    if (mesa_ran) {
        CHECK(rc[0] == rc[1], "%s: returns %d, Mesa %d", what, rc[1], rc[0]);
        compare_textures(target, tex[0], tex[1], what, unreliable);
    }
    glDeleteTextures(2, tex);
    free(data);
}

static void test_builders(void)
{
    static const int sizes[][2] = { { 1, 1 }, { 8, 8 }, { 16, 2 }, { 1, 32 }, { 5, 7 },
                                    { 24, 12 }, { 100, 3 }, { 6, 64 }, { 33, 47 } };
    static const GLenum tex_formats[] = { GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                          GL_ALPHA, GL_RED };
    for (size_t f = 0; f < sizeof tex_formats / sizeof *tex_formats; f++)
        for (size_t t = 0; t < sizeof types / sizeof *types; t++)
            for (size_t z = 0; z < sizeof sizes / sizeof *sizes; z++) {
                const store_case *s = &stores[(f + t + z) % 4];
                compare_build(true, BUILD_MIPMAPS, tex_formats[f], types[t], sizes[z][0],
                              sizes[z][1], 0, 0, 0, s);
                compare_build(false, BUILD_MIPMAPS, tex_formats[f], types[t], sizes[z][0] * 3,
                              1, 0, 0, 0, s);
            }
    /* levels: a sub-range, a user level above 0, and the illegal combinations */
    static const int ranges[][3] = { { 0, 0, 3 }, { 0, 1, 2 }, { 2, 2, 6 }, { 1, 3, 4 },
                                     { 0, 0, 9 }, { 1, 0, 2 }, { 0, 3, 2 }, { 0, -1, 2 } };
    for (size_t r = 0; r < sizeof ranges / sizeof *ranges; r++)
        for (size_t t = 0; t < sizeof types / sizeof *types; t++) {
            compare_build(true, BUILD_LEVELS, GL_RGBA, types[t], 16, 4, ranges[r][0],
                          ranges[r][1], ranges[r][2], &stores[r % 4]);
            compare_build(false, BUILD_LEVELS, GL_LUMINANCE, types[t], 32, 1, ranges[r][0],
                          ranges[r][1], ranges[r][2], &stores[(r + 1) % 4]);
        }
    /* argument errors */
    compare_build(true, BUILD_MIPMAPS, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 4, 4, 0, 0, 0,
                  &stores[0]);
    compare_build(true, BUILD_MIPMAPS, GL_RGBA, GL_DOUBLE, 4, 4, 0, 0, 0, &stores[0]);
    compare_build(true, BUILD_MIPMAPS, GL_RGBA, GL_UNSIGNED_BYTE, 0, 4, 0, 0, 0, &stores[0]);
    compare_build(false, BUILD_MIPMAPS, GL_RGBA, GL_UNSIGNED_BYTE, -2, 1, 0, 0, 0, &stores[0]);
    compare_build(true, BUILD_LEVELS, GL_RGBA, GL_UNSIGNED_BYTE, 6, 4, 0, 0, 2, &stores[0]);
    compare_build(false, BUILD_LEVELS, GL_RGBA, GL_UNSIGNED_BYTE, 12, 1, 0, 0, 2, &stores[0]);
    /* wider than GL_MAX_TEXTURE_SIZE: the proxy texture decides the size */
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    compare_build(false, BUILD_MIPMAPS, GL_LUMINANCE, GL_UNSIGNED_BYTE, 3 * max, 1, 0, 0, 0,
                  &stores[0]);
}

/* The level-0 sizes Mesa's builder picks for widths 1..64 (printed: the measurement). */
static void test_sizes(void)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    printf("GL_MAX_TEXTURE_SIZE %d; gluBuild1DMipmaps level-0 widths:", max);
    unsigned char data[64 * 4] = { 0 };
    for (int w = 1; w <= 64; w++) {
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_1D, t);
        gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, w, GL_RGBA, GL_UNSIGNED_BYTE, data);
        GLint got = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &got);
        printf(" %d:%d", w, got);
        glDeleteTextures(1, &t);
        CHECK(got == pgl_glu_nearest_power((unsigned)w), "width %d: Mesa picks %d, PGL %d", w,
              got, pgl_glu_nearest_power((unsigned)w));
    }
    printf("\n");
}

int main(void)
{
    static unsigned char buf[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 8)) {
        fprintf(stderr, "test_glu_image_mesa: no OSMesa context\n");
        return 1;
    }
    test_sizes();
    test_scale_image();
    test_builders();
    printf("%d gluScaleImage cases (%ld elements, %ld not identical), %d mipmap levels "
           "compared (%ld texel bytes, %ld off by one)\n", scale_cases, scale_elements,
           scale_inexact, levels_compared, texels_compared, texels_off_by_one);
    OSMesaDestroyContext(ctx);
    return check_result("test_glu_image_mesa");
}
