/* Per-fragment and framebuffer state (GL 1.1 chapter 4): scissor, depth test, masks,
 * clears; and the calls that end a frame (chapter 5: glFlush, glFinish). */
#include <GL/gl.h>

#include "context/context.h"
#include "pgl_visibility.h"
#include "record/list.h"
#include "record/record.h"

static float clampf01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

PGL_API void glScissor(GLint x, GLint y, GLsizei width, GLsizei height)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_SCISSOR, PGL_LI(x), PGL_LI(y), PGL_LI(width), PGL_LI(height));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        pgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    pgl_scissor_state *s = &ctx->gl.scissor;
    s->x = x;
    s->y = y;
    s->width = width;
    s->height = height;
    pgl_draw_state_changed(ctx);
}

PGL_API void glDepthFunc(GLenum func)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_DEPTH_FUNC, PGL_LU(func));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (func < GL_NEVER || func > GL_ALWAYS) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->gl.depth.func = func;
    pgl_draw_state_changed(ctx);
}

PGL_API void glDepthMask(GLboolean flag)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_DEPTH_MASK, PGL_LU(flag));
    PGL_OUTSIDE_BEGIN_END(ctx);
    ctx->gl.depth.mask = flag ? GL_TRUE : GL_FALSE;
    pgl_draw_state_changed(ctx);
}

PGL_API void glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_COLOR_MASK, PGL_LU(red), PGL_LU(green), PGL_LU(blue), PGL_LU(alpha));
    PGL_OUTSIDE_BEGIN_END(ctx);
    GLboolean *m = ctx->gl.color.mask;
    m[0] = red ? GL_TRUE : GL_FALSE;
    m[1] = green ? GL_TRUE : GL_FALSE;
    m[2] = blue ? GL_TRUE : GL_FALSE;
    m[3] = alpha ? GL_TRUE : GL_FALSE;
    pgl_draw_state_changed(ctx);
}

PGL_API void glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_CLEAR_COLOR, PGL_LF(red), PGL_LF(green), PGL_LF(blue), PGL_LF(alpha));
    PGL_OUTSIDE_BEGIN_END(ctx);
    float *c = ctx->gl.color.clear;
    c[0] = clampf01(red);
    c[1] = clampf01(green);
    c[2] = clampf01(blue);
    c[3] = clampf01(alpha);
}

PGL_API void glClearDepth(GLclampd depth)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_CLEAR_DEPTH, PGL_LD(depth));
    PGL_OUTSIDE_BEGIN_END(ctx);
    ctx->gl.depth.clear = depth > 0.0 ? (depth < 1.0 ? depth : 1.0) : 0.0;
}

PGL_API void glClear(GLbitfield mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_CLEAR, PGL_LU(mask));
    PGL_OUTSIDE_BEGIN_END(ctx);
    const GLbitfield known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                             GL_ACCUM_BUFFER_BIT;
    if (mask & ~known) {
        pgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    /* Stencil and accumulation buffers do not exist in PGL yet; clearing them is a
     * no-op as GL specifies for absent buffers. */
    mask &= GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;
    if (mask)
        pgl_record_clear(ctx, mask);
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
