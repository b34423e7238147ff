/* The evaluator's arithmetic (src/geometry/eval.c) against Mesa's: random Bezier curves
 * of every order 1 to 30 and surfaces up to 10 x 10, evaluated by Mesa through
 * glEvalCoord into its feedback buffer (texture coordinates, which nothing clamps or
 * transforms with identity matrices) and by pgl_eval_curve / pgl_eval_surface, at
 * parameters spread over and beyond the domain. PGL evaluates in double by de
 * Casteljau, Mesa in float; the test passes when every value agrees within a bound of
 * float rounding, 2e-6 times the order relative to the larger of the largest control
 * point and the value (outside the domain a curve of high order grows fast; the worst
 * case measured is printed as a fraction of that bound),
 * and fails for any other evaluation (a wrong basis, order or parameter mapping is off
 * by far more). Built against the system headers and OSMesa only. */
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "geometry/eval.h"

enum { FEEDBACK_FLOATS = 13 * 64 };

static float random_in(float lo, float hi)
{
    return lo + (hi - lo) * (float)rand() / (float)RAND_MAX;
}

static double worst;

/* Mesa's texture coordinates for the n parameters of us (and vs for a surface). */
static int mesa_values(int dims, const float *us, const float *vs, int n, float *out)
{
    static GLfloat feedback[FEEDBACK_FLOATS];
    glFeedbackBuffer(FEEDBACK_FLOATS, GL_4D_COLOR_TEXTURE, feedback);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    for (int i = 0; i < n; i++) {
        if (dims == 1)
            glEvalCoord1f(us[i]);
        else
            glEvalCoord2f(us[i], vs[i]);
    }
    glEnd();
    const GLint used = glRenderMode(GL_RENDER);
    if (used != n * 13)
        return -1;
    for (int i = 0; i < n; i++)
        memcpy(&out[i * 4], &feedback[i * 13 + 9], 4 * sizeof *out);
    return 0;
}

static void compare(const char *what, int order, const float *mesa, const double *pgl,
                    float scale)
{
    for (int c = 0; c < 4; c++) {
        /* Float rounding grows with the number of terms: the bound grows with the order
         * (a surface's is the sum of its two). */
        const double bound = 2e-6 * (order > 100 ? order / 100 + order % 100 : order);
        const double d = fabs((double)mesa[c] - pgl[c]) / fmax(scale, fabs(pgl[c])) / bound;
        if (d > worst)
            worst = d;
        CHECK(d <= 1.0, "%s order %d component %d: Mesa %.9g, PGL %.9g", what, order, c,
              (double)mesa[c], pgl[c]);
    }
}

static void curves(void)
{
    float points[30 * 4];
    for (int order = 1; order <= 30; order++)
        for (int trial = 0; trial < 4; trial++) {
            float scale = 1.0f;
            for (int i = 0; i < order * 4; i++) {
                points[i] = random_in(-10.0f, 10.0f);
                scale = fmaxf(scale, fabsf(points[i]));
            }
            const float u1 = random_in(-3.0f, 3.0f), u2 = u1 + random_in(0.5f, 4.0f);
            glMap1f(GL_MAP1_TEXTURE_COORD_4, u1, u2, 4, order, points);
            float us[64], mesa[64 * 4];
            for (int i = 0; i < 64; i++)
                us[i] = u1 + (u2 - u1) * ((float)i / 63.0f * 1.2f - 0.1f);
            CHECK(mesa_values(1, us, NULL, 64, mesa) == 0, "Mesa's feedback for a curve");
            for (int i = 0; i < 64; i++) {
                double pgl[4];
                const double t = ((double)us[i] - u1) / ((double)u2 - u1);
                pgl_eval_curve(points, order, 4, t, pgl, NULL);
                compare("curve", order, &mesa[i * 4], pgl, scale);
            }
        }
}

static void surfaces(void)
{
    float points[10 * 10 * 4];
    for (int uorder = 1; uorder <= 10; uorder++)
        for (int vorder = 1; vorder <= 10; vorder += 3) {
            float scale = 1.0f;
            for (int i = 0; i < uorder * vorder * 4; i++) {
                points[i] = random_in(-5.0f, 5.0f);
                scale = fmaxf(scale, fabsf(points[i]));
            }
            const float u1 = random_in(-2.0f, 2.0f), u2 = u1 - random_in(0.5f, 3.0f);
            const float v1 = random_in(-2.0f, 2.0f), v2 = v1 + random_in(0.5f, 3.0f);
            glMap2f(GL_MAP2_TEXTURE_COORD_4, u1, u2, 4 * vorder, uorder, v1, v2, 4, vorder,
                    points);
            float us[64], vs[64], mesa[64 * 4];
            for (int i = 0; i < 64; i++) {
                us[i] = u1 + (u2 - u1) * random_in(-0.1f, 1.1f);
                vs[i] = v1 + (v2 - v1) * random_in(-0.1f, 1.1f);
            }
            CHECK(mesa_values(2, us, vs, 64, mesa) == 0, "Mesa's feedback for a surface");
            for (int i = 0; i < 64; i++) {
                double pgl[4];
                const double s = ((double)us[i] - u1) / ((double)u2 - u1);
                const double t = ((double)vs[i] - v1) / ((double)v2 - v1);
                pgl_eval_surface(points, uorder, vorder, 4, s, t, pgl, NULL, NULL);
                compare("surface", uorder * 100 + vorder, &mesa[i * 4], pgl, scale);
            }
        }
}

int main(void)
{
    static unsigned char buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    srand(16);
    /* Every vertex the same point in the view: only the texture coordinates vary. */
    static const GLfloat origin[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 1, origin);
    glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 4, 1, 0.0f, 1.0f, 4, 1, origin);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP1_TEXTURE_COORD_4);
    glEnable(GL_MAP2_TEXTURE_COORD_4);
    curves();
    surfaces();
    printf("largest difference from Mesa: %.3g of the bound\n", worst);
    OSMesaDestroyContext(ctx);
    return check_result("test_eval_mesa");
}
