/* Per-fragment operations on spans (see fragment.h for the order and conventions).
 *
 * Workload: every covered pixel of every primitive passes through pgl_frag_apply_span,
 * so the loop is specialised once per span on the flags that change its shape
 * (perspective or not, depth test or not), never decided per pixel. */
#include "fragment/fragment.h"

#include "fragment/fog.h"

#include "fragment/fog.h"

#include <math.h>
#include <string.h>

/* Colour rounds to nearest with ties to even, in float, as Mesa's llvmpipe does
 * (measured: a clear or a fragment of 0.5/255 gives 0 and one of 1.5/255 gives 2).
 * Adding and removing 1.5 * 2^23 rounds a float of magnitude below 2^22 to an integer in
 * the current (nearest-even) rounding mode. Depth also rounds half to even, in double
 * (measured: glClearDepth(0.3) at 24 bits is a tie that Mesa stores as 5033164). */
uint32_t pgl_frag_depth_to_fixed(double z, uint32_t depth_max)
{
    if (!(z > 0.0)) /* also NaN */
        return 0;
    if (z >= 1.0)
        return depth_max;
    return (uint32_t)lrint(z * (double)depth_max);
}

uint8_t pgl_frag_color_to_ubyte(float c)
{
    if (!(c > 0.0f))
        return 0;
    if (c >= 1.0f)
        return 255;
    float v = c * 255.0f + 0x1.8p23f; /* not folded away: C forbids it without fast-math */
    return (uint8_t)(v - 0x1.8p23f);
}

static int depth_passes(uint8_t func, uint32_t incoming, uint32_t stored)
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
            dst[ch] = pgl_frag_color_to_ubyte(rgba[ch]);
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

void pgl_frag_apply_span(const pgl_band *band, const pgl_frag_state *state, const pgl_span *span)
{
    int32_t row = pgl_band_row(band, span->y);
    if (row < 0 || span->n <= 0)
        return;
    /* Cut to the framebuffer; i counts from the span's own first pixel so that values
     * stay those the span describes. */
    int64_t first = span->x < 0 ? -(int64_t)span->x : 0;
    int64_t end = (int64_t)span->n;
    if ((int64_t)span->x + end > band->width)
        end = (int64_t)band->width - span->x;
    if (first >= end)
        return;

    uint8_t *color = band->color + ((size_t)row * (size_t)band->width) * 4;
    uint32_t *depth = band->depth ? band->depth + (size_t)row * (size_t)band->width : NULL;
    const int test = state->depth_test && depth != NULL;
    const int write_depth = test && state->depth_write;
    const int any_color = state->color_write[0] | state->color_write[1] |
                          state->color_write[2] | state->color_write[3];
    const int fog = state->fog != PGL_FOG_OFF && (span->flags & PGL_SPAN_FOG);

    for (int64_t i = first; i < end; i++) {
        int32_t x = span->x + (int32_t)i;
        if (test) {
            float z = span->z + (float)i * span->dz;
            uint32_t zf = pgl_frag_depth_to_fixed(z, band->depth_max);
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
