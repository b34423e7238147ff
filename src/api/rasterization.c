/* Rasterization state (GL 1.1 chapter 3): point size, line width, polygon culling and
 * polygon mode. Values are checked here and take effect for primitives specified after
 * the call. */
#include <GL/gl.h>

#include "context/context.h"
#include "pgl_visibility.h"
#include "record/list.h"

PGL_API void glPointSize(GLfloat size)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_POINT_SIZE, PGL_LF(size));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (!(size > 0.0f)) {
        pgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->gl.point.size == size)
        return;
    ctx->gl.point.size = size;
    pgl_draw_state_changed(ctx);
}

PGL_API void glLineWidth(GLfloat width)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_LINE_WIDTH, PGL_LF(width));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (!(width > 0.0f)) {
        pgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->gl.line.width == width)
        return;
    ctx->gl.line.width = width;
    pgl_draw_state_changed(ctx);
}

PGL_API void glCullFace(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_CULL_FACE, PGL_LU(mode));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->gl.polygon.cull_face = mode;
    pgl_draw_state_changed(ctx);
}

PGL_API void glFrontFace(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_FRONT_FACE, PGL_LU(mode));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_CW && mode != GL_CCW) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->gl.polygon.front_face = mode;
    pgl_draw_state_changed(ctx);
}

PGL_API void glPolygonMode(GLenum face, GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_POLYGON_MODE, PGL_LU(face), PGL_LU(mode));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
        (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (face != GL_BACK)
        ctx->gl.polygon.mode_front = mode;
    if (face != GL_FRONT)
        ctx->gl.polygon.mode_back = mode;
    pgl_draw_state_changed(ctx);
}
