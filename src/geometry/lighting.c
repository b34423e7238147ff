/* Fixed-function lighting (see lighting.h), GL 1.1 equation 2.5 per face:
 *
 *   c = e_cm + a_cm a_cs + sum over enabled lights i of
 *       att_i spot_i (a_cm a_cli + (n . VP_i)+ d_cm d_cli + f_i (n . h_i)+^s_rm s_cm s_cli)
 *
 * with alpha the material's diffuse alpha. Where GL leaves the evaluation open, PGL
 * follows Mesa's fixed-function vertex program (main/ffvertex_prog.c), which the
 * reference images come from:
 *   - f_i is 1 when n . VP_i > 0 and 0 otherwise, as its LIT instruction computes it;
 *   - the spot factor is (-VP . s)^e where -VP . s exceeds cos(cutoff), else 0;
 *   - attenuation applies to positional lights only, 1 / (k0 + k1 d + k2 d^2);
 *   - the half vector of a directional light under an infinite viewer is
 *     normalize(normalize(P) + (0, 0, 1)), made once; under a local viewer
 *     h = normalize(VP - normalize(V)); for a positional light and an infinite viewer
 *     normalize(VP + (0, 0, 1));
 *   - the vertex position V is the eye position's x, y, z (w is not divided out).
 * Back faces use the reversed normal: the dot products change sign.
 *
 * Workload: per vertex when GL_LIGHTING is on (the lit benchmark: two lights, two
 * faces, colour material); products of constant light and material colours are made
 * once per state, powf is skipped when a face has no specular colour. */
#include "geometry/lighting.h"

#include <math.h>
#include <string.h>

#include "math/convert.h"
#include "math/matrix.h"

static float dot3(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* v scaled to unit length; a zero vector stays zero, as Mesa's NORMALIZE_3FV leaves it. */
static void normalize3(float v[3])
{
    float len2 = dot3(v, v);
    if (len2 > 0.0f) {
        float inv = 1.0f / sqrtf(len2);
        v[0] *= inv;
        v[1] *= inv;
        v[2] *= inv;
    }
}

static unsigned track_bits(GLenum mode)
{
    switch (mode) {
    case GL_AMBIENT: return PGL_LIGHT_TRACK_AMBIENT;
    case GL_DIFFUSE: return PGL_LIGHT_TRACK_DIFFUSE;
    case GL_SPECULAR: return PGL_LIGHT_TRACK_SPECULAR;
    case GL_EMISSION: return PGL_LIGHT_TRACK_EMISSION;
    default: return PGL_LIGHT_TRACK_AMBIENT | PGL_LIGHT_TRACK_DIFFUSE;
    }
}

void pgl_light_setup_init(pgl_light_setup *s, const pgl_lighting_state *l,
                          const float modelview[16], int normalize, int rescale)
{
    memset(s, 0, sizeof *s);
    s->faces = l->two_side ? 2 : 1;
    s->local_viewer = l->local_viewer;
    s->normalize = normalize;
    pgl_mat4_normal_matrix(s->normal_matrix, modelview);
    /* EXT_rescale_normal: the transformed normal times f = 1 / |(m31, m32, m33)|, the
     * third row of the inverse modelview's upper 3 x 3 (the normal matrix's third
     * column here), which undoes a uniform scale. Folded into the normal matrix, so it
     * costs nothing per vertex; GL_NORMALIZE, when on too, makes it irrelevant and
     * takes precedence, as the extension says. */
    if (rescale && !normalize) {
        const float *m3 = s->normal_matrix + 6;
        const float len2 = m3[0] * m3[0] + m3[1] * m3[1] + m3[2] * m3[2];
        if (len2 > 0.0f) {
            const float f = 1.0f / sqrtf(len2);
            for (int i = 0; i < 9; i++)
                s->normal_matrix[i] *= f;
        }
    }
    if (l->color_material) {
        unsigned bits = track_bits(l->color_material_mode);
        if (l->color_material_face != GL_BACK)
            s->tracked[0] = bits;
        if (l->color_material_face != GL_FRONT)
            s->tracked[1] = bits;
    }
    memcpy(s->material, l->material, sizeof s->material);
    for (int f = 0; f < s->faces; f++) {
        const float *sp = l->material[f].specular;
        if ((s->tracked[f] & PGL_LIGHT_TRACK_SPECULAR) || sp[0] != 0.0f || sp[1] != 0.0f ||
            sp[2] != 0.0f)
            s->need_half = 1;
    }
    memcpy(s->model_ambient, l->model_ambient, sizeof s->model_ambient);
    for (int f = 0; f < 2; f++)
        for (int k = 0; k < 3; k++)
            s->scene[f][k] = l->material[f].emission[k] +
                             l->model_ambient[k] * l->material[f].ambient[k];

    for (int i = 0; i < PGL_MAX_LIGHTS; i++) {
        const pgl_light *src = &l->light[i];
        if (!src->enabled)
            continue;
        pgl_light_eval *e = &s->light[s->count++];
        e->positional = src->position[3] != 0.0f;
        if (e->positional) {
            float inv_w = 1.0f / src->position[3];
            for (int k = 0; k < 3; k++)
                e->position[k] = src->position[k] * inv_w;
        } else {
            memcpy(e->position, src->position, sizeof e->position);
            normalize3(e->position);
            memcpy(e->half, e->position, sizeof e->half);
            e->half[2] += 1.0f;
            normalize3(e->half);
        }
        e->spot = src->spot_cutoff != 180.0f;
        if (e->spot) {
            memcpy(e->spot_direction, src->spot_direction, sizeof e->spot_direction);
            normalize3(e->spot_direction);
            /* In float, as Mesa computes _CosCutoff; never below 0 (cutoff <= 90). */
            e->cos_cutoff = (float)cos((double)src->spot_cutoff * 3.14159265358979323846 / 180.0);
            if (e->cos_cutoff < 0.0f)
                e->cos_cutoff = 0.0f;
            e->spot_exponent = src->spot_exponent;
        }
        memcpy(e->attenuation, src->attenuation, sizeof e->attenuation);
        e->attenuated = e->positional && (src->attenuation[0] != 1.0f ||
                                          src->attenuation[1] != 0.0f ||
                                          src->attenuation[2] != 0.0f);
        memcpy(e->ambient, src->ambient, sizeof e->ambient);
        memcpy(e->diffuse, src->diffuse, sizeof e->diffuse);
        memcpy(e->specular, src->specular, sizeof e->specular);
        for (int f = 0; f < 2; f++)
            for (int k = 0; k < 3; k++) {
                e->prod[f][0][k] = src->ambient[k] * l->material[f].ambient[k];
                e->prod[f][1][k] = src->diffuse[k] * l->material[f].diffuse[k];
                e->prod[f][2][k] = src->specular[k] * l->material[f].specular[k];
            }
    }
}

/* What one light contributes before the face and material are known. */
typedef struct light_terms {
    float scale;    /* att * spot */
    float nl, nh;   /* n . VP and n . h for the front face */
} light_terms;

/* One face. sign: +1 front, -1 back (the reversed normal). own: the setup's material
 * is this face's, so the precomputed products apply where nothing tracks the colour. */
static void light_face(const pgl_light_setup *s, int face, float sign, const light_terms *t,
                       const float color[4], const pgl_material *m, int own, float out[4])
{
    const unsigned tracked = s->tracked[face];
    const float *ambient = (tracked & PGL_LIGHT_TRACK_AMBIENT) ? color : m->ambient;
    const float *diffuse = (tracked & PGL_LIGHT_TRACK_DIFFUSE) ? color : m->diffuse;
    const float *specular = (tracked & PGL_LIGHT_TRACK_SPECULAR) ? color : m->specular;
    const float *emission = (tracked & PGL_LIGHT_TRACK_EMISSION) ? color : m->emission;
    const int fixed_products = own && !tracked;
    const int has_specular = specular[0] != 0.0f || specular[1] != 0.0f || specular[2] != 0.0f;

    float c[3];
    if (own && !(tracked & (PGL_LIGHT_TRACK_AMBIENT | PGL_LIGHT_TRACK_EMISSION))) {
        memcpy(c, s->scene[face], sizeof c);
    } else {
        for (int k = 0; k < 3; k++)
            c[k] = emission[k] + s->model_ambient[k] * ambient[k];
    }
    for (int i = 0; i < s->count; i++) {
        const pgl_light_eval *e = &s->light[i];
        if (t[i].scale == 0.0f)
            continue;
        float nl = sign * t[i].nl;
        float kd = nl > 0.0f ? nl : 0.0f;
        float ks = 0.0f;
        if (nl > 0.0f && has_specular) {
            float nh = sign * t[i].nh;
            ks = m->shininess == 0.0f ? 1.0f : (nh > 0.0f ? powf(nh, m->shininess) : 0.0f);
        }
        float term[3];
        if (fixed_products) {
            const float (*p)[3] = e->prod[face];
            for (int k = 0; k < 3; k++)
                term[k] = p[0][k] + kd * p[1][k] + ks * p[2][k];
        } else {
            for (int k = 0; k < 3; k++)
                term[k] = e->ambient[k] * ambient[k] + kd * (e->diffuse[k] * diffuse[k]) +
                          ks * (e->specular[k] * specular[k]);
        }
        for (int k = 0; k < 3; k++)
            c[k] += t[i].scale * term[k];
    }
    for (int k = 0; k < 3; k++)
        out[k] = pgl_clamp01f(c[k]);
    out[3] = pgl_clamp01f(diffuse[3]);
}

void pgl_light_vertex(const pgl_light_setup *s, const float eye[4], const float normal[3],
                      const float color[4], const pgl_material material[2], float front[4],
                      float back[4])
{
    const float *nm = s->normal_matrix;
    float n[3];
    for (int r = 0; r < 3; r++)
        n[r] = nm[r] * normal[0] + nm[3 + r] * normal[1] + nm[6 + r] * normal[2];
    if (s->normalize)
        normalize3(n);

    float eye_hat[3] = {eye[0], eye[1], eye[2]};
    if (s->local_viewer)
        normalize3(eye_hat);

    light_terms t[PGL_MAX_LIGHTS];
    for (int i = 0; i < s->count; i++) {
        const pgl_light_eval *e = &s->light[i];
        float vp[3], scale = 1.0f, dist = 0.0f;
        if (e->positional) {
            for (int k = 0; k < 3; k++)
                vp[k] = e->position[k] - eye[k];
            float d2 = dot3(vp, vp);
            if (d2 > 0.0f) {
                float inv = 1.0f / sqrtf(d2);
                for (int k = 0; k < 3; k++)
                    vp[k] *= inv;
                dist = d2 * inv;
            }
        } else {
            memcpy(vp, e->position, sizeof vp);
        }
        if (e->spot) {
            float sd = -dot3(vp, e->spot_direction);
            scale = sd > e->cos_cutoff ? powf(sd, e->spot_exponent) : 0.0f;
        }
        if (e->attenuated) {
            const float *k = e->attenuation;
            scale *= 1.0f / (k[0] + k[1] * dist + k[2] * dist * dist);
        }
        t[i].scale = scale;
        t[i].nl = dot3(n, vp);
        t[i].nh = 0.0f;
        if (!s->need_half && !material)
            continue;
        float h[3];
        if (s->local_viewer) {
            for (int k = 0; k < 3; k++)
                h[k] = vp[k] - eye_hat[k];
            normalize3(h);
        } else if (!e->positional) {
            memcpy(h, e->half, sizeof h);
        } else {
            h[0] = vp[0];
            h[1] = vp[1];
            h[2] = vp[2] + 1.0f;
            normalize3(h);
        }
        t[i].nh = dot3(n, h);
    }

    const pgl_material *m = material ? material : s->material;
    const int own = material == NULL;
    if (front)
        light_face(s, 0, 1.0f, t, color, &m[0], own, front);
    if (s->faces == 2 && back)
        light_face(s, 1, -1.0f, t, color, &m[1], own, back);
}
