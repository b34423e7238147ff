/* Texturing a span (see shade.h for the quads and the workload).
 *
 * Plane values at a pixel are evaluated as start + i * step from the span's first pixel
 * (as span.h does for colour), and at a quad's corners directly from the planes, so a
 * quad's lambda depends only on the quad. */
#include "texture/shade.h"

#include "texture/env.h"
#include "texture/sample.h"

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
    pgl_tex_lod lod[CHUNK], quad_lod;
    int32_t quad = INT32_MIN;
    if (affine)
        pgl_tex_view_lod(&view, quad_lambda(planes, x & ~1, top, width, height), &quad_lod);
    for (int32_t first = 0; first < n; first += CHUNK) {
        int32_t m = n - first < CHUNK ? n - first : CHUNK;
        for (int32_t k = 0; k < m; k++) {
            int32_t i = first + k;
            int32_t qx = (x + i) & ~1;
            if (!affine && qx != quad) {
                quad = qx;
                pgl_tex_view_lod(&view, quad_lambda(planes, qx, top, width, height), &quad_lod);
            }
            lod[k] = quad_lod;
            float fi = (float)i;
            float r = 1.0f / (q_start + fi * planes->qx);
            s[k] = (s_start + fi * planes->sx) * r;
            t[k] = (t_start + fi * planes->tx) * r;
        }
        pgl_tex_view_sample_run(&view, lod, s, t, m, tex);
        pgl_tex_env_run(unit->env_mode, base, unit->env_color, (const float (*)[4])tex,
                        rgba + first, m);
    }
}
