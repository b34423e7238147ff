/* Texture sampling: mipmap completeness, level of detail, wrap and filters (GL 1.1
 * sections 3.8.2 - 3.8.4 and 3.8.9).
 *
 * Workload: one sample per textured fragment, so everything that depends only on the
 * texture (level pointers, sizes, which filter path) is resolved once per span into a
 * pgl_tex_view (pgl_tex_view_init), what lambda selects once per 2x2 quad into a
 * pgl_tex_lod, and the per-pixel loop (pgl_tex_view_sample_run) touches only those,
 * four pixels at a time in SSE2 lanes where it can.
 *
 * The reference is Mesa 22's llvmpipe, which PGL's pictures are compared with; where
 * the specification leaves a choice, or where llvmpipe departs from GL 1.1, PGL does
 * what llvmpipe does. The facts were read in gallivm's lp_bld_sample.c,
 * lp_bld_sample_aos.c and lp_bld_sample_soa.c and measured against Mesa 22.3 by
 * conformance/unit/texture_sample/sample_vs_mesa.c, where each alternative named below
 * (exact log2, rho_approx's largest absolute derivative, c = 0.5, per-pixel lambda,
 * other quad alignments, an unrounded lerp, the 8-bit path under GL_CLAMP) makes cases
 * fail or lose exactness:
 *
 * - Level of detail. lambda = log2(rho) with rho^2 = max(ux^2 + vx^2, uy^2 + vy^2)
 *   (u = s * width, v = t * height of level 0; x and y derivatives), which is the
 *   specification's rho (3.8.2, the "max of the two lengths" form). The derivatives are
 *   finite differences inside llvmpipe's 2x2 pixel quads (its default GALLIVM_PERF has
 *   no "no_quad_lod", so lambda is one value per quad; no "rho_approx", so the exact sum
 *   of squares; no "brilinear"). The log is llvmpipe's fast one: for
 *   rho^2 = m * 2^e with m in [1, 2), log2(rho^2) ~ e + (m - 1), exact at powers of two,
 *   so the nearest-level thresholds (lambda = k + 1/2) are the exact ones and only the
 *   weight between two levels differs from a true log. An infinite or NaN rho counts as
 *   0. See shade.h for the quads.
 * - Minification vs magnification. llvmpipe minifies when lambda > 0 whatever the
 *   filters: the switch-over c is 0 always. GL 1.1 (3.8.3) asks c = 0.5 when the
 *   magnification filter is LINEAR and the minification filter NEAREST_MIPMAP_NEAREST or
 *   NEAREST_MIPMAP_LINEAR (GL 3.1 and later allow c = 0). PGL follows GL 1.1, the
 *   judge (docs/differences.md); PGL_TEX_SPEC_SWITCHOVER 0 gives llvmpipe's rule, for
 *   experiments.
 * - Level choice. *_MIPMAP_NEAREST: level d = ceil(lambda + 1/2) - 1 clamped to the
 *   array (3.8.2; llvmpipe rounds to nearest, which differs only on exact ties).
 *   *_MIPMAP_LINEAR: levels floor(lambda) and floor(lambda) + 1, weight frac(lambda),
 *   both clamped to the array (weight 0 at the ends).
 * - Two filter paths, as llvmpipe has. With every wrap GL_REPEAT, its 8-bit AoS path:
 *   NEAREST takes texel floor(s * width) & (width - 1) (GL 1.1 sizes are powers of
 *   two); LINEAR takes u = round_even(s * width * 256) - 128 as an integer, i0 = u >> 8,
 *   weight u & 255, and each lerp is a + ((w (b - a) + 128) >> 8) on 8-bit values, s
 *   first, then t; mipmap-linear blends the two levels' 8-bit results the same way with
 *   weight trunc(frac(lambda) * 256). With a GL_CLAMP axis, whatever the filters, its
 *   float SoA path: NEAREST clamps floor(s * width) to the array (never the border);
 *   LINEAR takes u = clamp(s * width, 0, width) - 1/2, i0 = floor(u), weight u - i0 in
 *   float, and texels -1 and width are the border texels when the image has a border,
 *   otherwise the border colour (3.8.3 and 3.8.4: GL_CLAMP blends the border in at the
 *   edge); mipmap-linear blends the levels in float.
 * - Borders. Mesa strips texture borders when an image is specified (its gallium
 *   drivers set StripTextureBorder) and so never samples border texels; PGL keeps them
 *   and follows the specification, so bordered textures are checked against the
 *   specification's formulas only (test_sample.c).
 *
 * Texel values are the stored bytes / 255 (texture.h); the result is RGBA in [0, 1]. */
#ifndef PGL_TEXTURE_SAMPLE_H
#define PGL_TEXTURE_SAMPLE_H

#include "texture/texture.h"

/* 1: GL 1.1's switch-over c (0.5 for LINEAR magnification with a NEAREST_MIPMAP_*
 * minification), PGL's; 0: llvmpipe's c = 0. */
#ifndef PGL_TEX_SPEC_SWITCHOVER
#define PGL_TEX_SPEC_SWITCHOVER 1
#endif

/* Whether the texture's levels are complete for its minification filter (3.8.9) and how
 * many levels the mipmap array has (1 when the filter takes no mipmaps); 0 when the
 * texture is not usable (level 0 missing, or mipmaps needed and incomplete: texturing is
 * then as if disabled). dims 1 or 2. */
int pgl_tex_complete(const pgl_tex_levels *levels, int dims, GLenum min_filter, int *level_count);

/* The filtered texture value (RGBA, each in [0,1], as texture.h stores them: the env
 * uses the base format) at texture coordinates s, t (already divided by q) with level of
 * detail lambda (log2 of the scale factor rho, section 3.8.2). */
void pgl_tex_sample(const pgl_tex_sampler *sampler, float s, float t, float lambda, float out[4]);

/* The switch-over point c of section 3.8.3 for these filters (see PGL_TEX_SPEC_SWITCHOVER):
 * lambda <= c magnifies. spec_rule selects GL 1.1's rule, otherwise c = 0. */
float pgl_tex_switchover(GLenum min_filter, GLenum mag_filter, int spec_rule);

/* llvmpipe's log2 (see above): exact at powers of two, linear between them. */
float pgl_tex_fast_log2(float x);

/* lambda from the derivatives of u = s * width, v = t * height (level 0) along x and y. */
float pgl_tex_lambda(float ux, float vx, float uy, float vy);

/* One level as the filters use it: texel (i, j) of the array, i in -border ... width +
 * border - 1, is at origin + (j * stride + i) * 4. */
typedef struct pgl_tex_level_view {
    const uint8_t *origin;
    int32_t width, height;      /* without the border; height 1 for 1D */
    int32_t border;
    int32_t stride;             /* texels per stored row */
    float fwidth, fheight;
    float fwidth256, fheight256;
} pgl_tex_level_view;

/* What sampling needs of a sampler, resolved once (per span). */
typedef struct pgl_tex_view {
    pgl_tex_level_view level[PGL_MAX_TEXTURE_LEVELS];
    int level_count;
    int dims;
    GLenum min_filter, mag_filter;
    int wrap_s_repeat, wrap_t_repeat;
    int fixed_path;             /* the 8-bit filters (all wraps GL_REPEAT) */
    float switchover;           /* c */
    float border_color[4];
} pgl_tex_view;

/* Fills view from sampler (which must be complete: level_count >= 1). */
void pgl_tex_view_init(pgl_tex_view *view, const pgl_tex_sampler *sampler);

/* What lambda selects (per quad): the level or the two levels, the texel filter, and
 * the weight of level1 (8-bit for the fixed path, float for the other; 0 when one
 * level). */
typedef struct pgl_tex_lod {
    int32_t level0, level1;
    int32_t linear;
    int32_t weight8;
    float frac;
} pgl_tex_lod;

void pgl_tex_view_lod(const pgl_tex_view *view, float lambda, pgl_tex_lod *lod);

/* Samples pixels 0 ... n-1 at (s[i], t[i]), pixel i with quad_lod[(parity + i) / 2] (the
 * lods of the 2x2 quads the run crosses; parity 1 when pixel 0 is the right pixel of its
 * quad): the per-pixel loop, kept in one function so that nothing is called per pixel. */
void pgl_tex_view_sample_run(const pgl_tex_view *view, const pgl_tex_lod *quad_lod, int32_t parity,
                             const float *s, const float *t, int32_t n, float (*out)[4]);

/* The sample at s, t with level of detail lambda, through a view. */
void pgl_tex_view_sample(const pgl_tex_view *view, float s, float t, float lambda, float out[4]);

#endif
