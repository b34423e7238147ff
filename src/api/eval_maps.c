/* Evaluator maps (GL 1.1 section 5.1): glMap1{f,d}, glMap2{f,d}, glGetMap{d,f,i}v, and
 * the maps' storage (context/eval_maps.h).
 *
 * glMap copies the application's points when it is called, packed (stride k), so a
 * program may reuse its array at once and a display list owns its copy: a glMap
 * compiled into a list defines the map again at each glCallList with the points given
 * at compile time. The arguments are checked at the call (Mesa's order of checks: the
 * domain, the order, the points, the target, the strides), and an error found while
 * compiling is generated when the list runs (api/state_ops.h). A NULL points is
 * GL_INVALID_VALUE, as Mesa answers it.
 *
 * Workload: a few glMap calls per program; at most 30 x 30 points of 4 floats each. */
#include <GL/gl.h>

#include <stdlib.h>
#include <string.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "context/eval_maps.h"
#include "math/convert.h"
#include "pgl_visibility.h"

static const int components[PGL_EVAL_TARGETS] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

/* The initial point of each target (table 6.22: the initial current values). */
static const float initial_points[PGL_EVAL_TARGETS][4] = {
    {1.0f, 1.0f, 1.0f, 1.0f}, {1.0f}, {0.0f, 0.0f, 1.0f}, {0.0f}, {0.0f, 0.0f},
    {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 1.0f},
};

int pgl_eval_components(int t)
{
    return components[t];
}

const float *pgl_eval_points(const pgl_eval_map *m, int t)
{
    return m->points ? m->points : initial_points[t];
}

static void map_reset(pgl_eval_map *m)
{
    free(m->points);
    m->points = NULL;
    m->uorder = m->vorder = 1;
    m->u1 = m->v1 = 0.0f;
    m->u2 = m->v2 = 1.0f;
}

void pgl_eval_maps_init(pgl_eval_maps *maps)
{
    memset(maps, 0, sizeof *maps);
    for (int t = 0; t < PGL_EVAL_TARGETS; t++) {
        map_reset(&maps->map1[t]);
        map_reset(&maps->map2[t]);
    }
}

void pgl_eval_maps_free(pgl_eval_maps *maps)
{
    for (int t = 0; t < PGL_EVAL_TARGETS; t++) {
        map_reset(&maps->map1[t]);
        map_reset(&maps->map2[t]);
    }
}

/* The index of target among dims's nine, or -1. */
static int target_index(GLenum target, int dims)
{
    const GLenum first = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
    if (target < first || target >= first + PGL_EVAL_TARGETS)
        return -1;
    return (int)(target - first);
}

/* The map glGetMap names, or NULL. */
static pgl_eval_map *lookup_map(pgl_context *ctx, GLenum target, int *dims, int *t)
{
    if ((*t = target_index(target, 1)) >= 0) {
        *dims = 1;
        return &ctx->eval_maps.map1[*t];
    }
    if ((*t = target_index(target, 2)) >= 0) {
        *dims = 2;
        return &ctx->eval_maps.map2[*t];
    }
    return NULL;
}

/* ---- glMap1, glMap2 ---- */

/* MAP1: target, u1, u2, order, packed points. MAP2: target, u1, u2, uorder, v1, v2,
 * vorder, packed points. The checks ran at the call: the target is known. */
static void define_map(pgl_context *ctx, pgl_eval_map *m, int t, int uorder, int vorder,
                       const float domain[4], const float *packed)
{
    const size_t n = (size_t)uorder * (size_t)vorder * (size_t)pgl_eval_components(t);
    float *points = malloc(n * sizeof *points);
    if (!points) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the map's control points (5.1)");
        return;
    }
    memcpy(points, packed, n * sizeof *points);
    free(m->points);
    m->points = points;
    m->uorder = uorder;
    m->vorder = vorder;
    m->u1 = domain[0];
    m->u2 = domain[1];
    m->v1 = domain[2];
    m->v2 = domain[3];
}

void pgl_apply_map1(pgl_context *ctx, const pgl_list_arg *a)
{
    const int t = target_index(a[0].u, 1);
    const float domain[4] = {a[1].f, a[2].f, 0.0f, 1.0f};
    define_map(ctx, &ctx->eval_maps.map1[t], t, a[3].i, 1, domain, a[4].p);
}

void pgl_apply_map2(pgl_context *ctx, const pgl_list_arg *a)
{
    const int t = target_index(a[0].u, 2);
    const float domain[4] = {a[1].f, a[2].f, a[4].f, a[5].f};
    define_map(ctx, &ctx->eval_maps.map2[t], t, a[3].i, a[6].i, domain, a[7].p);
}

/* The errors of one dimension's domain and order. */
static GLenum check_axis(float lo, float hi, GLint order, const char **why)
{
    if (lo == hi)
        return pgl_reject(why, GL_INVALID_VALUE, "the domain's ends are equal (5.1)");
    if (order < 1 || order > PGL_MAX_EVAL_ORDER)
        return pgl_reject(why, GL_INVALID_VALUE,
                          "the order is below 1 or above GL_MAX_EVAL_ORDER (5.1)");
    return GL_NO_ERROR;
}

/* The errors of a glMap call, in Mesa's order. */
static GLenum check_map(int dims, GLenum target, const float domain[4], GLint uorder,
                        GLint vorder, GLint ustride, GLint vstride, int have_points,
                        const char **why)
{
    GLenum error = check_axis(domain[0], domain[1], uorder, why);
    if (error == GL_NO_ERROR && dims == 2)
        error = check_axis(domain[2], domain[3], vorder, why);
    if (error != GL_NO_ERROR)
        return error;
    if (!have_points)
        return pgl_reject(why, GL_INVALID_VALUE, "points is NULL");
    const int t = target_index(target, dims);
    if (t < 0)
        return pgl_reject(why, GL_INVALID_ENUM,
                          dims == 1 ? "target is not a GL_MAP1 target (5.1)"
                                    : "target is not a GL_MAP2 target (5.1)");
    const int k = pgl_eval_components(t);
    if (ustride < k || (dims == 2 && vstride < k))
        return pgl_reject(why, GL_INVALID_VALUE,
                          "a stride is less than the target's number of components (5.1)");
    return GL_NO_ERROR;
}

/* Reads point (i, j) of the application's array, of either type. */
typedef struct client_points {
    const GLfloat *f;
    const GLdouble *d;
} client_points;

static float client_value(client_points p, size_t at)
{
    return p.f ? p.f[at] : (float)p.d[at];
}

/* The common path of the four glMap calls (dims 1: vorder 1, vstride 0). */
static void map(pgl_context *ctx, int dims, GLenum target, const float domain[4],
                GLint ustride, GLint uorder, GLint vstride, GLint vorder, client_points p)
{
    const char *why = NULL;
    const GLenum error = check_map(dims, target, domain, uorder, vorder, ustride, vstride,
                                   p.f || p.d, &why);
    const pgl_list_opcode code = dims == 1 ? PGL_LOP_MAP1 : PGL_LOP_MAP2;
    float packed[PGL_MAX_EVAL_ORDER * PGL_MAX_EVAL_ORDER * 4];
    pgl_list_arg a[8];
    memset(a, 0, sizeof a);
    uint32_t n = 0;
    size_t count = 0;
    if (error == GL_NO_ERROR) {
        const int k = pgl_eval_components(target_index(target, dims));
        float *out = packed;
        for (GLint i = 0; i < uorder; i++)
            for (GLint j = 0; j < (dims == 2 ? vorder : 1); j++)
                for (int c = 0; c < k; c++)
                    *out++ = client_value(p, (size_t)i * (size_t)ustride +
                                                 (size_t)j * (size_t)vstride + (size_t)c);
        count = (size_t)(out - packed);
        a[0].u = target;
        a[1].f = domain[0];
        a[2].f = domain[1];
        a[3].i = uorder;
        if (dims == 1) {
            a[4].p = packed;
            n = 5;
        } else {
            a[4].f = domain[2];
            a[5].f = domain[3];
            a[6].i = vorder;
            a[7].p = packed;
            n = 8;
        }
    }
    if (ctx->lists.building) {
        int go_on;
        if (error == GL_NO_ERROR) {
            pgl_list_arg saved[8];
            memcpy(saved, a, sizeof saved);
            saved[n - 1].p = pgl_list_keep_data(ctx, packed, count * sizeof *packed);
            if (!saved[n - 1].p)
                return;
            go_on = pgl_list_save(ctx, code, saved, n);
        } else {
            go_on = pgl_list_save_error(ctx, error, 1, why);
        }
        if (!go_on)
            return;
    }
    pgl_state_execute(ctx, code, a, error, why);
}

PGL_API void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
                     const GLfloat *points)
{
    PGL_GET_CONTEXT(ctx);
    const float domain[4] = {u1, u2, 0.0f, 1.0f};
    map(ctx, 1, target, domain, stride, order, 0, 1, (client_points){points, NULL});
}

PGL_API void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                     const GLdouble *points)
{
    PGL_GET_CONTEXT(ctx);
    const float domain[4] = {(float)u1, (float)u2, 0.0f, 1.0f};
    map(ctx, 1, target, domain, stride, order, 0, 1, (client_points){NULL, points});
}

PGL_API void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder,
                     GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points)
{
    PGL_GET_CONTEXT(ctx);
    const float domain[4] = {u1, u2, v1, v2};
    map(ctx, 2, target, domain, ustride, uorder, vstride, vorder,
        (client_points){points, NULL});
}

PGL_API void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                     GLdouble v1, GLdouble v2, GLint vstride, GLint vorder,
                     const GLdouble *points)
{
    PGL_GET_CONTEXT(ctx);
    const float domain[4] = {(float)u1, (float)u2, (float)v1, (float)v2};
    map(ctx, 2, target, domain, ustride, uorder, vstride, vorder,
        (client_points){NULL, points});
}

/* ---- glGetMap ---- */

/* The values glGetMap answers for (target, query) into v (up to 30 x 30 x 4), their
 * count into *count, and whether they are integers (the orders). GL_NO_ERROR or the
 * error, for why. */
static GLenum map_values(pgl_context *ctx, GLenum target, GLenum query, double *v,
                         size_t *count, int *integers, const char **why)
{
    int dims, t;
    const pgl_eval_map *m = lookup_map(ctx, target, &dims, &t);
    if (!m)
        return pgl_reject(why, GL_INVALID_ENUM, "target is not a map target (6.1.8)");
    *integers = 0;
    switch (query) {
    case GL_COEFF: {
        const float *p = pgl_eval_points(m, t);
        *count = (size_t)m->uorder * (size_t)m->vorder * (size_t)pgl_eval_components(t);
        for (size_t i = 0; i < *count; i++)
            v[i] = p[i];
        return GL_NO_ERROR;
    }
    case GL_ORDER:
        *integers = 1;
        v[0] = m->uorder;
        v[1] = m->vorder;
        *count = (size_t)dims;
        return GL_NO_ERROR;
    case GL_DOMAIN:
        v[0] = m->u1;
        v[1] = m->u2;
        v[2] = m->v1;
        v[3] = m->v2;
        *count = 2 * (size_t)dims;
        return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM,
                          "query is not GL_COEFF, GL_ORDER or GL_DOMAIN (6.1.8)");
    }
}

/* The three glGetMap calls: as doubles, floats or integers (rounded, as glGetIntegerv
 * rounds; the orders are integers already). A NULL v receives nothing. */
enum get_type { AS_DOUBLE, AS_FLOAT, AS_INT };

static void get_map(GLenum target, GLenum query, void *out, enum get_type type)
{
    PGL_GET_CONTEXT_FOR(ctx, "glGetMap");
    PGL_OUTSIDE_BEGIN_END(ctx);
    double v[PGL_MAX_EVAL_ORDER * PGL_MAX_EVAL_ORDER * 4];
    size_t count = 0;
    int integers = 0;
    const char *why = NULL;
    const GLenum error = map_values(ctx, target, query, v, &count, &integers, &why);
    if (error != GL_NO_ERROR) {
        pgl_error_why(ctx, error, why);
        return;
    }
    if (!out)
        return;
    for (size_t i = 0; i < count; i++)
        switch (type) {
        case AS_DOUBLE: ((GLdouble *)out)[i] = v[i]; break;
        case AS_FLOAT: ((GLfloat *)out)[i] = (GLfloat)v[i]; break;
        default:
            ((GLint *)out)[i] = integers ? (GLint)v[i] : pgl_round_to_int(v[i]);
            break;
        }
}

PGL_API void glGetMapdv(GLenum target, GLenum query, GLdouble *v)
{
    get_map(target, query, v, AS_DOUBLE);
}

PGL_API void glGetMapfv(GLenum target, GLenum query, GLfloat *v)
{
    get_map(target, query, v, AS_FLOAT);
}

PGL_API void glGetMapiv(GLenum target, GLenum query, GLint *v)
{
    get_map(target, query, v, AS_INT);
}
