/* Texturing a span (see shade.h for the quads and the workload).
 *
 * Plane values at a pixel are evaluated as start + i * step from the span's first pixel
 * (as span.h does for colour), and at a quad's corners directly from the planes, so a
 * quad's lambda depends only on the quad. */
#include "texture/shade.h"

#include "texture/env.h"
#include "texture/sample.h"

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
#if defined(__SSE2__)
    /* Lanes: top-left, top-right, lower-left (and the top-left again); the same
     * operations as the scalar code below, lane by lane. */
    __m128 dx = _mm_setr_ps(dx0, dx1, dx0, dx0), dy = _mm_setr_ps(dyt, dyt, dyb, dyt);
    __m128 q = _mm_add_ps(_mm_add_ps(_mm_set1_ps(p->q0), _mm_mul_ps(_mm_set1_ps(p->qx), dx)),
                          _mm_mul_ps(_mm_set1_ps(p->qy), dy));
    __m128 r = _mm_div_ps(_mm_set1_ps(1.0f), q);
    __m128 s = _mm_add_ps(_mm_add_ps(_mm_set1_ps(p->s0), _mm_mul_ps(_mm_set1_ps(p->sx), dx)),
                          _mm_mul_ps(_mm_set1_ps(p->sy), dy));
    __m128 t = _mm_add_ps(_mm_add_ps(_mm_set1_ps(p->t0), _mm_mul_ps(_mm_set1_ps(p->tx), dx)),
                          _mm_mul_ps(_mm_set1_ps(p->ty), dy));
    float sv[4], tv[4];
    _mm_storeu_ps(sv, _mm_mul_ps(s, r));
    _mm_storeu_ps(tv, _mm_mul_ps(t, r));
    float s00 = sv[0], s10 = sv[1], s01 = sv[2], t00 = tv[0], t10 = tv[1], t01 = tv[2];
#else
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
#endif
    return pgl_tex_lambda((s10 - s00) * width, (t10 - t00) * height,
                          (s01 - s00) * width, (t01 - t00) * height);
}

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
    pgl_tex_base base = sampler->levels->level[0].format.base;
    float width = view.level[0].fwidth;
    float height = view.dims == 1 ? 0.0f : view.level[0].fheight;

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
        pgl_tex_view_lod(&view, quad_lambda(planes, x & ~1, top, width, height), &quad_lod[0]);
    for (int32_t first = 0; first < n; first += CHUNK) {
        int32_t m = n - first < CHUNK ? n - first : CHUNK;
        int32_t px = x + first, parity = px & 1;
        int32_t quads = (parity + m + 1) / 2;
        for (int32_t k = 0; k < quads; k++)
            if (affine)
                quad_lod[k] = quad_lod[0];
            else
                pgl_tex_view_lod(&view, quad_lambda(planes, (px & ~1) + 2 * k, top, width, height),
                                 &quad_lod[k]);
        int32_t k = 0;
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
        pgl_tex_view_sample_run(&view, quad_lod, parity, s, t, m, tex);
        pgl_tex_env_run(unit->env_mode, base, unit->env_color, (const float (*)[4])tex,
                        rgba + first, m);
    }
}
