/* The name stack and the hit flag (GL 1.1 section 5.2): glInitNames, glLoadName,
 * glPushName, glPopName.
 *
 * Outside GL_SELECT the four calls do nothing (no error, the stack unchanged), as the
 * specification and Mesa agree. In GL_SELECT each one that changes the stack first
 * closes the hit gathered since the last such event into a hit record; one that fails
 * on a full or empty stack changes nothing, the hit included (an error has no effect,
 * section 2.5; Mesa agrees, measured in probe.select_hits). Every hit-closing
 * event starts a new epoch: with partitioned streams, hits of different ranks in the
 * same epoch with the same names are one hit (select/merge.c).
 *
 * The calls are compiled into display lists; the stack errors depend on the state, so
 * they are found when the list runs. Between glBegin and glEnd: GL_INVALID_OPERATION. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"
#include "select/select.h"

void pgl_apply_init_names(pgl_context *ctx, const pgl_list_arg *a)
{
    (void)a;
    pgl_select_state *s = &ctx->select;
    if (s->mode != GL_SELECT)
        return;
    pgl_select_close_hit(s);
    s->name_depth = 0;
}

void pgl_apply_load_name(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_select_state *s = &ctx->select;
    if (s->mode != GL_SELECT)
        return;
    if (s->name_depth == 0) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "glLoadName with an empty name stack (5.2)");
        return;
    }
    pgl_select_close_hit(s);
    s->names[s->name_depth - 1] = a[0].u;
}

void pgl_apply_push_name(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_select_state *s = &ctx->select;
    if (s->mode != GL_SELECT)
        return;
    if (s->name_depth >= PGL_MAX_NAME_STACK_DEPTH) {
        pgl_error_why(ctx, GL_STACK_OVERFLOW, "glPushName on a full name stack (5.2)");
        return;
    }
    pgl_select_close_hit(s);
    s->names[s->name_depth++] = a[0].u;
}

void pgl_apply_pop_name(pgl_context *ctx, const pgl_list_arg *a)
{
    (void)a;
    pgl_select_state *s = &ctx->select;
    if (s->mode != GL_SELECT)
        return;
    if (s->name_depth == 0) {
        pgl_error_why(ctx, GL_STACK_UNDERFLOW, "glPopName on an empty name stack (5.2)");
        return;
    }
    pgl_select_close_hit(s);
    s->name_depth--;
}

PGL_API void glInitNames(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL0(ctx, PGL_LOP_INIT_NAMES);
}

PGL_API void glLoadName(GLuint name)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_LOAD_NAME, PGL_LU(name));
}

PGL_API void glPushName(GLuint name)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_PUSH_NAME, PGL_LU(name));
}

PGL_API void glPopName(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL0(ctx, PGL_LOP_POP_NAME);
}
