/* The colour operations of the fragment stage (GL 1.1 sections 4.1.3, 4.1.6, 4.1.7):
 * the alpha test, blending and the logic op, per fragment. Inline: the fragment loops
 * (fragment.c) call them per pixel.
 *
 * Conventions, measured against Mesa 22's llvmpipe on an RGBA8 buffer:
 *   - the alpha test compares in 8 bits: the fragment's alpha rounded as it would be
 *     written with the reference rounded the same way (measured: alpha 0.501 passes
 *     GL_EQUAL against 0.5, both 128; 0.499, 127, passes GL_LESS);
 *   - blending is unorm8 arithmetic on the fragment's colour already rounded to 8 bits:
 *     each product a * b of two 8-bit values is t = a b, (t + (t >> 8) + 0x80) >> 8 (one
 *     below a b / 255 rounded in a few cases, as llvmpipe's), and the two products add
 *     with saturation at 255. 80000 random colour, factor and destination triples gave
 *     Mesa's bytes exactly (GL_SRC_ALPHA_SATURATE is min(As, 1 - Ad) for red, green and
 *     blue and 1 for alpha, section 4.1.6);
 *   - a framebuffer without alpha (OSMESA_RGB, OSMESA_BGR) reads destination alpha as 1
 *     (section 4.1.6: "if no alpha ... 1"), as Mesa does: PGL stores 4 bytes a pixel
 *     whatever the format and drops alpha at assembly, so the stored alpha is not used;
 *   - the logic op works on the 8-bit source and destination and replaces blending when
 *     GL_COLOR_LOGIC_OP is on (4.1.7). GL_LOGIC_OP is GL_INDEX_LOGIC_OP, which an RGBA
 *     context keeps and ignores, as Mesa does. */
#ifndef PGL_FRAGMENT_COLOR_OPS_H
#define PGL_FRAGMENT_COLOR_OPS_H

#include <GL/gl.h>
#include <stdint.h>

#include "fragment/fragment.h"

/* Blend factors: GL_ZERO, GL_ONE, then GL_SRC_COLOR + k as 2 + k (up to
 * GL_SRC_ALPHA_SATURATE). */
enum {
    PGL_BLEND_ZERO, PGL_BLEND_ONE, PGL_BLEND_SRC_COLOR, PGL_BLEND_ONE_MINUS_SRC_COLOR,
    PGL_BLEND_SRC_ALPHA, PGL_BLEND_ONE_MINUS_SRC_ALPHA, PGL_BLEND_DST_ALPHA,
    PGL_BLEND_ONE_MINUS_DST_ALPHA, PGL_BLEND_DST_COLOR, PGL_BLEND_ONE_MINUS_DST_COLOR,
    PGL_BLEND_SRC_ALPHA_SATURATE
};

/* pgl_frag_state.logic_op when the logic op is off; else 1 + (op - GL_CLEAR). */
#define PGL_LOGIC_OFF 0u

/* The factor code of a GL blend factor token (one glBlendFunc accepted). */
static inline uint8_t pgl_frag_blend_factor(GLenum factor)
{
    return factor == GL_ZERO ? PGL_BLEND_ZERO
         : factor == GL_ONE  ? PGL_BLEND_ONE
                             : (uint8_t)(PGL_BLEND_SRC_COLOR + (factor - GL_SRC_COLOR));
}

/* Whether a fragment of 8-bit alpha a passes the alpha test (func in the order of the
 * depth functions, PGL_DEPTH_*); 1 when the test is off. */
static inline int pgl_frag_alpha_passes(const pgl_frag_state *st, uint8_t a)
{
    if (!st->alpha_test)
        return 1;
    const uint8_t ref = st->alpha_ref;
    switch (st->alpha_func) {
    case PGL_DEPTH_NEVER: return 0;
    case PGL_DEPTH_LESS: return a < ref;
    case PGL_DEPTH_EQUAL: return a == ref;
    case PGL_DEPTH_LEQUAL: return a <= ref;
    case PGL_DEPTH_GREATER: return a > ref;
    case PGL_DEPTH_NOTEQUAL: return a != ref;
    case PGL_DEPTH_GEQUAL: return a >= ref;
    default: return 1;
    }
}

/* a * b / 255 in llvmpipe's unorm8 rounding (see above). */
static inline uint32_t pgl_frag_mul8(uint32_t a, uint32_t b)
{
    const uint32_t t = a * b;
    return (t + (t >> 8) + 0x80u) >> 8;
}

static inline uint32_t blend_factor_of(uint8_t code, int ch, const uint8_t s[4],
                                       const uint8_t d[4], uint32_t dst_alpha)
{
    switch (code) {
    case PGL_BLEND_ZERO: return 0;
    case PGL_BLEND_ONE: return 255;
    case PGL_BLEND_SRC_COLOR: return s[ch];
    case PGL_BLEND_ONE_MINUS_SRC_COLOR: return 255u - s[ch];
    case PGL_BLEND_SRC_ALPHA: return s[3];
    case PGL_BLEND_ONE_MINUS_SRC_ALPHA: return 255u - s[3];
    case PGL_BLEND_DST_ALPHA: return dst_alpha;
    case PGL_BLEND_ONE_MINUS_DST_ALPHA: return 255u - dst_alpha;
    case PGL_BLEND_DST_COLOR: return d[ch];
    case PGL_BLEND_ONE_MINUS_DST_COLOR: return 255u - d[ch];
    default: /* PGL_BLEND_SRC_ALPHA_SATURATE */
        if (ch == 3)
            return 255;
        return s[3] < 255u - dst_alpha ? s[3] : 255u - dst_alpha;
    }
}

static inline uint8_t logic_op8(uint8_t op, uint8_t s, uint8_t d)
{
    switch (op) {
    case 0: return 0;                           /* GL_CLEAR */
    case 1: return s & d;                       /* GL_AND */
    case 2: return (uint8_t)(s & ~d);           /* GL_AND_REVERSE */
    case 3: return s;                           /* GL_COPY */
    case 4: return (uint8_t)(~s & d);           /* GL_AND_INVERTED */
    case 5: return d;                           /* GL_NOOP */
    case 6: return s ^ d;                       /* GL_XOR */
    case 7: return s | d;                       /* GL_OR */
    case 8: return (uint8_t)~(s | d);           /* GL_NOR */
    case 9: return (uint8_t)~(s ^ d);           /* GL_EQUIV */
    case 10: return (uint8_t)~d;                /* GL_INVERT */
    case 11: return (uint8_t)(s | ~d);          /* GL_OR_REVERSE */
    case 12: return (uint8_t)~s;                /* GL_COPY_INVERTED */
    case 13: return (uint8_t)(~s | d);          /* GL_OR_INVERTED */
    case 14: return (uint8_t)~(s & d);          /* GL_NAND */
    default: return 0xff;                       /* GL_SET */
    }
}

/* Whether the state changes the colour a fragment writes beyond the mask. */
static inline int pgl_frag_color_ops_on(const pgl_frag_state *st)
{
    return st->blend || st->logic_op != PGL_LOGIC_OFF;
}

/* Writes the 8-bit source colour s to the pixel dst through logic op or blending and
 * the colour mask. */
static inline void pgl_frag_combine(const pgl_frag_state *st, const pgl_band *band,
                                    const uint8_t s[4], uint8_t *dst)
{
    uint8_t d[4] = {dst[0], dst[1], dst[2], dst[3]};
    uint8_t out[4];
    if (st->logic_op != PGL_LOGIC_OFF) {
        for (int ch = 0; ch < 4; ch++)
            out[ch] = logic_op8((uint8_t)(st->logic_op - 1u), s[ch], d[ch]);
    } else if (st->blend) {
        const uint32_t da = band->no_alpha ? 255u : d[3];
        for (int ch = 0; ch < 4; ch++) {
            uint32_t v = pgl_frag_mul8(s[ch], blend_factor_of(st->blend_src, ch, s, d, da)) +
                         pgl_frag_mul8(d[ch], blend_factor_of(st->blend_dst, ch, s, d, da));
            out[ch] = (uint8_t)(v < 255u ? v : 255u);
        }
    } else {
        for (int ch = 0; ch < 4; ch++)
            out[ch] = s[ch];
    }
    for (int ch = 0; ch < 4; ch++)
        if (st->color_write[ch])
            dst[ch] = out[ch];
}

#endif
