/* The fragment stage: spans into the rows of the framebuffer this rank owns.
 *
 * Pure functions of a band of rows, a fragment state and a span; no GL context, no MPI.
 * Per-fragment operations run in the order of GL 1.1 chapter 4 for what PGL implements:
 * (pixel ownership and scissor are settled by the rasterizer and the band) depth test,
 * depth write, fog (section 3.9, applied to the fragment's colour as it enters the
 * per-fragment operations, fragment/fog.h), colour conversion to 8 bits, colour mask,
 * write. The alpha test comes before the stencil and depth tests, blending or the logic
 * op after them, before the mask (fragment/color_ops.h); the stencil test
 * (fragment/stencil.h) comes before the depth test and its operations after it, as GL
 * 1.1 sections 4.1.3 to 4.1.7 order them.
 *
 * Rows: the band stores rows y0, y0 + ystep, y0 + 2 * ystep, ... of a width x height
 * framebuffer. One rank: y0 = 0, ystep = 1. Interleaved rows on p ranks: y0 = rank,
 * ystep = p. Contiguous strips: y0 = strip start, ystep = 1, rows = strip height. */
#ifndef PGL_FRAGMENT_H
#define PGL_FRAGMENT_H

#include <stdint.h>

#include "raster/span.h"

typedef struct pgl_band {
    int32_t width, height;      /* the whole framebuffer */
    int32_t y0, ystep, rows;    /* which rows are stored here */
    uint8_t *color;             /* rows * width RGBA8 pixels, local row 0 first */
    uint32_t *depth;            /* rows * width, or NULL when there is no depth buffer */
    uint32_t depth_max;         /* largest depth value: 2^depth_bits - 1 */
    /* The framebuffer has no alpha (OSMESA_RGB, OSMESA_BGR): blending reads destination
     * alpha as 1 (fragment/color_ops.h). */
    uint8_t no_alpha;
    uint8_t *stencil;           /* rows * width 8-bit values, or NULL without a stencil buffer */
    /* The accumulation buffer (fragment/accum.h): rows * width * 4 signed 16-bit values,
     * or NULL without one. */
    int16_t *accum;
} pgl_band;

/* Depth functions in the order of their GL tokens (GL_NEVER + i). */
enum { PGL_DEPTH_NEVER, PGL_DEPTH_LESS, PGL_DEPTH_EQUAL, PGL_DEPTH_LEQUAL,
       PGL_DEPTH_GREATER, PGL_DEPTH_NOTEQUAL, PGL_DEPTH_GEQUAL, PGL_DEPTH_ALWAYS };

typedef struct pgl_frag_state {
    uint8_t depth_test;         /* GL_DEPTH_TEST enabled and a depth buffer exists */
    uint8_t depth_func;         /* PGL_DEPTH_* */
    uint8_t depth_write;        /* glDepthMask, only honoured when depth_test is set */
    uint8_t color_write[4];     /* glColorMask per channel */
    uint8_t fog;                /* PGL_FOG_* (fragment/fog.h), PGL_FOG_OFF without GL_FOG */
    float fog_param[2];         /* see fragment/fog.h */
    float fog_color[3];
    /* Alpha test, blending, logic op (fragment/color_ops.h); all zero is all off.
     * alpha_func is PGL_DEPTH_*; blend is set only when the logic op is off; blend_src,
     * blend_dst are PGL_BLEND_*; logic_op is 0 when off, else 1 + (op - GL_CLEAR). */
    uint8_t alpha_test, alpha_func;
    uint8_t blend, blend_src, blend_dst;
    uint8_t logic_op;
    uint8_t alpha_ref;          /* the reference in 8 bits, rounded as colours are */
    /* The stencil test (fragment/stencil.h); all 0 when it is off. */
    uint8_t stencil_test;       /* GL_STENCIL_TEST enabled and a stencil buffer exists */
    uint8_t stencil_func;       /* PGL_DEPTH_* numbering */
    uint8_t stencil_ref;        /* clamped to [0, 255] */
    uint8_t stencil_value_mask, stencil_write_mask; /* their low 8 bits */
    uint8_t stencil_op[3];      /* PGL_STENCIL_* for fail, zfail, zpass */
    /* glStencilMask's low 8 bits whether the test is on or not: what stencil spans
     * (glDrawPixels of stencil indices) write through. */
    uint8_t stencil_draw_mask;
} pgl_frag_state;

typedef struct pgl_frag_clear {
    int32_t x0, y0, x1, y1;     /* half-open window rectangle: scissor ∩ framebuffer */
    uint8_t clear_color, clear_depth;
    uint8_t color[4];           /* clear colour already in 8 bits */
    uint8_t color_write[4];     /* glColorMask */
    uint32_t depth;             /* clear depth in buffer units */
    uint8_t clear_stencil;      /* GL_STENCIL_BUFFER_BIT, with a stencil buffer */
    uint8_t stencil;            /* glClearStencil's low 8 bits */
    uint8_t stencil_write_mask; /* glStencilMask's low 8 bits */
    /* GL_ACCUM_BUFFER_BIT, with an accumulation buffer: glClearAccum's value in buffer
     * units (fragment/accum.h); the colour mask does not apply (4.2.3). */
    uint8_t clear_accum;
    int16_t accum[4];
} pgl_frag_clear;

/* Local row index of window row y, or -1 when this band does not own it. */
static inline int32_t pgl_band_row(const pgl_band *band, int32_t y)
{
    if (y < band->y0 || y >= band->height)
        return -1;
    int32_t d = y - band->y0;
    if (d % band->ystep != 0)
        return -1;
    d /= band->ystep;
    return d < band->rows ? d : -1;
}

/* Colour rounds to nearest with ties to even, in float, as Mesa's llvmpipe does
 * (measured: a clear or a fragment of 0.5/255 gives 0 and one of 1.5/255 gives 2), by
 * adding and removing 1.5 * 2^23. Inline: every written pixel comes here. */
static inline uint8_t pgl_frag_ubyte(float c)
{
    c = c > 0.0f ? c : 0.0f;
    c = c < 1.0f ? c : 1.0f;
    return (uint8_t)((c * 255.0f + 0x1.8p23f) - 0x1.8p23f);
}

/* The colour of pixel i of a span (raster/span.h: flat, linear or perspective). */
static inline void pgl_frag_span_color(const pgl_span *span, int32_t i, float out[4])
{
    if (span->flags & PGL_SPAN_FLAT) {
        for (int ch = 0; ch < 4; ch++)
            out[ch] = span->c[ch];
    } else if (span->flags & PGL_SPAN_PERSPECTIVE) {
        float w = 1.0f / (span->q + (float)i * span->dq);
        for (int ch = 0; ch < 4; ch++)
            out[ch] = (span->c[ch] + (float)i * span->dc[ch]) * w;
    } else {
        for (int ch = 0; ch < 4; ch++)
            out[ch] = span->c[ch] + (float)i * span->dc[ch];
    }
}

/* Window depth in [0, 1] to depth-buffer units, as the depth test compares them. */
uint32_t pgl_frag_depth_to_fixed(double z, uint32_t depth_max);

/* A colour channel in [0, 1] (clamped here) to 8 bits. */
uint8_t pgl_frag_color_to_ubyte(float c);

/* Applies one span. Spans for rows this band does not own, or reaching outside the
 * framebuffer, are cut to what is valid (the exchange delivers spans from other ranks,
 * and a bad span must not write out of bounds). wide: the eight-wide AVX2 loops may be
 * taken, which only a processor with AVX2 may ask for (pgl_frag_wide_supported); else
 * the four-wide SSE2 ones, which write the same bytes. */
void pgl_frag_apply_span(const pgl_band *band, const pgl_frag_state *state, const pgl_span *span,
                         int wide);

/* Early depth: pass[i] = whether pixel first + i of the span, i < n, would pass the
 * depth test against the band as it is now (1 for all without a test, 0 for pixels
 * outside the band). With the stencil test on every pixel of the band passes: a
 * fragment that fails the depth test still writes the stencil buffer (zfail). Writes nothing. Returns how many pass. The texture stage asks
 * this on one rank, where a span is applied as soon as it is made (texture/stage.h). */
int32_t pgl_frag_depth_pass(const pgl_band *band, const pgl_frag_state *state,
                            const pgl_span *span, int32_t first, int32_t n, uint8_t *pass);

/* The same through the general loop only, never the fast paths (for the test that
 * compares the two). */
void pgl_frag_apply_span_general(const pgl_band *band, const pgl_frag_state *state,
                                 const pgl_span *span);

/* Whether this processor has the eight-wide loops (AVX2, in a build that has them). A
 * property of the machine: the process asks once (context/process.h). */
int pgl_frag_wide_supported(void);

/* Clears the part of the rectangle this band owns. */
void pgl_frag_apply_clear(const pgl_band *band, const pgl_frag_clear *clear);

#endif
