/* Unit tests of src/glu/glu.c without a GL context: the few GL entry points GLU calls
 * are stubbed here on one float matrix (src/math/matrix.c, converting doubles to float
 * as PGL's API layer does); gluProject/gluUnProject take their matrices as arguments.
 * Bit-exactness against the system GLU is test_mesa_ref's job. */
#include <GL/glu.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "math/matrix.h"

static float cur[16];

void glMultMatrixf(const GLfloat *m) { pgl_mat4_multiply(cur, cur, m); }
void glMultMatrixd(const GLdouble *m)
{
    float f[16];
    for (int i = 0; i < 16; i++)
        f[i] = (float)m[i];
    pgl_mat4_multiply(cur, cur, f);
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    pgl_mat4_translate(cur, (float)x, (float)y, (float)z);
}
/* gluPickMatrix's two calls. */
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { pgl_mat4_translate(cur, x, y, z); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { pgl_mat4_scale(cur, x, y, z); }
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    float m[16];
    pgl_mat4_ortho(m, (float)l, (float)r, (float)b, (float)t, (float)n, (float)f);
    pgl_mat4_multiply(cur, cur, m);
}

static void apply(double out[4], const float m[16], const double v[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

static void test_perspective_lookat_ortho(void)
{
    pgl_mat4_identity(cur);
    gluPerspective(90.0, 2.0, 1.0, 3.0);
    const float want[16] = { 0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0 };
    for (int i = 0; i < 16; i++)
        CHECK(fabsf(cur[i] - want[i]) < 1e-6f, "gluPerspective[%d] = %g, want %g", i, cur[i],
              want[i]);
    float before[16];
    memcpy(before, cur, sizeof cur);
    gluPerspective(0.0, 1.0, 1.0, 2.0);     /* degenerate: no change */
    gluPerspective(60.0, 0.0, 1.0, 2.0);
    gluPerspective(60.0, 1.0, 2.0, 2.0);
    CHECK(memcmp(before, cur, sizeof cur) == 0, "degenerate gluPerspective changed the matrix");

    /* gluLookAt maps the eye to the origin and the centre onto -z, up into the y-z plane */
    for (int t = 0; t < 200; t++) {
        const double e[3] = { check_rand(-9, 9), check_rand(-9, 9), check_rand(-9, 9) };
        const double c[3] = { check_rand(-9, 9), check_rand(-9, 9), check_rand(-9, 9) };
        const double up[3] = { check_rand(-1, 1), check_rand(-1, 1), check_rand(-1, 1) };
        pgl_mat4_identity(cur);
        gluLookAt(e[0], e[1], e[2], c[0], c[1], c[2], up[0], up[1], up[2]);
        const double ev[4] = { e[0], e[1], e[2], 1 }, cv[4] = { c[0], c[1], c[2], 1 };
        const double uv[4] = { e[0] + up[0], e[1] + up[1], e[2] + up[2], 1 };
        double eo[4], co[4], uo[4];
        apply(eo, cur, ev);
        apply(co, cur, cv);
        apply(uo, cur, uv);
        const double dist = sqrt((c[0] - e[0]) * (c[0] - e[0]) + (c[1] - e[1]) * (c[1] - e[1]) +
                                 (c[2] - e[2]) * (c[2] - e[2]));
        CHECK(fabs(eo[0]) < 1e-4 && fabs(eo[1]) < 1e-4 && fabs(eo[2]) < 1e-4,
              "eye maps to %g %g %g", eo[0], eo[1], eo[2]);
        CHECK(fabs(co[0]) < 1e-4 * dist + 1e-4 && fabs(co[1]) < 1e-4 * dist + 1e-4 &&
                  fabs(co[2] + dist) < 1e-4 * dist + 1e-4,
              "centre maps to %g %g %g (distance %g)", co[0], co[1], co[2], dist);
        CHECK(fabs(uo[0]) < 1e-3, "up leaves the y-z plane: x = %g", uo[0]);
    }
    pgl_mat4_identity(cur);
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    const float tz[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1 };
    for (int i = 0; i < 16; i++)
        CHECK(cur[i] == tz[i], "gluLookAt down -z [%d] = %g", i, cur[i]);

    pgl_mat4_identity(cur);
    gluOrtho2D(0, 640, 0, 480);
    float o[16];
    pgl_mat4_ortho(o, 0, 640, 0, 480, -1, 1);
    for (int i = 0; i < 16; i++)    /* == : I * O may turn a -0 into 0 */
        CHECK(o[i] == cur[i], "gluOrtho2D != glOrtho(..., -1, 1) at [%d]", i);
}

static void test_project_roundtrip(void)
{
    for (int t = 0; t < 500; t++) {
        double model[16], proj[16];
        const GLint view[4] = { (GLint)check_rand(-100, 100), (GLint)check_rand(-100, 100),
                                (GLint)check_rand(1, 4000), (GLint)check_rand(1, 4000) };
        pgl_mat4_identity(cur);
        gluPerspective(check_rand(10, 120), check_rand(0.3, 3), check_rand(0.1, 2),
                       check_rand(10, 1000));
        for (int i = 0; i < 16; i++)
            proj[i] = cur[i];
        pgl_mat4_identity(cur);
        gluLookAt(check_rand(-9, 9), check_rand(-9, 9), check_rand(-9, 9), 0, 0, 0, 0, 1, 0);
        for (int i = 0; i < 16; i++)
            model[i] = cur[i];
        const double p[3] = { check_rand(-3, 3), check_rand(-3, 3), check_rand(-3, 3) };
        double w[3], q[3];
        CHECK(gluProject(p[0], p[1], p[2], model, proj, view, &w[0], &w[1], &w[2]) == GL_TRUE,
              "gluProject failed");
        CHECK(gluUnProject(w[0], w[1], w[2], model, proj, view, &q[0], &q[1], &q[2]) == GL_TRUE,
              "gluUnProject failed");
        double e = 0.0;
        for (int i = 0; i < 3; i++)
            e = fmax(e, fabs(q[i] - p[i]));
        CHECK(e < 1e-7, "round trip error %g", e);
    }
    /* known value: identity matrices map (0,0,0) to the viewport centre, depth 0.5 */
    double id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    const GLint view[4] = { 10, 20, 100, 50 };
    double x, y, z;
    CHECK(gluProject(0, 0, 0, id, id, view, &x, &y, &z) && x == 60 && y == 45 && z == 0.5,
          "gluProject identity: %g %g %g", x, y, z);
    CHECK(gluProject(1, -1, 1, id, id, view, &x, &y, &z) && x == 110 && y == 20 && z == 1,
          "gluProject corner: %g %g %g", x, y, z);
    /* failures: w = 0, singular matrices */
    double zero_w[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0 };
    CHECK(gluProject(0, 0, 0, id, zero_w, view, &x, &y, &z) == GL_FALSE, "w = 0 projected");
    double sing[16] = { 0 };
    CHECK(gluUnProject(0, 0, 0, id, sing, view, &x, &y, &z) == GL_FALSE, "singular unprojected");
}

static void test_error_string(void)
{
    const GLenum known[] = { GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE,
                             GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW,
                             GL_OUT_OF_MEMORY, GLU_INVALID_ENUM, GLU_INVALID_VALUE,
                             GLU_OUT_OF_MEMORY };
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        CHECK(gluErrorString(known[i]) && gluErrorString(known[i])[0],
              "no string for 0x%x", known[i]);
    CHECK(!strcmp((const char *)gluErrorString(GL_OUT_OF_MEMORY), "out of memory"),
          "GL_OUT_OF_MEMORY string");
    CHECK(gluErrorString(12345) == NULL && gluErrorString(0x0507) == NULL,
          "unknown error codes should give NULL");
}

int main(void)
{
    test_perspective_lookat_ortho();
    test_project_roundtrip();
    test_error_string();
    return check_result("test_glu");
}
