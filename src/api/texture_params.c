/* Texture parameters, the texture environment and coordinate generation (GL 1.1
 * sections 3.8.3, 3.8.5 and 2.10.4) and their queries (6.1.3, 6.1.4):
 * glTexParameter*, glTexEnv*, glTexGen*, glGetTexParameter*v, glGetTexEnv*v,
 * glGetTexGen*v.
 *
 * The setters are compiled into display lists with their values as floats (an enum
 * value is exact in a float), checked when compiled; the vector forms read only as many
 * values as the parameter takes. Integer colours (border, environment) map by table
 * 2.6, integer planes convert directly. An eye plane is multiplied by the inverse of
 * the modelview matrix current when the call is executed (2.10.4). */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "math/matrix.h"
#include "pgl_visibility.h"

static int target_dims(GLenum target)
{
    return target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_2D ? 2 : 0;
}

/* A float that must be one of a few enums: the enum, or 0 when it is none of them. */
static GLenum as_enum(float v)
{
    GLenum e = (GLenum)(GLint)v;
    return (float)e == v ? e : 0;
}

static int is_min_filter(GLenum e)
{
    return e == GL_NEAREST || e == GL_LINEAR || e == GL_NEAREST_MIPMAP_NEAREST ||
           e == GL_LINEAR_MIPMAP_NEAREST || e == GL_NEAREST_MIPMAP_LINEAR ||
           e == GL_LINEAR_MIPMAP_LINEAR;
}

/* How many values a parameter takes: 4 for the colours and planes, 1 for the rest, 0
 * for a pname the command does not have. */
static int tex_parameter_count(GLenum pname)
{
    switch (pname) {
    case GL_TEXTURE_BORDER_COLOR: return 4;
    case GL_TEXTURE_MIN_FILTER: case GL_TEXTURE_MAG_FILTER: case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T: case GL_TEXTURE_PRIORITY:
        return 1;
    default: return 0;
    }
}

/* glTexParameter: target, pname, four floats; a[5].i: the call was a scalar form. */
GLenum pgl_check_tex_parameter(const pgl_list_arg *a, const char **why)
{
    if (!target_dims(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "target is not GL_TEXTURE_1D or GL_TEXTURE_2D (3.8.3)");
    const float v = a[2].f;
    switch (a[1].u) {
    case GL_TEXTURE_MIN_FILTER:
        if (!is_min_filter(as_enum(v)))
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_TEXTURE_MIN_FILTER is not a minification filter (3.8.3)");
        return GL_NO_ERROR;
    case GL_TEXTURE_MAG_FILTER:
        if (as_enum(v) != GL_NEAREST && as_enum(v) != GL_LINEAR)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_TEXTURE_MAG_FILTER is not GL_NEAREST or GL_LINEAR (3.8.3)");
        return GL_NO_ERROR;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T:
        if (as_enum(v) != GL_REPEAT && as_enum(v) != GL_CLAMP)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "the wrap mode is not GL_REPEAT or GL_CLAMP (3.8.3)");
        return GL_NO_ERROR;
    case GL_TEXTURE_PRIORITY:
        return GL_NO_ERROR;
    case GL_TEXTURE_BORDER_COLOR:
        if (a[6].i)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_TEXTURE_BORDER_COLOR needs the vector form (3.8.3)");
        return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM, "pname is not a texture parameter (3.8.3)");
    }
}

void pgl_apply_tex_parameter(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_tex_params *p = &pgl_tex_bound(ctx, target_dims(a[0].u))->params;
    const float v = a[2].f;
    switch (a[1].u) {
    case GL_TEXTURE_MIN_FILTER: p->min_filter = as_enum(v); break;
    case GL_TEXTURE_MAG_FILTER: p->mag_filter = as_enum(v); break;
    case GL_TEXTURE_WRAP_S: p->wrap_s = as_enum(v); break;
    case GL_TEXTURE_WRAP_T: p->wrap_t = as_enum(v); break;
    case GL_TEXTURE_PRIORITY: p->priority = pgl_clamp01f(v); break;
    default: /* GL_TEXTURE_BORDER_COLOR */
        for (int i = 0; i < 4; i++)
            p->border_color[i] = pgl_clamp01f(a[2 + i].f);
        break;
    }
    pgl_draw_state_changed(ctx);
}

/* Every setter's one path: target (or coord), pname, count values of v, and whether the
 * call was a scalar form (which may not set a vector parameter). */
static void set_param(pgl_context *ctx, pgl_list_opcode code, GLenum e0, GLenum e1,
                      const GLfloat *v, int count, int scalar)
{
    pgl_list_arg a[7] = {{0}};
    a[0].u = e0;
    a[1].u = e1;
    for (int i = 0; i < count && i < 4; i++)
        a[2 + i].f = v[i];
    a[6].i = scalar;
    pgl_state_call(ctx, code, a, 7);
}

static void tex_parameter(GLenum target, GLenum pname, const GLfloat *v, int scalar)
{
    PGL_GET_CONTEXT_FOR(ctx, "glTexParameter");
    int count = scalar ? 1 : tex_parameter_count(pname);
    set_param(ctx, PGL_LOP_TEX_PARAMETER, target, pname, v, count, scalar);
}

PGL_API void glTexParameterf(GLenum target, GLenum pname, GLfloat param)
{
    tex_parameter(target, pname, &param, 1);
}

PGL_API void glTexParameteri(GLenum target, GLenum pname, GLint param)
{
    const GLfloat v = (GLfloat)param;
    tex_parameter(target, pname, &v, 1);
}

PGL_API void glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params)
{
    if (!params)
        return; /* NULL holds no values: nothing to do */
    tex_parameter(target, pname, params, 0);
}

PGL_API void glTexParameteriv(GLenum target, GLenum pname, const GLint *params)
{
    if (!params)
        return;
    GLfloat v[4] = {(GLfloat)params[0], 0.0f, 0.0f, 0.0f};
    if (pname == GL_TEXTURE_BORDER_COLOR)
        for (int i = 0; i < 4; i++)
            v[i] = pgl_int_to_float(params[i]);
    tex_parameter(target, pname, v, 0);
}

/* glTexEnv: target, pname, four floats, scalar. */
GLenum pgl_check_tex_env(const pgl_list_arg *a, const char **why)
{
    if (a[0].u != GL_TEXTURE_ENV)
        return pgl_reject(why, GL_INVALID_ENUM, "target is not GL_TEXTURE_ENV (3.8.5)");
    switch (a[1].u) {
    case GL_TEXTURE_ENV_MODE: {
        GLenum mode = as_enum(a[2].f);
        if (mode != GL_MODULATE && mode != GL_DECAL && mode != GL_BLEND && mode != GL_REPLACE)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_TEXTURE_ENV_MODE is not GL_MODULATE, GL_DECAL, GL_BLEND or "
                              "GL_REPLACE (3.8.5)");
        return GL_NO_ERROR;
    }
    case GL_TEXTURE_ENV_COLOR:
        if (a[6].i)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_TEXTURE_ENV_COLOR needs the vector form (3.8.5)");
        return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM,
                          "pname is not GL_TEXTURE_ENV_MODE or GL_TEXTURE_ENV_COLOR (3.8.5)");
    }
}

void pgl_apply_tex_env(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_texture_state *t = &ctx->gl.texture;
    if (a[1].u == GL_TEXTURE_ENV_MODE)
        t->env_mode = as_enum(a[2].f);
    else
        for (int i = 0; i < 4; i++)
            t->env_color[i] = pgl_clamp01f(a[2 + i].f);
    pgl_draw_state_changed(ctx);
}

static void tex_env(GLenum target, GLenum pname, const GLfloat *v, int scalar)
{
    PGL_GET_CONTEXT_FOR(ctx, "glTexEnv");
    int count = scalar || pname != GL_TEXTURE_ENV_COLOR ? 1 : 4;
    set_param(ctx, PGL_LOP_TEX_ENV, target, pname, v, count, scalar);
}

PGL_API void glTexEnvf(GLenum target, GLenum pname, GLfloat param)
{
    tex_env(target, pname, &param, 1);
}

PGL_API void glTexEnvi(GLenum target, GLenum pname, GLint param)
{
    const GLfloat v = (GLfloat)param;
    tex_env(target, pname, &v, 1);
}

PGL_API void glTexEnvfv(GLenum target, GLenum pname, const GLfloat *params)
{
    if (params)
        tex_env(target, pname, params, 0);
}

PGL_API void glTexEnviv(GLenum target, GLenum pname, const GLint *params)
{
    if (!params)
        return;
    GLfloat v[4] = {(GLfloat)params[0], 0.0f, 0.0f, 0.0f};
    if (pname == GL_TEXTURE_ENV_COLOR)
        for (int i = 0; i < 4; i++)
            v[i] = pgl_int_to_float(params[i]);
    tex_env(target, pname, v, 0);
}

static int gen_coord(GLenum coord)
{
    return coord >= GL_S && coord <= GL_Q ? (int)(coord - GL_S) : -1;
}

/* glTexGen: coord, pname, four floats, scalar. */
GLenum pgl_check_tex_gen(const pgl_list_arg *a, const char **why)
{
    const int c = gen_coord(a[0].u);
    if (c < 0)
        return pgl_reject(why, GL_INVALID_ENUM, "coord is not GL_S, GL_T, GL_R or GL_Q (2.10.4)");
    switch (a[1].u) {
    case GL_TEXTURE_GEN_MODE: {
        GLenum mode = as_enum(a[2].f);
        if (mode != GL_OBJECT_LINEAR && mode != GL_EYE_LINEAR && mode != GL_SPHERE_MAP)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_TEXTURE_GEN_MODE is not GL_OBJECT_LINEAR, GL_EYE_LINEAR or "
                              "GL_SPHERE_MAP (2.10.4)");
        if (mode == GL_SPHERE_MAP && c >= 2)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_SPHERE_MAP is only for GL_S and GL_T (2.10.4)");
        return GL_NO_ERROR;
    }
    case GL_OBJECT_PLANE: case GL_EYE_PLANE:
        if (a[6].i)
            return pgl_reject(why, GL_INVALID_ENUM, "a plane needs the vector form (2.10.4)");
        return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM,
                          "pname is not GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE or GL_EYE_PLANE "
                          "(2.10.4)");
    }
}

void pgl_apply_tex_gen(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_texgen *g = &ctx->gl.texture.gen;
    const int c = gen_coord(a[0].u);
    const float p[4] = {a[2].f, a[3].f, a[4].f, a[5].f};
    switch (a[1].u) {
    case GL_TEXTURE_GEN_MODE: g->mode[c] = as_enum(p[0]); break;
    case GL_OBJECT_PLANE:
        for (int i = 0; i < 4; i++)
            g->object_plane[c][i] = p[i];
        break;
    default: /* GL_EYE_PLANE */
        pgl_texgen_eye_plane(pgl_stack_top(&ctx->modelview), p, g->eye_plane[c]);
        break;
    }
    pgl_draw_state_changed(ctx);
}

static void tex_gen(GLenum coord, GLenum pname, const GLfloat *v, int scalar)
{
    PGL_GET_CONTEXT_FOR(ctx, "glTexGen");
    int count = scalar || pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
    set_param(ctx, PGL_LOP_TEX_GEN, coord, pname, v, count, scalar);
}

PGL_API void glTexGenf(GLenum coord, GLenum pname, GLfloat param)
{
    tex_gen(coord, pname, &param, 1);
}

PGL_API void glTexGeni(GLenum coord, GLenum pname, GLint param)
{
    const GLfloat v = (GLfloat)param;
    tex_gen(coord, pname, &v, 1);
}

PGL_API void glTexGend(GLenum coord, GLenum pname, GLdouble param)
{
    const GLfloat v = (GLfloat)param;
    tex_gen(coord, pname, &v, 1);
}

PGL_API void glTexGenfv(GLenum coord, GLenum pname, const GLfloat *params)
{
    if (params)
        tex_gen(coord, pname, params, 0);
}

PGL_API void glTexGeniv(GLenum coord, GLenum pname, const GLint *params)
{
    if (!params)
        return;
    const int n = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
    GLfloat v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int i = 0; i < n; i++)
        v[i] = (GLfloat)params[i];
    tex_gen(coord, pname, v, 0);
}

PGL_API void glTexGendv(GLenum coord, GLenum pname, const GLdouble *params)
{
    if (!params)
        return;
    const int n = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
    GLfloat v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int i = 0; i < n; i++)
        v[i] = (GLfloat)params[i];
    tex_gen(coord, pname, v, 0);
}

/* Queries. Each fills up to four floats and says how an integer query converts them:
 * colours and the priority by table 2.6's inverse, enums and planes by rounding. */
enum as_int { INT_ENUM, INT_NORM, INT_ROUND };

static int get_tex_parameter(pgl_context *ctx, GLenum target, GLenum pname, float v[4],
                             enum as_int *conv)
{
    const int dims = target_dims(target);
    if (!dims) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_TEXTURE_1D or GL_TEXTURE_2D (6.1.3)");
        return 0;
    }
    const pgl_tex_params *p = &pgl_tex_bound(ctx, dims)->params;
    *conv = INT_ENUM;
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER: v[0] = (float)p->min_filter; return 1;
    case GL_TEXTURE_MAG_FILTER: v[0] = (float)p->mag_filter; return 1;
    case GL_TEXTURE_WRAP_S: v[0] = (float)p->wrap_s; return 1;
    case GL_TEXTURE_WRAP_T: v[0] = (float)p->wrap_t; return 1;
    case GL_TEXTURE_RESIDENT: v[0] = 1.0f; return 1;
    case GL_TEXTURE_PRIORITY: *conv = INT_NORM; v[0] = p->priority; return 1;
    case GL_TEXTURE_BORDER_COLOR:
        *conv = INT_NORM;
        for (int i = 0; i < 4; i++)
            v[i] = p->border_color[i];
        return 4;
    default:
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not a texture parameter (6.1.3)");
        return 0;
    }
}

static int get_tex_env(pgl_context *ctx, GLenum target, GLenum pname, float v[4],
                       enum as_int *conv)
{
    const pgl_texture_state *t = &ctx->gl.texture;
    if (target != GL_TEXTURE_ENV) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "target is not GL_TEXTURE_ENV (6.1.3)");
        return 0;
    }
    if (pname == GL_TEXTURE_ENV_MODE) {
        *conv = INT_ENUM;
        v[0] = (float)t->env_mode;
        return 1;
    }
    if (pname == GL_TEXTURE_ENV_COLOR) {
        *conv = INT_NORM;
        for (int i = 0; i < 4; i++)
            v[i] = t->env_color[i];
        return 4;
    }
    pgl_error_why(ctx, GL_INVALID_ENUM,
                  "pname is not GL_TEXTURE_ENV_MODE or GL_TEXTURE_ENV_COLOR (6.1.3)");
    return 0;
}

static int get_tex_gen(pgl_context *ctx, GLenum coord, GLenum pname, float v[4],
                       enum as_int *conv)
{
    const pgl_texgen *g = &ctx->gl.texture.gen;
    const int c = gen_coord(coord);
    if (c < 0) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "coord is not GL_S, GL_T, GL_R or GL_Q (6.1.3)");
        return 0;
    }
    switch (pname) {
    case GL_TEXTURE_GEN_MODE: *conv = INT_ENUM; v[0] = (float)g->mode[c]; return 1;
    case GL_OBJECT_PLANE: case GL_EYE_PLANE: {
        const float *p = pname == GL_OBJECT_PLANE ? g->object_plane[c] : g->eye_plane[c];
        *conv = INT_ROUND;
        for (int i = 0; i < 4; i++)
            v[i] = p[i];
        return 4;
    }
    default:
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "pname is not GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE or GL_EYE_PLANE (6.1.3)");
        return 0;
    }
}

typedef int (*getter)(pgl_context *ctx, GLenum e0, GLenum e1, float v[4], enum as_int *conv);

static void get_floats(const char *entry, getter get, GLenum e0, GLenum e1, GLfloat *out)
{
    PGL_GET_CONTEXT_FOR(ctx, entry);
    PGL_OUTSIDE_BEGIN_END(ctx);
    float v[4];
    enum as_int conv;
    int n = get(ctx, e0, e1, v, &conv);
    if (out)
        for (int i = 0; i < n; i++)
            out[i] = v[i];
}

static void get_ints(const char *entry, getter get, GLenum e0, GLenum e1, GLint *out)
{
    PGL_GET_CONTEXT_FOR(ctx, entry);
    PGL_OUTSIDE_BEGIN_END(ctx);
    float v[4];
    enum as_int conv = INT_ENUM;
    int n = get(ctx, e0, e1, v, &conv);
    if (!out)
        return;
    for (int i = 0; i < n; i++)
        out[i] = conv == INT_NORM ? pgl_norm_to_int(v[i])
               : conv == INT_ROUND ? pgl_round_to_int(v[i])
                                   : (GLint)v[i];
}

PGL_API void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat *params)
{
    get_floats("glGetTexParameterfv", get_tex_parameter, target, pname, params);
}

PGL_API void glGetTexParameteriv(GLenum target, GLenum pname, GLint *params)
{
    get_ints("glGetTexParameteriv", get_tex_parameter, target, pname, params);
}

PGL_API void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat *params)
{
    get_floats("glGetTexEnvfv", get_tex_env, target, pname, params);
}

PGL_API void glGetTexEnviv(GLenum target, GLenum pname, GLint *params)
{
    get_ints("glGetTexEnviv", get_tex_env, target, pname, params);
}

PGL_API void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat *params)
{
    get_floats("glGetTexGenfv", get_tex_gen, coord, pname, params);
}

PGL_API void glGetTexGeniv(GLenum coord, GLenum pname, GLint *params)
{
    get_ints("glGetTexGeniv", get_tex_gen, coord, pname, params);
}

PGL_API void glGetTexGendv(GLenum coord, GLenum pname, GLdouble *params)
{
    GLfloat v[4];
    PGL_GET_CONTEXT_FOR(ctx, "glGetTexGendv");
    PGL_OUTSIDE_BEGIN_END(ctx);
    enum as_int conv;
    int n = get_tex_gen(ctx, coord, pname, v, &conv);
    if (params)
        for (int i = 0; i < n; i++)
            params[i] = v[i];
}
