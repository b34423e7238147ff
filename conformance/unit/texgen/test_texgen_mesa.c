/* Texture coordinate generation against Mesa: points drawn in feedback mode
 * (GL_3D_COLOR_TEXTURE returns each vertex's texture coordinates as Mesa generated and
 * transformed them; the texture matrix is the identity) with object linear, eye linear
 * and sphere map generation, eye planes given under one modelview and vertices drawn
 * under another, GL_NORMALIZE on and off, compared with pgl_texgen_vertex on the same
 * inputs (tolerance 1e-5 relative to the terms' size). Built against the system headers
 * and libOSMesa only; texturing is enabled so that Mesa's fixed-function program keeps
 * the coordinates. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "geometry/texgen.h"
#include "math/matrix.h"

enum { POINTS = 40, VALUES_PER_POINT = 1 + 3 + 4 + 4 };

static void random_vec(float *v, int n, double lo, double hi)
{
    for (int i = 0; i < n; i++)
        v[i] = (float)check_rand(lo, hi);
}

static void random_modelview(float m[16], int kind)
{
    pgl_mat4_identity(m);
    if (kind == 0)
        return;
    pgl_mat4_translate(m, (float)check_rand(-5, 5), (float)check_rand(-5, 5),
                       (float)check_rand(-5, 5));
    pgl_mat4_rotate(m, (float)check_rand(-180, 180), (float)check_rand(-1, 1),
                    (float)check_rand(-1, 1), (float)check_rand(0.1, 1));
    if (kind >= 2)
        pgl_mat4_scale(m, (float)check_rand(0.5, 2), (float)check_rand(0.5, 2),
                       (float)check_rand(0.5, 2));
    if (kind >= 3) { /* a shear too: a general affine matrix */
        m[4] += (float)check_rand(-0.5, 0.5);
        m[9] += (float)check_rand(-0.5, 0.5);
    }
}

static int cases;
static double worst[2]; /* largest |difference| / scale: linear modes, sphere map */

/* One state: modes[i] per coordinate (0 = not enabled), planes set under plane_mv,
 * points drawn under draw_mv. */
static void run_case(const GLenum modes[4], const float plane_mv[16], const float draw_mv[16],
                     bool normalize)
{
    pgl_texgen g;
    pgl_texgen_init(&g);
    float object[4][4], eye_given[4][4];
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(plane_mv);
    for (int i = 0; i < 4; i++) {
        random_vec(object[i], 4, -2, 2);
        random_vec(eye_given[i], 4, -2, 2);
        const GLenum coord = GL_S + (GLenum)i;
        glTexGenfv(coord, GL_OBJECT_PLANE, object[i]);
        glTexGenfv(coord, GL_EYE_PLANE, eye_given[i]);
        memcpy(g.object_plane[i], object[i], sizeof object[i]);
        pgl_texgen_eye_plane(plane_mv, eye_given[i], g.eye_plane[i]);
        const GLenum gen = GL_TEXTURE_GEN_S + (GLenum)i;
        if (modes[i]) {
            glTexGeni(coord, GL_TEXTURE_GEN_MODE, (GLint)modes[i]);
            glEnable(gen);
            g.enabled |= 1u << i;
            g.mode[i] = modes[i];
        } else {
            glDisable(gen);
        }
    }
    if (normalize)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
    glLoadMatrixf(draw_mv);

    float obj[POINTS][4], normal[POINTS][3], current[POINTS][4];
    for (int p = 0; p < POINTS; p++) {
        random_vec(obj[p], 3, -5, 5);
        obj[p][3] = p % 4 ? 1.0f : (float)check_rand(0.7, 1.5);
        random_vec(normal[p], 3, -1, 1);
        random_vec(current[p], 4, -3, 3);
    }
    static GLfloat feedback[POINTS * VALUES_PER_POINT + 16];
    glFeedbackBuffer((GLsizei)(sizeof feedback / sizeof *feedback), GL_3D_COLOR_TEXTURE,
                     feedback);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    for (int p = 0; p < POINTS; p++) {
        glTexCoord4fv(current[p]);
        glNormal3fv(normal[p]);
        glVertex4fv(obj[p]);
    }
    glEnd();
    const GLint n = glRenderMode(GL_RENDER);
    CHECK(n == POINTS * VALUES_PER_POINT, "feedback returned %d values, want %d", n,
          POINTS * VALUES_PER_POINT);
    if (n != POINTS * VALUES_PER_POINT)
        return;

    float normal_matrix[9];
    pgl_mat4_normal_matrix(normal_matrix, draw_mv);
    for (int p = 0; p < POINTS; p++) {
        const GLfloat *v = feedback + p * VALUES_PER_POINT;
        CHECK(v[0] == GL_POINT_TOKEN, "point %d: token %g", p, v[0]);
        float eye[4], en[3];
        pgl_mat4_transform(eye, draw_mv, obj[p]);
        for (int r = 0; r < 3; r++)
            en[r] = normal_matrix[r] * normal[p][0] + normal_matrix[3 + r] * normal[p][1] +
                    normal_matrix[6 + r] * normal[p][2];
        if (normalize) {
            const float l = sqrtf(en[0] * en[0] + en[1] * en[1] + en[2] * en[2]);
            for (int r = 0; r < 3; r++)
                en[r] /= l;
        }
        float tex[4];
        memcpy(tex, current[p], sizeof tex);
        pgl_texgen_vertex(&g, obj[p], eye, en, tex);
        for (int i = 0; i < 4; i++) {
            /* the size of what was summed, for a tolerance relative to it */
            double scale = 1;
            if (modes[i] == GL_OBJECT_LINEAR || modes[i] == GL_EYE_LINEAR) {
                const float *plane = modes[i] == GL_OBJECT_LINEAR ? g.object_plane[i]
                                                                  : g.eye_plane[i];
                const float *at = modes[i] == GL_OBJECT_LINEAR ? obj[p] : eye;
                for (int k = 0; k < 4; k++)
                    scale += fabs((double)plane[k] * at[k]);
            } /* sphere map coordinates lie in [0, 1]: the tolerance is absolute there */
            const double mesa = v[8 + i];
            const double err = fabs(mesa - tex[i]) / scale;
            double *w = &worst[modes[i] == GL_SPHERE_MAP];
            if (modes[i] && err > *w)
                *w = err;
            CHECK(fabs(mesa - tex[i]) <= 1e-5 * scale,
                  "mode %#x coordinate %d point %d: %.9g, Mesa %.9g", modes[i], i, p, tex[i],
                  mesa);
        }
    }
    cases++;
}

int main(void)
{
    static unsigned char buf[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "test_texgen_mesa: no OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-100, 100, -100, 100, -100, 100);
    const GLubyte white[4] = { 255, 255, 255, 255 };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);

    static const GLenum mode_sets[][4] = {
        { GL_OBJECT_LINEAR, GL_OBJECT_LINEAR, GL_OBJECT_LINEAR, GL_OBJECT_LINEAR },
        { GL_EYE_LINEAR, GL_EYE_LINEAR, GL_EYE_LINEAR, GL_EYE_LINEAR },
        { GL_SPHERE_MAP, GL_SPHERE_MAP, GL_OBJECT_LINEAR, GL_EYE_LINEAR },
        { GL_EYE_LINEAR, GL_OBJECT_LINEAR, 0, 0 },
        { GL_SPHERE_MAP, 0, GL_EYE_LINEAR, 0 },
        { 0, GL_SPHERE_MAP, 0, GL_OBJECT_LINEAR },
    };
    for (int kind = 0; kind < 4; kind++)
        for (int rep = 0; rep < 3; rep++)
            for (size_t s = 0; s < sizeof mode_sets / sizeof *mode_sets; s++)
                for (int normalize = 0; normalize < 2; normalize++) {
                    float plane_mv[16], draw_mv[16];
                    random_modelview(plane_mv, (kind + rep) % 4);
                    random_modelview(draw_mv, kind);
                    run_case(mode_sets[s], plane_mv, draw_mv, normalize);
                }
    printf("%d texgen states compared, %d points each; largest relative differences: "
           "linear %.3g, sphere map %.3g\n", cases, POINTS, worst[0], worst[1]);
    OSMesaDestroyContext(ctx);
    return check_result("test_texgen_mesa");
}
