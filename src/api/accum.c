/* The accumulation buffer's entry points (GL 1.1 section 4.2.4): glAccum and
 * glClearAccum; its clear is glClear's GL_ACCUM_BUFFER_BIT (api/framebuffer.c).
 *
 * A context has the buffer when OSMesaCreateContextExt was asked for accumulation bits:
 * 16 a channel, alpha included, for any request above 0, as Mesa 22 gives
 * (probe.osmesa_sizes; OSMesaCreateContext asks for none). glAccum checks its operation
 * (GL_INVALID_ENUM) when called or compiled; without the buffer it is
 * GL_INVALID_OPERATION at execution, as Mesa has it. The clear value is clamped to
 * [-1, 1] when given and belongs to GL_ACCUM_BUFFER_BIT; it travels with each glClear.
 *
 * glAccum reads the colour drawn before it and writes what is drawn after it reads, so
 * it is an event of the frame at its place in the stream, applied by every rank to its
 * rows (frame/segments.h, fragment/accum.h). Both are compiled into display lists. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "fragment/accum.h"
#include "pgl_visibility.h"
#include "select/select.h"
#include "record/record.h"

GLenum pgl_check_accum(const pgl_list_arg *a, const char **why)
{
    if (pgl_accum_op_of(a[0].u) < 0)
        return pgl_reject(why, GL_INVALID_ENUM,
                          "op is not GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT or GL_ADD (4.2.4)");
    return GL_NO_ERROR;
}

void pgl_apply_accum(pgl_context *ctx, const pgl_list_arg *a)
{
    if (ctx->accum_bits == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION,
                      "the context has no accumulation buffer (4.2.4): ask "
                      "OSMesaCreateContextExt for accumulation bits");
        return;
    }
    /* GL_SELECT and GL_FEEDBACK leave the framebuffer alone (5.2, 5.3), as glClear. */
    if (pgl_select_active(&ctx->select))
        return;
    pgl_record_accum(ctx, a[0].u, a[1].f);
}

PGL_API void glAccum(GLenum op, GLfloat value)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_ACCUM, PGL_LU(op), PGL_LF(value));
}

static float clamp_signed(float v)
{
    return v > -1.0f ? (v < 1.0f ? v : 1.0f) : -1.0f;
}

void pgl_apply_clear_accum(pgl_context *ctx, const pgl_list_arg *a)
{
    for (int i = 0; i < 4; i++)
        ctx->gl.accum_clear[i] = clamp_signed(a[i].f);
}

PGL_API void glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_CLEAR_ACCUM, PGL_LF(red), PGL_LF(green), PGL_LF(blue),
                   PGL_LF(alpha));
}
