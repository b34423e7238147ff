/* Bezier evaluation for the evaluators (GL 1.1 section 5.1, equations 5.1 to 5.3):
 * pure functions of control points and a parameter, no GL state.
 *
 * Conventions: points are floats packed k components a point (context/eval_maps.h's
 * layout); parameters are already mapped to [0, 1] of the map's domain (t = (u - u1) /
 * (u2 - u1)); results are doubles. The arithmetic is de Casteljau's, in double, so a
 * point on the patch costs O(uorder * vorder^2) operations, at most 30 x 30 points. */
#ifndef PGL_GEOMETRY_EVAL_H
#define PGL_GEOMETRY_EVAL_H

/* The curve of order points (k components each) at t: out[0 .. k-1]; and, when
 * derivative is not NULL, its derivative with respect to t. */
void pgl_eval_curve(const float *points, int order, int k, double t, double *out,
                    double *derivative);

/* The surface of uorder x vorder points (point (i, j) at (i * vorder + j) * k) at
 * (s, t): out[0 .. k-1]; and, when du and dv are not NULL, its partial derivatives with
 * respect to s and t. */
void pgl_eval_surface(const float *points, int uorder, int vorder, int k, double s,
                      double t, double *out, double *du, double *dv);

#endif
