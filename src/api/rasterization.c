/* Rasterization state (GL 1.1 chapter 3): point size, line width, polygon culling and
 * polygon mode. Values are checked here (api/state_ops.h: once, also for a list) and take
 * effect for primitives specified after the call. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"

/* glPointSize, glLineWidth: the size must be positive. */
GLenum pgl_check_positive_size(const pgl_list_arg *a, const char **why)
{
    if (!(a[0].f > 0.0f))
        return pgl_reject(why, GL_INVALID_VALUE, "the size is not greater than 0 (3.3, 3.4)");
    return GL_NO_ERROR;
}

void pgl_apply_point_size(pgl_context *ctx, const pgl_list_arg *a)
{
    if (ctx->gl.point.size == a[0].f)
        return;
    ctx->gl.point.size = a[0].f;
    pgl_draw_state_changed(ctx);
}

PGL_API void glPointSize(GLfloat size)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_POINT_SIZE, PGL_LF(size));
}

void pgl_apply_line_width(pgl_context *ctx, const pgl_list_arg *a)
{
    if (ctx->gl.line.width == a[0].f)
        return;
    ctx->gl.line.width = a[0].f;
    pgl_draw_state_changed(ctx);
}

PGL_API void glLineWidth(GLfloat width)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_LINE_WIDTH, PGL_LF(width));
}

static int face_valid(GLenum face)
{
    return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

GLenum pgl_check_cull_face(const pgl_list_arg *a, const char **why)
{
    if (!face_valid(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "mode is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK (3.5.1)");
    return GL_NO_ERROR;
}

void pgl_apply_cull_face(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.polygon.cull_face = a[0].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glCullFace(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_CULL_FACE, PGL_LU(mode));
}

GLenum pgl_check_front_face(const pgl_list_arg *a, const char **why)
{
    if (a[0].u != GL_CW && a[0].u != GL_CCW)
        return pgl_reject(why, GL_INVALID_ENUM, "mode is not GL_CW or GL_CCW (2.13.1)");
    return GL_NO_ERROR;
}

void pgl_apply_front_face(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.polygon.front_face = a[0].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glFrontFace(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_FRONT_FACE, PGL_LU(mode));
}

/* glPolygonMode: face, mode. */
GLenum pgl_check_polygon_mode(const pgl_list_arg *a, const char **why)
{
    GLenum mode = a[1].u;
    if (!face_valid(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "face is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK (3.5.4)");
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)
        return pgl_reject(why, GL_INVALID_ENUM, "mode is not GL_POINT, GL_LINE or GL_FILL (3.5.4)");
    return GL_NO_ERROR;
}

void pgl_apply_polygon_mode(pgl_context *ctx, const pgl_list_arg *a)
{
    GLenum face = a[0].u, mode = a[1].u;
    if (face != GL_BACK)
        ctx->gl.polygon.mode_front = mode;
    if (face != GL_FRONT)
        ctx->gl.polygon.mode_back = mode;
    pgl_draw_state_changed(ctx);
}

PGL_API void glPolygonMode(GLenum face, GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_POLYGON_MODE, PGL_LU(face), PGL_LU(mode));
}
