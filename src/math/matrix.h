/* 4x4 float matrices as GL 1.1 stores them.
 *
 * Conventions: column-major, element (row r, column c) is m[c * 4 + r]; vectors are
 * columns and transform as v' = M v; "a * b" applies b first. Everything is float,
 * like the GL matrix stacks of the reference implementation (Mesa), and each function
 * evaluates its sums in the same order Mesa does, so that the matrices a program builds
 * with glRotate/glTranslate/glFrustum... come out bit-identical. Callers convert
 * double arguments (glFrustumd, glOrtho, glRotated...) to float before calling, as Mesa
 * does.
 *
 * Workload: a few calls per state change, never per vertex except pgl_mat4_transform.
 * Pure functions: no GL state, no allocation; every output may alias an input. */
#ifndef PGL_MATH_MATRIX_H
#define PGL_MATH_MATRIX_H

#include <stdbool.h>

/* m = I */
void pgl_mat4_identity(float m[16]);

/* out = a * b. out may be a or b. */
void pgl_mat4_multiply(float out[16], const float a[16], const float b[16]);

/* m = m * T(x, y, z): glTranslate. */
void pgl_mat4_translate(float m[16], float x, float y, float z);

/* m = m * S(x, y, z): glScale. */
void pgl_mat4_scale(float m[16], float x, float y, float z);

/* out = R(angle, axis), the glRotate matrix (angle in degrees, axis normalized here).
 * Returns false, leaving out untouched, when the axis is too short to normalize
 * (|axis| <= 1e-4): glRotate then leaves the current matrix unchanged, as Mesa does. */
bool pgl_mat4_rotation(float out[16], float angle, float x, float y, float z);

/* m = m * R(angle, axis): glRotate; a no-op for angle 0 and for a near-zero axis. */
void pgl_mat4_rotate(float m[16], float angle, float x, float y, float z);

/* out = the glFrustum / glOrtho matrix of GL 1.1 section 2.10.2. The caller has already
 * rejected invalid arguments (GL_INVALID_VALUE) and multiplies the result onto the
 * current matrix. */
void pgl_mat4_frustum(float out[16], float left, float right, float bottom, float top,
                      float znear, float zfar);
void pgl_mat4_ortho(float out[16], float left, float right, float bottom, float top,
                    float znear, float zfar);

/* out = m^-1. Returns false when m is singular (or not finite); out is then the
 * identity, which is what Mesa uses in place of the inverse of a singular matrix. */
bool pgl_mat4_invert(float out[16], const float m[16]);

/* out = m v. out may be v. */
void pgl_mat4_transform(float out[4], const float m[16], const float v[4]);

/* The normal matrix: n = transpose of the upper-left 3x3 block of m^-1, column-major
 * 3x3 (n[c * 3 + r]), so that a normal transforms as n' = N n (GL 1.1 section 2.10.3).
 * Returns false when m is singular; n is then the identity. */
bool pgl_mat4_normal_matrix(float n[9], const float m[16]);

#endif
