/* Texture sampling (see sample.h for the rules and where they come from).
 *
 * Two filter paths, chosen once per view as llvmpipe chooses them: an 8-bit fixed-point
 * one when every wrap is GL_REPEAT, and a float one otherwise (GL_CLAMP, even with
 * NEAREST filters only: measured, llvmpipe blends two NEAREST levels in float then).
 * Indices stay in
 * int32_t: coordinates are clamped into a range where the conversions are defined
 * before they are converted, so NaN, infinities and huge values sample some texel of
 * the array instead of invoking undefined behaviour. */
#include "texture/sample.h"

#include <math.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* Coordinates beyond this (in texels * 256) carry no sub-texel information left in a
 * float; clamping there keeps every conversion in range. A multiple of 256 * 4096. */
#define COORD_LIMIT 536870912.0f   /* 2^29 */

static inline float clamp_coord(float u)
{
    if (!(u > -COORD_LIMIT))    /* NaN too */
        return -COORD_LIMIT;
    return u < COORD_LIMIT ? u : COORD_LIMIT;
}

/* floor of a clamped coordinate. */
static inline int32_t ifloor(float u)
{
    int32_t i = (int32_t)u;
    return i - (u < (float)i);
}

/* Round to nearest, ties to even (llvmpipe's iround is cvtps2dq). */
static inline int32_t iround_even(float u)
{
#if defined(__SSE2__)
    return _mm_cvtss_si32(_mm_set_ss(u));
#else
    return (int32_t)lrintf(u);
#endif
}

static inline int32_t clampi(int32_t i, int32_t lo, int32_t hi)
{
    return i < lo ? lo : i > hi ? hi : i;
}

static inline int filter_takes_mipmaps(GLenum min_filter)
{
    return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}

int pgl_tex_complete(const pgl_tex_levels *levels, int dims, GLenum min_filter, int *level_count)
{
    *level_count = 0;
    if (!levels)
        return 0;
    const pgl_tex_image *base = &levels->level[0];
    if (!base->texels || base->width <= 0 || base->height <= 0)
        return 0;
    if (!filter_takes_mipmaps(min_filter)) {
        *level_count = 1;
        return 1;
    }
    int32_t w = base->width - 2 * base->border;
    int32_t h = dims == 1 ? 1 : base->height - 2 * base->border;
    int n = 1;
    while (w > 1 || h > 1) {
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
        if (n >= PGL_MAX_TEXTURE_LEVELS)
            return 0;
        const pgl_tex_image *lv = &levels->level[n];
        int32_t stored_h = dims == 1 ? 1 : h + 2 * base->border;
        if (!lv->texels || lv->border != base->border || lv->width != w + 2 * base->border
            || lv->height != stored_h || lv->format.internal != base->format.internal)
            return 0;
        n++;
    }
    *level_count = n;
    return 1;
}

float pgl_tex_switchover(GLenum min_filter, GLenum mag_filter, int spec_rule)
{
    if (spec_rule && mag_filter == GL_LINEAR
        && (min_filter == GL_NEAREST_MIPMAP_NEAREST || min_filter == GL_NEAREST_MIPMAP_LINEAR))
        return 0.5f;
    return 0.0f;
}

float pgl_tex_fast_log2(float x)
{
    uint32_t bits;
    memcpy(&bits, &x, sizeof bits);
    if (!(x > 0.0f))
        return -INFINITY;
    if (!(x < INFINITY))
        return INFINITY;
    int32_t e = (int32_t)((bits >> 23) & 0xffu) - 127;
    uint32_t mbits = (bits & 0x7fffffu) | 0x3f800000u;   /* m in [1, 2) */
    float m;
    memcpy(&m, &mbits, sizeof m);
    if (e == -127)      /* denormal: far below any level of interest */
        return -126.0f;
    return (float)e + (m - 1.0f);
}

float pgl_tex_lambda(float ux, float vx, float uy, float vy)
{
    float rx = ux * ux + vx * vx, ry = uy * uy + vy * vy;
    float rho2 = rx > ry ? rx : ry;
    if (!(rho2 < INFINITY))     /* llvmpipe takes an infinite or NaN rho as 0 */
        rho2 = 0.0f;
    return 0.5f * pgl_tex_fast_log2(rho2);
}

void pgl_tex_view_init(pgl_tex_view *view, const pgl_tex_sampler *sampler)
{
    const pgl_tex_params *p = &sampler->params;
    view->dims = sampler->dims;
    view->level_count = sampler->level_count;
    view->min_filter = p->min_filter;
    view->mag_filter = p->mag_filter;
    view->wrap_s_repeat = p->wrap_s == GL_REPEAT;
    view->wrap_t_repeat = sampler->dims == 1 || p->wrap_t == GL_REPEAT;
    view->fixed_path = view->wrap_s_repeat && view->wrap_t_repeat;
    view->switchover = pgl_tex_switchover(p->min_filter, p->mag_filter, PGL_TEX_SPEC_SWITCHOVER);
    memcpy(view->border_color, p->border_color, sizeof view->border_color);
    for (int l = 0; l < view->level_count; l++) {
        const pgl_tex_image *img = &sampler->levels->level[l];
        pgl_tex_level_view *lv = &view->level[l];
        int32_t b = img->border;
        lv->border = b;
        lv->stride = img->width;
        lv->width = img->width - 2 * b;
        lv->height = sampler->dims == 1 ? 1 : img->height - 2 * b;
        int32_t row0 = sampler->dims == 1 ? 0 : b;
        lv->origin = img->texels->data + ((size_t)row0 * (size_t)img->width + (size_t)b) * 4;
        lv->fwidth = (float)lv->width;
        lv->fheight = (float)lv->height;
        lv->fwidth256 = (float)(lv->width * 256);
        lv->fheight256 = (float)(lv->height * 256);
    }
}

static inline const uint8_t *texel_at(const pgl_tex_level_view *lv, int32_t i, int32_t j)
{
    return lv->origin + ((ptrdiff_t)j * lv->stride + i) * 4;
}

/* ---- the 8-bit path ---- */

static inline int32_t nearest_index(float u, int32_t size, int repeat)
{
    int32_t i = ifloor(clamp_coord(u));
    return repeat ? (i & (size - 1)) : clampi(i, 0, size - 1);
}

static inline void nearest_bytes(const pgl_tex_view *v, const pgl_tex_level_view *lv, float s,
                                 float t, int32_t out[4])
{
    int32_t i = nearest_index(s * lv->fwidth, lv->width, v->wrap_s_repeat);
    int32_t j = v->dims == 1 ? 0 : nearest_index(t * lv->fheight, lv->height, v->wrap_t_repeat);
    const uint8_t *p = texel_at(lv, i, j);
    for (int c = 0; c < 4; c++)
        out[c] = p[c];
}

/* a + round(w * (b - a) / 256), rounding half up, in exact integer arithmetic. */
static inline int32_t lerp8(int32_t w, int32_t a, int32_t b)
{
    return a + ((w * (b - a) + 128 + 65536) >> 8) - 256;
}

/* One axis of the 8-bit linear filter (REPEAT). The clamped coordinate plus 2^30 (a
 * multiple of 256 * size) is positive, so the shift is a floor and the mask a modulo. */
static inline void fixed_axis(float s, float size256, int32_t size, int32_t *i0, int32_t *i1,
                              int32_t *w)
{
    uint32_t u = (uint32_t)(iround_even(clamp_coord(s * size256)) - 128) + (1u << 30);
    *w = (int32_t)(u & 255u);
    *i0 = (int32_t)((u >> 8) & (uint32_t)(size - 1));
    *i1 = (*i0 + 1) & (size - 1);
}

static inline void linear_bytes(const pgl_tex_view *v, const pgl_tex_level_view *lv, float s,
                                float t, int32_t out[4])
{
    int32_t i0, i1, ws;
    fixed_axis(s, lv->fwidth256, lv->width, &i0, &i1, &ws);
    if (v->dims == 1) {
        const uint8_t *a = texel_at(lv, i0, 0), *b = texel_at(lv, i1, 0);
        for (int c = 0; c < 4; c++)
            out[c] = lerp8(ws, a[c], b[c]);
        return;
    }
    int32_t j0, j1, wt;
    fixed_axis(t, lv->fheight256, lv->height, &j0, &j1, &wt);
    const uint8_t *p00 = texel_at(lv, i0, j0), *p10 = texel_at(lv, i1, j0);
    const uint8_t *p01 = texel_at(lv, i0, j1), *p11 = texel_at(lv, i1, j1);
    for (int c = 0; c < 4; c++)
        out[c] = lerp8(wt, lerp8(ws, p00[c], p10[c]), lerp8(ws, p01[c], p11[c]));
}

static inline void level_bytes(const pgl_tex_view *v, int level, int linear, float s, float t,
                               int32_t out[4])
{
    if (linear)
        linear_bytes(v, &v->level[level], s, t, out);
    else
        nearest_bytes(v, &v->level[level], s, t, out);
}

/* ---- the float path ---- */

static inline void float_axis(float s, float fsize, int32_t size, int repeat, int32_t *i0,
                              int32_t *i1, float *a)
{
    float u = s * fsize;
    if (repeat) {
        u = clamp_coord(u) - 0.5f;
        int32_t f = ifloor(u);
        *a = u - (float)f;
        *i0 = f & (size - 1);
        *i1 = (f + 1) & (size - 1);
    } else {
        u = u > 0.0f ? u : 0.0f;        /* NaN goes to 0 */
        u = u < fsize ? u : fsize;
        u -= 0.5f;
        int32_t f = ifloor(u);
        *a = u - (float)f;
        *i0 = f;
        *i1 = f + 1;
    }
}

/* Texel (i, j) as floats; outside the array it is the border texel when the image has
 * one and the border colour otherwise (GL_CLAMP only reaches one texel beyond). */
static inline void fetch_float(const pgl_tex_view *v, const pgl_tex_level_view *lv, int32_t i,
                               int32_t j, float out[4])
{
    int outside = i < 0 || i >= lv->width || (v->dims > 1 && (j < 0 || j >= lv->height));
    if (outside && lv->border == 0) {
        memcpy(out, v->border_color, sizeof v->border_color);
        return;
    }
    const uint8_t *p = texel_at(lv, i, v->dims == 1 ? 0 : j);
    for (int c = 0; c < 4; c++)
        out[c] = (float)p[c] * (1.0f / 255.0f);
}

static inline float lerpf(float w, float a, float b)
{
    return a + w * (b - a);
}

static void level_float(const pgl_tex_view *v, int level, int linear, float s, float t,
                        float out[4])
{
    const pgl_tex_level_view *lv = &v->level[level];
    if (!linear) {
        int32_t i = nearest_index(s * lv->fwidth, lv->width, v->wrap_s_repeat);
        int32_t j = v->dims == 1 ? 0
                  : nearest_index(t * lv->fheight, lv->height, v->wrap_t_repeat);
        fetch_float(v, lv, i, j, out);
        return;
    }
    int32_t i0, i1;
    float a;
    float_axis(s, lv->fwidth, lv->width, v->wrap_s_repeat, &i0, &i1, &a);
    float t00[4], t10[4];
    if (v->dims == 1) {
        fetch_float(v, lv, i0, 0, t00);
        fetch_float(v, lv, i1, 0, t10);
        for (int c = 0; c < 4; c++)
            out[c] = lerpf(a, t00[c], t10[c]);
        return;
    }
    int32_t j0, j1;
    float b;
    float_axis(t, lv->fheight, lv->height, v->wrap_t_repeat, &j0, &j1, &b);
    float t01[4], t11[4];
    fetch_float(v, lv, i0, j0, t00);
    fetch_float(v, lv, i1, j0, t10);
    fetch_float(v, lv, i0, j1, t01);
    fetch_float(v, lv, i1, j1, t11);
    for (int c = 0; c < 4; c++)
        out[c] = lerpf(b, lerpf(a, t00[c], t10[c]), lerpf(a, t01[c], t11[c]));
}

/* ---- level selection ---- */

void pgl_tex_view_lod(const pgl_tex_view *v, float lambda, pgl_tex_lod *lod)
{
    int32_t level0 = 0, level1 = 0, linear;
    float frac = 0.0f;
    if (!(lambda > v->switchover)) {        /* magnification (NaN too) */
        linear = v->mag_filter == GL_LINEAR;
    } else {
        GLenum f = v->min_filter;
        int32_t last = v->level_count - 1;
        linear = f == GL_LINEAR || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_LINEAR;
        float l = lambda < 64.0f ? lambda : 64.0f;
        if (f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST) {
            /* ceil(x) - 1 is floor(x), or x - 1 when x is an integer. */
            float x = l + 0.5f;
            int32_t d = ifloor(x);
            d -= (float)d == x;
            level0 = clampi(d, 0, last);
            level1 = level0;
        } else if (f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR) {
            int32_t d = ifloor(l);
            if (d < 0) {
                level0 = level1 = 0;
            } else if (d >= last) {
                level0 = level1 = last;
            } else {
                level0 = d;
                level1 = d + 1;
                frac = l - (float)d;
            }
        }
    }
    lod->level0 = level0;
    lod->level1 = level1;
    lod->linear = linear;
    lod->weight8 = level1 != level0 ? (int32_t)(frac * 256.0f) : 0;
    lod->frac = level1 != level0 ? frac : 0.0f;
}

/* One sample on the 8-bit path, as four values 0 ... 255. */
static inline void sample_bytes(const pgl_tex_view *v, const pgl_tex_lod *lod, float s, float t,
                                int32_t out[4])
{
    level_bytes(v, lod->level0, lod->linear, s, t, out);
    if (lod->weight8 > 0) {
        int32_t c1[4];
        level_bytes(v, lod->level1, lod->linear, s, t, c1);
        for (int c = 0; c < 4; c++)
            out[c] = lerp8(lod->weight8, out[c], c1[c]);
    }
}

static inline void sample_float(const pgl_tex_view *v, const pgl_tex_lod *lod, float s, float t,
                                float out[4])
{
    level_float(v, lod->level0, lod->linear, s, t, out);
    if (lod->frac > 0.0f) {
        float c1[4];
        level_float(v, lod->level1, lod->linear, s, t, c1);
        for (int c = 0; c < 4; c++)
            out[c] = lerpf(lod->frac, out[c], c1[c]);
    }
}

#if defined(__SSE2__)
/* The 8-bit path four channels at a time, as 16-bit lanes 0 ... 3 of the result. A lerp
 * a + ((w (b - a) + 128) >> 8) is (a (256 - w) + b w + 128) >> 8 (the 256 a term only
 * moves the floor by a), whose terms stay below 2^16: unsigned 16-bit lanes hold it. */
static inline __m128i texel_u16(const uint8_t *p)
{
    int32_t word;
    memcpy(&word, p, sizeof word);
    return _mm_unpacklo_epi8(_mm_cvtsi32_si128(word), _mm_setzero_si128());
}

/* Texels p and q as 16-bit lanes 0 ... 3 and 4 ... 7. */
static inline __m128i texel_pair_u16(const uint8_t *p, const uint8_t *q)
{
    int32_t a, b;
    memcpy(&a, p, sizeof a);
    memcpy(&b, q, sizeof b);
    __m128i ab = _mm_unpacklo_epi32(_mm_cvtsi32_si128(a), _mm_cvtsi32_si128(b));
    return _mm_unpacklo_epi8(ab, _mm_setzero_si128());
}

/* (a (256 - w) + b w + 128) >> 8 lane by lane. */
static inline __m128i lerp_pair(__m128i a, __m128i b, __m128i w)
{
    __m128i m = _mm_add_epi16(_mm_mullo_epi16(a, _mm_sub_epi16(_mm_set1_epi16(256), w)),
                              _mm_mullo_epi16(b, w));
    return _mm_srli_epi16(_mm_add_epi16(m, _mm_set1_epi16(128)), 8);
}

/* Lanes 0 ... 3 of a times (256 - w) plus lanes 4 ... 7 times w, + 128, >> 8. */
static inline __m128i lerp_halves(__m128i ab, int32_t w)
{
    __m128i weights = _mm_set_epi16((short)w, (short)w, (short)w, (short)w, (short)(256 - w),
                                    (short)(256 - w), (short)(256 - w), (short)(256 - w));
    __m128i m = _mm_mullo_epi16(ab, weights);
    m = _mm_add_epi16(m, _mm_srli_si128(m, 8));
    return _mm_srli_epi16(_mm_add_epi16(m, _mm_set1_epi16(128)), 8);
}

static inline __m128i level_u16(const pgl_tex_view *v, const pgl_tex_level_view *lv, int linear,
                                float s, float t)
{
    if (!linear) {
        int32_t i = nearest_index(s * lv->fwidth, lv->width, v->wrap_s_repeat);
        int32_t j = v->dims == 1 ? 0 : nearest_index(t * lv->fheight, lv->height, v->wrap_t_repeat);
        return texel_u16(texel_at(lv, i, j));
    }
    int32_t i0, i1, ws, j0 = 0, j1 = 0, wt = 0;
    fixed_axis(s, lv->fwidth256, lv->width, &i0, &i1, &ws);
    if (v->dims > 1)
        fixed_axis(t, lv->fheight256, lv->height, &j0, &j1, &wt);
    __m128i r0 = texel_pair_u16(texel_at(lv, i0, j0), texel_at(lv, i1, j0));
    __m128i r1 = texel_pair_u16(texel_at(lv, i0, j1), texel_at(lv, i1, j1));
    __m128i h0 = lerp_halves(r0, ws), h1 = lerp_halves(r1, ws);
    return lerp_halves(_mm_unpacklo_epi64(h0, h1), wt);
}

/* ---- four pixels of one lod at a time: coordinates to indices in SSE2 lanes, the same
 * operations lane by lane as the scalar functions above, so the same texels ---- */

static inline __m128 clamp_coord4(__m128 u)
{
    /* maxps returns its second operand when the first is NaN, as clamp_coord does. */
    u = _mm_max_ps(u, _mm_set1_ps(-COORD_LIMIT));
    return _mm_min_ps(u, _mm_set1_ps(COORD_LIMIT));
}

static inline __m128i ifloor4(__m128 u)
{
    __m128i i = _mm_cvttps_epi32(u);
    __m128 below = _mm_cmplt_ps(u, _mm_cvtepi32_ps(i));
    return _mm_add_epi32(i, _mm_castps_si128(below));     /* the mask is -1 */
}

static inline __m128i clamp_index4(__m128i i, int32_t size)
{
    __m128i zero = _mm_setzero_si128(), last = _mm_set1_epi32(size - 1);
    i = _mm_andnot_si128(_mm_cmplt_epi32(i, zero), i);
    __m128i over = _mm_cmpgt_epi32(i, last);
    return _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, i));
}

static inline __m128i nearest_index4(__m128 u, int32_t size, int repeat)
{
    __m128i i = ifloor4(clamp_coord4(u));
    return repeat ? _mm_and_si128(i, _mm_set1_epi32(size - 1)) : clamp_index4(i, size);
}

static inline void fixed_axis4(__m128 s, float size256, int32_t size, __m128i *i0, __m128i *i1,
                               __m128i *w)
{
    __m128i u = _mm_cvtps_epi32(clamp_coord4(_mm_mul_ps(s, _mm_set1_ps(size256))));
    u = _mm_add_epi32(u, _mm_set1_epi32((1 << 30) - 128));
    __m128i mask = _mm_set1_epi32(size - 1);
    *w = _mm_and_si128(u, _mm_set1_epi32(255));
    *i0 = _mm_and_si128(_mm_srli_epi32(u, 8), mask);
    *i1 = _mm_and_si128(_mm_add_epi32(*i0, _mm_set1_epi32(1)), mask);
}

static inline void level4_u16(const pgl_tex_view *v, const pgl_tex_level_view *lv, int linear,
                              __m128 s, __m128 t, __m128i c[4])
{
    int32_t i0[4], j0[4];
    if (!linear) {
        _mm_storeu_si128((__m128i *)i0, nearest_index4(_mm_mul_ps(s, _mm_set1_ps(lv->fwidth)),
                                                       lv->width, v->wrap_s_repeat));
        if (v->dims > 1)
            _mm_storeu_si128((__m128i *)j0, nearest_index4(_mm_mul_ps(t, _mm_set1_ps(lv->fheight)),
                                                           lv->height, v->wrap_t_repeat));
        else
            memset(j0, 0, sizeof j0);
        for (int k = 0; k < 4; k++)
            c[k] = texel_u16(texel_at(lv, i0[k], j0[k]));
        return;
    }
    int32_t i1[4], j1[4];
    __m128i a, b, ws, wt = _mm_setzero_si128();
    fixed_axis4(s, lv->fwidth256, lv->width, &a, &b, &ws);
    _mm_storeu_si128((__m128i *)i0, a);
    _mm_storeu_si128((__m128i *)i1, b);
    if (v->dims > 1) {
        fixed_axis4(t, lv->fheight256, lv->height, &a, &b, &wt);
        _mm_storeu_si128((__m128i *)j0, a);
        _mm_storeu_si128((__m128i *)j1, b);
    } else {
        memset(j0, 0, sizeof j0);
        memset(j1, 0, sizeof j1);
    }
    /* Two pixels per register: weights w0 x4, w1 x4 (and w2, w3) as 16-bit lanes. */
    __m128i ws16 = _mm_packs_epi32(ws, ws), wt16 = _mm_packs_epi32(wt, wt);
    ws16 = _mm_unpacklo_epi16(ws16, ws16);
    wt16 = _mm_unpacklo_epi16(wt16, wt16);
    __m128i wsp[2] = {_mm_unpacklo_epi32(ws16, ws16), _mm_unpackhi_epi32(ws16, ws16)};
    __m128i wtp[2] = {_mm_unpacklo_epi32(wt16, wt16), _mm_unpackhi_epi32(wt16, wt16)};
    for (int p = 0; p < 2; p++) {
        int k0 = 2 * p, k1 = 2 * p + 1;
        __m128i x0 = texel_pair_u16(texel_at(lv, i0[k0], j0[k0]), texel_at(lv, i0[k1], j0[k1]));
        __m128i x1 = texel_pair_u16(texel_at(lv, i1[k0], j0[k0]), texel_at(lv, i1[k1], j0[k1]));
        __m128i y0 = texel_pair_u16(texel_at(lv, i0[k0], j1[k0]), texel_at(lv, i0[k1], j1[k1]));
        __m128i y1 = texel_pair_u16(texel_at(lv, i1[k0], j1[k0]), texel_at(lv, i1[k1], j1[k1]));
        __m128i r = lerp_pair(lerp_pair(x0, x1, wsp[p]), lerp_pair(y0, y1, wsp[p]), wtp[p]);
        c[k0] = r;
        c[k1] = _mm_srli_si128(r, 8);
    }
}

/* Pixels that sample the same levels with the same filter (their weights may differ). */
static inline int same_lod(const pgl_tex_lod *a, const pgl_tex_lod *b)
{
    return a->level0 == b->level0 && a->level1 == b->level1 && a->linear == b->linear;
}

static inline void store_u16(__m128i c, float *out)
{
    __m128 f = _mm_cvtepi32_ps(_mm_unpacklo_epi16(c, _mm_setzero_si128()));
    _mm_storeu_ps(out, _mm_mul_ps(f, _mm_set1_ps(1.0f / 255.0f)));
}
/* ---- the float path with the four channels in SSE2 lanes: fetch_float, lerpf and
 * level_float's operations lane by lane, so the same values ---- */

static inline __m128 texel_float4(const pgl_tex_view *v, const pgl_tex_level_view *lv, int32_t i,
                                  int32_t j)
{
    int outside = i < 0 || i >= lv->width || (v->dims > 1 && (j < 0 || j >= lv->height));
    if (outside && lv->border == 0)
        return _mm_loadu_ps(v->border_color);
    __m128i x = _mm_unpacklo_epi16(texel_u16(texel_at(lv, i, v->dims == 1 ? 0 : j)),
                                   _mm_setzero_si128());
    return _mm_mul_ps(_mm_cvtepi32_ps(x), _mm_set1_ps(1.0f / 255.0f));
}

static inline __m128 lerp4(float w, __m128 a, __m128 b)
{
    return _mm_add_ps(a, _mm_mul_ps(_mm_set1_ps(w), _mm_sub_ps(b, a)));
}

static inline __m128 level_float4(const pgl_tex_view *v, int level, int linear, float s, float t)
{
    const pgl_tex_level_view *lv = &v->level[level];
    if (!linear) {
        int32_t i = nearest_index(s * lv->fwidth, lv->width, v->wrap_s_repeat);
        int32_t j = v->dims == 1 ? 0
                  : nearest_index(t * lv->fheight, lv->height, v->wrap_t_repeat);
        return texel_float4(v, lv, i, j);
    }
    int32_t i0, i1;
    float a;
    float_axis(s, lv->fwidth, lv->width, v->wrap_s_repeat, &i0, &i1, &a);
    if (v->dims == 1)
        return lerp4(a, texel_float4(v, lv, i0, 0), texel_float4(v, lv, i1, 0));
    int32_t j0, j1;
    float b;
    float_axis(t, lv->fheight, lv->height, v->wrap_t_repeat, &j0, &j1, &b);
    __m128 top = lerp4(a, texel_float4(v, lv, i0, j0), texel_float4(v, lv, i1, j0));
    __m128 bottom = lerp4(a, texel_float4(v, lv, i0, j1), texel_float4(v, lv, i1, j1));
    return lerp4(b, top, bottom);
}
#endif

void pgl_tex_view_sample_run(const pgl_tex_view *v, const pgl_tex_lod *quad_lod, int32_t parity,
                             const float *s, const float *t, int32_t n, float (*out)[4])
{
#define LOD_OF(i) (&quad_lod[(parity + (i)) >> 1])
    if (!v->fixed_path) {
#if defined(__SSE2__)
        for (int32_t i = 0; i < n; i++) {
            const pgl_tex_lod *l = LOD_OF(i);
            __m128 c = level_float4(v, l->level0, l->linear, s[i], t[i]);
            if (l->frac > 0.0f)
                c = lerp4(l->frac, c, level_float4(v, l->level1, l->linear, s[i], t[i]));
            _mm_storeu_ps(out[i], c);
        }
#else
        for (int32_t i = 0; i < n; i++)
            sample_float(v, LOD_OF(i), s[i], t[i], out[i]);
#endif
        return;
    }
#if defined(__SSE2__)
    int32_t i = 0;
    while (i < n) {
        const pgl_tex_lod *l = LOD_OF(i);
        if (i + 4 > n || !same_lod(l, LOD_OF(i + 1)) || !same_lod(l, LOD_OF(i + 3))) {
            __m128i c = level_u16(v, &v->level[l->level0], l->linear, s[i], t[i]);
            if (l->weight8 > 0) {
                __m128i c1 = level_u16(v, &v->level[l->level1], l->linear, s[i], t[i]);
                c = lerp_halves(_mm_unpacklo_epi64(c, c1), l->weight8);
            }
            store_u16(c, out[i]);
            i++;
            continue;
        }
        __m128 s4 = _mm_loadu_ps(s + i), t4 = _mm_loadu_ps(t + i);
        __m128i c[4];
        level4_u16(v, &v->level[l->level0], l->linear, s4, t4, c);
        if (l->level1 != l->level0) {
            /* A weight of 0 gives level0's value exactly: (256 c + 128) >> 8 = c. */
            __m128i c1[4];
            level4_u16(v, &v->level[l->level1], l->linear, s4, t4, c1);
            for (int k = 0; k < 4; k++)
                c[k] = lerp_halves(_mm_unpacklo_epi64(c[k], c1[k]), LOD_OF(i + k)->weight8);
        }
        for (int k = 0; k < 4; k++)
            store_u16(c[k], out[i + k]);
        i += 4;
    }
#else
    for (int32_t i = 0; i < n; i++) {
        int32_t c[4];
        sample_bytes(v, LOD_OF(i), s[i], t[i], c);
        for (int k = 0; k < 4; k++)
            out[i][k] = (float)c[k] * (1.0f / 255.0f);
    }
#endif
#undef LOD_OF
}

void pgl_tex_view_sample(const pgl_tex_view *v, float s, float t, float lambda, float out[4])
{
    pgl_tex_lod lod;
    pgl_tex_view_lod(v, lambda, &lod);
    pgl_tex_view_sample_run(v, &lod, 0, &s, &t, 1, (float (*)[4])out);
}

void pgl_tex_sample(const pgl_tex_sampler *sampler, float s, float t, float lambda, float out[4])
{
    pgl_tex_view view;
    pgl_tex_view_init(&view, sampler);
    pgl_tex_view_sample(&view, s, t, lambda, out);
}
