/* glRenderMode and glSelectBuffer (GL 1.1 sections 5.2, 5.3), and the selection and
 * feedback state of a context.
 *
 * glRenderMode leaving GL_SELECT or GL_FEEDBACK returns the hit records or values
 * written, or -1 when they did not fit (output.c); the name stack is emptied and the
 * hit flag cleared. Entering a mode starts a new log. On several ranks the call is
 * collective: it ends a pending frame (what GL_RENDER drew before must be drawn before
 * anything after it) and, with partitioned streams, merges the ranks' logs.
 *
 * Errors: GL_INVALID_ENUM for a mode that is none of the three; GL_INVALID_OPERATION
 * between glBegin and glEnd, and for GL_SELECT (GL_FEEDBACK) before glSelectBuffer
 * (glFeedbackBuffer) was ever called. A refused call leaves the mode as it was (section
 * 2.5; Mesa 22 enters the mode anyway: docs/differences.md). Neither command is
 * compiled into display lists (5.4). */
#include <GL/gl.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "context/context.h"
#include "context/process.h"
#include "frame/config.h"
#include "frame/frame.h"
#include "record/stream.h"
#include "pgl_visibility.h"
#include "select/select.h"

void pgl_select_init(pgl_select_state *s)
{
    memset(s, 0, sizeof *s);
    s->mode = GL_RENDER;
    s->feedback_type = GL_2D;
    s->hit_min = 1.0f;
    s->hit_max = 0.0f;
}

/* Whether this rank's log must be merged with the other ranks'. */
static int merging(pgl_context *ctx)
{
    return pgl_config_of(ctx->process)->streams == PGL_PARTITIONED && pgl_comm_size() > 1;
}

/* Leaves the current mode: its answer. */
static GLint leave_mode(pgl_context *ctx)
{
    pgl_select_state *s = &ctx->select;
    const GLenum left = s->mode;
    if (left == GL_RENDER)
        return 0;
    pgl_frame_finish_before_rebind(ctx);
    /* No rank had a frame to end; what the pass recorded and took out again is given
     * back (every rank comes here alike), so that passes without frames in between do
     * not pile up in the stream's arena. */
    if (ctx->stream.commands == 0 && ctx->stream.bytes > 0)
        pgl_stream_reset(&ctx->stream);
    if (left == GL_SELECT)
        pgl_select_close_hit(s);
    int short_of_memory = 0;
    if (merging(ctx))
        short_of_memory = pgl_select_merge(s, left == GL_SELECT) != 0;
    GLint result = pgl_select_write(s, left, short_of_memory);
    s->name_depth = 0;
    s->hit = 0;
    s->hit_min = 1.0f;
    s->hit_max = 0.0f;
    s->hits = 0;
    s->epoch = 0;
    s->batches = 0;
    pgl_select_log_reset(&s->log, 0);
    s->mode = GL_RENDER;
    return result;
}

PGL_API GLint glRenderMode(GLenum mode)
{
    PGL_GET_CONTEXT_OR(ctx, 0);
    PGL_OUTSIDE_BEGIN_END_OR(ctx, 0);
    pgl_select_state *s = &ctx->select;
    if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "mode is not GL_RENDER, GL_SELECT or GL_FEEDBACK (5)");
        return 0;
    }
    if (mode == GL_SELECT && !s->select_given) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "GL_SELECT before any glSelectBuffer (5.2)");
        return 0;
    }
    if (mode == GL_FEEDBACK && !s->feedback_given) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "GL_FEEDBACK before any glFeedbackBuffer (5.3)");
        return 0;
    }
    GLint result = leave_mode(ctx);
    if (mode != GL_RENDER) {
        const GLsizei size = mode == GL_SELECT ? s->select_size : s->feedback_size;
        pgl_select_log_reset(&s->log, (uint64_t)size);
        s->mode = mode;
    }
    return result;
}

PGL_API void glSelectBuffer(GLsizei size, GLuint *buffer)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_select_state *s = &ctx->select;
    /* In Mesa's order (probe.select_errors). */
    if (size < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "size is negative (5.2)");
        return;
    }
    if (s->mode == GL_SELECT) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "glSelectBuffer in selection mode (5.2)");
        return;
    }
    /* A NULL buffer is taken, as by Mesa, and never written. */
    s->select_buffer = buffer;
    s->select_size = size;
    s->select_given = 1;
}
