/* The current raster position (see raster_pos.h).
 *
 * Workload: one call per glRasterPos (text code makes one per string or glyph run),
 * so the lighting setup is derived for each call rather than kept. */
#include "geometry/raster_pos.h"

#include <math.h>
#include <string.h>

#include "geometry/lighting.h"
#include "geometry/texgen.h"
#include "math/convert.h"
#include "math/matrix.h"

/* Column-major m times v. */
static void transform4(const float m[16], const float v[4], float out[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

/* GL's clip test of a point: inside the view volume and every enabled user plane. */
static int inside(const pgl_transform_state *t, const float clip[4], const float eye[4])
{
    const float w = clip[3];
    for (int i = 0; i < 3; i++)
        if (!(clip[i] >= -w && clip[i] <= w))
            return 0;
    for (int i = 0; i < PGL_MAX_CLIP_PLANES; i++) {
        if (!(t->clip_enabled & (1u << i)))
            continue;
        const double *p = t->clip_plane[i];
        double d = p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3] * eye[3];
        if (!(d >= 0.0))
            return 0;
    }
    return 1;
}

static void texture_coords(const pgl_gl_state *gl, const pgl_raster_pos_matrices *m,
                           const float obj[4], const float eye[4], float out[4])
{
    float tex[4];
    memcpy(tex, gl->current.texcoord, sizeof tex);
    const pgl_texgen *gen = &gl->texture.gen;
    if (gen->enabled) {
        float n[3] = {0.0f, 0.0f, 1.0f};
        float nm[9];
        if (pgl_mat4_normal_matrix(nm, m->modelview)) {
            const float *in = gl->current.normal;
            for (int r = 0; r < 3; r++)
                n[r] = nm[r] * in[0] + nm[3 + r] * in[1] + nm[6 + r] * in[2];
            if (gl->transform.normalize) {
                float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                if (len > 0.0f)
                    for (int r = 0; r < 3; r++)
                        n[r] /= len;
            }
        }
        pgl_texgen_vertex(gen, obj, eye, n, tex);
    }
    transform4(m->texture, tex, out);
}

void pgl_raster_pos_compute(const pgl_gl_state *gl, const pgl_raster_pos_matrices *m,
                            const float obj[4], pgl_raster_state *out)
{
    float mvp[16], clip[4], eye[4];
    pgl_mat4_multiply(mvp, m->projection, m->modelview);
    transform4(mvp, obj, clip);
    transform4(m->modelview, obj, eye);
    if (!inside(&gl->transform, clip, eye)) {
        out->valid = GL_FALSE;
        return;
    }
    /* The viewport mapping of geometry.c's to_window, vertices out of the vertex stage. */
    const pgl_viewport_state *vp = &gl->viewport;
    const float half_w = (float)vp->width * 0.5f, half_h = (float)vp->height * 0.5f;
    const float inv_w = 1.0f / clip[3];
    const float height = (float)m->fb_height;
    out->window[0] = fmaf(clip[0] * inv_w, half_w, (float)vp->x + half_w);
    const float y_down = fmaf(clip[1] * inv_w, -half_h, height - ((float)vp->y + half_h));
    out->window[1] = height - y_down;
    out->window[2] = fmaf(clip[2] * inv_w, (float)((vp->far_val - vp->near_val) * 0.5),
                          (float)((vp->far_val + vp->near_val) * 0.5));
    out->window[3] = clip[3];
    if (gl->lighting.enabled) {
        pgl_light_setup light;
        pgl_light_setup_init(&light, &gl->lighting, m->modelview, gl->transform.normalize,
                             gl->transform.rescale_normal);
        pgl_light_vertex(&light, eye, gl->current.normal, gl->current.color, NULL,
                         out->color, NULL);
    } else {
        for (int i = 0; i < 4; i++)
            out->color[i] = pgl_clamp01f(gl->current.color[i]);
    }
    texture_coords(gl, m, obj, eye, out->tex);
    out->distance = sqrtf(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
    out->index = gl->current.index;
    out->valid = GL_TRUE;
}
