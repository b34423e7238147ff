/* Unit tests of src/texture's sampling against the specification's formulas (GL 1.1
 * sections 3.8.2 - 3.8.5, 3.8.9): mipmap completeness, the level of detail and the
 * level choice, wrap modes with and without border texels, the filters, every texture
 * environment mode with every base format (table 3.18), and span texturing (one lambda
 * per 2x2 quad, perspective division).
 *
 * Expected values are computed here from the formulas, independently of the code under
 * test; where PGL follows llvmpipe instead of an exact formula (8-bit filter weights,
 * the piecewise-linear log2) the tolerance says how far the two may be apart and
 * sample_vs_mesa checks the exact agreement with Mesa. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "texture/env.h"
#include "texture/sample.h"
#include "texture/shade.h"

static int failures, checks;

#define CHECK(cond, ...)                                                                      \
    do {                                                                                      \
        checks++;                                                                             \
        if (!(cond)) {                                                                        \
            failures++;                                                                       \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                                       \
            printf(__VA_ARGS__);                                                              \
            printf("\n");                                                                     \
        }                                                                                     \
    } while (0)

static uint32_t rng = 24681357u;
static uint32_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}
static float frnd(void)
{
    return (float)(rnd() % 1000001u) / 1000000.0f;
}

/* ---- building chains ---- */

static pgl_tex_levels chain;

static void clear_chain(void)
{
    for (int l = 0; l < PGL_MAX_TEXTURE_LEVELS; l++)
        pgl_tex_texels_release(chain.level[l].texels);
    memset(&chain, 0, sizeof chain);
}

/* Level l of interior size w x h (stored height 1 when dims is 1), every texel from fill. */
static void set_level(int l, int dims, int w, int h, int border, GLenum internal,
                      void (*fill)(int l, int i, int j, unsigned char *rgba))
{
    int sw = w + 2 * border, sh = dims == 1 ? 1 : h + 2 * border;
    pgl_tex_image *img = &chain.level[l];
    pgl_tex_texels_release(img->texels);
    img->texels = pgl_tex_texels_new((size_t)sw * (size_t)sh * 4);
    img->width = sw;
    img->height = sh;
    img->border = border;
    img->format.internal = internal;
    img->format.base = PGL_TEX_RGBA;
    for (int y = 0; y < sh; y++)
        for (int x = 0; x < sw; x++)
            fill(l, x - border, dims == 1 ? 0 : y - border, &img->texels->data[(y * sw + x) * 4]);
}

static void fill_level_grey(int l, int i, int j, unsigned char *p)
{
    (void)i;
    (void)j;
    p[0] = p[1] = p[2] = (unsigned char)(10 + 20 * l);
    p[3] = 255;
}

/* Texel (i, j) of level 0 gets a value telling i and j apart; border texels (i or j
 * outside 0..3 of a 4x4 interior) get 250. */
static void fill_coded(int l, int i, int j, unsigned char *p)
{
    (void)l;
    int inside = i >= 0 && i < 4 && j >= 0 && j < 4;
    p[0] = (unsigned char)(inside ? 10 + 40 * i : 250);
    p[1] = (unsigned char)(inside ? 10 + 40 * j : 250);
    p[2] = 0;
    p[3] = 255;
}

static void full_chain(int dims, int w, int h, int border,
                       void (*fill)(int, int, int, unsigned char *))
{
    clear_chain();
    for (int l = 0;; l++) {
        set_level(l, dims, w, h, border, GL_RGBA8, fill);
        if (w == 1 && h == 1)
            break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

static pgl_tex_sampler make_sampler(int dims, GLenum min, GLenum mag, GLenum wrap)
{
    pgl_tex_sampler s;
    memset(&s, 0, sizeof s);
    s.levels = &chain;
    s.dims = dims;
    s.params.min_filter = min;
    s.params.mag_filter = mag;
    s.params.wrap_s = s.params.wrap_t = wrap;
    s.params.border_color[0] = 0.2f;
    s.params.border_color[1] = 0.4f;
    s.params.border_color[2] = 0.6f;
    s.params.border_color[3] = 0.8f;
    int count = 0;
    if (!pgl_tex_complete(&chain, dims, min, &count))
        count = 0;
    s.level_count = count;
    return s;
}

/* ---- completeness (3.8.9) ---- */

static void test_completeness(void)
{
    int count;
    clear_chain();
    CHECK(!pgl_tex_complete(&chain, 2, GL_LINEAR, &count) && count == 0, "empty chain");

    full_chain(2, 8, 4, 0, fill_level_grey);
    CHECK(pgl_tex_complete(&chain, 2, GL_LINEAR_MIPMAP_LINEAR, &count) && count == 4,
          "8x4 chain has 4 levels, got %d", count);
    CHECK(pgl_tex_complete(&chain, 2, GL_LINEAR, &count) && count == 1, "no mipmaps: 1 level");

    set_level(2, 2, 2, 2, 0, GL_RGBA8, fill_level_grey); /* should be 2x1 */
    CHECK(!pgl_tex_complete(&chain, 2, GL_NEAREST_MIPMAP_NEAREST, &count), "wrong size");
    CHECK(pgl_tex_complete(&chain, 2, GL_NEAREST, &count) && count == 1,
          "a broken chain does not matter without mipmaps");

    full_chain(2, 8, 4, 0, fill_level_grey);
    chain.level[3].format.internal = GL_RGB8;
    CHECK(!pgl_tex_complete(&chain, 2, GL_LINEAR_MIPMAP_NEAREST, &count), "format differs");

    full_chain(2, 8, 4, 0, fill_level_grey);
    pgl_tex_texels_release(chain.level[3].texels);
    memset(&chain.level[3], 0, sizeof chain.level[3]);
    CHECK(!pgl_tex_complete(&chain, 2, GL_NEAREST_MIPMAP_LINEAR, &count), "1x1 level missing");

    full_chain(2, 8, 8, 1, fill_level_grey);
    CHECK(pgl_tex_complete(&chain, 2, GL_LINEAR_MIPMAP_LINEAR, &count) && count == 4,
          "bordered 8x8 chain, got %d", count);
    set_level(2, 2, 2, 2, 0, GL_RGBA8, fill_level_grey);
    CHECK(!pgl_tex_complete(&chain, 2, GL_LINEAR_MIPMAP_LINEAR, &count), "border differs");

    full_chain(1, 16, 1, 0, fill_level_grey);
    CHECK(pgl_tex_complete(&chain, 1, GL_LINEAR_MIPMAP_LINEAR, &count) && count == 5,
          "1D chain of 16 has 5 levels, got %d", count);

    full_chain(2, 8, 4, 0, fill_level_grey);
    pgl_tex_texels_release(chain.level[0].texels);
    memset(&chain.level[0], 0, sizeof chain.level[0]);
    CHECK(!pgl_tex_complete(&chain, 2, GL_LINEAR, &count) && count == 0, "level 0 missing");
}

/* ---- level of detail and level choice (3.8.2, 3.8.3) ---- */

static void test_lambda(void)
{
    for (int e = -10; e <= 12; e++)
        CHECK(pgl_tex_fast_log2(ldexpf(1.0f, e)) == (float)e, "fast log2 of 2^%d", e);
    for (int i = 0; i < 1000; i++) {
        float x = ldexpf(1.0f + frnd(), (int)(rnd() % 20u) - 10);
        float d = pgl_tex_fast_log2(x) - log2f(x);
        CHECK(d <= 1e-5f && d > -0.0861f, "fast log2(%g) off by %g", x, d);
    }
    /* rho = max of the two lengths (3.8.2). */
    for (int i = 0; i < 1000; i++) {
        float ux = 8 * frnd() - 4, vx = 8 * frnd() - 4, uy = 8 * frnd() - 4, vy = 8 * frnd() - 4;
        float rho = fmaxf(sqrtf(ux * ux + vx * vx), sqrtf(uy * uy + vy * vy));
        if (rho < 1e-3f)
            continue;
        float d = pgl_tex_lambda(ux, vx, uy, vy) - log2f(rho);
        CHECK(d <= 1e-5f && d > -0.044f, "lambda off by %g", d);
    }
    CHECK(pgl_tex_lambda(4, 0, 0, 4) == 2.0f, "lambda of a 4:1 minification");
    CHECK(pgl_tex_lambda(INFINITY, 0, 0, 0) < 0.0f, "infinite rho counts as 0");
    CHECK(pgl_tex_switchover(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 1) == 0.5f, "c = 0.5");
    CHECK(pgl_tex_switchover(GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, 1) == 0.5f, "c = 0.5");
    CHECK(pgl_tex_switchover(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, 1) == 0.0f, "c = 0");
    CHECK(pgl_tex_switchover(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, 1) == 0.0f, "c = 0");
    CHECK(pgl_tex_switchover(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 0) == 0.0f, "llvmpipe's c");
}

static void test_level_choice(void)
{
    /* Levels of 32x32 ... 1x1, level l uniformly grey (10 + 20 l) / 255. */
    full_chain(2, 32, 32, 0, fill_level_grey);
    const int last = 5;
    float c = pgl_tex_switchover(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, PGL_TEX_SPEC_SWITCHOVER);
    for (float lambda = -2.0f; lambda <= 8.0f; lambda += 0.0625f) {
        float out[4];
        /* Magnification: level 0 whatever the minification filter. */
        pgl_tex_sampler s = make_sampler(2, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT);
        pgl_tex_sample(&s, 0.3f, 0.6f, lambda, out);
        int d = (int)ceilf(lambda + 0.5f) - 1;
        d = lambda <= c ? 0 : d < 0 ? 0 : d > last ? last : d;
        CHECK(fabsf(out[0] * 255.0f - (float)(10 + 20 * d)) < 1e-3f,
              "NEAREST_MIPMAP_NEAREST lambda %g: level %d expected, got %g", lambda, d,
              out[0] * 255.0f);

        s = make_sampler(2, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, GL_REPEAT);
        pgl_tex_sample(&s, 0.3f, 0.6f, lambda, out);
        float expect;
        if (lambda <= 0.0f) {
            expect = 10.0f;
        } else {
            int d1 = (int)floorf(lambda);
            if (d1 >= last) {
                expect = (float)(10 + 20 * last);
            } else {
                float f = lambda - floorf(lambda);
                expect = (1.0f - f) * (float)(10 + 20 * d1) + f * (float)(10 + 20 * (d1 + 1));
            }
        }
        /* 8-bit weight: within one unit of the exact blend. */
        CHECK(fabsf(out[0] * 255.0f - expect) <= 1.0f,
              "LINEAR_MIPMAP_LINEAR lambda %g: %g expected, got %g", lambda, expect,
              out[0] * 255.0f);

        s = make_sampler(2, GL_LINEAR, GL_NEAREST, GL_REPEAT);
        pgl_tex_sample(&s, 0.3f, 0.6f, lambda, out);
        CHECK(out[0] * 255.0f == 10.0f, "LINEAR minification stays on level 0");
    }
}

/* ---- wrap and filters (3.8.3, 3.8.4) ---- */

static float coded(int i, int j, int ch)
{
    int inside = i >= 0 && i < 4 && j >= 0 && j < 4;
    if (ch >= 2)
        return ch == 2 ? 0.0f : 1.0f;
    if (!inside)
        return 250.0f / 255.0f;
    return (float)(10 + 40 * (ch == 0 ? i : j)) / 255.0f;
}

static int wrap_repeat(int i)
{
    return ((i % 4) + 4) % 4;
}

/* The specification's LINEAR value of channel ch at (s, t) on the 4x4 coded image: the
 * four texels around u - 1/2, v - 1/2, wrapped (REPEAT) or with border texel / colour
 * (CLAMP). */
static float spec_linear(float s, float t, GLenum wrap, int border, const float *bc, int ch)
{
    float u = s * 4.0f, v = t * 4.0f;
    if (wrap == GL_CLAMP) {
        u = fminf(fmaxf(u, 0.0f), 4.0f);
        v = fminf(fmaxf(v, 0.0f), 4.0f);
    }
    int i0 = (int)floorf(u - 0.5f), j0 = (int)floorf(v - 0.5f);
    float a = (u - 0.5f) - floorf(u - 0.5f), b = (v - 0.5f) - floorf(v - 0.5f);
    float sum = 0.0f;
    for (int dj = 0; dj < 2; dj++)
        for (int di = 0; di < 2; di++) {
            int i = i0 + di, j = j0 + dj;
            float value;
            if (wrap == GL_REPEAT)
                value = coded(wrap_repeat(i), wrap_repeat(j), ch);
            else if (i < 0 || i > 3 || j < 0 || j > 3)
                value = border ? coded(i, j, ch) : bc[ch];
            else
                value = coded(i, j, ch);
            sum += (di ? a : 1.0f - a) * (dj ? b : 1.0f - b) * value;
        }
    return sum;
}

static void test_wrap_and_filters(void)
{
    for (int border = 0; border <= 1; border++) {
        clear_chain();
        set_level(0, 2, 4, 4, border, GL_RGBA8, fill_coded);
        for (int w = 0; w < 2; w++) {
            GLenum wrap = w ? GL_CLAMP : GL_REPEAT;
            /* NEAREST: floor(u), wrapped or clamped to the array; never the border. */
            pgl_tex_sampler s = make_sampler(2, GL_NEAREST, GL_NEAREST, wrap);
            for (int k = 0; k < 400; k++) {
                float ss = 6 * frnd() - 3, tt = 6 * frnd() - 3, out[4];
                pgl_tex_sample(&s, ss, tt, 0.0f, out);
                int i = (int)floorf(ss * 4), j = (int)floorf(tt * 4);
                if (wrap == GL_REPEAT) {
                    i = wrap_repeat(i);
                    j = wrap_repeat(j);
                } else {
                    i = i < 0 ? 0 : i > 3 ? 3 : i;
                    j = j < 0 ? 0 : j > 3 ? 3 : j;
                }
                CHECK(fabsf(out[0] - coded(i, j, 0)) < 1e-6f
                          && fabsf(out[1] - coded(i, j, 1)) < 1e-6f,
                      "NEAREST %s border %d at (%g, %g): texel (%d, %d) expected",
                      w ? "CLAMP" : "REPEAT", border, ss, tt, i, j);
            }
            /* LINEAR: the specification's weights (8-bit ones under REPEAT). */
            s = make_sampler(2, GL_LINEAR, GL_LINEAR, wrap);
            float tol = wrap == GL_REPEAT ? 1.5f / 255.0f : 1e-5f;
            for (int k = 0; k < 2000; k++) {
                float ss = 3 * frnd() - 1, tt = 3 * frnd() - 1, out[4];
                pgl_tex_sample(&s, ss, tt, 0.0f, out);
                for (int ch = 0; ch < 4; ch++) {
                    float e = spec_linear(ss, tt, wrap, border, s.params.border_color, ch);
                    CHECK(fabsf(out[ch] - e) <= tol,
                          "LINEAR %s border %d at (%g, %g) ch %d: %g, got %g",
                          w ? "CLAMP" : "REPEAT", border, ss, tt, ch, e, out[ch]);
                }
            }
        }
    }
    /* Far outside, non-finite: some texel or the border colour, no crash. */
    clear_chain();
    set_level(0, 2, 4, 4, 0, GL_RGBA8, fill_coded);
    static const float odd[5] = {1e30f, -1e30f, INFINITY, -INFINITY, NAN};
    for (int w = 0; w < 2; w++)
        for (int f = 0; f < 2; f++) {
            GLenum filter = f ? GL_LINEAR : GL_NEAREST;
            pgl_tex_sampler s = make_sampler(2, filter, filter,
                                             w ? GL_CLAMP : GL_REPEAT);
            for (int a = 0; a < 5; a++) {
                float out[4];
                pgl_tex_sample(&s, odd[a], odd[4 - a], odd[a], out);
                CHECK(out[0] >= 0.0f && out[0] <= 1.0f, "odd coordinates give a value in range");
            }
        }
}

/* ---- the texture environment (table 3.18) ---- */

/* The table, written out per base format as the specification lists it. */
static void spec_env(GLenum mode, pgl_tex_base base, const float cc[4], const float t[4],
                     const float cf[4], float out[4])
{
    float L = t[0], I = t[0], A = t[3];
    memcpy(out, cf, 4 * sizeof(float));
    for (int c = 0; c < 3; c++) {
        float C = t[c];
        switch (base) {
        case PGL_TEX_ALPHA:
            break;
        case PGL_TEX_LUMINANCE:
        case PGL_TEX_LUMINANCE_ALPHA:
            out[c] = mode == GL_REPLACE ? L : mode == GL_MODULATE ? cf[c] * L
                   : mode == GL_BLEND ? cf[c] * (1 - L) + cc[c] * L : cf[c];
            break;
        case PGL_TEX_INTENSITY:
            out[c] = mode == GL_REPLACE ? I : mode == GL_MODULATE ? cf[c] * I
                   : mode == GL_BLEND ? cf[c] * (1 - I) + cc[c] * I : cf[c];
            break;
        case PGL_TEX_RGB:
            out[c] = mode == GL_REPLACE || mode == GL_DECAL ? C : mode == GL_MODULATE ? cf[c] * C
                   : cf[c] * (1 - C) + cc[c] * C;
            break;
        case PGL_TEX_RGBA:
            out[c] = mode == GL_REPLACE ? C : mode == GL_MODULATE ? cf[c] * C
                   : mode == GL_DECAL ? cf[c] * (1 - A) + C * A : cf[c] * (1 - C) + cc[c] * C;
            break;
        }
    }
    switch (base) {
    case PGL_TEX_ALPHA:
    case PGL_TEX_LUMINANCE_ALPHA:
    case PGL_TEX_RGBA:
        out[3] = mode == GL_REPLACE ? A : mode == GL_DECAL ? cf[3] : cf[3] * A;
        break;
    case PGL_TEX_INTENSITY:
        out[3] = mode == GL_REPLACE ? I : mode == GL_MODULATE ? cf[3] * I
               : mode == GL_BLEND ? cf[3] * (1 - I) + cc[3] * I : cf[3];
        break;
    default:
        out[3] = cf[3];
        break;
    }
}

static void test_env(void)
{
    static const GLenum modes[4] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE};
    for (int b = PGL_TEX_ALPHA; b <= PGL_TEX_RGBA; b++)
        for (int m = 0; m < 4; m++)
            for (int k = 0; k < 200; k++) {
                float r = frnd(), g = frnd(), bl = frnd(), a = frnd(), t[4], cf[4], cc[4];
                /* Stored as texture.h says the base format is stored. */
                switch ((pgl_tex_base)b) {
                case PGL_TEX_ALPHA: t[0] = t[1] = t[2] = 0; t[3] = a; break;
                case PGL_TEX_LUMINANCE: t[0] = t[1] = t[2] = r; t[3] = 1; break;
                case PGL_TEX_LUMINANCE_ALPHA: t[0] = t[1] = t[2] = r; t[3] = a; break;
                case PGL_TEX_INTENSITY: t[0] = t[1] = t[2] = t[3] = r; break;
                case PGL_TEX_RGB: t[0] = r; t[1] = g; t[2] = bl; t[3] = 1; break;
                case PGL_TEX_RGBA: t[0] = r; t[1] = g; t[2] = bl; t[3] = a; break;
                }
                for (int c = 0; c < 4; c++) {
                    cf[c] = frnd();
                    cc[c] = frnd();
                }
                float expect[4], got[4];
                spec_env(modes[m], (pgl_tex_base)b, cc, t, cf, expect);
                memcpy(got, cf, sizeof got);
                pgl_tex_env(modes[m], (pgl_tex_base)b, cc, t, got);
                for (int c = 0; c < 4; c++)
                    CHECK(fabsf(got[c] - expect[c]) <= 1e-6f,
                          "env mode %d base %d ch %d: %g, got %g",
                          m, b, c, expect[c], got[c]);
            }
}

/* ---- span texturing ---- */

static void test_shade_span(void)
{
    /* 64x64 ... 1x1, level l grey 10 + 20 l: the colour tells the level. */
    full_chain(2, 64, 64, 0, fill_level_grey);
    pgl_tex_unit unit;
    memset(&unit, 0, sizeof unit);
    unit.sampler = make_sampler(2, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
    unit.env_mode = GL_MODULATE;
    for (int scale = 0; scale <= 5; scale++) {
        /* s advances 2^scale texels per pixel: lambda = scale exactly. */
        pgl_tex_planes p = {0};
        p.sx = ldexpf(1.0f, scale) / 64.0f;
        p.ty = ldexpf(1.0f, scale) / 64.0f;
        p.q0 = 1.0f;
        float rgba[40][4];
        for (int i = 0; i < 40; i++)
            for (int c = 0; c < 4; c++)
                rgba[i][c] = 0.5f;
        pgl_tex_shade_span(&unit, &p, 3, 7, 40, 64, rgba);
        int level = scale;
        for (int i = 0; i < 40; i++)
            CHECK(fabsf(rgba[i][0] - 0.5f * (float)(10 + 20 * level) / 255.0f) < 1e-6f
                  && fabsf(rgba[i][3] - 0.5f) < 1e-6f,
                  "scale 2^%d pixel %d: level %d expected, got %g", scale, i, level, rgba[i][0]);
    }
    /* Perspective: lambda varies along the span but is one value per quad (pixels 2k and
     * 2k + 1), and the coordinate is s / q at each pixel. */
    pgl_tex_planes p = {0};
    p.ox = 0.0f;
    p.oy = 0.0f;
    p.s0 = 0.0f;
    p.sx = 0.05f;
    p.t0 = 0.0f;
    p.ty = 0.05f;
    p.q0 = 1.0f;
    p.qx = 0.03f;
    float rgba[60][4];
    for (int i = 0; i < 60; i++)
        for (int c = 0; c < 4; c++)
            rgba[i][c] = 1.0f;
    pgl_tex_shade_span(&unit, &p, 1, 10, 60, 64, rgba);
    /* Pixel 1 is alone in its quad (quad x 0..1): pixels 2k+1 and 2k+2 share a quad. */
    int levels_seen = 0;
    float prev = -1.0f;
    for (int i = 1; i + 1 < 60; i += 2) {
        CHECK(rgba[i][0] == rgba[i + 1][0], "pixels %d and %d of one quad differ", i + 1, i + 2);
        if (rgba[i][0] != prev)
            levels_seen++;
        prev = rgba[i][0];
    }
    CHECK(levels_seen >= 2, "perspective span crosses levels (%d seen)", levels_seen);
    /* The quad's lambda by the formula, for quad x 20..21 of row 10 (top row 11 in the
     * y-down view of a 64-row framebuffer: rows 10 and 11 form a quad). */
    {
        float q00 = 1.0f + 0.03f * 20.5f, q10 = 1.0f + 0.03f * 21.5f;
        float s00 = 0.05f * 20.5f / q00, s10 = 0.05f * 21.5f / q10;
        float t00 = 0.05f * 11.5f / q00, t10 = 0.05f * 11.5f / q10, t01 = 0.05f * 10.5f / q00;
        float lambda = pgl_tex_lambda((s10 - s00) * 64, (t10 - t00) * 64, 0.0f, (t01 - t00) * 64);
        int d = (int)ceilf(lambda + 0.5f) - 1;
        d = lambda <= 0.0f ? 0 : d < 0 ? 0 : d > 6 ? 6 : d;
        CHECK(fabsf(rgba[19][0] - (float)(10 + 20 * d) / 255.0f) < 1e-6f,
              "perspective quad level %d expected, got %g", d, rgba[19][0] * 255.0f);
    }
    /* A row cut into spans anywhere textures every pixel as the whole row does: lambda
     * belongs to the quad (its lanes or the scalar tail compute the same value), and
     * with dyadic planes the coordinates are exact wherever a span starts. */
    {
        pgl_tex_planes d = {0};
        d.sx = 1.0f / 32.0f;
        d.sy = 1.0f / 128.0f;
        d.tx = 1.0f / 256.0f;
        d.ty = 1.0f / 16.0f;
        d.q0 = 1.0f;
        d.qx = 1.0f / 64.0f;
        d.qy = 1.0f / 128.0f;
        static const GLenum filters[3] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR,
                                          GL_NEAREST_MIPMAP_LINEAR};
        for (int f = 0; f < 3; f++) {
            unit.sampler = make_sampler(2, filters[f], GL_LINEAR, GL_REPEAT);
            for (int row = 20; row < 24; row++) {
                float whole[150][4], cut[150][4];
                for (int i = 0; i < 150; i++)
                    for (int c = 0; c < 4; c++)
                        whole[i][c] = cut[i][c] = 1.0f;
                pgl_tex_shade_span(&unit, &d, 0, row, 150, 64, whole);
                int at = 0;
                while (at < 150) {
                    int len = 1 + (int)(rnd() % 37u);
                    len = at + len > 150 ? 150 - at : len;
                    pgl_tex_shade_span(&unit, &d, at, row, len, 64, cut + at);
                    at += len;
                }
                int same = 1;
                for (int i = 0; i < 150; i++)
                    same &= memcmp(whole[i], cut[i], sizeof whole[i]) == 0;
                CHECK(same, "filter %d row %d: cut spans differ from the whole row", f, row);
            }
        }
    }
    unit.sampler = make_sampler(2, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
    /* An incomplete texture leaves the fragments alone. */
    unit.sampler.level_count = 0;
    float keep[4][4] = {{0.1f, 0.2f, 0.3f, 0.4f}};
    pgl_tex_shade_span(&unit, &p, 0, 0, 1, 64, keep);
    CHECK(keep[0][0] == 0.1f && keep[0][3] == 0.4f, "incomplete texture changes nothing");
}

int main(void)
{
    test_completeness();
    test_lambda();
    test_level_choice();
    test_wrap_and_filters();
    test_env();
    test_shade_span();
    clear_chain();
    printf("test_texture_sample: %d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
