/* Texturing a span (see shade.h for the quads and the workload).
 *
 * Plane values at a pixel are evaluated as start + i * step from the span's first pixel
 * (as span.h does for colour), and at a quad's corners directly from the planes, so a
 * quad's lambda depends only on the quad. */
#include "texture/shade.h"

#include "texture/env.h"
#include "texture/sample.h"

#include <math.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* A plane's value at pixel (px, py) (its centre). */
static inline float plane_at(float a0, float ax, float ay, float dx, float dy)
{
    return a0 + ax * dx + ay * dy;
}

/* lambda of the quad whose top-left pixel (in llvmpipe's y-down view) is (qx, top). */
static float quad_lambda(const pgl_tex_planes *p, int32_t qx, int32_t top, float width,
                         float height)
{
    float dx0 = (float)qx + 0.5f - p->ox, dx1 = dx0 + 1.0f;
    float dyt = (float)top + 0.5f - p->oy, dyb = dyt - 1.0f;
    float q00 = plane_at(p->q0, p->qx, p->qy, dx0, dyt);
    float q10 = plane_at(p->q0, p->qx, p->qy, dx1, dyt);
    float q01 = plane_at(p->q0, p->qx, p->qy, dx0, dyb);
    float r00 = 1.0f / q00, r10 = 1.0f / q10, r01 = 1.0f / q01;
    float s00 = plane_at(p->s0, p->sx, p->sy, dx0, dyt) * r00;
    float s10 = plane_at(p->s0, p->sx, p->sy, dx1, dyt) * r10;
    float s01 = plane_at(p->s0, p->sx, p->sy, dx0, dyb) * r01;
    float t00 = plane_at(p->t0, p->tx, p->ty, dx0, dyt) * r00;
    float t10 = plane_at(p->t0, p->tx, p->ty, dx1, dyt) * r10;
    float t01 = plane_at(p->t0, p->tx, p->ty, dx0, dyb) * r01;
    return pgl_tex_lambda((s10 - s00) * width, (t10 - t00) * height,
                          (s01 - s00) * width, (t01 - t00) * height);
}

#if defined(__SSE2__)
static inline __m128 plane4(float a0, float ax, float ay, __m128 dx, __m128 dy)
{
    return _mm_add_ps(_mm_add_ps(_mm_set1_ps(a0), _mm_mul_ps(_mm_set1_ps(ax), dx)),
                      _mm_mul_ps(_mm_set1_ps(ay), dy));
}

/* quad_lambda of the quads at qx, qx + 2, qx + 4, qx + 6, one per lane: the same
 * operations lane by lane, and pgl_tex_lambda's (sample.c) with its edge cases, so the
 * same values. */
static void quad_lambda4(const pgl_tex_planes *p, int32_t qx, int32_t top, float width,
                         float height, float out[4])
{
    __m128 fx = _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(qx), _mm_setr_epi32(0, 2, 4, 6)));
    __m128 dx0 = _mm_sub_ps(_mm_add_ps(fx, _mm_set1_ps(0.5f)), _mm_set1_ps(p->ox));
    __m128 dx1 = _mm_add_ps(dx0, _mm_set1_ps(1.0f));
    float dyt_s = (float)top + 0.5f - p->oy;
    __m128 dyt = _mm_set1_ps(dyt_s), dyb = _mm_set1_ps(dyt_s - 1.0f);
    __m128 one = _mm_set1_ps(1.0f);
    __m128 r00 = _mm_div_ps(one, plane4(p->q0, p->qx, p->qy, dx0, dyt));
    __m128 r10 = _mm_div_ps(one, plane4(p->q0, p->qx, p->qy, dx1, dyt));
    __m128 r01 = _mm_div_ps(one, plane4(p->q0, p->qx, p->qy, dx0, dyb));
    __m128 s00 = _mm_mul_ps(plane4(p->s0, p->sx, p->sy, dx0, dyt), r00);
    __m128 s10 = _mm_mul_ps(plane4(p->s0, p->sx, p->sy, dx1, dyt), r10);
    __m128 s01 = _mm_mul_ps(plane4(p->s0, p->sx, p->sy, dx0, dyb), r01);
    __m128 t00 = _mm_mul_ps(plane4(p->t0, p->tx, p->ty, dx0, dyt), r00);
    __m128 t10 = _mm_mul_ps(plane4(p->t0, p->tx, p->ty, dx1, dyt), r10);
    __m128 t01 = _mm_mul_ps(plane4(p->t0, p->tx, p->ty, dx0, dyb), r01);
    __m128 w = _mm_set1_ps(width), h = _mm_set1_ps(height);
    __m128 ux = _mm_mul_ps(_mm_sub_ps(s10, s00), w), vx = _mm_mul_ps(_mm_sub_ps(t10, t00), h);
    __m128 uy = _mm_mul_ps(_mm_sub_ps(s01, s00), w), vy = _mm_mul_ps(_mm_sub_ps(t01, t00), h);
    __m128 rx = _mm_add_ps(_mm_mul_ps(ux, ux), _mm_mul_ps(vx, vx));
    __m128 ry = _mm_add_ps(_mm_mul_ps(uy, uy), _mm_mul_ps(vy, vy));
    /* rx > ry ? rx : ry, NaN included: maxps returns its second operand on NaN. */
    __m128 rho2 = _mm_max_ps(rx, ry);
    rho2 = _mm_and_ps(rho2, _mm_cmplt_ps(rho2, _mm_set1_ps(INFINITY)));
    __m128i bits = _mm_castps_si128(rho2);
    __m128i e = _mm_sub_epi32(_mm_and_si128(_mm_srli_epi32(bits, 23), _mm_set1_epi32(0xff)),
                              _mm_set1_epi32(127));
    __m128 m = _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x7fffff)),
                                             _mm_set1_epi32(0x3f800000)));
    __m128 lg = _mm_add_ps(_mm_cvtepi32_ps(e), _mm_sub_ps(m, one));
    __m128 denormal = _mm_castsi128_ps(_mm_cmpeq_epi32(e, _mm_set1_epi32(-127)));
    lg = _mm_or_ps(_mm_and_ps(denormal, _mm_set1_ps(-126.0f)), _mm_andnot_ps(denormal, lg));
    __m128 positive = _mm_cmpgt_ps(rho2, _mm_setzero_ps());
    lg = _mm_or_ps(_mm_and_ps(positive, lg), _mm_andnot_ps(positive, _mm_set1_ps(-INFINITY)));
    _mm_storeu_ps(out, _mm_mul_ps(lg, _mm_set1_ps(0.5f)));
}
#endif

/* Pixels per pass: the coordinates, lods and texels of a pass live on the stack. */
#define CHUNK 64

void pgl_tex_shade_span(const pgl_tex_unit *unit, const pgl_tex_planes *planes, int32_t x,
                        int32_t y, int32_t n, int32_t fb_height, float (*rgba)[4])
{
    const pgl_tex_sampler *sampler = &unit->sampler;
    if (sampler->level_count <= 0 || !sampler->levels || n <= 0)
        return;
    pgl_tex_view view;
    pgl_tex_view_init(&view, sampler);
    pgl_tex_shade_span_view(unit, &view, planes, x, y, n, fb_height, rgba);
}

void pgl_tex_shade_span_view(const pgl_tex_unit *unit, const pgl_tex_view *view,
                             const pgl_tex_planes *planes, int32_t x, int32_t y, int32_t n,
                             int32_t fb_height, float (*rgba)[4])
{
    const pgl_tex_sampler *sampler = &unit->sampler;
    if (sampler->level_count <= 0 || !sampler->levels || n <= 0)
        return;
    pgl_tex_base base = sampler->levels->level[0].format.base;
    float width = view->level[0].fwidth;
    float height = view->dims == 1 ? 0.0f : view->level[0].fheight;

    int32_t top = fb_height - 1 - ((fb_height - 1 - y) & ~1);
    float dx = (float)x + 0.5f - planes->ox, dy = (float)y + 0.5f - planes->oy;
    float s_start = plane_at(planes->s0, planes->sx, planes->sy, dx, dy);
    float t_start = plane_at(planes->t0, planes->tx, planes->ty, dx, dy);
    float q_start = plane_at(planes->q0, planes->qx, planes->qy, dx, dy);
    /* Affine planes (q constant) have one lambda for the whole primitive. */
    int affine = planes->qx == 0.0f && planes->qy == 0.0f;

    float s[CHUNK], t[CHUNK], tex[CHUNK][4];
    pgl_tex_lod quad_lod[CHUNK / 2 + 1];
    if (affine)
        pgl_tex_view_lod(view, quad_lambda(planes, x & ~1, top, width, height), &quad_lod[0]);
    for (int32_t first = 0; first < n; first += CHUNK) {
        int32_t m = n - first < CHUNK ? n - first : CHUNK;
        int32_t px = x + first, parity = px & 1;
        int32_t quads = (parity + m + 1) / 2;
        int32_t k = 0;
        if (affine) {
            for (k = 1; k < quads; k++)
                quad_lod[k] = quad_lod[0];
        } else {
#if defined(__SSE2__)
            for (; k + 4 <= quads; k += 4) {
                float lambda[4];
                quad_lambda4(planes, (px & ~1) + 2 * k, top, width, height, lambda);
                for (int j = 0; j < 4; j++)
                    pgl_tex_view_lod(view, lambda[j], &quad_lod[k + j]);
            }
#endif
            for (; k < quads; k++)
                pgl_tex_view_lod(view, quad_lambda(planes, (px & ~1) + 2 * k, top, width, height),
                                 &quad_lod[k]);
        }
        k = 0;
#if defined(__SSE2__)
        /* The scalar loop's operations four lanes at a time (the same values). */
        __m128 qs = _mm_set1_ps(q_start), qx = _mm_set1_ps(planes->qx);
        __m128 ss = _mm_set1_ps(s_start), sx = _mm_set1_ps(planes->sx);
        __m128 ts = _mm_set1_ps(t_start), tx = _mm_set1_ps(planes->tx);
        for (; k + 4 <= m; k += 4) {
            __m128 fi = _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(first + k),
                                                      _mm_setr_epi32(0, 1, 2, 3)));
            __m128 r = _mm_div_ps(_mm_set1_ps(1.0f), _mm_add_ps(qs, _mm_mul_ps(fi, qx)));
            _mm_storeu_ps(s + k, _mm_mul_ps(_mm_add_ps(ss, _mm_mul_ps(fi, sx)), r));
            _mm_storeu_ps(t + k, _mm_mul_ps(_mm_add_ps(ts, _mm_mul_ps(fi, tx)), r));
        }
#endif
        for (; k < m; k++) {
            float fi = (float)(first + k);
            float r = 1.0f / (q_start + fi * planes->qx);
            s[k] = (s_start + fi * planes->sx) * r;
            t[k] = (t_start + fi * planes->tx) * r;
        }
        pgl_tex_view_sample_run(view, quad_lod, parity, s, t, m, tex);
        pgl_tex_env_run(unit->env_mode, base, unit->env_color, (const float (*)[4])tex,
                        rgba + first, m);
    }
}
