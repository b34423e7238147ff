/* Per-fragment and framebuffer state (GL 1.1 chapter 4): scissor, depth test, masks,
 * clears; and the calls that end a frame (chapter 5: glFlush, glFinish). */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"
#include "record/record.h"

GLenum pgl_check_scissor(const pgl_list_arg *a, const char **why)
{
    if (a[2].i < 0 || a[3].i < 0)
        return pgl_reject(why, GL_INVALID_VALUE, "width or height is negative (4.1.2)");
    return GL_NO_ERROR;
}

void pgl_apply_scissor(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_scissor_state *s = &ctx->gl.scissor;
    s->x = a[0].i;
    s->y = a[1].i;
    s->width = a[2].i;
    s->height = a[3].i;
    pgl_draw_state_changed(ctx);
}

PGL_API void glScissor(GLint x, GLint y, GLsizei width, GLsizei height)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_SCISSOR, PGL_LI(x), PGL_LI(y), PGL_LI(width), PGL_LI(height));
}

GLenum pgl_check_depth_func(const pgl_list_arg *a, const char **why)
{
    if (a[0].u < GL_NEVER || a[0].u > GL_ALWAYS)
        return pgl_reject(why, GL_INVALID_ENUM, "func is not one of the eight comparisons (4.1.5)");
    return GL_NO_ERROR;
}

void pgl_apply_depth_func(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.depth.func = a[0].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glDepthFunc(GLenum func)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_DEPTH_FUNC, PGL_LU(func));
}

void pgl_apply_depth_mask(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.depth.mask = a[0].u ? GL_TRUE : GL_FALSE;
    pgl_draw_state_changed(ctx);
}

PGL_API void glDepthMask(GLboolean flag)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_DEPTH_MASK, PGL_LU(flag));
}

void pgl_apply_color_mask(pgl_context *ctx, const pgl_list_arg *a)
{
    for (int i = 0; i < 4; i++)
        ctx->gl.color.mask[i] = a[i].u ? GL_TRUE : GL_FALSE;
    pgl_draw_state_changed(ctx);
}

PGL_API void glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_COLOR_MASK, PGL_LU(red), PGL_LU(green), PGL_LU(blue),
                   PGL_LU(alpha));
}

void pgl_apply_clear_color(pgl_context *ctx, const pgl_list_arg *a)
{
    for (int i = 0; i < 4; i++)
        ctx->gl.color.clear[i] = pgl_clamp01f(a[i].f);
}

PGL_API void glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_CLEAR_COLOR, PGL_LF(red), PGL_LF(green), PGL_LF(blue),
                   PGL_LF(alpha));
}

void pgl_apply_clear_depth(pgl_context *ctx, const pgl_list_arg *a)
{
    double depth = a[0].d;
    ctx->gl.depth.clear = depth > 0.0 ? (depth < 1.0 ? depth : 1.0) : 0.0;
}

PGL_API void glClearDepth(GLclampd depth)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_CLEAR_DEPTH, PGL_LD(depth));
}

GLenum pgl_check_clear(const pgl_list_arg *a, const char **why)
{
    const GLbitfield known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                             GL_ACCUM_BUFFER_BIT;
    if (a[0].u & ~known)
        return pgl_reject(why, GL_INVALID_VALUE, "mask has a bit that names no buffer (4.2.3)");
    return GL_NO_ERROR;
}

void pgl_apply_clear(pgl_context *ctx, const pgl_list_arg *a)
{
    /* GL_SELECT and GL_FEEDBACK leave the framebuffer alone (5.2, 5.3). */
    if (pgl_select_active(&ctx->select))
        return;
    /* Clearing a buffer the context lacks is a no-op, as GL specifies (the stencil and
     * accumulation clears without their buffers, frame/segments.c). */
    GLbitfield mask = a[0].u & (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                                GL_ACCUM_BUFFER_BIT);
    if (mask)
        pgl_record_clear(ctx, mask);
}

PGL_API void glClear(GLbitfield mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_CLEAR, PGL_LU(mask));
}

PGL_API void glFlush(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_frame_finish(ctx);
}

PGL_API void glFinish(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_frame_finish(ctx);
}
