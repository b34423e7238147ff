/* Texture coordinate generation (see texgen.h), GL 1.1 section 2.10.4:
 *   object linear: g = p1 xo + p2 yo + p3 zo + p4 wo;
 *   eye linear:    g = p1' xe + p2' ye + p3' ze + p4' we, (p1' .. p4') = (p1 .. p4) M^-1
 *                  with M the modelview matrix when the plane was specified;
 *   sphere map:    u = unit(eye position), r = u - 2 (n . u) n,
 *                  m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), s = rx / m + 1/2, t = ry / m + 1/2.
 * Arithmetic as Mesa's fixed-function vertex program orders it: four-term dot products
 * summed left to right; the sphere map's 2 (n . u) as a doubled dot product, r as
 * u - that times n, and r / m + 1/2 as r times (1 / sqrt(...)) / 2 plus 1/2.
 *
 * Workload: per vertex when any coordinate is generated; the modes are a switch per
 * coordinate, the sphere map's reflection made once for S and T together. */
#include "geometry/texgen.h"

#include <math.h>
#include <string.h>

#include "math/matrix.h"

void pgl_texgen_init(pgl_texgen *g)
{
    memset(g, 0, sizeof *g);
    for (int i = 0; i < 4; i++)
        g->mode[i] = GL_EYE_LINEAR;
    g->object_plane[0][0] = g->eye_plane[0][0] = 1.0f;
    g->object_plane[1][1] = g->eye_plane[1][1] = 1.0f;
}

void pgl_texgen_eye_plane(const float modelview[16], const float p[4], float out[4])
{
    float inv[16];
    pgl_mat4_invert(inv, modelview); /* the identity when singular */
    float r[4];
    /* the row vector p times the inverse: column j of the inverse dotted with p */
    for (int j = 0; j < 4; j++)
        r[j] = p[0] * inv[j * 4 + 0] + p[1] * inv[j * 4 + 1] + p[2] * inv[j * 4 + 2] +
               p[3] * inv[j * 4 + 3];
    memcpy(out, r, sizeof r);
}

static float dot4(const float a[4], const float b[4])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/* s and t of the sphere map. */
static void sphere_map(const float eye[4], const float n[3], float st[2])
{
    float u[3] = { eye[0], eye[1], eye[2] };
    const float len2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    if (len2 > 0.0f) {
        const float inv = 1.0f / sqrtf(len2);
        u[0] *= inv;
        u[1] *= inv;
        u[2] *= inv;
    } else {
        u[0] = u[1] = u[2] = 0.0f;
    }
    float two_nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
    two_nu = two_nu + two_nu;
    const float r[3] = { -two_nu * n[0] + u[0], -two_nu * n[1] + u[1], -two_nu * n[2] + u[2] };
    const float rz1 = r[2] + 1.0f;
    const float m2 = r[0] * r[0] + r[1] * r[1] + rz1 * rz1;
    if (!(m2 > 0.0f)) {
        st[0] = st[1] = 0.5f;
        return;
    }
    const float inv_m = (1.0f / sqrtf(m2)) * 0.5f;
    st[0] = r[0] * inv_m + 0.5f;
    st[1] = r[1] * inv_m + 0.5f;
}

void pgl_texgen_vertex(const pgl_texgen *g, const float obj[4], const float eye[4],
                       const float eye_normal[3], float tex[4])
{
    float st[2];
    int sphere_done = 0;
    for (int i = 0; i < 4; i++) {
        if (!(g->enabled & (1u << i)))
            continue;
        switch (g->mode[i]) {
        case GL_OBJECT_LINEAR:
            tex[i] = dot4(obj, g->object_plane[i]);
            break;
        case GL_SPHERE_MAP:
            if (i < 2) {
                if (!sphere_done) {
                    sphere_map(eye, eye_normal, st);
                    sphere_done = 1;
                }
                tex[i] = st[i];
            }
            break;
        default:
            tex[i] = dot4(eye, g->eye_plane[i]);
            break;
        }
    }
}
