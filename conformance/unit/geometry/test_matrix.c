/* Unit tests of src/math/matrix.c against double-precision reference formulas and the
 * matrices written out in the GL 1.1 specification (section 2.10.2). Bit-exactness
 * against Mesa itself is checked separately by test_mesa_ref. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "math/matrix.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define M(m, r, c) ((m)[(c) * 4 + (r)])

static void rand_mat(float m[16], double range)
{
    for (int i = 0; i < 16; i++)
        m[i] = (float)check_rand(-range, range);
}

/* Largest |a - b| relative to max(1, |b|) over n entries. */
static double max_err(const float *a, const double *b, int n)
{
    double e = 0.0;
    for (int i = 0; i < n; i++) {
        const double d = fabs(a[i] - b[i]) / fmax(1.0, fabs(b[i]));
        if (!(d <= e))
            e = d;  /* NaN propagates as failure */
    }
    return e;
}

static void ref_mul(double out[16], const float a[16], const float b[16])
{
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += (double)M(a, r, k) * M(b, k, c);
            M(out, r, c) = s;
        }
}

static void test_identity_multiply(void)
{
    float i[16], a[16], b[16], p[16];
    double ref[16];

    pgl_mat4_identity(i);
    for (int k = 0; k < 16; k++)
        CHECK(i[k] == ((k % 5 == 0) ? 1.0f : 0.0f), "identity[%d] = %g", k, i[k]);

    for (int t = 0; t < 200; t++) {
        rand_mat(a, 10.0);
        rand_mat(b, 10.0);
        ref_mul(ref, a, b);
        pgl_mat4_multiply(p, a, b);
        CHECK(max_err(p, ref, 16) < 1e-5, "multiply error %g", max_err(p, ref, 16));

        /* aliasing: out == a and out == b give the same bits */
        float q[16];
        memcpy(q, a, sizeof q);
        pgl_mat4_multiply(q, q, b);
        CHECK(memcmp(q, p, sizeof q) == 0, "multiply with out == a differs");
        memcpy(q, b, sizeof q);
        pgl_mat4_multiply(q, a, q);
        CHECK(memcmp(q, p, sizeof q) == 0, "multiply with out == b differs");

        pgl_mat4_multiply(q, a, i);
        CHECK(memcmp(q, a, sizeof q) == 0, "a * I != a");
    }
}

static void test_translate_scale(void)
{
    for (int t = 0; t < 100; t++) {
        float a[16], m[16], tm[16], p[16];
        const float x = (float)check_rand(-5, 5), y = (float)check_rand(-5, 5),
                    z = (float)check_rand(-5, 5);

        rand_mat(a, 4.0);
        /* translate == a * T, exactly (same sums in the same order) */
        pgl_mat4_identity(tm);
        M(tm, 0, 3) = x; M(tm, 1, 3) = y; M(tm, 2, 3) = z;
        pgl_mat4_multiply(p, a, tm);
        memcpy(m, a, sizeof m);
        pgl_mat4_translate(m, x, y, z);
        CHECK(memcmp(m, p, sizeof m) == 0, "translate != a * T");

        pgl_mat4_identity(tm);
        M(tm, 0, 0) = x; M(tm, 1, 1) = y; M(tm, 2, 2) = z;
        pgl_mat4_multiply(p, a, tm);
        memcpy(m, a, sizeof m);
        pgl_mat4_scale(m, x, y, z);
        double ref[16];
        ref_mul(ref, a, tm);
        CHECK(max_err(m, ref, 16) < 1e-6, "scale error %g", max_err(m, ref, 16));
    }
}

/* GL 1.1: R = u u^T + cos(a) (I - u u^T) + sin(a) S, u the normalized axis. */
static void ref_rotation(double r[16], double ang, double x, double y, double z)
{
    const double len = sqrt(x * x + y * y + z * z);
    const double u[3] = { x / len, y / len, z / len };
    const double s = sin(ang * M_PI / 180.0), c = cos(ang * M_PI / 180.0);
    const double S[3][3] = { { 0, -u[2], u[1] }, { u[2], 0, -u[0] }, { -u[1], u[0], 0 } };

    memset(r, 0, 16 * sizeof r[0]);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            M(r, i, j) = u[i] * u[j] + c * ((i == j) - u[i] * u[j]) + s * S[i][j];
    M(r, 3, 3) = 1.0;
}

static void test_rotate(void)
{
    float r[16];
    double ref[16];

    for (int t = 0; t < 500; t++) {
        const float ang = (float)check_rand(-720, 720);
        float x = (float)check_rand(-3, 3), y = (float)check_rand(-3, 3),
              z = (float)check_rand(-3, 3);
        if (t % 7 == 1) x = 0.0f;
        if (t % 7 == 2) y = z = 0.0f;
        if (t % 7 == 3) x = z = 0.0f;
        if (t % 7 == 4) x = y = 0.0f;
        if (sqrt((double)x * x + (double)y * y + (double)z * z) < 1e-3)
            continue;
        CHECK(pgl_mat4_rotation(r, ang, x, y, z), "rotation refused axis (%g %g %g)", x, y, z);
        ref_rotation(ref, ang, x, y, z);
        CHECK(max_err(r, ref, 16) < 2e-6, "rotation(%g; %g %g %g) error %g", ang, x, y, z,
              max_err(r, ref, 16));
    }

    /* Coordinate axes: the axis entry stays exactly 1, and the signs follow the axis. */
    CHECK(pgl_mat4_rotation(r, 90.0f, 0.0f, 0.0f, 2.0f) && M(r, 2, 2) == 1.0f &&
              M(r, 1, 0) > 0.99f && M(r, 0, 1) < -0.99f, "z rotation");
    CHECK(pgl_mat4_rotation(r, 90.0f, 0.0f, 0.0f, -1.0f) && M(r, 1, 0) < -0.99f, "-z rotation");
    CHECK(pgl_mat4_rotation(r, 30.0f, 0.0f, 5.0f, 0.0f) && M(r, 1, 1) == 1.0f &&
              M(r, 0, 2) > 0.49f && M(r, 2, 0) < -0.49f, "y rotation");
    CHECK(pgl_mat4_rotation(r, 30.0f, -1.0f, 0.0f, 0.0f) && M(r, 0, 0) == 1.0f &&
              M(r, 2, 1) < -0.49f, "-x rotation");

    /* Zero (or tiny) axis: no rotation at all, matrix untouched. */
    float m[16], before[16];
    rand_mat(m, 3.0);
    memcpy(before, m, sizeof m);
    CHECK(!pgl_mat4_rotation(r, 45.0f, 0.0f, 0.0f, 0.0f), "zero axis accepted");
    CHECK(!pgl_mat4_rotation(r, 45.0f, 5e-5f, 5e-5f, 0.0f), "tiny axis accepted");
    pgl_mat4_rotate(m, 45.0f, 0.0f, 0.0f, 0.0f);
    CHECK(memcmp(m, before, sizeof m) == 0, "rotate about a zero axis changed the matrix");

    /* Angle 0 is skipped, even when the matrix holds an infinity (Inf * 0 = NaN). */
    m[3] = INFINITY;
    memcpy(before, m, sizeof m);
    pgl_mat4_rotate(m, 0.0f, 1.0f, 1.0f, 0.0f);
    CHECK(memcmp(m, before, sizeof m) == 0, "rotate by 0 changed the matrix");

    /* rotate == m * rotation */
    rand_mat(m, 3.0);
    float p[16];
    pgl_mat4_rotation(r, 33.0f, 1.0f, 2.0f, 3.0f);
    pgl_mat4_multiply(p, m, r);
    pgl_mat4_rotate(m, 33.0f, 1.0f, 2.0f, 3.0f);
    CHECK(memcmp(m, p, sizeof m) == 0, "rotate != m * R");
}

static void test_frustum_ortho(void)
{
    for (int t = 0; t < 200; t++) {
        const double l = check_rand(-5, -0.1), r = check_rand(0.1, 5);
        const double b = check_rand(-5, -0.1), tp = check_rand(0.1, 5);
        const double n = check_rand(0.01, 2), f = n + check_rand(0.1, 100);
        float m[16];
        double ref[16] = { 0 };

        pgl_mat4_frustum(m, (float)l, (float)r, (float)b, (float)tp, (float)n, (float)f);
        M(ref, 0, 0) = 2 * n / (r - l);
        M(ref, 0, 2) = (r + l) / (r - l);
        M(ref, 1, 1) = 2 * n / (tp - b);
        M(ref, 1, 2) = (tp + b) / (tp - b);
        M(ref, 2, 2) = -(f + n) / (f - n);
        M(ref, 2, 3) = -2 * f * n / (f - n);
        M(ref, 3, 2) = -1;
        CHECK(max_err(m, ref, 16) < 1e-5, "frustum error %g", max_err(m, ref, 16));

        memset(ref, 0, sizeof ref);
        pgl_mat4_ortho(m, (float)l, (float)r, (float)b, (float)tp, (float)-n, (float)f);
        M(ref, 0, 0) = 2 / (r - l);
        M(ref, 0, 3) = -(r + l) / (r - l);
        M(ref, 1, 1) = 2 / (tp - b);
        M(ref, 1, 3) = -(tp + b) / (tp - b);
        M(ref, 2, 2) = -2 / (f + n);
        M(ref, 2, 3) = -(f - n) / (f + n);
        M(ref, 3, 3) = 1;
        CHECK(max_err(m, ref, 16) < 1e-5, "ortho error %g", max_err(m, ref, 16));
    }

    /* Exactly representable cases: glFrustum(-1, 1, -1, 1, 1, 3), glOrtho(0, 4, 0, 2, -1, 1). */
    float m[16];
    const float fr[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0 };
    pgl_mat4_frustum(m, -1, 1, -1, 1, 1, 3);
    CHECK(memcmp(m, fr, sizeof m) == 0, "frustum(-1,1,-1,1,1,3) not exact");
    const float or[16] = { 0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, -1, -1, 0, 1 };
    pgl_mat4_ortho(m, 0, 4, 0, 2, -1, 1);
    for (int i = 0; i < 16; i++)    /* == so that -0 (from -(f + n)) matches 0 */
        CHECK(m[i] == or[i], "ortho(0,4,0,2,-1,1)[%d] = %g", i, m[i]);

    /* The near plane maps to z_ndc = -1, the far one to +1. */
    float v[4] = { 0, 0, -1, 1 }, o[4];
    pgl_mat4_frustum(m, -1, 1, -1, 1, 1, 3);
    pgl_mat4_transform(o, m, v);
    CHECK(o[2] / o[3] == -1.0f, "near plane maps to %g", o[2] / o[3]);
    v[2] = -3;
    pgl_mat4_transform(o, m, v);
    CHECK(fabsf(o[2] / o[3] - 1.0f) < 1e-6f, "far plane maps to %g", o[2] / o[3]);
}

static void check_inverse(const float m[16], double tol, const char *what)
{
    float inv[16], p[16];
    double ref[16], id[16];

    CHECK(pgl_mat4_invert(inv, m), "%s: invert failed", what);
    ref_mul(ref, m, inv);
    for (int i = 0; i < 16; i++)
        id[i] = (i % 5 == 0) ? 1.0 : 0.0;
    pgl_mat4_multiply(p, m, inv);
    double e = 0.0;
    for (int i = 0; i < 16; i++)
        e = fmax(e, fabs(ref[i] - id[i]));
    CHECK(e < tol, "%s: m * inv differs from I by %g", what, e);
    ref_mul(ref, inv, m);
    e = 0.0;
    for (int i = 0; i < 16; i++)
        e = fmax(e, fabs(ref[i] - id[i]));
    CHECK(e < tol, "%s: inv * m differs from I by %g", what, e);
}

static void test_invert(void)
{
    for (int t = 0; t < 200; t++) {
        float m[16], r[16], f[16];

        /* affine: rotation, non-uniform scale, translation */
        pgl_mat4_identity(m);
        pgl_mat4_translate(m, (float)check_rand(-10, 10), (float)check_rand(-10, 10),
                           (float)check_rand(-10, 10));
        pgl_mat4_rotate(m, (float)check_rand(-180, 180), (float)check_rand(-1, 1),
                        (float)check_rand(-1, 1), (float)check_rand(-1, 1));
        pgl_mat4_scale(m, (float)check_rand(0.2, 3), (float)check_rand(0.2, 3),
                       (float)check_rand(0.2, 3));
        check_inverse(m, 1e-4, "affine");

        /* scale and translation only */
        pgl_mat4_identity(m);
        pgl_mat4_translate(m, (float)check_rand(-10, 10), 2.0f, -3.0f);
        pgl_mat4_scale(m, (float)check_rand(0.2, 3), (float)check_rand(-3, -0.2), 0.5f);
        check_inverse(m, 1e-5, "no rotation");

        /* projective: frustum * modelview */
        pgl_mat4_frustum(f, -1, 1, -0.75f, 0.75f, 1, 50);
        pgl_mat4_rotation(r, (float)check_rand(-180, 180), 1, 2, 3);
        pgl_mat4_multiply(m, f, r);
        check_inverse(m, 1e-4, "projective");

        /* general random (well conditioned enough with a dominant diagonal) */
        rand_mat(m, 1.0);
        for (int i = 0; i < 4; i++)
            M(m, i, i) += 4.0f;
        check_inverse(m, 1e-5, "general");
    }

    float m[16] = { 0 }, inv[16], id[16];
    pgl_mat4_identity(id);
    CHECK(!pgl_mat4_invert(inv, m) && memcmp(inv, id, sizeof id) == 0, "zero matrix");
    pgl_mat4_identity(m);
    pgl_mat4_scale(m, 1.0f, 0.0f, 1.0f);
    CHECK(!pgl_mat4_invert(inv, m) && memcmp(inv, id, sizeof id) == 0, "zero scale");
    pgl_mat4_identity(m);
    M(m, 0, 1) = 1.0f;
    M(m, 1, 0) = 1.0f;
    M(m, 0, 0) = 1.0f;
    M(m, 1, 1) = 1.0f; /* rank 3, affine */
    CHECK(!pgl_mat4_invert(inv, m), "rank-deficient affine matrix inverted");
    rand_mat(m, 1.0);
    for (int r = 0; r < 4; r++)
        M(m, r, 3) = M(m, r, 1) * 2.0f; /* column 3 = 2 column 1, projective */
    M(m, 3, 0) = 0.5f;
    CHECK(!pgl_mat4_invert(inv, m) || fabsf(inv[0]) > 1e5f,
          "singular general matrix gave a modest inverse");
    pgl_mat4_identity(m);
    m[5] = NAN;
    CHECK(!pgl_mat4_invert(inv, m) && memcmp(inv, id, sizeof id) == 0, "NaN matrix");

    /* the inverse may be written over the input */
    pgl_mat4_frustum(m, -1, 1, -1, 1, 1, 10);
    float copy[16];
    pgl_mat4_invert(copy, m);
    pgl_mat4_invert(m, m);
    CHECK(memcmp(copy, m, sizeof m) == 0, "in-place inverse differs");
}

static void test_transform_normal(void)
{
    for (int t = 0; t < 100; t++) {
        float m[16], v[4], o[4], n[9];
        double ref[4];

        rand_mat(m, 5.0);
        for (int i = 0; i < 4; i++)
            v[i] = (float)check_rand(-5, 5);
        for (int r = 0; r < 4; r++) {
            ref[r] = 0.0;
            for (int c = 0; c < 4; c++)
                ref[r] += (double)M(m, r, c) * v[c];
        }
        pgl_mat4_transform(o, m, v);
        CHECK(max_err(o, ref, 4) < 1e-5, "transform error %g", max_err(o, ref, 4));
        float w[4];
        memcpy(w, v, sizeof w);
        pgl_mat4_transform(w, m, w);
        CHECK(memcmp(w, o, sizeof w) == 0, "in-place transform differs");

        /* normal matrix of an affine map keeps normals perpendicular to mapped tangents */
        pgl_mat4_identity(m);
        pgl_mat4_rotate(m, (float)check_rand(-180, 180), 1.0f, (float)check_rand(-1, 1), 0.5f);
        pgl_mat4_scale(m, (float)check_rand(0.2, 3), (float)check_rand(0.2, 3),
                       (float)check_rand(0.2, 3));
        pgl_mat4_translate(m, 3, 4, 5);
        CHECK(pgl_mat4_normal_matrix(n, m), "normal matrix failed");
        const double nrm[3] = { 0.0, 0.0, 1.0 }, tan[3] = { 1.0, 2.0, 0.0 };
        double tn[3], tt[3];
        for (int r = 0; r < 3; r++) {
            tn[r] = tt[r] = 0.0;
            for (int c = 0; c < 3; c++) {
                tn[r] += (double)n[c * 3 + r] * nrm[c];
                tt[r] += (double)M(m, r, c) * tan[c];
            }
        }
        const double dot = tn[0] * tt[0] + tn[1] * tt[1] + tn[2] * tt[2];
        const double scale = sqrt(tn[0] * tn[0] + tn[1] * tn[1] + tn[2] * tn[2]) *
                             sqrt(tt[0] * tt[0] + tt[1] * tt[1] + tt[2] * tt[2]);
        CHECK(fabs(dot) < 1e-5 * scale, "transformed normal not perpendicular: %g", dot / scale);
    }
    float m[16] = { 0 }, n[9];
    CHECK(!pgl_mat4_normal_matrix(n, m) && n[0] == 1 && n[4] == 1 && n[8] == 1 && n[1] == 0,
          "singular modelview: normal matrix should be the identity");
}

int main(void)
{
    test_identity_multiply();
    test_translate_scale();
    test_rotate();
    test_frustum_ortho();
    test_invert();
    test_transform_normal();
    return check_result("test_matrix");
}
