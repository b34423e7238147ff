/* Evaluation (GL 1.1 section 5.1): glEvalCoord1/2{f,d}[v], glEvalPoint1/2,
 * glEvalMesh1/2, glMapGrid1/2{f,d}.
 *
 * Evaluation happens when the call is recorded (immediately, or when a list holding
 * it runs, with the maps current then): each evaluated vertex goes into the glBegin/
 * glEnd being specified like a glVertex, carrying the evaluated colour, normal and
 * texture coordinates of the enabled maps and the current values of the others. As
 * the specification says (and Mesa 22 does), evaluation changes no current value. Of
 * the vertex maps the 4-component one wins when both are enabled, of the texture maps
 * the one of most components; without an enabled vertex map nothing happens. The
 * colour index map is evaluated by nobody: an RGBA context's vertices carry no index.
 * GL_AUTO_NORMAL with a 2D vertex map gives the normal (dp/du x dp/dv) / |...|, with
 * p = (x, y, z) / w for GL_MAP2_VERTEX_4, the derivatives taken with respect to the
 * map's own parameters u' = (u - u1) / (u2 - u1) and v' (equation 5.1's p is a Bernstein
 * polynomial in u'), as Mesa 22 takes them: a domain given from high to low does not turn
 * the normal over. It overrides GL_MAP2_NORMAL. A zero cross product stays zero.
 *
 * glEvalMesh: grid point i is u1 + i (u2 - u1) / n in float. GL_LINE and GL_POINT are
 * the line strips and points of the specification; GL_FILL is its quad strips, except
 * that when both faces are filled and smooth shaded each strip is sent as the triangle
 * strip of the same vertices in the same order: the same surface, split along the
 * diagonal Mesa 22's picture shows (GL leaves a quad's split open). Outlined or flat
 * shaded, the quads' edges and provoking vertices are the specification's, where Mesa's
 * triangle strips differ (docs/differences.md). A mesh of more than PGL_EVAL_MESH_MAX
 * (2^26) vertices is GL_OUT_OF_MEMORY and draws nothing.
 *
 * Display lists: glEvalCoord, glEvalPoint, glEvalMesh and glMapGrid are compiled as
 * they are called; glEvalMesh's mode and glMapGrid's segment counts are checked then.
 *
 * Workload: one de Casteljau evaluation per enabled map per vertex, at record time. */
#include <GL/gl.h>

#include <math.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "context/eval_maps.h"
#include "geometry/eval.h"
#include "pgl_visibility.h"

#define PGL_EVAL_MESH_MAX ((long long)1 << 26)

/* The enabled target of enables among first ... last preferring the last, or -1. */
static int highest_enabled(unsigned enables, int first, int last)
{
    for (int t = last; t >= first; t--)
        if (enables & (1u << t))
            return t;
    return -1;
}

/* Map m of target t at (u, v) (v ignored for one dimension) into out[0 .. k-1]. */
static void evaluate(const pgl_eval_map *m, int t, int dims, double u, double v, double *out,
                     double *du, double *dv)
{
    const double s = (u - m->u1) / ((double)m->u2 - m->u1);
    const int k = pgl_eval_components(t);
    if (dims == 1) {
        pgl_eval_curve(pgl_eval_points(m, t), m->uorder, k, s, out, NULL);
        return;
    }
    const double tt = (v - m->v1) / ((double)m->v2 - m->v1);
    pgl_eval_surface(pgl_eval_points(m, t), m->uorder, m->vorder, k, s, tt, out, du, dv);
}

/* The normalised cross product of the position's partial derivatives. */
static void auto_normal(const double p[4], int k, const double du[4], const double dv[4],
                        float normal[3])
{
    double a[3], b[3];
    for (int c = 0; c < 3; c++) {
        a[c] = du[c];
        b[c] = dv[c];
        /* d(x / w) is (dx w - x dw) / w^2; the positive 1 / w^2 does not turn it. */
        if (k == 4 && p[3] != 0.0) {
            a[c] = du[c] * p[3] - p[c] * du[3];
            b[c] = dv[c] * p[3] - p[c] * dv[3];
        }
    }
    const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                         a[0] * b[1] - a[1] * b[0]};
    const double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int c = 0; c < 3; c++)
        normal[c] = (float)(len > 0.0 ? n[c] / len : n[c]);
}

/* glEvalCoord1 (dims 1) or 2 at (u, v): one vertex into the open primitive. */
static void eval_coord(pgl_context *ctx, int dims, double u, double v)
{
    const pgl_eval_state *e = &ctx->gl.eval;
    const unsigned enables = dims == 1 ? e->map1 : e->map2;
    const pgl_eval_map *maps = dims == 1 ? ctx->eval_maps.map1 : ctx->eval_maps.map2;
    const int vt = highest_enabled(enables, PGL_EVAL_VERTEX_3, PGL_EVAL_VERTEX_4);
    if (vt < 0 || ctx->begin_mode == PGL_NO_PRIMITIVE)
        return;
    pgl_rvertex *out = pgl_begin_next_vertex(ctx);
    if (!out) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the vertices of this glBegin/glEnd");
        return;
    }
    if (out == &ctx->begin_discard)
        return; /* another rank's to draw */
    const pgl_current_state *cur = &ctx->gl.current;
    double value[4], du[4], dv[4];
    const int want_normal = dims == 2 && e->auto_normal;
    evaluate(&maps[vt], vt, dims, u, v, value, want_normal ? du : NULL,
             want_normal ? dv : NULL);
    for (int c = 0; c < 3; c++)
        out->obj[c] = (float)value[c];
    out->obj[3] = vt == PGL_EVAL_VERTEX_4 ? (float)value[3] : 1.0f;

    double a[4];
    for (int c = 0; c < 4; c++)
        out->color[c] = cur->color[c];
    if (enables & (1u << PGL_EVAL_COLOR_4)) {
        evaluate(&maps[PGL_EVAL_COLOR_4], PGL_EVAL_COLOR_4, dims, u, v, a, NULL, NULL);
        for (int c = 0; c < 4; c++)
            out->color[c] = (float)a[c];
    }
    for (int c = 0; c < 3; c++)
        out->normal[c] = cur->normal[c];
    if (want_normal) {
        auto_normal(value, pgl_eval_components(vt), du, dv, out->normal);
    } else if (enables & (1u << PGL_EVAL_NORMAL)) {
        evaluate(&maps[PGL_EVAL_NORMAL], PGL_EVAL_NORMAL, dims, u, v, a, NULL, NULL);
        for (int c = 0; c < 3; c++)
            out->normal[c] = (float)a[c];
    }
    for (int c = 0; c < 4; c++)
        out->texcoord[c] = cur->texcoord[c];
    const int tt = highest_enabled(enables, PGL_EVAL_TEXTURE_COORD_1, PGL_EVAL_TEXTURE_COORD_4);
    if (tt >= 0) {
        evaluate(&maps[tt], tt, dims, u, v, a, NULL, NULL);
        const int k = pgl_eval_components(tt);
        for (int c = 0; c < 4; c++)
            out->texcoord[c] = c < k ? (float)a[c] : (c == 3 ? 1.0f : 0.0f);
    }
    out->edge = cur->edge_flag;
    out->material = (uint16_t)ctx->begin_material_count;
}

/* Grid point i of one dimension, as the specification's i (u2 - u1) / n + u1. */
static float grid_point(GLint i, GLint n, float u1, float u2)
{
    return (float)i * ((u2 - u1) / (float)n) + u1;
}

static float grid1(const pgl_context *ctx, GLint i)
{
    const pgl_eval_state *e = &ctx->gl.eval;
    return grid_point(i, e->grid1_n, e->grid1_u[0], e->grid1_u[1]);
}

static void grid2(const pgl_context *ctx, GLint i, GLint j, float *u, float *v)
{
    const pgl_eval_state *e = &ctx->gl.eval;
    *u = grid_point(i, e->grid2_n[0], e->grid2_domain[0], e->grid2_domain[1]);
    *v = grid_point(j, e->grid2_n[1], e->grid2_domain[2], e->grid2_domain[3]);
}

static void eval_point2(pgl_context *ctx, GLint i, GLint j)
{
    float u, v;
    grid2(ctx, i, j, &u, &v);
    eval_coord(ctx, 2, u, v);
}

/* ---- State ops (api/entries.def) ---- */

void pgl_apply_eval_coord1(pgl_context *ctx, const pgl_list_arg *a)
{
    eval_coord(ctx, 1, a[0].f, 0.0);
}

void pgl_apply_eval_coord2(pgl_context *ctx, const pgl_list_arg *a)
{
    eval_coord(ctx, 2, a[0].f, a[1].f);
}

void pgl_apply_eval_point1(pgl_context *ctx, const pgl_list_arg *a)
{
    eval_coord(ctx, 1, grid1(ctx, a[0].i), 0.0);
}

void pgl_apply_eval_point2(pgl_context *ctx, const pgl_list_arg *a)
{
    eval_point2(ctx, a[0].i, a[1].i);
}

/* glEvalMesh1: mode, i1, i2; glEvalMesh2: mode, i1, i2, j1, j2. */
GLenum pgl_check_eval_mesh1(const pgl_list_arg *a, const char **why)
{
    if (a[0].u != GL_POINT && a[0].u != GL_LINE)
        return pgl_reject(why, GL_INVALID_ENUM, "mode is not GL_POINT or GL_LINE (5.1)");
    return GL_NO_ERROR;
}

GLenum pgl_check_eval_mesh2(const pgl_list_arg *a, const char **why)
{
    if (a[0].u != GL_POINT && a[0].u != GL_LINE && a[0].u != GL_FILL)
        return pgl_reject(why, GL_INVALID_ENUM,
                          "mode is not GL_POINT, GL_LINE or GL_FILL (5.1)");
    return GL_NO_ERROR;
}

static void begin(pgl_context *ctx, GLenum mode)
{
    const pgl_list_arg a[1] = {{.u = mode}};
    pgl_apply_begin(ctx, a);
}

static void end(pgl_context *ctx)
{
    pgl_apply_end(ctx, NULL);
}

/* Whether copies x ni x nj vertices exceed the bound (each count at most 2^32, so the
 * product is formed only once both are known to be small). */
static int too_large(pgl_context *ctx, long long copies, long long ni, long long nj)
{
    if (ni <= PGL_EVAL_MESH_MAX && nj <= PGL_EVAL_MESH_MAX &&
        copies * ni * nj <= PGL_EVAL_MESH_MAX)
        return 0;
    pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                  "the mesh has more vertices than PGL evaluates in one call (2^26)");
    return 1;
}

void pgl_apply_eval_mesh1(pgl_context *ctx, const pgl_list_arg *a)
{
    const GLint i1 = a[1].i, i2 = a[2].i;
    if (i2 < i1 || too_large(ctx, 1, (long long)i2 - i1 + 1, 1))
        return;
    begin(ctx, a[0].u == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
    for (long long i = i1; i <= i2; i++)
        eval_coord(ctx, 1, grid1(ctx, (GLint)i), 0.0);
    end(ctx);
}

void pgl_apply_eval_mesh2(pgl_context *ctx, const pgl_list_arg *a)
{
    const GLint i1 = a[1].i, i2 = a[2].i, j1 = a[3].i, j2 = a[4].i;
    if (i2 < i1 || j2 < j1)
        return;
    const long long ni = (long long)i2 - i1 + 1, nj = (long long)j2 - j1 + 1;
    switch (a[0].u) {
    case GL_POINT:
        if (too_large(ctx, 1, ni, nj))
            return;
        begin(ctx, GL_POINTS);
        for (long long j = j1; j <= j2; j++)
            for (long long i = i1; i <= i2; i++)
                eval_point2(ctx, (GLint)i, (GLint)j);
        end(ctx);
        break;
    case GL_LINE:
        if (too_large(ctx, 2, ni, nj))
            return;
        for (long long j = j1; j <= j2; j++) {
            begin(ctx, GL_LINE_STRIP);
            for (long long i = i1; i <= i2; i++)
                eval_point2(ctx, (GLint)i, (GLint)j);
            end(ctx);
        }
        for (long long i = i1; i <= i2; i++) {
            begin(ctx, GL_LINE_STRIP);
            for (long long j = j1; j <= j2; j++)
                eval_point2(ctx, (GLint)i, (GLint)j);
            end(ctx);
        }
        break;
    default: { /* GL_FILL */
        if (too_large(ctx, 2, ni, nj - 1))
            return;
        const pgl_gl_state *g = &ctx->gl;
        const GLenum strip = g->polygon.mode_front == GL_FILL && g->polygon.mode_back == GL_FILL &&
                                     g->shading.shade_model == GL_SMOOTH
                                 ? GL_TRIANGLE_STRIP
                                 : GL_QUAD_STRIP;
        for (long long j = j1; j < j2; j++) {
            begin(ctx, strip);
            for (long long i = i1; i <= i2; i++) {
                eval_point2(ctx, (GLint)i, (GLint)j);
                eval_point2(ctx, (GLint)i, (GLint)(j + 1));
            }
            end(ctx);
        }
        break;
    }
    }
}

/* glMapGrid1: n, u1, u2; glMapGrid2: un, u1, u2, vn, v1, v2. */
GLenum pgl_check_map_grid1(const pgl_list_arg *a, const char **why)
{
    if (a[0].i <= 0)
        return pgl_reject(why, GL_INVALID_VALUE, "un is not positive (5.1)");
    return GL_NO_ERROR;
}

GLenum pgl_check_map_grid2(const pgl_list_arg *a, const char **why)
{
    if (a[0].i <= 0 || a[3].i <= 0)
        return pgl_reject(why, GL_INVALID_VALUE, "un or vn is not positive (5.1)");
    return GL_NO_ERROR;
}

void pgl_apply_map_grid1(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_eval_state *e = &ctx->gl.eval;
    e->grid1_n = a[0].i;
    e->grid1_u[0] = a[1].f;
    e->grid1_u[1] = a[2].f;
}

void pgl_apply_map_grid2(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_eval_state *e = &ctx->gl.eval;
    e->grid2_n[0] = a[0].i;
    e->grid2_domain[0] = a[1].f;
    e->grid2_domain[1] = a[2].f;
    e->grid2_n[1] = a[3].i;
    e->grid2_domain[2] = a[4].f;
    e->grid2_domain[3] = a[5].f;
}

/* ---- Entry points ---- */

PGL_API void glEvalCoord1f(GLfloat u)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_EVAL_COORD1, PGL_LF(u));
}

PGL_API void glEvalCoord1d(GLdouble u) { glEvalCoord1f((GLfloat)u); }
PGL_API void glEvalCoord1fv(const GLfloat *u) { if (u) glEvalCoord1f(u[0]); }
PGL_API void glEvalCoord1dv(const GLdouble *u) { if (u) glEvalCoord1f((GLfloat)u[0]); }

PGL_API void glEvalCoord2f(GLfloat u, GLfloat v)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_EVAL_COORD2, PGL_LF(u), PGL_LF(v));
}

PGL_API void glEvalCoord2d(GLdouble u, GLdouble v) { glEvalCoord2f((GLfloat)u, (GLfloat)v); }
PGL_API void glEvalCoord2fv(const GLfloat *u) { if (u) glEvalCoord2f(u[0], u[1]); }
PGL_API void glEvalCoord2dv(const GLdouble *u)
{
    if (u)
        glEvalCoord2f((GLfloat)u[0], (GLfloat)u[1]);
}

PGL_API void glEvalPoint1(GLint i)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_EVAL_POINT1, PGL_LI(i));
}

PGL_API void glEvalPoint2(GLint i, GLint j)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_EVAL_POINT2, PGL_LI(i), PGL_LI(j));
}

PGL_API void glEvalMesh1(GLenum mode, GLint i1, GLint i2)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_EVAL_MESH1, PGL_LU(mode), PGL_LI(i1), PGL_LI(i2));
}

PGL_API void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_EVAL_MESH2, PGL_LU(mode), PGL_LI(i1), PGL_LI(i2),
                   PGL_LI(j1), PGL_LI(j2));
}

PGL_API void glMapGrid1f(GLint un, GLfloat u1, GLfloat u2)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_MAP_GRID1, PGL_LI(un), PGL_LF(u1), PGL_LF(u2));
}

PGL_API void glMapGrid1d(GLint un, GLdouble u1, GLdouble u2)
{
    glMapGrid1f(un, (GLfloat)u1, (GLfloat)u2);
}

PGL_API void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_MAP_GRID2, PGL_LI(un), PGL_LF(u1), PGL_LF(u2), PGL_LI(vn),
                   PGL_LF(v1), PGL_LF(v2));
}

PGL_API void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1,
                         GLdouble v2)
{
    glMapGrid2f(un, (GLfloat)u1, (GLfloat)u2, vn, (GLfloat)v1, (GLfloat)v2);
}
