/* 4x4 float matrices: the arithmetic behind glRotate, glTranslate, glScale,
 * glFrustum, glOrtho, glMultMatrix and the inverse used for normals and clip planes.
 *
 * Column-major, M(r, c) = m[c * 4 + r] (see matrix.h). Bit-exactness against Mesa is
 * the point of most details here: sums run left to right over the inner index, rotation
 * takes its sine and cosine in single precision of a double-precision radian angle, and
 * rotations about a coordinate axis skip the general formula (whose (1 - c) + c need not
 * round back to 1). Build with floating-point contraction off (ISO C mode does this with
 * GCC) so that no fused multiply-add changes a rounding. */
#include "math/matrix.h"

#include <math.h>
#include <string.h>

#define M(m, r, c) ((m)[(c) * 4 + (r)])

static const float identity[16] = {
    1.0f, 0.0f, 0.0f, 0.0f,
    0.0f, 1.0f, 0.0f, 0.0f,
    0.0f, 0.0f, 1.0f, 0.0f,
    0.0f, 0.0f, 0.0f, 1.0f,
};

void pgl_mat4_identity(float m[16])
{
    memcpy(m, identity, sizeof identity);
}

void pgl_mat4_multiply(float out[16], const float a[16], const float b[16])
{
    float p[16];

    for (int r = 0; r < 4; r++) {
        const float a0 = M(a, r, 0), a1 = M(a, r, 1), a2 = M(a, r, 2), a3 = M(a, r, 3);
        for (int c = 0; c < 4; c++)
            M(p, r, c) = a0 * M(b, 0, c) + a1 * M(b, 1, c) + a2 * M(b, 2, c) + a3 * M(b, 3, c);
    }
    memcpy(out, p, sizeof p);
}

/* In place rather than through a full product: the translation column is the only one
 * that changes, and this is the order of operations the reference uses. */
void pgl_mat4_translate(float m[16], float x, float y, float z)
{
    for (int r = 0; r < 4; r++)
        M(m, r, 3) = M(m, r, 0) * x + M(m, r, 1) * y + M(m, r, 2) * z + M(m, r, 3);
}

void pgl_mat4_scale(float m[16], float x, float y, float z)
{
    for (int r = 0; r < 4; r++) {
        M(m, r, 0) *= x;
        M(m, r, 1) *= y;
        M(m, r, 2) *= z;
    }
}

bool pgl_mat4_rotation(float out[16], float angle, float x, float y, float z)
{
    /* The radian angle is formed in double, then rounded once to float for sinf/cosf. */
    const double rad = angle * 3.14159265358979323846 / 180.0;
    const float s = sinf((float)rad);
    const float c = cosf((float)rad);
    float r[16];

    memcpy(r, identity, sizeof identity);

    /* Rotation about a single coordinate axis: only the sign of that component
     * matters, and the untouched diagonal entry stays exactly 1. */
    if (x == 0.0f && y == 0.0f && z != 0.0f) {
        const float sz = z < 0.0f ? -s : s;
        M(r, 0, 0) = c;  M(r, 0, 1) = -sz;
        M(r, 1, 0) = sz; M(r, 1, 1) = c;
    } else if (x == 0.0f && z == 0.0f && y != 0.0f) {
        const float sy = y < 0.0f ? -s : s;
        M(r, 0, 0) = c;   M(r, 0, 2) = sy;
        M(r, 2, 0) = -sy; M(r, 2, 2) = c;
    } else if (y == 0.0f && z == 0.0f && x != 0.0f) {
        const float sx = x < 0.0f ? -s : s;
        M(r, 1, 1) = c;  M(r, 1, 2) = -sx;
        M(r, 2, 1) = sx; M(r, 2, 2) = c;
    } else {
        const float len = sqrtf(x * x + y * y + z * z);
        /* Also catches the all-zero axis; a NaN axis falls through and yields NaNs. */
        if (len <= 1.0e-4f)
            return false;
        x /= len;
        y /= len;
        z /= len;
        const float k = 1.0f - c;   /* GL 1.1's (1 - cos) */
        const float xx = x * x, yy = y * y, zz = z * z;
        const float xy = x * y, yz = y * z, zx = z * x;
        const float xs = x * s, ys = y * s, zs = z * s;
        M(r, 0, 0) = k * xx + c;  M(r, 0, 1) = k * xy - zs; M(r, 0, 2) = k * zx + ys;
        M(r, 1, 0) = k * xy + zs; M(r, 1, 1) = k * yy + c;  M(r, 1, 2) = k * yz - xs;
        M(r, 2, 0) = k * zx - ys; M(r, 2, 1) = k * yz + xs; M(r, 2, 2) = k * zz + c;
    }
    memcpy(out, r, sizeof r);
    return true;
}

void pgl_mat4_rotate(float m[16], float angle, float x, float y, float z)
{
    float r[16];

    /* A zero angle leaves the matrix alone (the reference skips it at its API edge), so
     * that no rounding, signed zero or Inf * 0 creeps in through an identity product. */
    if (angle != 0.0f && pgl_mat4_rotation(r, angle, x, y, z))
        pgl_mat4_multiply(m, m, r);
}

void pgl_mat4_frustum(float out[16], float left, float right, float bottom, float top,
                      float znear, float zfar)
{
    memset(out, 0, 16 * sizeof out[0]);
    M(out, 0, 0) = (2.0f * znear) / (right - left);
    M(out, 0, 2) = (right + left) / (right - left);
    M(out, 1, 1) = (2.0f * znear) / (top - bottom);
    M(out, 1, 2) = (top + bottom) / (top - bottom);
    M(out, 2, 2) = -(zfar + znear) / (zfar - znear);
    M(out, 2, 3) = -(2.0f * zfar * znear) / (zfar - znear);
    M(out, 3, 2) = -1.0f;
}

void pgl_mat4_ortho(float out[16], float left, float right, float bottom, float top,
                    float znear, float zfar)
{
    memcpy(out, identity, sizeof identity);
    M(out, 0, 0) = 2.0f / (right - left);
    M(out, 0, 3) = -(right + left) / (right - left);
    M(out, 1, 1) = 2.0f / (top - bottom);
    M(out, 1, 3) = -(top + bottom) / (top - bottom);
    M(out, 2, 2) = -2.0f / (zfar - znear);
    M(out, 2, 3) = -(zfar + znear) / (zfar - znear);
}

static bool is_affine(const float m[16])
{
    return M(m, 3, 0) == 0.0f && M(m, 3, 1) == 0.0f && M(m, 3, 2) == 0.0f &&
           M(m, 3, 3) == 1.0f;
}

/* Scale and translation only (glScale/glTranslate stacks, 2D ortho setups): the inverse
 * is exact reciprocals, as in the reference. */
static bool invert_no_rotation(float out[16], const float m[16])
{
    if (M(m, 0, 0) == 0.0f || M(m, 1, 1) == 0.0f || M(m, 2, 2) == 0.0f)
        return false;
    float inv[16];
    memcpy(inv, identity, sizeof identity);
    for (int i = 0; i < 3; i++) {
        M(inv, i, i) = 1.0f / M(m, i, i);
        M(inv, i, 3) = -(M(m, i, 3) * M(inv, i, i));
    }
    memcpy(out, inv, sizeof inv);
    return true;
}

/* Affine: invert the 3x3 block by cofactors, then carry the translation through it.
 * The determinant sums positive and negative terms apart, which loses less to
 * cancellation; a determinant below 1e-25 counts as singular (the reference's limit). */
static bool invert_affine(float out[16], const float m[16])
{
    const float terms[6] = {
        M(m, 0, 0) * M(m, 1, 1) * M(m, 2, 2),
        M(m, 1, 0) * M(m, 2, 1) * M(m, 0, 2),
        M(m, 2, 0) * M(m, 0, 1) * M(m, 1, 2),
        -M(m, 2, 0) * M(m, 1, 1) * M(m, 0, 2),
        -M(m, 1, 0) * M(m, 0, 1) * M(m, 2, 2),
        -M(m, 0, 0) * M(m, 2, 1) * M(m, 1, 2),
    };
    float pos = 0.0f, neg = 0.0f;
    for (int i = 0; i < 6; i++) {
        if (terms[i] >= 0.0f)
            pos += terms[i];
        else
            neg += terms[i];
    }
    float det = pos + neg;
    if (!(fabsf(det) >= 1e-25f))    /* also rejects a NaN determinant */
        return false;
    det = 1.0f / det;

    float inv[16];
    memcpy(inv, identity, sizeof identity);
    M(inv, 0, 0) =  (M(m, 1, 1) * M(m, 2, 2) - M(m, 2, 1) * M(m, 1, 2)) * det;
    M(inv, 0, 1) = -(M(m, 0, 1) * M(m, 2, 2) - M(m, 2, 1) * M(m, 0, 2)) * det;
    M(inv, 0, 2) =  (M(m, 0, 1) * M(m, 1, 2) - M(m, 1, 1) * M(m, 0, 2)) * det;
    M(inv, 1, 0) = -(M(m, 1, 0) * M(m, 2, 2) - M(m, 2, 0) * M(m, 1, 2)) * det;
    M(inv, 1, 1) =  (M(m, 0, 0) * M(m, 2, 2) - M(m, 2, 0) * M(m, 0, 2)) * det;
    M(inv, 1, 2) = -(M(m, 0, 0) * M(m, 1, 2) - M(m, 1, 0) * M(m, 0, 2)) * det;
    M(inv, 2, 0) =  (M(m, 1, 0) * M(m, 2, 1) - M(m, 2, 0) * M(m, 1, 1)) * det;
    M(inv, 2, 1) = -(M(m, 0, 0) * M(m, 2, 1) - M(m, 2, 0) * M(m, 0, 1)) * det;
    M(inv, 2, 2) =  (M(m, 0, 0) * M(m, 1, 1) - M(m, 1, 0) * M(m, 0, 1)) * det;
    for (int r = 0; r < 3; r++)
        M(inv, r, 3) = -(M(m, 0, 3) * M(inv, r, 0) + M(m, 1, 3) * M(inv, r, 1) +
                         M(m, 2, 3) * M(inv, r, 2));
    memcpy(out, inv, sizeof inv);
    return true;
}

/* Anything else (projective matrices): Gauss-Jordan elimination with partial pivoting,
 * carried in double so that only the final rounding to float is lost. */
static bool invert_general(float out[16], const float m[16])
{
    double a[4][8];     /* rows of [m | I] */

    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            a[r][c] = M(m, r, c);
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(a[r][col]) > fabs(a[piv][col]))
                piv = r;
        if (!(a[piv][col] != 0.0))
            return false;
        if (piv != col)
            for (int c = 0; c < 8; c++) {
                const double t = a[col][c];
                a[col][c] = a[piv][c];
                a[piv][c] = t;
            }
        const double scale = 1.0 / a[col][col];
        for (int c = 0; c < 8; c++)
            a[col][c] *= scale;
        for (int r = 0; r < 4; r++) {
            if (r == col || a[r][col] == 0.0)
                continue;
            const double f = a[r][col];
            for (int c = 0; c < 8; c++)
                a[r][c] -= f * a[col][c];
        }
    }
    float inv[16];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            M(inv, r, c) = (float)a[r][c + 4];
            if (!isfinite(M(inv, r, c)))
                return false;
        }
    memcpy(out, inv, sizeof inv);
    return true;
}

bool pgl_mat4_invert(float out[16], const float m[16])
{
    bool ok;

    for (int i = 0; i < 16; i++)
        if (!isfinite(m[i])) {
            pgl_mat4_identity(out);
            return false;
        }
    if (!is_affine(m))
        ok = invert_general(out, m);
    else if (M(m, 1, 0) == 0.0f && M(m, 2, 0) == 0.0f && M(m, 0, 1) == 0.0f &&
             M(m, 2, 1) == 0.0f && M(m, 0, 2) == 0.0f && M(m, 1, 2) == 0.0f)
        ok = invert_no_rotation(out, m);
    else
        ok = invert_affine(out, m);
    if (!ok)
        pgl_mat4_identity(out);
    return ok;
}

void pgl_mat4_transform(float out[4], const float m[16], const float v[4])
{
    const float x = v[0], y = v[1], z = v[2], w = v[3];

    for (int r = 0; r < 4; r++)
        out[r] = M(m, r, 0) * x + M(m, r, 1) * y + M(m, r, 2) * z + M(m, r, 3) * w;
}

bool pgl_mat4_normal_matrix(float n[9], const float m[16])
{
    float inv[16];
    const bool ok = pgl_mat4_invert(inv, m);

    /* N(r, c) = inv(c, r) */
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            n[c * 3 + r] = M(inv, c, r);
    return ok;
}
