/* Texturing against Mesa: PGL's src/texture (sample, env, shade) versus OSMesa
 * (llvmpipe), pixel by pixel, on the same textured primitives.
 *
 * Mesa draws each case with identity matrices and vertices (x w, y w, 0, w) in clip
 * space, so window positions are known and texture coordinates are interpolated
 * perspective-correctly with the chosen w. PGL rasterizes the same triangles with
 * src/raster (whose coverage agrees with Mesa's exactly, conformance/unit/raster), makes
 * the texture-coordinate planes (s/w, t/w, 1/w through the three vertices) as a
 * rasterizer would, textures each span with pgl_tex_shade_span and rounds colour as
 * Mesa does. The texture is uploaded to both from the same RGBA bytes (PGL's copy
 * stored as texture/texture.h says each base format is stored).
 *
 * Cases: magnified NEAREST and LINEAR (GL_REPEAT, GL_CLAMP with a border colour),
 * minified at several scales with each minification filter, receding perspective planes
 * through many visibly different mipmap levels (level l is tinted by l) with each
 * minification filter and both magnification filters, projective texture coordinates
 * (q differing per vertex), 1D textures, and every
 * environment mode with every base format (cases where GL 1.1's minification
 * switch-over differs from llvmpipe's are left out, see run). A case passes when at least 99% of its
 * pixels are within 2 of Mesa's in every channel (the brief PGL is held to: float
 * evaluation orders differ, so a coordinate within an ulp of a texel edge may pick the
 * other texel); coverage must agree. Mismatching pixels are counted, so the test
 * fails if the level choice, the filters, the wrap or the environment differ.
 *
 * Run with -v for per-case lines. Links libOSMesa, not libpgl (their gl* symbols would
 * clash): CMake compiles the src/raster and src/texture sources in directly. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raster/raster.h"
#include "texture/sample.h"
#include "texture/shade.h"

/* The framebuffer is drawn at two heights, even and odd: llvmpipe's 2x2 quads are
 * aligned in its y-down rows, so the pairs of window rows forming a quad change with the
 * height's parity, and so does every per-quad level of detail. */
#define W 128
#define H_MAX 128
#define H fb_height
#define TEX_MAX 64

static int fb_height = H_MAX;
static unsigned char mesa_buf[W * H_MAX * 4], pgl_buf[W * H_MAX * 4];
static int verbose;

static uint32_t rng = 987654321u;
static uint32_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}

/* ---- textures ---- */

typedef struct texture {
    int dims, size, levels;     /* square size x size (1D: size x 1) */
    GLenum internal;
    pgl_tex_base base;
    unsigned char rgba[PGL_MAX_TEXTURE_LEVELS][TEX_MAX * TEX_MAX * 4];
} texture;

static texture tex;
static pgl_tex_levels pgl_levels;
static pgl_tex_texels *pgl_texels[PGL_MAX_TEXTURE_LEVELS];

/* Level l gets a strong tint of its own plus noise of the given contrast (0 ... 255). */
static void make_texture(int dims, int size, int mipmaps, int contrast)
{
    static const int tint[8][3] = {{255, 40, 40}, {40, 255, 40}, {40, 40, 255}, {255, 255, 40},
                                   {255, 40, 255}, {40, 255, 255}, {255, 255, 255}, {128, 60, 0}};
    tex.dims = dims;
    tex.size = size;
    tex.levels = 1;
    if (mipmaps)
        for (int s = size; s > 1; s /= 2)
            tex.levels++;
    for (int l = 0; l < tex.levels; l++) {
        int w = size >> l, h = dims == 1 ? 1 : size >> l;
        for (int i = 0; i < w * h; i++)
            for (int c = 0; c < 4; c++) {
                int base = c < 3 ? tint[l % 8][c] : 200;
                int v = base * (255 - contrast) / 255 + (int)(rnd() % (uint32_t)(contrast + 1));
                tex.rgba[l][i * 4 + c] = (unsigned char)(v > 255 ? 255 : v);
            }
    }
}

static pgl_tex_base base_of(GLenum internal)
{
    switch (internal) {
    case GL_ALPHA: return PGL_TEX_ALPHA;
    case GL_LUMINANCE: return PGL_TEX_LUMINANCE;
    case GL_LUMINANCE_ALPHA: return PGL_TEX_LUMINANCE_ALPHA;
    case GL_INTENSITY: return PGL_TEX_INTENSITY;
    case GL_RGB: return PGL_TEX_RGB;
    default: return PGL_TEX_RGBA;
    }
}

/* Uploads tex to Mesa and builds PGL's chain from the same bytes. */
static void upload(GLenum internal)
{
    tex.internal = internal;
    tex.base = base_of(internal);
    GLenum target = tex.dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0; l < PGL_MAX_TEXTURE_LEVELS; l++) {
        pgl_tex_texels_release(pgl_texels[l]);
        pgl_texels[l] = NULL;
        memset(&pgl_levels.level[l], 0, sizeof pgl_levels.level[l]);
    }
    for (int l = 0; l < tex.levels; l++) {
        int w = tex.size >> l, h = tex.dims == 1 ? 1 : tex.size >> l;
        if (tex.dims == 1)
            glTexImage1D(target, l, (GLint)internal, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex.rgba[l]);
        else
            glTexImage2D(target, l, (GLint)internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         tex.rgba[l]);
        pgl_tex_texels *t = pgl_tex_texels_new((size_t)w * (size_t)h * 4);
        for (int i = 0; i < w * h; i++) {
            const unsigned char *p = &tex.rgba[l][i * 4];
            unsigned char *q = &t->data[i * 4];
            switch (tex.base) {
            case PGL_TEX_ALPHA: q[0] = q[1] = q[2] = 0; q[3] = p[3]; break;
            case PGL_TEX_LUMINANCE: q[0] = q[1] = q[2] = p[0]; q[3] = 255; break;
            case PGL_TEX_LUMINANCE_ALPHA: q[0] = q[1] = q[2] = p[0]; q[3] = p[3]; break;
            case PGL_TEX_INTENSITY: q[0] = q[1] = q[2] = q[3] = p[0]; break;
            case PGL_TEX_RGB: memcpy(q, p, 3); q[3] = 255; break;
            case PGL_TEX_RGBA: memcpy(q, p, 4); break;
            }
        }
        pgl_texels[l] = t;
        pgl_tex_image *img = &pgl_levels.level[l];
        img->width = w;
        img->height = h;
        img->border = 0;
        img->format.internal = internal;
        img->format.base = tex.base;
        img->texels = t;
    }
}

/* ---- the state of a case ---- */

typedef struct state {
    GLenum min, mag, wrap_s, wrap_t, env;
    float env_color[4], border_color[4];
} state;

static state st;

static void set_state(GLenum min, GLenum mag, GLenum wrap, GLenum env)
{
    st.min = min;
    st.mag = mag;
    st.wrap_s = st.wrap_t = wrap;
    st.env = env;
    static const float ec[4] = {0.2f, 0.7f, 0.4f, 0.6f}, bc[4] = {0.9f, 0.1f, 0.5f, 0.3f};
    memcpy(st.env_color, ec, sizeof ec);
    memcpy(st.border_color, bc, sizeof bc);
}

static void apply_state_mesa(void)
{
    GLenum target = tex.dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_2D);
    glEnable(target);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)st.min);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)st.mag);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)st.wrap_s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)st.wrap_t);
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, st.border_color);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)st.env);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, st.env_color);
}

/* ---- primitives ---- */

typedef struct tvert {
    float x, y, w;      /* window position, clip w */
    float s, t;         /* texture coordinates as given (q = 1 unless set) */
    float c[4];
    float q;
} tvert;

#define MAXT 64
static tvert tris[MAXT][3];
static int ntris;

static void quad(const tvert *a, const tvert *b, const tvert *c, const tvert *d)
{
    if (ntris + 2 > MAXT)
        return;
    tris[ntris][0] = *a; tris[ntris][1] = *b; tris[ntris][2] = *c; ntris++;
    tris[ntris][0] = *a; tris[ntris][1] = *c; tris[ntris][2] = *d; ntris++;
}

static tvert tv(float x, float y, float w, float s, float t, const float c[4])
{
    tvert v = {x, y, w, s, t, {c[0], c[1], c[2], c[3]}, 1.0f};
    return v;
}

static void draw_mesa(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    apply_state_mesa();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < ntris; i++)
        for (int k = 0; k < 3; k++) {
            const tvert *v = &tris[i][k];
            glColor4fv(v->c);
            glTexCoord4f(v->s, v->t, 0.0f, v->q);
            float nx = v->x / (float)W * 2.0f - 1.0f, ny = v->y / (float)H * 2.0f - 1.0f;
            glVertex4f(nx * v->w, ny * v->w, 0.0f, v->w);
        }
    glEnd();
    glFinish();
}

/* Colour as Mesa rounds it: nearest, ties to even. */
static int to8(float c)
{
    c = c < 0.0f ? 0.0f : c > 1.0f ? 1.0f : c;
    return (int)lrintf(c * 255.0f);
}

static pgl_tex_unit unit;
static pgl_tex_planes planes;

/* The plane of the values a[0..2] at the window positions of triangle v. */
static void plane(const tvert *v, const float *a, float *a0, float *ax, float *ay)
{
    float x1 = v[1].x - v[0].x, y1 = v[1].y - v[0].y;
    float x2 = v[2].x - v[0].x, y2 = v[2].y - v[0].y;
    float d1 = a[1] - a[0], d2 = a[2] - a[0];
    float det = x1 * y2 - x2 * y1;
    *a0 = a[0];
    *ax = (d1 * y2 - d2 * y1) / det;
    *ay = (x1 * d2 - x2 * d1) / det;
}

static void sink(void *user, const pgl_span *s)
{
    (void)user;
    static float rgba[W][4];
    for (int i = 0; i < s->n; i++)
        for (int k = 0; k < 4; k++) {
            float c = s->c[k] + (float)i * s->dc[k];
            if (s->flags & PGL_SPAN_PERSPECTIVE)
                c /= s->q + (float)i * s->dq;
            rgba[i][k] = c;
        }
    pgl_tex_shade_span(&unit, &planes, s->x, s->y, s->n, H, rgba);
    for (int i = 0; i < s->n; i++)
        for (int k = 0; k < 4; k++)
            pgl_buf[(s->y * W + s->x + i) * 4 + k] = (unsigned char)to8(rgba[i][k]);
}

static int draw_pgl(void)
{
    memset(pgl_buf, 0, sizeof pgl_buf);
    memset(&unit, 0, sizeof unit);
    unit.sampler.levels = &pgl_levels;
    unit.sampler.dims = tex.dims;
    int count;
    if (!pgl_tex_complete(&pgl_levels, tex.dims, st.min, &count))
        return 0;
    unit.sampler.level_count = count;
    unit.sampler.params.min_filter = st.min;
    unit.sampler.params.mag_filter = st.mag;
    unit.sampler.params.wrap_s = st.wrap_s;
    unit.sampler.params.wrap_t = st.wrap_t;
    memcpy(unit.sampler.params.border_color, st.border_color, sizeof st.border_color);
    unit.env_mode = st.env;
    memcpy(unit.env_color, st.env_color, sizeof st.env_color);

    pgl_raster_params par;
    memset(&par, 0, sizeof par);
    par.clip_x1 = W;
    par.clip_y1 = H;
    par.flags = PGL_SPAN_PERSPECTIVE;
    for (int i = 0; i < ntris; i++) {
        const tvert *v = tris[i];
        pgl_wvertex wv[3];
        float s[3], t[3], q[3];
        for (int k = 0; k < 3; k++) {
            memset(&wv[k], 0, sizeof wv[k]);
            wv[k].x = v[k].x;
            wv[k].y = v[k].y;
            wv[k].z = 0.5f;
            wv[k].inv_w = 1.0f / v[k].w;
            memcpy(wv[k].c, v[k].c, sizeof wv[k].c);
            s[k] = v[k].s * wv[k].inv_w;
            t[k] = v[k].t * wv[k].inv_w;
            q[k] = v[k].q * wv[k].inv_w;
        }
        planes.ox = v[0].x;
        planes.oy = v[0].y;
        plane(v, s, &planes.s0, &planes.sx, &planes.sy);
        plane(v, t, &planes.t0, &planes.tx, &planes.ty);
        plane(v, q, &planes.q0, &planes.qx, &planes.qy);
        par.order = (uint32_t)i;
        pgl_raster_triangle(&par, &wv[0], &wv[1], &wv[2], sink, NULL);
    }
    return 1;
}

/* ---- running and judging ---- */

static int cases, failed;

static void run(const char *name)
{
    /* LINEAR magnification with a NEAREST_MIPMAP_* minification: GL 1.1 switches over at
     * lambda 0.5 where llvmpipe switches at 0 (sample.h, docs/differences.md), so Mesa
     * is no reference there; test_sample.c holds the rule to the specification. */
    if (pgl_tex_switchover(st.min, st.mag, 1) != pgl_tex_switchover(st.min, st.mag, 0)) {
        if (verbose)
            printf("skip %s: GL 1.1's switch-over, not llvmpipe's\n", name);
        return;
    }
    draw_mesa();
    if (!draw_pgl()) {
        printf("FAIL %s: PGL finds the texture incomplete\n", name);
        cases++;
        failed++;
        return;
    }
    long covered = 0, coverage_bad = 0, exact = 0, within2 = 0, worst = 0;
    for (int i = 0; i < W * H; i++) {
        const unsigned char *m = &mesa_buf[i * 4], *p = &pgl_buf[i * 4];
        /* Every case's fragments have a non-zero alpha in both or in neither, except
         * where the texture makes it 0, which both then agree on within 2. */
        int mc = m[0] | m[1] | m[2] | m[3], pc = p[0] | p[1] | p[2] | p[3];
        if (!mc && !pc)
            continue;
        covered++;
        long d = 0;
        for (int k = 0; k < 4; k++) {
            long e = labs((long)m[k] - (long)p[k]);
            d = e > d ? e : d;
        }
        if ((mc != 0) != (pc != 0) && d > 2)
            coverage_bad++;
        exact += d == 0;
        if (getenv("TS_DUMP") && d > 0 && strstr(name, getenv("TS_DUMP")))
            printf("  (%d,%d) mesa %3d %3d %3d %3d pgl %3d %3d %3d %3d\n", i % W, i / W, m[0],
                   m[1], m[2], m[3], p[0], p[1], p[2], p[3]);
        within2 += d <= 2;
        worst = d > worst ? d : worst;
    }
    double frac = covered ? (double)within2 / (double)covered : 1.0;
    int ok = covered > 0 && frac >= 0.99 && coverage_bad == 0;
    cases++;
    if (!ok)
        failed++;
    if (verbose || !ok)
        printf("%s h%d %-44s px %5ld exact %5.1f%% within2 %6.2f%% worst %3ld\n",
               ok ? "ok  " : "FAIL", fb_height, name, covered,
               covered ? 100.0 * (double)exact / (double)covered : 0.0, 100.0 * frac, worst);
}

static const float white[4] = {1, 1, 1, 1};

static const char *filter_name(GLenum f)
{
    switch (f) {
    case GL_NEAREST: return "NEAREST";
    case GL_LINEAR: return "LINEAR";
    case GL_NEAREST_MIPMAP_NEAREST: return "NEAREST_MIPMAP_NEAREST";
    case GL_LINEAR_MIPMAP_NEAREST: return "LINEAR_MIPMAP_NEAREST";
    case GL_NEAREST_MIPMAP_LINEAR: return "NEAREST_MIPMAP_LINEAR";
    default: return "LINEAR_MIPMAP_LINEAR";
    }
}

static const GLenum min_filters[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                      GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                      GL_LINEAR_MIPMAP_LINEAR};

/* A screen-aligned rectangle with texture coordinates s0..s1, t0..t1. */
static void rect(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1,
                 const float c[4])
{
    tvert a = tv(x0, y0, 1, s0, t0, c), b = tv(x1, y0, 1, s1, t0, c);
    tvert d = tv(x1, y1, 1, s1, t1, c), e = tv(x0, y1, 1, s0, t1, c);
    quad(&a, &b, &d, &e);
}

static void magnified_cases(void)
{
    char name[96];
    make_texture(2, 16, 0, 255);
    upload(GL_RGBA);
    static const GLenum wraps[2] = {GL_REPEAT, GL_CLAMP};
    for (int f = 0; f < 2; f++)
        for (int w = 0; w < 2; w++) {
            GLenum filt = f ? GL_LINEAR : GL_NEAREST;
            set_state(filt, filt, wraps[w], GL_MODULATE);
            ntris = 0;
            rect(3.25f, 5.5f, 121.75f, 118.125f, -0.13f, -0.21f, 1.17f, 1.09f, white);
            snprintf(name, sizeof name, "magnified %s %s", filter_name(filt),
                     w ? "CLAMP" : "REPEAT");
            run(name);
            /* Rotated and skewed: coordinates off the texel grid everywhere. */
            ntris = 0;
            tvert a = tv(10.3f, 20.7f, 1, -0.3f, 0.1f, white);
            tvert b = tv(100.1f, 4.2f, 1, 1.4f, -0.2f, white);
            tvert c = tv(120.6f, 110.9f, 1, 1.2f, 1.3f, white);
            tvert d = tv(15.2f, 124.4f, 1, -0.1f, 1.1f, white);
            quad(&a, &b, &c, &d);
            snprintf(name, sizeof name, "magnified rotated %s %s", filter_name(filt),
                     w ? "CLAMP" : "REPEAT");
            run(name);
        }
}

/* Texel to pixel just below and above 1:1 (lambda just below and above 0: the switch
 * between the two filters) and exactly 2:1 and 4:1 (lambda 1 and 2, between two mipmap
 * levels), the texture a fraction of a texel off the pixel grid so that the filters
 * differ. Exactly 1:1 is a tie that rounding decides, quad row by quad row, inside
 * llvmpipe itself (rho^2 comes out 1 plus or minus an ulp), so it is not a case. */
static void exact_scale_cases(void)
{
    char name[96];
    make_texture(2, 64, 1, 255);
    upload(GL_RGBA);
    static const GLenum pairs[4][2] = {{GL_NEAREST, GL_LINEAR}, {GL_LINEAR, GL_NEAREST},
                                       {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST},
                                       {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR}};
    static const float scales[4] = {63.0f / 64.0f, 65.0f / 64.0f, 2.0f, 4.0f};
    for (int k = 0; k < 4; k++)
        for (int c = 0; c < 4; c++) {
            set_state(pairs[k][0], pairs[k][1], GL_REPEAT, GL_MODULATE);
            ntris = 0;
            float off = 0.3f / 64.0f;
            rect(0.0f, 0.0f, 64.0f, 64.0f, off, off, off + scales[c], off + scales[c], white);
            snprintf(name, sizeof name, "scale %g:1 min %s mag %s", (double)scales[c],
                     filter_name(pairs[k][0]), filter_name(pairs[k][1]));
            run(name);
        }
}

static void minified_cases(void)
{
    char name[96];
    make_texture(2, 64, 1, 120);
    upload(GL_RGB);
    static const float sizes[4] = {45.3f, 23.7f, 11.2f, 5.9f};
    for (int m = 0; m < 6; m++)
        for (int mag = 0; mag < 2; mag++) {
            set_state(min_filters[m], mag ? GL_LINEAR : GL_NEAREST, GL_REPEAT, GL_MODULATE);
            ntris = 0;
            float x = 2.0f;
            for (int k = 0; k < 4; k++) {
                rect(x + 0.3f, 3.4f, x + sizes[k] + 0.3f, 3.4f + sizes[k], 0.02f, 0.03f, 1.02f,
                     1.03f, white);
                rect(x + 0.3f, 60.4f, x + sizes[k] + 0.3f, 60.4f + sizes[k] * 1.9f, 0.013f,
                     0.017f, 2.013f, 3.017f, white);
                x += sizes[k] + 3.0f;
            }
            snprintf(name, sizeof name, "minified %s mag %s", filter_name(min_filters[m]),
                     mag ? "LINEAR" : "NEAREST");
            run(name);
        }
}

/* A floor receding towards the horizon: w grows from 1 at the bottom to far at the top,
 * with texture coordinates repeating many times, so lambda sweeps through the levels. */
static void receding_cases(void)
{
    char name[96];
    make_texture(2, 64, 1, 100);
    upload(GL_RGBA);
    static const GLenum wraps[2] = {GL_REPEAT, GL_CLAMP};
    for (int m = 0; m < 6; m++)
        for (int mag = 0; mag < 2; mag++)
            for (int w = 0; w < 2; w++) {
                set_state(min_filters[m], mag ? GL_LINEAR : GL_NEAREST, wraps[w], GL_MODULATE);
                ntris = 0;
                /* 64 texels over 128 / rep pixels at the bottom (lambda about
                 * log2(rep) - 1), 16 times smaller at the top. */
                float rep = w ? 1.0f : 3.0f;
                tvert a = tv(0.4f, 0.6f, 1.0f, 0.0f, 0.0f, white);
                tvert b = tv(127.7f, 0.6f, 1.0f, rep, 0.0f, white);
                tvert c = tv(100.2f, 120.3f, 16.0f, rep, rep * 4.0f, white);
                tvert d = tv(27.9f, 120.3f, 16.0f, 0.0f, rep * 4.0f, white);
                quad(&a, &b, &c, &d);
                snprintf(name, sizeof name, "receding %s mag %s %s", filter_name(min_filters[m]),
                         mag ? "LINEAR" : "NEAREST", w ? "CLAMP" : "REPEAT");
                run(name);
            }
    /* A wall turning away: perspective along x. */
    for (int m = 0; m < 6; m++) {
        set_state(min_filters[m], GL_LINEAR, GL_REPEAT, GL_REPLACE);
        ntris = 0;
        tvert a = tv(2.3f, 1.7f, 1.0f, 0.0f, 0.0f, white);
        tvert b = tv(125.6f, 40.2f, 6.0f, 10.0f, 0.0f, white);
        tvert c = tv(125.6f, 88.9f, 6.0f, 10.0f, 2.0f, white);
        tvert d = tv(2.3f, 126.1f, 1.0f, 0.0f, 2.0f, white);
        quad(&a, &b, &c, &d);
        snprintf(name, sizeof name, "wall %s", filter_name(min_filters[m]));
        run(name);
    }
}

/* Projective texture coordinates: q differs per vertex (glTexCoord4), so s / q and
 * t / q vary projectively across a triangle whose w is 1, and again with w too. */
static void projective_cases(void)
{
    char name[96];
    make_texture(2, 64, 1, 140);
    upload(GL_RGBA);
    for (int m = 0; m < 6; m++)
        for (int persp = 0; persp < 2; persp++) {
            set_state(min_filters[m], GL_LINEAR, GL_REPEAT, GL_MODULATE);
            ntris = 0;
            float w1 = persp ? 3.0f : 1.0f;
            /* (s, t) given as (s q, t q) with the q below: the texture lands on s, t. */
            static const float q[4] = {1.0f, 2.5f, 0.6f, 1.7f};
            tvert a = tv(3.2f, 2.1f, 1.0f, 0.0f * q[0], 0.0f * q[0], white);
            tvert b = tv(124.7f, 9.3f, w1, 3.0f * q[1], 0.0f * q[1], white);
            tvert c = tv(117.1f, 125.8f, w1, 3.0f * q[2], 2.0f * q[2], white);
            tvert d = tv(6.6f, 118.4f, 1.0f, 0.0f * q[3], 2.0f * q[3], white);
            a.q = q[0];
            b.q = q[1];
            c.q = q[2];
            d.q = q[3];
            quad(&a, &b, &c, &d);
            snprintf(name, sizeof name, "projective %s%s", filter_name(min_filters[m]),
                     persp ? " with w" : "");
            run(name);
        }
}

static void one_d_cases(void)
{
    char name[96];
    make_texture(1, 32, 1, 200);
    upload(GL_RGBA);
    for (int m = 0; m < 6; m++) {
        set_state(min_filters[m], GL_LINEAR, GL_REPEAT, GL_MODULATE);
        ntris = 0;
        rect(1.2f, 1.3f, 126.4f, 40.6f, -0.2f, 0.0f, 1.3f, 0.0f, white);
        tvert a = tv(0.4f, 50.6f, 1.0f, 0.0f, 0.0f, white);
        tvert b = tv(127.7f, 50.6f, 7.0f, 9.0f, 0.0f, white);
        tvert c = tv(127.7f, 126.3f, 7.0f, 9.0f, 0.0f, white);
        tvert d = tv(0.4f, 126.3f, 1.0f, 0.0f, 0.0f, white);
        quad(&a, &b, &c, &d);
        snprintf(name, sizeof name, "1D %s", filter_name(min_filters[m]));
        run(name);
    }
}

static void env_cases(void)
{
    char name[96];
    static const GLenum formats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY,
                                      GL_RGB, GL_RGBA};
    static const char *format_names[6] = {"ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY",
                                          "RGB", "RGBA"};
    static const GLenum modes[4] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE};
    static const char *mode_names[4] = {"MODULATE", "DECAL", "BLEND", "REPLACE"};
    static const float colours[3][4] = {{0.9f, 0.6f, 0.8f, 0.7f}, {0.3f, 0.5f, 0.95f, 0.45f},
                                        {0.7f, 0.2f, 0.4f, 0.9f}};
    make_texture(2, 16, 0, 255);
    for (int f = 0; f < 6; f++) {
        upload(formats[f]);
        for (int m = 0; m < 4; m++) {
            set_state(GL_LINEAR, GL_LINEAR, GL_REPEAT, modes[m]);
            ntris = 0;
            rect(4.3f, 4.1f, 60.2f, 60.7f, 0.0f, 0.0f, 1.0f, 1.0f, colours[0]);
            rect(66.3f, 4.1f, 124.2f, 60.7f, 0.1f, 0.2f, 2.1f, 2.2f, colours[1]);
            rect(4.3f, 66.1f, 124.2f, 124.7f, 0.3f, 0.1f, 0.9f, 0.6f, colours[2]);
            snprintf(name, sizeof name, "env %s %s", mode_names[m], format_names[f]);
            run(name);
        }
    }
}

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "-v"))
            verbose = 1;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    for (fb_height = H_MAX; fb_height >= H_MAX - 1; fb_height--) {
        if (!ctx || !OSMesaMakeCurrent(ctx, mesa_buf, GL_UNSIGNED_BYTE, W, fb_height)) {
            fprintf(stderr, "sample_vs_mesa: cannot create an OSMesa context\n");
            return 1;
        }
        glViewport(0, 0, W, fb_height);
        magnified_cases();
        exact_scale_cases();
        minified_cases();
        receding_cases();
        projective_cases();
        one_d_cases();
        env_cases();
    }
    OSMesaDestroyContext(ctx);
    for (int l = 0; l < PGL_MAX_TEXTURE_LEVELS; l++)
        pgl_tex_texels_release(pgl_texels[l]);
    printf("sample_vs_mesa: %d cases, %d failed\n", cases, failed);
    return failed ? 1 : 0;
}
