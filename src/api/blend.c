/* The colour operations' entry points (GL 1.1 sections 4.1.3, 4.1.6, 4.1.7):
 * glAlphaFunc, glBlendFunc, glLogicOp. Their enables (GL_ALPHA_TEST, GL_BLEND,
 * GL_COLOR_LOGIC_OP, GL_LOGIC_OP) live in api/enable.c, their queries in api/get.c,
 * the fragment arithmetic in fragment/color_ops.h.
 *
 * The state is pgl_color_ops_state (GL_COLOR_BUFFER_BIT); it is cooperative, so a
 * change opens a segment (frame/segments.c). Each call is compiled into display lists,
 * checked when compiled (api/state_ops.h).
 *
 * glBlendFunc takes the factors GL 1.1 table 4.1 and 4.2 list, no more: Mesa 22 also
 * takes GL_SRC_COLOR and GL_ONE_MINUS_SRC_COLOR as source factors, GL_DST_COLOR,
 * GL_ONE_MINUS_DST_COLOR and GL_SRC_ALPHA_SATURATE as destination factors and the
 * constant-colour factors of later versions, which GL 1.1 makes GL_INVALID_ENUM
 * (docs/differences.md). */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"

GLenum pgl_check_alpha_func(const pgl_list_arg *a, const char **why)
{
    if (a[0].u < GL_NEVER || a[0].u > GL_ALWAYS)
        return pgl_reject(why, GL_INVALID_ENUM, "func is not one of the eight comparisons (4.1.3)");
    return GL_NO_ERROR;
}

void pgl_apply_alpha_func(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_color_ops_state *ops = &ctx->gl.color.ops;
    const float ref = pgl_clamp01f(a[1].f);
    if (ops->alpha_func == a[0].u && ops->alpha_ref == ref)
        return;
    ops->alpha_func = a[0].u;
    ops->alpha_ref = ref;
    pgl_draw_state_changed(ctx);
}

PGL_API void glAlphaFunc(GLenum func, GLclampf ref)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_ALPHA_FUNC, PGL_LU(func), PGL_LF(ref));
}

static int is_source_factor(GLenum f)
{
    switch (f) {
    case GL_ZERO: case GL_ONE: case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: case GL_SRC_ALPHA_SATURATE:
        return 1;
    default:
        return 0;
    }
}

static int is_destination_factor(GLenum f)
{
    switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR:
    case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
        return 1;
    default:
        return 0;
    }
}

GLenum pgl_check_blend_func(const pgl_list_arg *a, const char **why)
{
    if (!is_source_factor(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "sfactor is not a source blend factor of table 4.1 (4.1.6)");
    if (!is_destination_factor(a[1].u))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "dfactor is not a destination blend factor of table 4.2 (4.1.6)");
    return GL_NO_ERROR;
}

void pgl_apply_blend_func(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_color_ops_state *ops = &ctx->gl.color.ops;
    if (ops->blend_src == a[0].u && ops->blend_dst == a[1].u)
        return;
    ops->blend_src = a[0].u;
    ops->blend_dst = a[1].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glBlendFunc(GLenum sfactor, GLenum dfactor)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_BLEND_FUNC, PGL_LU(sfactor), PGL_LU(dfactor));
}

GLenum pgl_check_logic_op(const pgl_list_arg *a, const char **why)
{
    if (a[0].u < GL_CLEAR || a[0].u > GL_SET)
        return pgl_reject(why, GL_INVALID_ENUM,
                          "opcode is not one of the sixteen logic ops of table 4.3 (4.1.7)");
    return GL_NO_ERROR;
}

void pgl_apply_logic_op(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_color_ops_state *ops = &ctx->gl.color.ops;
    if (ops->logic_op == a[0].u)
        return;
    ops->logic_op = a[0].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glLogicOp(GLenum opcode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_LOGIC_OP, PGL_LU(opcode));
}
