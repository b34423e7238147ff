/* glFeedbackBuffer and glPassThrough (GL 1.1 section 5.3).
 *
 * glFeedbackBuffer is not compiled into display lists (5.4 lists it with the commands
 * executed at once). Errors, in the order Mesa 22 checks them (measured, probe.select_errors):
 * GL_INVALID_OPERATION in GL_FEEDBACK mode, GL_INVALID_VALUE for a negative size or a
 * NULL buffer with a positive one (there would be nowhere to write), then
 * GL_INVALID_ENUM for a bad type. A refused call changes nothing
 * (Mesa forgets the old buffer's size on a NULL one: docs/differences.md).
 *
 * glPassThrough is compiled; in GL_FEEDBACK it logs GL_PASS_THROUGH_TOKEN and its
 * value, keyed for the merge of partitioned streams by the batch this rank draws next;
 * otherwise it does nothing. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"
#include "select/select.h"

static int feedback_type_known(GLenum type)
{
    return type == GL_2D || type == GL_3D || type == GL_3D_COLOR ||
           type == GL_3D_COLOR_TEXTURE || type == GL_4D_COLOR_TEXTURE;
}

PGL_API void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_select_state *s = &ctx->select;
    if (s->mode == GL_FEEDBACK) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "glFeedbackBuffer in feedback mode (5.3)");
        return;
    }
    if (size < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "size is negative (5.3)");
        return;
    }
    if (!buffer && size > 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "buffer is NULL and size is not 0");
        return;
    }
    if (!feedback_type_known(type)) {
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "type is not GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE or "
                      "GL_4D_COLOR_TEXTURE (5.3)");
        return;
    }
    s->feedback_buffer = buffer;
    s->feedback_size = size;
    s->feedback_type = type;
    s->feedback_given = 1;
}

void pgl_apply_pass_through(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_select_state *s = &ctx->select;
    if (s->mode != GL_FEEDBACK)
        return;
    pgl_select_log_begin(&s->log, s->batches);
    pgl_select_log_float(&s->log, (GLfloat)GL_PASS_THROUGH_TOKEN);
    pgl_select_log_float(&s->log, a[0].f);
    pgl_select_log_end(&s->log);
}

PGL_API void glPassThrough(GLfloat token)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_PASS_THROUGH, PGL_LF(token));
}
