/* Bezier curves and surfaces by de Casteljau's construction (see eval.h).
 *
 * Each level replaces neighbouring points by their affine combination (1 - t) a + t b;
 * after order - 1 levels one point is left, the curve's value. The two points of the
 * last level give the derivative: (order - 1) (b - a). Only affine combinations of the
 * control points are formed, so the result stays within their convex hull whatever
 * the order, which the power basis would not promise in floating point.
 *
 * Workload: one call per evaluated vertex and map, at record time, on every rank of a
 * replicated stream. */
#include "geometry/eval.h"

#include <string.h>

#include "context/eval_maps.h"

#define MAX_COMPONENTS 4

/* de Casteljau over order points of k doubles in work (destroyed). */
static void casteljau(double (*work)[MAX_COMPONENTS], int order, int k, double t,
                      double *out, double *derivative)
{
    const double s = 1.0 - t;
    for (int level = order - 1; level >= 1; level--) {
        if (level == 1 && derivative)
            for (int c = 0; c < k; c++)
                derivative[c] = (double)(order - 1) * (work[1][c] - work[0][c]);
        for (int i = 0; i < level; i++)
            for (int c = 0; c < k; c++)
                work[i][c] = s * work[i][c] + t * work[i + 1][c];
    }
    if (order == 1 && derivative)
        for (int c = 0; c < k; c++)
            derivative[c] = 0.0;
    memcpy(out, work[0], (size_t)k * sizeof *out);
}

void pgl_eval_curve(const float *points, int order, int k, double t, double *out,
                    double *derivative)
{
    double work[PGL_MAX_EVAL_ORDER][MAX_COMPONENTS];
    for (int i = 0; i < order; i++)
        for (int c = 0; c < k; c++)
            work[i][c] = points[i * k + c];
    casteljau(work, order, k, t, out, derivative);
}

void pgl_eval_surface(const float *points, int uorder, int vorder, int k, double s,
                      double t, double *out, double *du, double *dv)
{
    /* Each row of constant i is a curve in t: its value and t-derivative at t are the
     * control points of the curves in s that give the value (and du) and dv. */
    double rows[PGL_MAX_EVAL_ORDER][MAX_COMPONENTS];
    double row_dv[PGL_MAX_EVAL_ORDER][MAX_COMPONENTS];
    for (int i = 0; i < uorder; i++)
        pgl_eval_curve(points + (size_t)i * (size_t)vorder * (size_t)k, vorder, k, t, rows[i],
                       dv ? row_dv[i] : NULL);
    casteljau(rows, uorder, k, s, out, du);
    if (dv)
        casteljau(row_dv, uorder, k, s, dv, NULL);
}
