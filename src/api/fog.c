/* Fog entry points (GL 1.1 section 3.9): glFog{f,i}[v].
 *
 * The fog colour is clamped to [0, 1] when given; integer colours map by table 2.6.
 * GL_FOG_MODE takes GL_LINEAR, GL_EXP or GL_EXP2, the density must not be negative;
 * start, end and the fog index take any value. glHint(GL_FOG_HINT) lives with the other
 * hints in api/get.c: PGL evaluates fog per fragment whatever the hint says.
 *
 * glFog is compiled into display lists (GL 1.1 section 5.4) with its values as floats,
 * checked when compiled; an error found then is generated when the list runs. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"

static void set_float(pgl_context *ctx, float *dst, float value)
{
    if (*dst == value)
        return;
    *dst = value;
    pgl_draw_state_changed(ctx);
}

/* How many values glFog reads for pname; 0 for a pname it rejects. */
static int fog_count(GLenum pname)
{
    switch (pname) {
    case GL_FOG_COLOR: return 4;
    case GL_FOG_MODE: case GL_FOG_DENSITY: case GL_FOG_START: case GL_FOG_END:
    case GL_FOG_INDEX:
        return 1;
    default: return 0;
    }
}

/* glFog: pname, then four floats. */
GLenum pgl_check_fog(const pgl_list_arg *a, const char **why)
{
    switch (a[0].u) {
    case GL_FOG_MODE: {
        GLenum mode = (GLenum)(GLint)a[1].f;
        if ((GLfloat)mode != a[1].f || (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2))
            return pgl_reject(why, GL_INVALID_ENUM,
                              "GL_FOG_MODE is not GL_LINEAR, GL_EXP or GL_EXP2 (3.9)");
        return GL_NO_ERROR;
    }
    case GL_FOG_DENSITY:
        if (!(a[1].f >= 0.0f))
            return pgl_reject(why, GL_INVALID_VALUE, "GL_FOG_DENSITY is negative (3.9)");
        return GL_NO_ERROR;
    case GL_FOG_START: case GL_FOG_END: case GL_FOG_INDEX: case GL_FOG_COLOR:
        return GL_NO_ERROR;
    default:
        return pgl_reject(why, GL_INVALID_ENUM, "pname is not a fog parameter (3.9)");
    }
}

void pgl_apply_fog(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_fog_state *f = &ctx->gl.fog;
    switch (a[0].u) {
    case GL_FOG_MODE: {
        GLenum mode = (GLenum)(GLint)a[1].f;
        if (f->mode != mode) {
            f->mode = mode;
            pgl_draw_state_changed(ctx);
        }
        break;
    }
    case GL_FOG_DENSITY: set_float(ctx, &f->density, a[1].f); break;
    case GL_FOG_START: set_float(ctx, &f->start, a[1].f); break;
    case GL_FOG_END: set_float(ctx, &f->end, a[1].f); break;
    case GL_FOG_INDEX: set_float(ctx, &f->index, a[1].f); break;
    default: /* GL_FOG_COLOR */
        for (int i = 0; i < 4; i++)
            set_float(ctx, &f->color[i], pgl_clamp01f(a[1 + i].f));
        break;
    }
}

/* params: the float values (as many as pname takes). */
static void fog(GLenum pname, const GLfloat *params)
{
    PGL_GET_CONTEXT_FOR(ctx, "glFog");
    if (!params) /* NULL holds no values: nothing to do, where Mesa crashes */
        return;
    pgl_state_call_fv(ctx, PGL_LOP_FOG, 1, pname, 0, params, fog_count(pname));
}

PGL_API void glFogfv(GLenum pname, const GLfloat *params)
{
    fog(pname, params);
}

PGL_API void glFogf(GLenum pname, GLfloat param)
{
    const GLfloat v[4] = {param, 0.0f, 0.0f, 0.0f};
    fog(pname, v);
}

PGL_API void glFogi(GLenum pname, GLint param)
{
    glFogf(pname, (GLfloat)param);
}

PGL_API void glFogiv(GLenum pname, const GLint *params)
{
    if (!params) {
        fog(pname, NULL);
        return;
    }
    GLfloat v[4] = {(GLfloat)params[0], 0.0f, 0.0f, 0.0f};
    if (pname == GL_FOG_COLOR)
        for (int i = 0; i < 4; i++)
            v[i] = pgl_int_to_float(params[i]);
    fog(pname, v);
}
