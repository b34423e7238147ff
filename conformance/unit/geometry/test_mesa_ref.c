/* Bit-exactness against the reference: builds matrices with Mesa's GL (through an OSMesa
 * context) and with src/math/matrix.c, and runs the system's SGI GLU beside PGL's, then
 * compares the float bits. Random sequences of glRotate/glTranslate/glScale/glFrustum/
 * glOrtho/glMultMatrix are replayed on both sides, converting double arguments to float
 * first, as PGL's API layer does. */
#include <GL/osmesa.h>
#include <GL/glu.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "math/matrix.h"

void pgltest_gluOrtho2D(GLdouble, GLdouble, GLdouble, GLdouble);
void pgltest_gluPerspective(GLdouble, GLdouble, GLdouble, GLdouble);
void pgltest_gluLookAt(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble,
                       GLdouble, GLdouble, GLdouble);
GLint pgltest_gluProject(GLdouble, GLdouble, GLdouble, const GLdouble *, const GLdouble *,
                         const GLint *, GLdouble *, GLdouble *, GLdouble *);
GLint pgltest_gluUnProject(GLdouble, GLdouble, GLdouble, const GLdouble *, const GLdouble *,
                           const GLint *, GLdouble *, GLdouble *, GLdouble *);
const GLubyte *pgltest_gluErrorString(GLenum);
/* Issue 16's GLU functions. */
void pgltest_gluPickMatrix(GLdouble, GLdouble, GLdouble, GLdouble, GLint *);
GLint pgltest_gluUnProject4(GLdouble, GLdouble, GLdouble, GLdouble, const GLdouble *,
                            const GLdouble *, const GLint *, GLdouble, GLdouble, GLdouble *,
                            GLdouble *, GLdouble *, GLdouble *);
const GLubyte *pgltest_gluGetString(GLenum);
GLboolean pgltest_gluCheckExtension(const GLubyte *, const GLubyte *);

static int same_bits(const float *a, const float *b, int n, int *first)
{
    for (int i = 0; i < n; i++) {
        uint32_t x, y;
        memcpy(&x, &a[i], 4);
        memcpy(&y, &b[i], 4);
        /* Signed zeros may differ where Mesa skips a product by zero (its 3x4 fast
         * multiply); images cannot see that. */
        if (x != y && !(a[i] == 0.0f && b[i] == 0.0f)) {
            *first = i;
            return 0;
        }
    }
    return 1;
}

static void mesa_matrix(float out[16])
{
    glGetFloatv(GL_MODELVIEW_MATRIX, out);
}

static void test_matrix_ops(void)
{
    for (int seq = 0; seq < 400; seq++) {
        float pgl[16], mesa[16];
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        pgl_mat4_identity(pgl);
        for (int step = 0; step < 6; step++) {
            const int op = (int)check_rand(0, 8);
            const double a = check_rand(-400, 400), x = check_rand(-3, 3),
                         y = check_rand(-3, 3), z = check_rand(-3, 3);
            const double l = check_rand(-4, -0.1), r = check_rand(0.1, 4);
            const double n = check_rand(0.05, 3), f = n + check_rand(0.5, 200);
            float m[16];
            switch (op) {
            case 0:
                glRotatef((float)a, (float)x, (float)y, (float)z);
                pgl_mat4_rotate(pgl, (float)a, (float)x, (float)y, (float)z);
                break;
            case 1: /* axis-aligned rotations take Mesa's special paths */
                glRotated(a, 0, 0, z);
                pgl_mat4_rotate(pgl, (float)a, 0, 0, (float)z);
                glRotated(a, x, 0, 0);
                pgl_mat4_rotate(pgl, (float)a, (float)x, 0, 0);
                glRotated(a, 0, y, 0);
                pgl_mat4_rotate(pgl, (float)a, 0, (float)y, 0);
                break;
            case 2:
                glTranslated(x * 10, y, z);
                pgl_mat4_translate(pgl, (float)(x * 10), (float)y, (float)z);
                break;
            case 3:
                glScalef((float)x, (float)y, (float)z);
                pgl_mat4_scale(pgl, (float)x, (float)y, (float)z);
                break;
            case 4:
                glFrustum(l, r, l * 0.75, r * 0.75, n, f);
                pgl_mat4_frustum(m, (float)l, (float)r, (float)(l * 0.75), (float)(r * 0.75),
                                 (float)n, (float)f);
                pgl_mat4_multiply(pgl, pgl, m);
                break;
            case 5:
                glOrtho(l, r, l * 1.5, r, -n, f);
                pgl_mat4_ortho(m, (float)l, (float)r, (float)(l * 1.5), (float)r, (float)-n,
                               (float)f);
                pgl_mat4_multiply(pgl, pgl, m);
                break;
            case 6: {
                double md[16];
                for (int i = 0; i < 16; i++)
                    md[i] = check_rand(-2, 2);
                glMultMatrixd(md);
                for (int i = 0; i < 16; i++)
                    m[i] = (float)md[i];
                pgl_mat4_multiply(pgl, pgl, m);
                break;
            }
            default:
                glRotatef((float)a, 0.0f, 0.0f, 0.0f);     /* zero axis: no-op */
                pgl_mat4_rotate(pgl, (float)a, 0.0f, 0.0f, 0.0f);
                glRotatef(0.0f, (float)x, (float)y, 1.0f);  /* zero angle: no-op */
                pgl_mat4_rotate(pgl, 0.0f, (float)x, (float)y, 1.0f);
                break;
            }
            mesa_matrix(mesa);
            int at = -1;
            CHECK(same_bits(pgl, mesa, 16, &at), "sequence %d step %d op %d: [%d] pgl %.9g mesa %.9g",
                  seq, step, op, at, at >= 0 ? pgl[at] : 0.0, at >= 0 ? mesa[at] : 0.0);
            if (at >= 0)
                break;
        }
    }
}

static void test_glu_matrices(void)
{
    for (int t = 0; t < 300; t++) {
        float sys[16], ours[16];
        int at = -1;
        const double v[9] = { check_rand(-20, 20), check_rand(-20, 20), check_rand(-20, 20),
                              check_rand(-20, 20), check_rand(-20, 20), check_rand(-20, 20),
                              check_rand(-1, 1), check_rand(-1, 1), check_rand(-1, 1) };
        const double fovy = check_rand(1, 179), aspect = check_rand(0.2, 5);
        const double n = check_rand(0.01, 5), f = n + check_rand(0.1, 1000);

        glLoadIdentity();
        gluPerspective(fovy, aspect, n, f);
        gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        mesa_matrix(sys);
        glLoadIdentity();
        pgltest_gluPerspective(fovy, aspect, n, f);
        pgltest_gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        mesa_matrix(ours);
        CHECK(same_bits(ours, sys, 16, &at), "perspective+lookat %d: [%d] %.9g vs %.9g", t, at,
              at >= 0 ? ours[at] : 0.0, at >= 0 ? sys[at] : 0.0);

        glLoadIdentity();
        gluOrtho2D(v[0], v[0] + 1 + fabs(v[1]), v[2], v[2] - 1 - fabs(v[3]));
        mesa_matrix(sys);
        glLoadIdentity();
        pgltest_gluOrtho2D(v[0], v[0] + 1 + fabs(v[1]), v[2], v[2] - 1 - fabs(v[3]));
        mesa_matrix(ours);
        CHECK(same_bits(ours, sys, 16, &at), "ortho2D %d: [%d]", t, at);

        /* project / unproject: same doubles as the SGI code */
        double model[16], proj[16];
        const GLint view[4] = { (GLint)check_rand(-50, 50), (GLint)check_rand(-50, 50),
                                (GLint)check_rand(1, 2000), (GLint)check_rand(1, 2000) };
        float fm[16];
        glLoadIdentity();
        gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        mesa_matrix(fm);
        for (int i = 0; i < 16; i++)
            model[i] = fm[i];
        glLoadIdentity();
        gluPerspective(fovy, aspect, n, f);
        mesa_matrix(fm);
        for (int i = 0; i < 16; i++)
            proj[i] = fm[i];
        const double ox = check_rand(-30, 30), oy = check_rand(-30, 30), oz = check_rand(-30, 30);
        double s[3], o[3];
        const GLint rs = gluProject(ox, oy, oz, model, proj, view, &s[0], &s[1], &s[2]);
        const GLint ro = pgltest_gluProject(ox, oy, oz, model, proj, view, &o[0], &o[1], &o[2]);
        CHECK(rs == ro && (!rs || (s[0] == o[0] && s[1] == o[1] && s[2] == o[2])),
              "gluProject %d differs: %.17g %.17g %.17g vs %.17g %.17g %.17g", t, o[0], o[1],
              o[2], s[0], s[1], s[2]);
        const double wz = check_rand(0, 1);
        const GLint us = gluUnProject(s[0], s[1], wz, model, proj, view, &s[0], &s[1], &s[2]);
        const GLint uo = pgltest_gluUnProject(o[0], o[1], wz, model, proj, view, &o[0], &o[1],
                                              &o[2]);
        double e = 0.0;
        for (int i = 0; i < 3; i++)
            e = fmax(e, fabs(s[i] - o[i]) / fmax(1.0, fabs(s[i])));
        /* a different cofactor grouping: agreement to rounding, not to the bit */
        CHECK(us == uo && (!us || e < 1e-9), "gluUnProject %d differs by %g", t, e);
    }
}

static void test_error_strings(void)
{
    const GLenum codes[] = { GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE,
                             GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW,
                             GL_OUT_OF_MEMORY, 0x8031, 0x0506, GLU_INVALID_ENUM,
                             GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY, GLU_INCOMPATIBLE_GL_VERSION,
                             GLU_INVALID_OPERATION, 1, 0x0507, 12345, 100905 };
    for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
        const char *s = (const char *)gluErrorString(codes[i]);
        const char *o = (const char *)pgltest_gluErrorString(codes[i]);
        CHECK((s == NULL) == (o == NULL) && (!s || strcmp(s, o) == 0),
              "gluErrorString(0x%x): \"%s\" vs system \"%s\"", codes[i], o ? o : "(null)",
              s ? s : "(null)");
    }
    /* The tessellator's errors, GLU_TESS_ERROR1..8, and their neighbours. */
    for (GLenum code = 100150; code <= 100159; code++) {
        const char *s = (const char *)gluErrorString(code);
        const char *o = (const char *)pgltest_gluErrorString(code);
        CHECK((s == NULL) == (o == NULL) && (!s || strcmp(s, o) == 0),
              "gluErrorString(%u): \"%s\" vs system \"%s\"", code, o ? o : "(null)",
              s ? s : "(null)");
    }
}

/* gluPickMatrix to the bit on Mesa's matrix stack, refused regions included;
 * gluUnProject4 to rounding (the inversion groups its cofactors otherwise), its
 * failures (singular matrices, a result of w 0) alike; gluGetString and
 * gluCheckExtension answer as the system GLU does, except GLU_EXTENSIONS
 * (docs/differences.md: PGL has none of Mesa's two). */
static void test_pick_unproject4_queries(void)
{
    for (int t = 0; t < 300; t++) {
        float sys[16], ours[16];
        int at = -1;
        GLint view[4] = { (GLint)check_rand(-50, 50), (GLint)check_rand(-50, 50),
                          (GLint)check_rand(1, 2000), (GLint)check_rand(1, 2000) };
        const double x = check_rand(-100, 2100), y = check_rand(-100, 2100);
        /* A tenth of the regions have no size or a negative one: the matrix stays. */
        const double dx = t % 10 == 3 ? -check_rand(0, 5) : t % 10 == 7 ? 0.0
                                                                         : check_rand(0.5, 50);
        const double dy = t % 10 == 5 ? 0.0 : check_rand(0.5, 50);

        glLoadIdentity();
        glRotatef(30.0f, 1.0f, 2.0f, 3.0f);
        gluPickMatrix(x, y, dx, dy, view);
        mesa_matrix(sys);
        glLoadIdentity();
        glRotatef(30.0f, 1.0f, 2.0f, 3.0f);
        pgltest_gluPickMatrix(x, y, dx, dy, view);
        mesa_matrix(ours);
        CHECK(same_bits(ours, sys, 16, &at), "gluPickMatrix %d: [%d]", t, at);

        double model[16], proj[16];
        for (int i = 0; i < 16; i++) {
            model[i] = check_rand(-2, 2);
            proj[i] = check_rand(-2, 2);
        }
        if (t % 25 == 0)                  /* singular: a zero column */
            for (int i = 0; i < 4; i++)
                model[4 + i] = 0.0;
        if (t % 25 == 1) {                /* w of 0: the last row of the inverse is 0 . in */
            for (int i = 0; i < 16; i++)
                model[i] = proj[i] = (i % 5 == 0);
        }
        const double wx = check_rand(-100, 2100), wy = check_rand(-100, 2100);
        const double wz = check_rand(0, 1), cw = t % 25 == 1 ? 0.0 : check_rand(-2, 2);
        const double n = check_rand(0, 0.5), f = check_rand(0.5, 1);
        double s[4] = { 7, 7, 7, 7 }, o[4] = { 7, 7, 7, 7 };
        const GLint rs = gluUnProject4(wx, wy, wz, cw, model, proj, view, n, f, &s[0], &s[1],
                                       &s[2], &s[3]);
        const GLint ro = pgltest_gluUnProject4(wx, wy, wz, cw, model, proj, view, n, f, &o[0],
                                               &o[1], &o[2], &o[3]);
        double e = 0.0;
        for (int i = 0; i < 4; i++)
            e = fmax(e, fabs(s[i] - o[i]) / fmax(1.0, fabs(s[i])));
        CHECK(rs == ro && e < 1e-9, "gluUnProject4 %d: %d vs system %d, difference %g", t, ro,
              rs, e);
        if (t % 25 <= 1)
            CHECK(!ro && o[0] == 7, "gluUnProject4 %d must fail and leave its outputs", t);
    }

    const char *version = (const char *)gluGetString(GLU_VERSION);
    const char *ours = (const char *)pgltest_gluGetString(GLU_VERSION);
    CHECK(version && ours && strcmp(version, ours) == 0, "GLU_VERSION \"%s\" vs \"%s\"",
          ours ? ours : "(null)", version ? version : "(null)");
    CHECK(pgltest_gluGetString(0) == NULL && gluGetString(0) == NULL &&
              pgltest_gluGetString(GLU_VERSION + 2) == NULL,
          "gluGetString of an unknown name");
    const char *ext = (const char *)gluGetString(GLU_EXTENSIONS);
    const char *our_ext = (const char *)pgltest_gluGetString(GLU_EXTENSIONS);
    CHECK(ext && strstr(ext, "GLU_EXT_nurbs_tessellator") && our_ext && our_ext[0] == 0,
          "GLU_EXTENSIONS: \"%s\" (Mesa: \"%s\")", our_ext ? our_ext : "(null)",
          ext ? ext : "(null)");

    static const char *const lists[] = { "", "A", "A B", " A ", "AB", "A\tB", "A  B",
                                         "GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ",
                                         "xA Ax A", "A B C D E", "   " };
    static const char *const names[] = { "", "A", "B", "AB", "A B", "A\tB", " ", "x",
                                         "GLU_EXT_object_space_tess", "GLU_EXT", "E" };
    for (size_t l = 0; l < sizeof lists / sizeof lists[0]; l++)
        for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
            const GLubyte *name = (const GLubyte *)names[k], *list = (const GLubyte *)lists[l];
            CHECK(gluCheckExtension(name, list) == pgltest_gluCheckExtension(name, list),
                  "gluCheckExtension(\"%s\", \"%s\")", names[k], lists[l]);
        }
    CHECK(!pgltest_gluCheckExtension(NULL, (const GLubyte *)"A") &&
              !pgltest_gluCheckExtension((const GLubyte *)"A", NULL),
          "gluCheckExtension with NULL");
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    static unsigned char buf[8 * 8 * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 8)) {
        fprintf(stderr, "test_mesa_ref: no OSMesa context\n");
        return 1;
    }
    test_matrix_ops();
    test_glu_matrices();
    test_error_strings();
    test_pick_unproject4_queries();
    CHECK(glGetError() == GL_NO_ERROR, "GL error during the test");
    OSMesaDestroyContext(ctx);
    return check_result("test_mesa_ref");
}
