/* Stencil entry points (GL 1.1 sections 4.1.4 and 4.2.2-4.2.3): glStencilFunc,
 * glStencilOp, glStencilMask, glClearStencil.
 *
 * glStencilFunc takes the eight comparisons of glDepthFunc and glStencilOp the six
 * operations for each outcome; any other token is GL_INVALID_ENUM and changes nothing.
 * The reference value is kept as given and clamped to [0, 2^s - 1] where it is used and
 * where glGet answers it (s: the context's stencil bits, 0 without a stencil buffer), as
 * section 4.1.4 clamps it; the masks and the clear value keep all their bits (glGet
 * answers them so, a mask above 2^31 - 1 saturated by glGetIntegerv as Mesa does) and
 * the buffer's 8 bits take the low ones. All four are compiled into
 * display lists; all but glClearStencil are fragment state, and changing them opens a
 * segment (frame/segments.c), while the clear value travels with each glClear. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "fragment/stencil.h"
#include "pgl_visibility.h"

GLenum pgl_check_stencil_func(const pgl_list_arg *a, const char **why)
{
    if (a[0].u < GL_NEVER || a[0].u > GL_ALWAYS)
        return pgl_reject(why, GL_INVALID_ENUM, "func is not one of the eight comparisons (4.1.4)");
    return GL_NO_ERROR;
}

void pgl_apply_stencil_func(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_stencil_state *s = &ctx->gl.stencil;
    if (s->func == a[0].u && s->ref == a[1].i && s->value_mask == a[2].u)
        return;
    s->func = a[0].u;
    s->ref = a[1].i;
    s->value_mask = a[2].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glStencilFunc(GLenum func, GLint ref, GLuint mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_STENCIL_FUNC, PGL_LU(func), PGL_LI(ref), PGL_LU(mask));
}

GLenum pgl_check_stencil_op(const pgl_list_arg *a, const char **why)
{
    for (int k = 0; k < 3; k++)
        if (pgl_stencil_op_of(a[k].u) < 0)
            return pgl_reject(why, GL_INVALID_ENUM,
                              "fail, zfail or zpass is not GL_KEEP, GL_ZERO, GL_REPLACE, "
                              "GL_INCR, GL_DECR or GL_INVERT (4.1.4)");
    return GL_NO_ERROR;
}

void pgl_apply_stencil_op(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_stencil_state *s = &ctx->gl.stencil;
    if (s->fail == a[0].u && s->zfail == a[1].u && s->zpass == a[2].u)
        return;
    s->fail = a[0].u;
    s->zfail = a[1].u;
    s->zpass = a[2].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_STENCIL_OP, PGL_LU(fail), PGL_LU(zfail), PGL_LU(zpass));
}

void pgl_apply_stencil_mask(pgl_context *ctx, const pgl_list_arg *a)
{
    if (ctx->gl.stencil.write_mask == a[0].u)
        return;
    ctx->gl.stencil.write_mask = a[0].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glStencilMask(GLuint mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_STENCIL_MASK, PGL_LU(mask));
}

void pgl_apply_clear_stencil(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.stencil.clear = a[0].i;
}

PGL_API void glClearStencil(GLint s)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_CLEAR_STENCIL, PGL_LI(s));
}
