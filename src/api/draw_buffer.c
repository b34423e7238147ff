/* glDrawBuffer and glReadBuffer (GL 1.1 sections 4.2.1, 4.3.2) for what an OSMesa
 * context has: one colour buffer, single-buffered, mono, no auxiliary buffers.
 *
 * The answers are Mesa 22's, probed: GL_FRONT (the initial value of both), GL_BACK,
 * GL_FRONT_AND_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT and GL_NONE are accepted and
 * kept as given (glGet answers the token); every one but GL_NONE names the one buffer
 * (Mesa draws GL_BACK into it too). GL_RIGHT, GL_FRONT_RIGHT, GL_BACK_RIGHT and
 * GL_AUX0 ... GL_AUX3 name buffers the context lacks: GL_INVALID_OPERATION; anything
 * else GL_INVALID_ENUM. The buffers are fixed when the context is made, so the check is
 * a function of the argument alone and runs when a list is compiled.
 *
 * Draw buffer GL_NONE writes and clears no colour (frame/segments.c), depth still
 * written; read buffer GL_NONE makes glReadPixels GL_INVALID_OPERATION (api/pixels.c).
 * The draw buffer is cooperative state (pgl_color_ops_state, GL_COLOR_BUFFER_BIT); the
 * read buffer is in GL_PIXEL_MODE_BIT and only read at the call. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"

static GLenum check_buffer(GLenum mode, const char **why)
{
    switch (mode) {
    case GL_NONE: case GL_FRONT: case GL_BACK: case GL_FRONT_AND_BACK: case GL_LEFT:
    case GL_FRONT_LEFT: case GL_BACK_LEFT:
        return GL_NO_ERROR;
    case GL_RIGHT: case GL_FRONT_RIGHT: case GL_BACK_RIGHT:
    case GL_AUX0: case GL_AUX1: case GL_AUX2: case GL_AUX3:
        return pgl_reject(why, GL_INVALID_OPERATION,
                          "an OSMesa context has no right or auxiliary buffer (4.2.1)");
    default:
        return pgl_reject(why, GL_INVALID_ENUM, "mode is not a colour buffer (4.2.1)");
    }
}

GLenum pgl_check_color_buffer(const pgl_list_arg *a, const char **why)
{
    return check_buffer(a[0].u, why);
}

void pgl_apply_draw_buffer(pgl_context *ctx, const pgl_list_arg *a)
{
    if (ctx->gl.color.ops.draw_buffer == a[0].u)
        return;
    ctx->gl.color.ops.draw_buffer = a[0].u;
    pgl_draw_state_changed(ctx);
}

void pgl_apply_read_buffer(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.read_buffer = a[0].u;
}

PGL_API void glDrawBuffer(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_DRAW_BUFFER, PGL_LU(mode));
}

PGL_API void glReadBuffer(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_READ_BUFFER, PGL_LU(mode));
}
