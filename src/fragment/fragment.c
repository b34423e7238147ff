/* Per-fragment operations on spans (see fragment.h for the order and conventions).
 *
 * Workload: every covered pixel of every primitive passes through pgl_frag_apply_span.
 * Almost every span has one shape: all four colour channels written, no fog, and either
 * no depth test or a LESS/LEQUAL/ALWAYS one. That shape gets loops of their own, with
 * the state decided once per span instead of per pixel; a fill-bound frame spends nearly
 * all its time there. Every other span takes the general loop. Both evaluate the same expressions in the same order, so they write the same
 * bytes (test_fragment checks this on random spans). */
#include "fragment/fragment.h"

#include "fragment/fog.h"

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

/* Colour rounds to nearest with ties to even, in float, as Mesa's llvmpipe does
 * (measured: a clear or a fragment of 0.5/255 gives 0 and one of 1.5/255 gives 2), by
 * the same trick with 1.5 * 2^23. */
static inline uint8_t color_ubyte(float c)
{
    c = c > 0.0f ? c : 0.0f;
    c = c < 1.0f ? c : 1.0f;
    return (uint8_t)((c * 255.0f + 0x1.8p23f) - 0x1.8p23f);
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
    if (span->flags & PGL_SPAN_FLAT) {
        memcpy(out, span->c, sizeof span->c);
    } else if (span->flags & PGL_SPAN_PERSPECTIVE) {
        float w = 1.0f / (span->q + (float)i * span->dq);
        for (int ch = 0; ch < 4; ch++)
            out[ch] = (span->c[ch] + (float)i * span->dc[ch]) * w;
    } else {
        for (int ch = 0; ch < 4; ch++)
            out[ch] = span->c[ch] + (float)i * span->dc[ch];
    }
}

/* A span cut to the framebuffer and to this band: pixels [first, end) of the span, i
 * counting from the span's own first pixel so that values stay those the span describes. */
typedef struct span_cut {
    int64_t first, end;
    uint8_t *color;     /* the row's first pixel */
    uint32_t *depth;    /* the row's first depth value, NULL without a depth buffer */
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

    for (int64_t i = cut->first; i < cut->end; i++) {
        int32_t x = span->x + (int32_t)i;
        if (test) {
            float z = span->z + (float)i * span->dz;
            uint32_t zf = depth_fixed(z, band->depth_max);
            if (!depth_passes(state->depth_func, zf, depth[x]))
                continue;
            if (write_depth)
                depth[x] = zf;
        }
        if (any_color) {
            float rgba[4];
            span_color(span, (int32_t)i, rgba);
            if (fog)
                pgl_frag_fog(state, pgl_frag_fog_coord(span, (int32_t)i), rgba);
            write_color(color + (size_t)x * 4, rgba, state->color_write);
        }
    }
}

enum shade { SHADE_FLAT, SHADE_LINEAR, SHADE_PERSPECTIVE };

/* The common shape, for one depth function and one shading, both constants where it is
 * called so that each call site becomes a loop of its own with no test of the state per
 * pixel. A fragment that fails the depth test skips its colour: in a deep scene most do
 * (measured on the fill-bound scene: this is a quarter faster than computing every
 * colour and selecting, and than converting depth a vector at a time first). */
static inline void apply_fast(const pgl_band *band, const pgl_span *span, const span_cut *cut,
                              int func, int write_depth, enum shade shade)
{
    uint8_t *restrict color = cut->color;
    uint32_t *restrict depth = cut->depth;
    const uint32_t depth_max = band->depth_max;
    const float z0 = span->z, dz = span->dz, q0 = span->q, dq = span->dq;
    const float c0[4] = {span->c[0], span->c[1], span->c[2], span->c[3]};
    const float dc[4] = {span->dc[0], span->dc[1], span->dc[2], span->dc[3]};
    const int64_t x0 = span->x;

    for (int64_t i = cut->first; i < cut->end; i++) {
        size_t x = (size_t)(x0 + i);
        if (func != PGL_DEPTH_ALWAYS || write_depth) {
            uint32_t zf = depth_fixed(z0 + (float)i * dz, depth_max);
            if (func == PGL_DEPTH_LESS && !(zf < depth[x]))
                continue;
            if (func == PGL_DEPTH_LEQUAL && !(zf <= depth[x]))
                continue;
            if (write_depth)
                depth[x] = zf;
        }
        float w = shade == SHADE_PERSPECTIVE ? 1.0f / (q0 + (float)i * dq) : 1.0f;
        uint8_t *p = color + x * 4;
        for (int ch = 0; ch < 4; ch++) {
            float v = shade == SHADE_FLAT ? c0[ch]
                    : shade == SHADE_LINEAR ? c0[ch] + (float)i * dc[ch]
                                            : (c0[ch] + (float)i * dc[ch]) * w;
            p[ch] = color_ubyte(v);
        }
    }
}

/* One loop per (depth function, shading) pair of the common shape. */
#define FAST_SHADES(func, write_depth)                                              \
    do {                                                                            \
        if (span->flags & PGL_SPAN_FLAT)                                            \
            apply_fast(band, span, &cut, func, write_depth, SHADE_FLAT);            \
        else if (span->flags & PGL_SPAN_PERSPECTIVE)                                \
            apply_fast(band, span, &cut, func, write_depth, SHADE_PERSPECTIVE);     \
        else                                                                        \
            apply_fast(band, span, &cut, func, write_depth, SHADE_LINEAR);          \
    } while (0)

void pgl_frag_apply_span(const pgl_band *band, const pgl_frag_state *state, const pgl_span *span)
{
    span_cut cut;
    if (!cut_span(band, span, &cut))
        return;
    const int test = state->depth_test && cut.depth != NULL;
    const int all_color = state->color_write[0] && state->color_write[1] &&
                          state->color_write[2] && state->color_write[3];
    const int fog = state->fog != PGL_FOG_OFF && (span->flags & PGL_SPAN_FOG);
    if (!all_color || fog) {
        apply_general(band, state, span, &cut);
        return;
    }
    if (!test)
        FAST_SHADES(PGL_DEPTH_ALWAYS, 0);
    else if (state->depth_func == PGL_DEPTH_LESS)
        FAST_SHADES(PGL_DEPTH_LESS, state->depth_write);
    else if (state->depth_func == PGL_DEPTH_LEQUAL)
        FAST_SHADES(PGL_DEPTH_LEQUAL, state->depth_write);
    else if (state->depth_func == PGL_DEPTH_ALWAYS)
        FAST_SHADES(PGL_DEPTH_ALWAYS, state->depth_write);
    else
        apply_general(band, state, span, &cut);
}

void pgl_frag_apply_span_general(const pgl_band *band, const pgl_frag_state *state,
                                 const pgl_span *span)
{
    span_cut cut;
    if (cut_span(band, span, &cut))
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
    }
}
