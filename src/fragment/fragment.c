/* Per-fragment operations on spans (see fragment.h for the order and conventions).
 *
 * Workload: every covered pixel of every primitive passes through pgl_frag_apply_span.
 * Almost every span has one shape: all four colour channels written, no fog, and either
 * no depth test or a LESS/LEQUAL/ALWAYS one. That shape gets loops of their own, with
 * the state decided once per span instead of per pixel, four pixels at a time (SSE2) or,
 * on long spans where the processor has AVX2, eight; a fill-bound frame spends nearly
 * all its time there. Every other span takes the general loop. All of them evaluate the
 * same expressions in the same order, so they write the same bytes (test_fragment
 * checks this on random spans, at both widths). A span under the stencil test always
 * takes the general loop. */
#include "fragment/fragment.h"
#include "fragment/accum.h"

#include "fragment/color_ops.h"
#include "fragment/fog.h"
#include "fragment/stencil.h"

#include <string.h>

/* Depth rounds half to even, in double (measured: glClearDepth(0.3) at 24 bits is a tie
 * that Mesa stores as 5033164). Adding and removing 1.5 * 2^52 rounds a double of
 * magnitude below 2^51 to an integer in the current (nearest-even) rounding mode; the
 * clamps come first and keep NaN at 0. */
static inline uint32_t depth_fixed(double z, uint32_t depth_max)
{
    double v = z * (double)depth_max;
    v = v > 0.0 ? v : 0.0;
    v = v < (double)depth_max ? v : (double)depth_max;
    return (uint32_t)((v + 0x1.8p52) - 0x1.8p52); /* not folded: C forbids it without fast-math */
}

static inline uint8_t color_ubyte(float c)
{
    return pgl_frag_ubyte(c);
}

uint32_t pgl_frag_depth_to_fixed(double z, uint32_t depth_max)
{
    return depth_fixed(z, depth_max);
}

uint8_t pgl_frag_color_to_ubyte(float c)
{
    return color_ubyte(c);
}

static inline int depth_passes(uint8_t func, uint32_t incoming, uint32_t stored)
{
    switch (func) {
    case PGL_DEPTH_NEVER: return 0;
    case PGL_DEPTH_LESS: return incoming < stored;
    case PGL_DEPTH_EQUAL: return incoming == stored;
    case PGL_DEPTH_LEQUAL: return incoming <= stored;
    case PGL_DEPTH_GREATER: return incoming > stored;
    case PGL_DEPTH_NOTEQUAL: return incoming != stored;
    case PGL_DEPTH_GEQUAL: return incoming >= stored;
    default: return 1;
    }
}

/* Writes one pixel's colour through the colour mask. */
static inline void write_color(uint8_t *dst, const float rgba[4], const uint8_t mask[4])
{
    for (int ch = 0; ch < 4; ch++)
        if (mask[ch])
            dst[ch] = color_ubyte(rgba[ch]);
}

static inline void span_color(const pgl_span *span, int32_t i, float out[4])
{
    pgl_frag_span_color(span, i, out);
}

/* A span cut to the framebuffer and to this band: pixels [first, end) of the span, i
 * counting from the span's own first pixel so that values stay those the span describes. */
typedef struct span_cut {
    int64_t first, end;
    uint8_t *color;     /* the row's first pixel */
    uint32_t *depth;    /* the row's first depth value, NULL without a depth buffer */
    uint8_t *stencil;   /* the row's first stencil value, NULL without a stencil buffer */
} span_cut;

static int cut_span(const pgl_band *band, const pgl_span *span, span_cut *cut)
{
    int32_t row = pgl_band_row(band, span->y);
    if (row < 0 || span->n <= 0)
        return 0;
    cut->first = span->x < 0 ? -(int64_t)span->x : 0;
    cut->end = (int64_t)span->n;
    if ((int64_t)span->x + cut->end > band->width)
        cut->end = (int64_t)band->width - span->x;
    if (cut->first >= cut->end)
        return 0;
    cut->color = band->color + ((size_t)row * (size_t)band->width) * 4;
    cut->depth = band->depth ? band->depth + (size_t)row * (size_t)band->width : NULL;
    cut->stencil = band->stencil ? band->stencil + (size_t)row * (size_t)band->width : NULL;
    return 1;
}

static void apply_general(const pgl_band *band, const pgl_frag_state *state,
                          const pgl_span *span, const span_cut *cut)
{
    uint8_t *color = cut->color;
    uint32_t *depth = cut->depth;
    const int test = state->depth_test && depth != NULL;
    const int write_depth = test && state->depth_write;
    const int any_color = state->color_write[0] | state->color_write[1] |
                          state->color_write[2] | state->color_write[3];
    const int fog = state->fog != PGL_FOG_OFF && (span->flags & PGL_SPAN_FOG);
    /* The alpha test needs the colour before the stencil and depth tests (section 4.1.3
     * precedes 4.1.4 and 4.1.5); the other colour operations read the destination. */
    const int alpha_test = state->alpha_test;
    const int color_ops = pgl_frag_color_ops_on(state);
    uint8_t *stencil = state->stencil_test ? cut->stencil : NULL;

    for (int64_t i = cut->first; i < cut->end; i++) {
        int32_t x = span->x + (int32_t)i;
        float rgba[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        if (alpha_test) {
            span_color(span, (int32_t)i, rgba);
            if (fog)
                pgl_frag_fog(state, pgl_frag_fog_coord(span, (int32_t)i), rgba);
            if (!pgl_frag_alpha_passes(state, color_ubyte(rgba[3])))
                continue;
        }
        /* Stencil test (section 4.1.4): a failing fragment takes the fail operation. */
        if (stencil && !pgl_stencil_passes(state, stencil[x])) {
            stencil[x] = pgl_stencil_update(state, PGL_STENCIL_FAIL, stencil[x]);
            continue;
        }
        if (test) {
            float z = span->z + (float)i * span->dz;
            uint32_t zf = depth_fixed(z, band->depth_max);
            if (!depth_passes(state->depth_func, zf, depth[x])) {
                if (stencil)
                    stencil[x] = pgl_stencil_update(state, PGL_STENCIL_ZFAIL, stencil[x]);
                continue;
            }
            if (write_depth)
                depth[x] = zf;
        }
        if (stencil) /* passed the depth test, or there is none (section 4.1.4) */
            stencil[x] = pgl_stencil_update(state, PGL_STENCIL_ZPASS, stencil[x]);
        if (any_color) {
            if (!alpha_test) {
                span_color(span, (int32_t)i, rgba);
                if (fog)
                    pgl_frag_fog(state, pgl_frag_fog_coord(span, (int32_t)i), rgba);
            }
            if (color_ops) {
                const uint8_t src[4] = {color_ubyte(rgba[0]), color_ubyte(rgba[1]),
                                        color_ubyte(rgba[2]), color_ubyte(rgba[3])};
                pgl_frag_combine(state, band, src, color + (size_t)x * 4);
            } else {
                write_color(color + (size_t)x * 4, rgba, state->color_write);
            }
        }
    }
}

/* A pixel span (raster/span.h): colours made where the primitive was rasterized, so
 * only the alpha test, the stencil test, the depth test, the colour operations and the
 * mask are left. Its pixels are [first, first + 12) of the span, cut to the span and the
 * band: the span may come from another rank. */
static void apply_pixels(const pgl_band *band, const pgl_frag_state *state,
                         const pgl_span *span, const span_cut *cut)
{
    uint8_t *color = cut->color;
    uint32_t *depth = cut->depth;
    const int test = state->depth_test && depth != NULL;
    const int write_depth = test && state->depth_write;
    const int64_t first = PGL_SPAN_PIXELS_FIRST(span->flags);
    const int64_t begin = cut->first > first ? cut->first : first;
    const int64_t end = cut->end < first + PGL_SPAN_MAX_PIXELS ? cut->end
                                                                : first + PGL_SPAN_MAX_PIXELS;
    const int alpha_test = state->alpha_test;
    const int color_ops = pgl_frag_color_ops_on(state);
    uint8_t *stencil = state->stencil_test ? cut->stencil : NULL;
    /* A depth span (raster/span.h): per-pixel depths, one colour, 11 pixels at most. */
    const int depths = (span->flags & PGL_SPAN_DEPTHS) != 0;
    const int64_t last = depths ? first + PGL_SPAN_MAX_DEPTHS : end;
    const int64_t stop = end < last ? end : last;
    for (int64_t i = begin; i < stop; i++) {
        int32_t x = span->x + (int32_t)i;
        const uint8_t *px = depths ? span->zc : span->px[i - first];
        if (alpha_test && !pgl_frag_alpha_passes(state, px[3]))
            continue;
        /* Stencil test and operations (section 4.1.4), as in apply_general. */
        if (stencil && !pgl_stencil_passes(state, stencil[x])) {
            stencil[x] = pgl_stencil_update(state, PGL_STENCIL_FAIL, stencil[x]);
            continue;
        }
        if (test) {
            float z = depths ? span->zs[i - first] : span->z + (float)i * span->dz;
            uint32_t zf = depth_fixed(z, band->depth_max);
            if (!depth_passes(state->depth_func, zf, depth[x])) {
                if (stencil)
                    stencil[x] = pgl_stencil_update(state, PGL_STENCIL_ZFAIL, stencil[x]);
                continue;
            }
            if (write_depth)
                depth[x] = zf;
        }
        if (stencil)
            stencil[x] = pgl_stencil_update(state, PGL_STENCIL_ZPASS, stencil[x]);
        uint8_t *dst = color + (size_t)x * 4;
        if (color_ops) {
            pgl_frag_combine(state, band, px, dst);
            continue;
        }
        for (int ch = 0; ch < 4; ch++)
            if (state->color_write[ch])
                dst[ch] = px[ch];
    }
}

/* A stencil span (raster/span.h): values written through the stencil write mask, as
 * glDrawPixels(GL_STENCIL_INDEX) writes them; cut like a pixel span. */
static void apply_stencils(const pgl_span *span, const span_cut *cut, uint8_t write_mask)
{
    uint8_t *stencil = cut->stencil;
    if (!stencil)
        return;
    const int64_t first = PGL_SPAN_PIXELS_FIRST(span->flags);
    const int64_t begin = cut->first > first ? cut->first : first;
    const int64_t end = cut->end < first + PGL_SPAN_MAX_PIXELS ? cut->end
                                                                : first + PGL_SPAN_MAX_PIXELS;
    for (int64_t i = begin; i < end; i++) {
        const int32_t x = span->x + (int32_t)i;
        stencil[x] = (uint8_t)((stencil[x] & ~write_mask) | (span->sv[i - first] & write_mask));
    }
}

enum shade { SHADE_FLAT, SHADE_LINEAR, SHADE_PERSPECTIVE };

/* The common shape, for one depth function and one shading, both constants where it is
 * called so that each call site becomes a loop of its own with no test of the state per
 * pixel. This is one pixel of it; a fragment that fails the depth test skips its colour. */
static inline void fast_pixel(const pgl_span *span, uint8_t *restrict color,
                              uint32_t *restrict depth, uint32_t depth_max, int64_t i,
                              int func, int write_depth, enum shade shade)
{
    size_t x = (size_t)(span->x + i);
    if (func != PGL_DEPTH_ALWAYS || write_depth) {
        uint32_t zf = depth_fixed(span->z + (float)i * span->dz, depth_max);
        if (func == PGL_DEPTH_LESS && !(zf < depth[x]))
            return;
        if (func == PGL_DEPTH_LEQUAL && !(zf <= depth[x]))
            return;
        if (write_depth)
            depth[x] = zf;
    }
    float w = shade == SHADE_PERSPECTIVE ? 1.0f / (span->q + (float)i * span->dq) : 1.0f;
    uint8_t *p = color + x * 4;
    for (int ch = 0; ch < 4; ch++) {
        float v = shade == SHADE_FLAT ? span->c[ch]
                : shade == SHADE_LINEAR ? span->c[ch] + (float)i * span->dc[ch]
                                        : (span->c[ch] + (float)i * span->dc[ch]) * w;
        p[ch] = color_ubyte(v);
    }
}

#if defined(__SSE2__)
/* Four pixels at a time with SSE2 (every x86-64 has it): the same operations as
 * fast_pixel lane by lane, so the same bytes (IEEE arithmetic is exact per lane, the
 * depth conversion runs in double two lanes at a time as the scalar one does, and maxps /
 * maxpd return their second operand for NaN, which is the clamp's 0). In a deep scene
 * most groups fail the depth test on all four pixels and cost a handful of instructions;
 * the others compute four colours at once and blend them in by the test's mask. Pixel
 * bytes are R, G, B, A in memory, so a 32-bit lane is R | G << 8 | B << 16 | A << 24. */
#include <emmintrin.h>
#define FAST_GROUP 4

static inline __m128i channel_bytes(__m128 v)
{
    v = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    const __m128 magic = _mm_set1_ps(0x1.8p23f);
    v = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(v, _mm_set1_ps(255.0f)), magic), magic);
    return _mm_cvttps_epi32(v);
}

/* Two depth values in double, clamped and rounded as depth_fixed does. */
static inline __m128i depth_pair(__m128 z, __m128d dmax)
{
    const __m128d magic = _mm_set1_pd(0x1.8p52);
    __m128d v = _mm_mul_pd(_mm_cvtps_pd(z), dmax);
    v = _mm_min_pd(_mm_max_pd(v, _mm_setzero_pd()), dmax);
    /* Depth buffers have at most 24 bits (OSMesaCreateContextExt): int32 holds them. */
    return _mm_cvttpd_epi32(_mm_sub_pd(_mm_add_pd(v, magic), magic));
}

static inline void fast_group(const pgl_span *span, uint8_t *restrict color,
                              uint32_t *restrict depth, uint32_t depth_max, int64_t i,
                              int func, int write_depth, enum shade shade)
{
    const size_t x = (size_t)(span->x + i);
    const int32_t i32 = (int32_t)i; /* spans have int32_t lengths */
    const __m128 idx = _mm_cvtepi32_ps(_mm_setr_epi32(i32, i32 + 1, i32 + 2, i32 + 3));
    __m128i pass = _mm_set1_epi32(-1);
    if (func != PGL_DEPTH_ALWAYS || write_depth) {
        const __m128 z = _mm_add_ps(_mm_set1_ps(span->z), _mm_mul_ps(idx, _mm_set1_ps(span->dz)));
        const __m128d dmax = _mm_set1_pd((double)depth_max);
        const __m128i zf = _mm_unpacklo_epi64(depth_pair(z, dmax),
                                              depth_pair(_mm_movehl_ps(z, z), dmax));
        __m128i *dst = (__m128i *)(void *)(depth + x);
        const __m128i old = _mm_loadu_si128(dst);
        /* Depths are below 2^31, so the signed compares order them as unsigned ones. */
        if (func == PGL_DEPTH_LESS)
            pass = _mm_cmplt_epi32(zf, old);
        else if (func == PGL_DEPTH_LEQUAL)
            pass = _mm_xor_si128(_mm_cmpgt_epi32(zf, old), _mm_set1_epi32(-1));
        if (!_mm_movemask_epi8(pass))
            return;
        if (write_depth)
            _mm_storeu_si128(dst, _mm_or_si128(_mm_and_si128(pass, zf),
                                               _mm_andnot_si128(pass, old)));
    }
    __m128 w = _mm_set1_ps(1.0f);
    if (shade == SHADE_PERSPECTIVE)
        w = _mm_div_ps(w, _mm_add_ps(_mm_set1_ps(span->q), _mm_mul_ps(idx, _mm_set1_ps(span->dq))));
    __m128i rgba = _mm_setzero_si128();
    for (int ch = 0; ch < 4; ch++) {
        __m128 v = _mm_set1_ps(span->c[ch]);
        if (shade != SHADE_FLAT)
            v = _mm_add_ps(v, _mm_mul_ps(idx, _mm_set1_ps(span->dc[ch])));
        if (shade == SHADE_PERSPECTIVE)
            v = _mm_mul_ps(v, w);
        rgba = _mm_or_si128(rgba, _mm_sll_epi32(channel_bytes(v), _mm_cvtsi32_si128(8 * ch)));
    }
    __m128i *dst = (__m128i *)(void *)(color + x * 4);
    const __m128i old = _mm_loadu_si128(dst);
    _mm_storeu_si128(dst, _mm_or_si128(_mm_and_si128(pass, rgba), _mm_andnot_si128(pass, old)));
}
#else
#define FAST_GROUP 1
#define fast_group fast_pixel
#endif

static inline void apply_fast(const pgl_band *band, const pgl_span *span, const span_cut *cut,
                              int func, int write_depth, enum shade shade)
{
    int64_t i = cut->first;
    for (; i + FAST_GROUP <= cut->end; i += FAST_GROUP)
        fast_group(span, cut->color, cut->depth, band->depth_max, i, func, write_depth, shade);
    for (; i < cut->end; i++)
        fast_pixel(span, cut->color, cut->depth, band->depth_max, i, func, write_depth, shade);
}

/* Blending, the common translucent shape: the fast loops' shape (all channels written,
 * no fog, no alpha test, no logic op, depth test off or LESS/LEQUAL/ALWAYS) with
 * blending on, as transparency draws it (depth writes usually off). The same colours
 * and depths as the general loop, then fragment/color_ops.h's products, four pixels at
 * a time with SSE2 (two pixels' channels to a register of 16-bit lanes, in which every
 * product is exact), a span's last pixels through copies; builds
 * without SSE2 go through pgl_frag_combine. test_fragment holds it to the general loop.
 * Measured on issue 15's translucent figure 7 (every fragment blends): the loop took 38%
 * of a one-rank frame before its factors became constants and its tails groups. */
static inline void blend_pixel(const pgl_band *band, const pgl_frag_state *state,
                               const pgl_span *span, const span_cut *cut, int64_t i, int func,
                               int write_depth, enum shade shade)
{
    const size_t x = (size_t)(span->x + i);
    if (func != PGL_DEPTH_ALWAYS || write_depth) {
        uint32_t zf = depth_fixed(span->z + (float)i * span->dz, band->depth_max);
        if (func == PGL_DEPTH_LESS && !(zf < cut->depth[x]))
            return;
        if (func == PGL_DEPTH_LEQUAL && !(zf <= cut->depth[x]))
            return;
        if (write_depth)
            cut->depth[x] = zf;
    }
    float w = shade == SHADE_PERSPECTIVE ? 1.0f / (span->q + (float)i * span->dq) : 1.0f;
    uint8_t src[4];
    for (int ch = 0; ch < 4; ch++) {
        float v = shade == SHADE_FLAT ? span->c[ch]
                : shade == SHADE_LINEAR ? span->c[ch] + (float)i * span->dc[ch]
                                        : (span->c[ch] + (float)i * span->dc[ch]) * w;
        src[ch] = color_ubyte(v);
    }
    pgl_frag_combine(state, band, src, cut->color + x * 4);
}

#if defined(__SSE2__)
/* Two pixels' channels as 16-bit lanes R0 G0 B0 A0 R1 G1 B1 A1: each pixel's alpha in
 * all four of its lanes. */
static inline __m128i alpha16(__m128i v)
{
    return _mm_shufflehi_epi16(_mm_shufflelo_epi16(v, 0xff), 0xff);
}

/* The factor of a blend code for two pixels in 16-bit lanes (values 0 ... 255); s, d the
 * source and destination channels, da the destination alpha in every lane. */
static inline __m128i blend_factor16(uint8_t code, __m128i s, __m128i d, __m128i da)
{
    const __m128i one = _mm_set1_epi16(255);
    switch (code) {
    case PGL_BLEND_ZERO: return _mm_setzero_si128();
    case PGL_BLEND_ONE: return one;
    case PGL_BLEND_SRC_COLOR: return s;
    case PGL_BLEND_ONE_MINUS_SRC_COLOR: return _mm_sub_epi16(one, s);
    case PGL_BLEND_SRC_ALPHA: return alpha16(s);
    case PGL_BLEND_ONE_MINUS_SRC_ALPHA: return _mm_sub_epi16(one, alpha16(s));
    case PGL_BLEND_DST_ALPHA: return da;
    case PGL_BLEND_ONE_MINUS_DST_ALPHA: return _mm_sub_epi16(one, da);
    case PGL_BLEND_DST_COLOR: return d;
    case PGL_BLEND_ONE_MINUS_DST_COLOR: return _mm_sub_epi16(one, d);
    default: { /* SATURATE: min(As, 1 - Ad) for red, green, blue; 1 for alpha */
        const __m128i f = _mm_min_epi16(alpha16(s), _mm_sub_epi16(one, da));
        const __m128i alpha_lanes = _mm_setr_epi16(0, 0, 0, -1, 0, 0, 0, -1);
        return _mm_or_si128(_mm_andnot_si128(alpha_lanes, f), _mm_and_si128(alpha_lanes, one));
    }
    }
}

/* pgl_frag_mul8 lane by lane: a b <= 65025 and t + (t >> 8) + 0x80 < 2^16, so 16 bits
 * hold every step. */
static inline __m128i mul8_16(__m128i a, __m128i b)
{
    const __m128i t = _mm_mullo_epi16(a, b);
    return _mm_srli_epi16(_mm_add_epi16(_mm_add_epi16(t, _mm_srli_epi16(t, 8)),
                                        _mm_set1_epi16(0x80)), 8);
}

/* Two pixels blended, 16-bit lanes; the sum saturates when packed to bytes. */
static inline __m128i blend16(__m128i s, __m128i d, int no_alpha, uint8_t sf, uint8_t df)
{
    const __m128i da = no_alpha ? _mm_set1_epi16(255) : alpha16(d);
    return _mm_add_epi16(mul8_16(s, blend_factor16(sf, s, d, da)),
                         mul8_16(d, blend_factor16(df, s, d, da)));
}

/* Pixels i ... i + 3 of the span, whose colour and depth values are at color and depth
 * (the band's, or a copy of a span's last pixels); sf, df: the blend codes, constants
 * where the caller can make them so. The source colour is made as fast_group makes it,
 * then blended two pixels to a register. */
static inline void blend_group(const pgl_band *band, const pgl_span *span, uint8_t *color,
                               uint32_t *depth, int64_t i, int func, int write_depth,
                               enum shade shade, uint8_t sf, uint8_t df)
{
    const int32_t i32 = (int32_t)i;
    const __m128 idx = _mm_cvtepi32_ps(_mm_setr_epi32(i32, i32 + 1, i32 + 2, i32 + 3));
    __m128i pass = _mm_set1_epi32(-1);
    if (func != PGL_DEPTH_ALWAYS || write_depth) {
        const __m128 z = _mm_add_ps(_mm_set1_ps(span->z), _mm_mul_ps(idx, _mm_set1_ps(span->dz)));
        const __m128d dmax = _mm_set1_pd((double)band->depth_max);
        const __m128i zf = _mm_unpacklo_epi64(depth_pair(z, dmax),
                                              depth_pair(_mm_movehl_ps(z, z), dmax));
        __m128i *dst = (__m128i *)(void *)depth;
        const __m128i old = _mm_loadu_si128(dst);
        /* Depths are below 2^31, so the signed compares order them as unsigned ones. */
        if (func == PGL_DEPTH_LESS)
            pass = _mm_cmplt_epi32(zf, old);
        else if (func == PGL_DEPTH_LEQUAL)
            pass = _mm_xor_si128(_mm_cmpgt_epi32(zf, old), _mm_set1_epi32(-1));
        if (!_mm_movemask_epi8(pass))
            return;
        if (write_depth)
            _mm_storeu_si128(dst, _mm_or_si128(_mm_and_si128(pass, zf),
                                               _mm_andnot_si128(pass, old)));
    }
    __m128 w = _mm_set1_ps(1.0f);
    if (shade == SHADE_PERSPECTIVE)
        w = _mm_div_ps(w, _mm_add_ps(_mm_set1_ps(span->q), _mm_mul_ps(idx, _mm_set1_ps(span->dq))));
    __m128i rgba = _mm_setzero_si128();
    for (int ch = 0; ch < 4; ch++) {
        __m128 v = _mm_set1_ps(span->c[ch]);
        if (shade != SHADE_FLAT)
            v = _mm_add_ps(v, _mm_mul_ps(idx, _mm_set1_ps(span->dc[ch])));
        if (shade == SHADE_PERSPECTIVE)
            v = _mm_mul_ps(v, w);
        rgba = _mm_or_si128(rgba, _mm_sll_epi32(channel_bytes(v), _mm_cvtsi32_si128(8 * ch)));
    }
    __m128i *dst = (__m128i *)(void *)color;
    const __m128i old = _mm_loadu_si128(dst);
    const __m128i zero = _mm_setzero_si128();
    const __m128i lo = blend16(_mm_unpacklo_epi8(rgba, zero), _mm_unpacklo_epi8(old, zero),
                               band->no_alpha, sf, df);
    const __m128i hi = blend16(_mm_unpackhi_epi8(rgba, zero), _mm_unpackhi_epi8(old, zero),
                               band->no_alpha, sf, df);
    const __m128i out = _mm_packus_epi16(lo, hi);
    _mm_storeu_si128(dst, _mm_or_si128(_mm_and_si128(pass, out), _mm_andnot_si128(pass, old)));
}

/* Copies n < 4 four-byte values with constant-size moves: a loop would become a call
 * to memcpy, which costs more than the group (measured: 12% of the frame). */
static inline void copy_lanes(void *dst, const void *src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    switch (n) {
    case 3: memcpy(d + 8, s + 8, 4); /* fall through */
    case 2: memcpy(d + 4, s + 4, 4); /* fall through */
    case 1: memcpy(d, s, 4); break;
    default: break;
    }
}

/* The span's pixels four at a time; its last one to three through copies of their
 * colour and depth values, so that no group reads or writes past the span (whose end
 * may be the band's). */
static inline void apply_blend(const pgl_band *band, const pgl_span *span, const span_cut *cut,
                               int func, int write_depth, enum shade shade, uint8_t sf,
                               uint8_t df)
{
    int64_t i = cut->first;
    for (; i + 4 <= cut->end; i += 4) {
        const size_t x = (size_t)(span->x + i);
        blend_group(band, span, cut->color + x * 4, cut->depth ? cut->depth + x : NULL, i,
                    func, write_depth, shade, sf, df);
    }
    if (i < cut->end) {
        const size_t x = (size_t)(span->x + i), n = (size_t)(cut->end - i);
        uint8_t color[16] = {0};
        uint32_t depth[4] = {0, 0, 0, 0};
        copy_lanes(color, cut->color + x * 4, n);
        if (cut->depth)
            copy_lanes(depth, cut->depth + x, n);
        blend_group(band, span, color, depth, i, func, write_depth, shade, sf, df);
        copy_lanes(cut->color + x * 4, color, n);
        if (cut->depth && write_depth)
            copy_lanes(cut->depth + x, depth, n);
    }
}
#else
static inline void apply_blend(const pgl_band *band, const pgl_frag_state *state,
                               const pgl_span *span, const span_cut *cut, int func,
                               int write_depth, enum shade shade)
{
    for (int64_t i = cut->first; i < cut->end; i++)
        blend_pixel(band, state, span, cut, i, func, write_depth, shade);
}
#endif

/* apply_blend for each shading and depth function of the shape; another goes to the
 * general loop. */
static void apply_blend_span(const pgl_band *band, const pgl_frag_state *state,
                             const pgl_span *span, const span_cut *cut, int test)
{
    const int func = !test ? PGL_DEPTH_ALWAYS : state->depth_func;
    const int write_depth = test && state->depth_write;
    if (func != PGL_DEPTH_LESS && func != PGL_DEPTH_LEQUAL && func != PGL_DEPTH_ALWAYS) {
        apply_general(band, state, span, cut);
        return;
    }
#if defined(__SSE2__)
/* The usual transparency pair as constants: its factors cost nothing per group. */
#define BLEND_APPLY(f, shade)                                                           \
    do {                                                                                \
        if (state->blend_src == PGL_BLEND_SRC_ALPHA &&                                  \
            state->blend_dst == PGL_BLEND_ONE_MINUS_SRC_ALPHA)                          \
            apply_blend(band, span, cut, f, write_depth, shade, PGL_BLEND_SRC_ALPHA,    \
                        PGL_BLEND_ONE_MINUS_SRC_ALPHA);                                 \
        else                                                                            \
            apply_blend(band, span, cut, f, write_depth, shade, state->blend_src,       \
                        state->blend_dst);                                              \
    } while (0)
#else
#define BLEND_APPLY(f, shade) apply_blend(band, state, span, cut, f, write_depth, shade)
#endif
#define BLEND_SHADES(f)                                                                 \
    do {                                                                                \
        if (span->flags & PGL_SPAN_FLAT)                                                \
            BLEND_APPLY(f, SHADE_FLAT);                                                 \
        else if (span->flags & PGL_SPAN_PERSPECTIVE)                                    \
            BLEND_APPLY(f, SHADE_PERSPECTIVE);                                          \
        else                                                                            \
            BLEND_APPLY(f, SHADE_LINEAR);                                               \
    } while (0)
    if (func == PGL_DEPTH_LESS)
        BLEND_SHADES(PGL_DEPTH_LESS);
    else if (func == PGL_DEPTH_LEQUAL)
        BLEND_SHADES(PGL_DEPTH_LEQUAL);
    else
        BLEND_SHADES(PGL_DEPTH_ALWAYS);
#undef BLEND_SHADES
#undef BLEND_APPLY
}

#if defined(__SSE2__) && defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
/* Eight pixels at a time with AVX2, where the processor has it (decided once, at run
 * time: the library is built for baseline x86-64). Lane by lane the same operations as
 * fast_group, in the same order and without fused multiply-adds (no "fma" target), so
 * the same bytes; the depth conversion runs in double four lanes at a time. The tail of
 * a span takes fast_group and fast_pixel. */
#include <immintrin.h>
#define PGL_FRAG_AVX2 1
#define AVX2 __attribute__((target("avx2")))
/* Each call site must become a loop of its own, as apply_fast's do (see FAST_SHADES). */
#define AVX2_INLINE __attribute__((target("avx2"), always_inline))

AVX2 static inline __m256i channel_bytes8(__m256 v)
{
    v = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    const __m256 magic = _mm256_set1_ps(0x1.8p23f);
    v = _mm256_sub_ps(_mm256_add_ps(_mm256_mul_ps(v, _mm256_set1_ps(255.0f)), magic), magic);
    return _mm256_cvttps_epi32(v);
}

/* Four depth values in double, clamped and rounded as depth_fixed does. */
AVX2 static inline __m128i depth_quad(__m128 z, __m256d dmax)
{
    const __m256d magic = _mm256_set1_pd(0x1.8p52);
    __m256d v = _mm256_mul_pd(_mm256_cvtps_pd(z), dmax);
    v = _mm256_min_pd(_mm256_max_pd(v, _mm256_setzero_pd()), dmax);
    return _mm256_cvttpd_epi32(_mm256_sub_pd(_mm256_add_pd(v, magic), magic));
}

AVX2_INLINE static inline void fast_group8(const pgl_span *span, uint8_t *restrict color,
                                    uint32_t *restrict depth, uint32_t depth_max, int64_t i,
                                    int func, int write_depth, enum shade shade)
{
    const size_t x = (size_t)(span->x + i);
    const int32_t i32 = (int32_t)i;
    const __m256 idx = _mm256_cvtepi32_ps(_mm256_setr_epi32(i32, i32 + 1, i32 + 2, i32 + 3,
                                                            i32 + 4, i32 + 5, i32 + 6, i32 + 7));
    __m256i pass = _mm256_set1_epi32(-1);
    if (func != PGL_DEPTH_ALWAYS || write_depth) {
        const __m256 z =
            _mm256_add_ps(_mm256_set1_ps(span->z), _mm256_mul_ps(idx, _mm256_set1_ps(span->dz)));
        const __m256d dmax = _mm256_set1_pd((double)depth_max);
        const __m256i zf = _mm256_set_m128i(depth_quad(_mm256_extractf128_ps(z, 1), dmax),
                                            depth_quad(_mm256_castps256_ps128(z), dmax));
        __m256i *dst = (__m256i *)(void *)(depth + x);
        const __m256i old = _mm256_loadu_si256(dst);
        /* Depths are below 2^31, so the signed compares order them as unsigned ones. */
        if (func == PGL_DEPTH_LESS)
            pass = _mm256_cmpgt_epi32(old, zf);
        else if (func == PGL_DEPTH_LEQUAL)
            pass = _mm256_xor_si256(_mm256_cmpgt_epi32(zf, old), _mm256_set1_epi32(-1));
        if (!_mm256_movemask_epi8(pass))
            return;
        if (write_depth)
            _mm256_storeu_si256(dst, _mm256_or_si256(_mm256_and_si256(pass, zf),
                                                     _mm256_andnot_si256(pass, old)));
    }
    __m256 w = _mm256_set1_ps(1.0f);
    if (shade == SHADE_PERSPECTIVE)
        w = _mm256_div_ps(w, _mm256_add_ps(_mm256_set1_ps(span->q),
                                           _mm256_mul_ps(idx, _mm256_set1_ps(span->dq))));
    __m256i rgba = _mm256_setzero_si256();
    for (int ch = 0; ch < 4; ch++) {
        __m256 v = _mm256_set1_ps(span->c[ch]);
        if (shade != SHADE_FLAT)
            v = _mm256_add_ps(v, _mm256_mul_ps(idx, _mm256_set1_ps(span->dc[ch])));
        if (shade == SHADE_PERSPECTIVE)
            v = _mm256_mul_ps(v, w);
        rgba = _mm256_or_si256(rgba, _mm256_sll_epi32(channel_bytes8(v),
                                                      _mm_cvtsi32_si128(8 * ch)));
    }
    __m256i *dst = (__m256i *)(void *)(color + x * 4);
    const __m256i old = _mm256_loadu_si256(dst);
    _mm256_storeu_si256(dst, _mm256_or_si256(_mm256_and_si256(pass, rgba),
                                             _mm256_andnot_si256(pass, old)));
}

AVX2_INLINE static inline void apply_fast8(const pgl_band *band, const pgl_span *span,
                                    const span_cut *cut, int func, int write_depth,
                                    enum shade shade)
{
    int64_t i = cut->first;
    for (; i + 8 <= cut->end; i += 8)
        fast_group8(span, cut->color, cut->depth, band->depth_max, i, func, write_depth, shade);
    for (; i + FAST_GROUP <= cut->end; i += FAST_GROUP)
        fast_group(span, cut->color, cut->depth, band->depth_max, i, func, write_depth, shade);
    for (; i < cut->end; i++)
        fast_pixel(span, cut->color, cut->depth, band->depth_max, i, func, write_depth, shade);
}
#endif

/* One loop per (depth function, shading) pair of the common shape, made of apply. */
#define FAST_SHADES(apply, func, write_depth)                                       \
    do {                                                                            \
        if (span->flags & PGL_SPAN_FLAT)                                            \
            apply(band, span, &cut, func, write_depth, SHADE_FLAT);                 \
        else if (span->flags & PGL_SPAN_PERSPECTIVE)                                \
            apply(band, span, &cut, func, write_depth, SHADE_PERSPECTIVE);          \
        else                                                                        \
            apply(band, span, &cut, func, write_depth, SHADE_LINEAR);               \
    } while (0)

/* The common shape's depth functions; any other goes to the general loop. */
#define FAST_FUNCS(apply)                                                           \
    do {                                                                            \
        if (!test)                                                                  \
            FAST_SHADES(apply, PGL_DEPTH_ALWAYS, 0);                                \
        else if (state->depth_func == PGL_DEPTH_LESS)                               \
            FAST_SHADES(apply, PGL_DEPTH_LESS, state->depth_write);                 \
        else if (state->depth_func == PGL_DEPTH_LEQUAL)                             \
            FAST_SHADES(apply, PGL_DEPTH_LEQUAL, state->depth_write);               \
        else if (state->depth_func == PGL_DEPTH_ALWAYS)                             \
            FAST_SHADES(apply, PGL_DEPTH_ALWAYS, state->depth_write);               \
        else                                                                        \
            apply_general(band, state, span, &cut);                                 \
    } while (0)

#if PGL_FRAG_AVX2
AVX2 static void apply_common_avx2(const pgl_band *band, const pgl_frag_state *state,
                                   const pgl_span *span, const span_cut *cut_in, int test)
{
    const span_cut cut = *cut_in;
    FAST_FUNCS(apply_fast8);
}

enum { PGL_FRAG_WIDE_MIN = 32 };

int pgl_frag_wide_supported(void)
{
    return __builtin_cpu_supports("avx2") != 0;
}
#else
int pgl_frag_wide_supported(void)
{
    return 0;
}
#endif

void pgl_frag_apply_span(const pgl_band *band, const pgl_frag_state *state, const pgl_span *span,
                         int wide)
{
    span_cut cut;
    if (!cut_span(band, span, &cut))
        return;
    if (span->flags & PGL_SPAN_STENCILS) {
        apply_stencils(span, &cut, state->stencil_draw_mask);
        return;
    }
    if (span->flags & (PGL_SPAN_PIXELS | PGL_SPAN_DEPTHS)) {
        apply_pixels(band, state, span, &cut);
        return;
    }
    const int test = state->depth_test && cut.depth != NULL;
    const int all_color = state->color_write[0] && state->color_write[1] &&
                          state->color_write[2] && state->color_write[3];
    const int fog = state->fog != PGL_FOG_OFF && (span->flags & PGL_SPAN_FOG);
    /* The alpha test, blending, the logic op and the stencil test are not the common
     * shape. */
    const int stencil = state->stencil_test && cut.stencil != NULL;
    const int color_ops = state->alpha_test || pgl_frag_color_ops_on(state);
    /* The blend loop knows blending and the depth test only: every other per-fragment
     * operation (and any added later) must keep spans out of it. */
    if (all_color && !fog && !state->alpha_test && !stencil && state->blend &&
        state->logic_op == PGL_LOGIC_OFF) {
        apply_blend_span(band, state, span, &cut, test);
        return;
    }
    if (!all_color || fog || color_ops || stencil) {
        apply_general(band, state, span, &cut);
        return;
    }
#if PGL_FRAG_AVX2
    /* Short spans stay here: the call and the change of vector width cost more than
     * eight-wide groups save on a few pixels (measured on figure 7, whose spans are a
     * few pixels long). */
    if (wide && cut.end - cut.first >= PGL_FRAG_WIDE_MIN) {
        apply_common_avx2(band, state, span, &cut, test);
        return;
    }
#else
    (void)wide;
#endif
    FAST_FUNCS(apply_fast);
}

int32_t pgl_frag_depth_pass(const pgl_band *band, const pgl_frag_state *state,
                            const pgl_span *span, int32_t first, int32_t n, uint8_t *pass)
{
    memset(pass, 0, (size_t)(n > 0 ? n : 0));
    span_cut cut;
    if (!cut_span(band, span, &cut))
        return 0;
    /* The pixels of [first, first + n) inside the band: [a, b), in the span's numbering. */
    const int64_t a = cut.first > first ? cut.first : first;
    const int64_t b = cut.end < (int64_t)first + n ? cut.end : (int64_t)first + n;
    if (a >= b)
        return 0;
    const int test = state->depth_test && cut.depth != NULL;
    /* With the stencil test on, a fragment that fails either test still changes the
     * stencil buffer (its fail or zfail operation), so none may be left out. */
    const int stencil = state->stencil_test && cut.stencil != NULL;
    if (!test || stencil) {
        memset(pass + (a - first), 1, (size_t)(b - a));
        return (int32_t)(b - a);
    }
    int32_t count = 0;
    int64_t k = a;
#if defined(__SSE2__)
    /* LESS and LEQUAL, four at a time: the depth values fast_group makes. */
    const int func = state->depth_func;
    if (func == PGL_DEPTH_LESS || func == PGL_DEPTH_LEQUAL) {
        const __m128d dmax = _mm_set1_pd((double)band->depth_max);
        for (; k + 4 <= b; k += 4) {
            const int32_t k32 = (int32_t)k;
            const __m128 idx = _mm_cvtepi32_ps(_mm_setr_epi32(k32, k32 + 1, k32 + 2, k32 + 3));
            const __m128 z = _mm_add_ps(_mm_set1_ps(span->z), _mm_mul_ps(idx, _mm_set1_ps(span->dz)));
            const __m128i zf = _mm_unpacklo_epi64(depth_pair(z, dmax),
                                                  depth_pair(_mm_movehl_ps(z, z), dmax));
            const __m128i old =
                _mm_loadu_si128((const __m128i *)(const void *)(cut.depth + span->x + k));
            /* Depths are below 2^31, so the signed compares order them as unsigned ones. */
            const __m128i ok = func == PGL_DEPTH_LESS
                                   ? _mm_cmplt_epi32(zf, old)
                                   : _mm_xor_si128(_mm_cmpgt_epi32(zf, old), _mm_set1_epi32(-1));
            const int bits = _mm_movemask_ps(_mm_castsi128_ps(ok));
            for (int j = 0; j < 4; j++) {
                const int on = (bits >> j) & 1;
                pass[k - first + j] = (uint8_t)on;
                count += on;
            }
        }
    }
#endif
    for (; k < b; k++) {
        const uint32_t zf = depth_fixed(span->z + (float)k * span->dz, band->depth_max);
        if (depth_passes(state->depth_func, zf, cut.depth[span->x + k])) {
            pass[k - first] = 1;
            count++;
        }
    }
    return count;
}

void pgl_frag_apply_span_general(const pgl_band *band, const pgl_frag_state *state,
                                 const pgl_span *span)
{
    span_cut cut;
    if (!cut_span(band, span, &cut))
        return;
    if (span->flags & PGL_SPAN_STENCILS)
        apply_stencils(span, &cut, state->stencil_draw_mask);
    else if (span->flags & (PGL_SPAN_PIXELS | PGL_SPAN_DEPTHS))
        apply_pixels(band, state, span, &cut);
    else
        apply_general(band, state, span, &cut);
}

void pgl_frag_apply_clear(const pgl_band *band, const pgl_frag_clear *clear)
{
    int32_t x0 = clear->x0 < 0 ? 0 : clear->x0;
    int32_t x1 = clear->x1 > band->width ? band->width : clear->x1;
    if (x0 >= x1)
        return;
    const int full_mask = clear->color_write[0] && clear->color_write[1] &&
                          clear->color_write[2] && clear->color_write[3];
    for (int32_t row = 0; row < band->rows; row++) {
        int32_t y = band->y0 + row * band->ystep;
        if (y < clear->y0 || y >= clear->y1)
            continue;
        if (clear->clear_color) {
            uint8_t *p = band->color + ((size_t)row * (size_t)band->width + (size_t)x0) * 4;
            for (int32_t x = x0; x < x1; x++, p += 4) {
                if (full_mask) {
                    memcpy(p, clear->color, 4);
                } else {
                    for (int ch = 0; ch < 4; ch++)
                        if (clear->color_write[ch])
                            p[ch] = clear->color[ch];
                }
            }
        }
        if (clear->clear_depth && band->depth) {
            uint32_t *d = band->depth + (size_t)row * (size_t)band->width;
            for (int32_t x = x0; x < x1; x++)
                d[x] = clear->depth;
        }
        /* The stencil write mask governs stencil clears (GL 1.1 section 4.2.3). */
        if (clear->clear_stencil && band->stencil) {
            uint8_t *s = band->stencil + (size_t)row * (size_t)band->width;
            const uint8_t keep = (uint8_t)~clear->stencil_write_mask;
            const uint8_t put = clear->stencil & clear->stencil_write_mask;
            for (int32_t x = x0; x < x1; x++)
                s[x] = (uint8_t)((s[x] & keep) | put);
        }
    }
    if (clear->clear_accum)
        pgl_frag_clear_accum(band, x0, clear->y0, x1, clear->y1, clear->accum);
}
