/* Unit tests of src/geometry/texgen.c against GL 1.1 section 2.10.4's formulas, evaluated
 * in double precision: object and eye linear planes, the eye plane's defining property
 * (a plane given under modelview M and evaluated at M v equals the plane at v), sphere
 * mapping, the initial state and the coordinates left alone. Agreement with Mesa itself
 * is test_texgen_mesa's job. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "geometry/texgen.h"
#include "math/matrix.h"

static void random_vec(float *v, int n, double lo, double hi)
{
    for (int i = 0; i < n; i++)
        v[i] = (float)check_rand(lo, hi);
}

static void random_modelview(float m[16])
{
    pgl_mat4_identity(m);
    pgl_mat4_translate(m, (float)check_rand(-5, 5), (float)check_rand(-5, 5),
                       (float)check_rand(-5, 5));
    pgl_mat4_rotate(m, (float)check_rand(-180, 180), (float)check_rand(-1, 1),
                    (float)check_rand(-1, 1), (float)check_rand(0.1, 1));
    pgl_mat4_scale(m, (float)check_rand(0.3, 3), (float)check_rand(0.3, 3),
                   (float)check_rand(0.3, 3));
}

static double dot4d(const float a[4], const float b[4], double *scale)
{
    double s = 0, mag = 0;
    for (int i = 0; i < 4; i++) {
        s += (double)a[i] * b[i];
        mag += fabs((double)a[i] * b[i]);
    }
    *scale = mag;
    return s;
}

static void test_init(void)
{
    pgl_texgen g;
    memset(&g, 0x55, sizeof g);
    pgl_texgen_init(&g);
    CHECK(g.enabled == 0, "nothing enabled initially");
    for (int i = 0; i < 4; i++) {
        CHECK(g.mode[i] == GL_EYE_LINEAR, "mode %d", i);
        for (int j = 0; j < 4; j++) {
            const float want = (i == j && i < 2) ? 1.0f : 0.0f;
            CHECK(g.object_plane[i][j] == want && g.eye_plane[i][j] == want,
                  "plane %d[%d] = %g / %g", i, j, g.object_plane[i][j], g.eye_plane[i][j]);
        }
    }
}

static void test_linear(void)
{
    for (int t = 0; t < 500; t++) {
        pgl_texgen g;
        pgl_texgen_init(&g);
        g.enabled = (unsigned)(t % 16) | 1u;
        float mv[16], plane[4][4], obj[4], eye[4], n[3] = { 0, 0, 1 };
        random_modelview(mv);
        for (int i = 0; i < 4; i++) {
            g.mode[i] = (t + i) % 2 ? GL_OBJECT_LINEAR : GL_EYE_LINEAR;
            random_vec(plane[i], 4, -3, 3);
            memcpy(g.object_plane[i], plane[i], sizeof plane[i]);
            pgl_texgen_eye_plane(mv, plane[i], g.eye_plane[i]);
        }
        random_vec(obj, 3, -10, 10);
        obj[3] = t % 3 ? 1.0f : (float)check_rand(0.5, 2);
        pgl_mat4_transform(eye, mv, obj);
        const float current[4] = { 0.25f, -7.0f, 3.5f, 1.0f };
        float tex[4];
        memcpy(tex, current, sizeof tex);
        pgl_texgen_vertex(&g, obj, eye, n, tex);
        for (int i = 0; i < 4; i++) {
            if (!(g.enabled & (1u << i))) {
                CHECK(tex[i] == current[i], "coordinate %d not enabled but changed", i);
                continue;
            }
            /* both modes must give the plane at the object position: the eye plane was
             * specified under the same modelview that made the eye coordinates */
            double scale;
            const double want = dot4d(plane[i], obj, &scale);
            CHECK(fabs(tex[i] - want) <= 1e-5 * (scale + 1), "%s coordinate %d: %.9g, want %.9g",
                  g.mode[i] == GL_OBJECT_LINEAR ? "object" : "eye", i, tex[i], want);
        }
    }
    /* a singular modelview stores the plane unchanged (Mesa's identity inverse) */
    float zero[16] = { 0 }, p[4] = { 1, 2, 3, 4 }, out[4];
    pgl_texgen_eye_plane(zero, p, out);
    CHECK(out[0] == 1 && out[1] == 2 && out[2] == 3 && out[3] == 4, "singular modelview");
}

static void test_sphere(void)
{
    pgl_texgen g;
    pgl_texgen_init(&g);
    g.enabled = 0xf;
    g.mode[0] = g.mode[1] = GL_SPHERE_MAP;
    g.mode[2] = GL_OBJECT_LINEAR;
    g.mode[3] = GL_OBJECT_LINEAR;
    g.object_plane[3][3] = 1;
    /* looking straight at a surface facing the viewer: the centre of the map */
    float tex[4] = { 0 };
    const float obj[4] = { 0, 0, -1, 1 }, n[3] = { 0, 0, 1 };
    pgl_texgen_vertex(&g, obj, obj, n, tex);
    CHECK(fabsf(tex[0] - 0.5f) < 1e-7f && fabsf(tex[1] - 0.5f) < 1e-7f && tex[3] == 1,
          "sphere map centre: %g %g (q %g)", tex[0], tex[1], tex[3]);
    for (int t = 0; t < 500; t++) {
        float eye[4], nn[3];
        random_vec(eye, 3, -10, 10);
        eye[3] = 1;
        random_vec(nn, 3, -1, 1);
        const double nl =
            sqrt((double)nn[0] * nn[0] + (double)nn[1] * nn[1] + (double)nn[2] * nn[2]);
        for (int i = 0; i < 3; i++)
            nn[i] = (float)(nn[i] / nl);
        const double el =
            sqrt((double)eye[0] * eye[0] + (double)eye[1] * eye[1] + (double)eye[2] * eye[2]);
        double u[3], r[3];
        for (int i = 0; i < 3; i++)
            u[i] = eye[i] / el;
        const double nu = nn[0] * u[0] + nn[1] * u[1] + nn[2] * u[2];
        for (int i = 0; i < 3; i++)
            r[i] = u[i] - 2 * nu * nn[i];
        const double m = 2 * sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1) * (r[2] + 1));
        if (m < 1e-2)
            continue; /* reflection almost straight back: ill-conditioned */
        float out[4] = { 9, 9, 9, 9 };
        g.enabled = 3;
        pgl_texgen_vertex(&g, eye, eye, nn, out);
        const double s = r[0] / m + 0.5, tt = r[1] / m + 0.5;
        const double tol = 1e-5 * (1 + 2 / m);
        CHECK(fabs(out[0] - s) <= tol && fabs(out[1] - tt) <= tol,
              "sphere map %d: %.9g %.9g, want %.9g %.9g", t, out[0], out[1], s, tt);
        CHECK(out[2] == 9 && out[3] == 9, "sphere map touched r or q");
    }
}

int main(void)
{
    test_init();
    test_linear();
    test_sphere();
    return check_result("test_texgen");
}
