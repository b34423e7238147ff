/* The table of state commands (api/state_ops.h) and the one path every state call
 * takes: check once, compile, execute.
 *
 * Workload: every state call of the application goes through pgl_state_call; a list's
 * replay goes through pgl_state_execute alone, with nothing to check again. */
#include "api/state_ops.h"

#include <string.h>

/* The entry table's PGL_LIST_OP rows, read as their check, apply and where. */
#define PGL_OP_CHECK(stem) pgl_check_##stem
#define PGL_OP_NO_CHECK NULL
#define PGL_OP_APPLY(stem) pgl_apply_##stem
#define PGL_OP_REPLAYED NULL
#define PGL_OP_OUTSIDE 1
#define PGL_OP_ANYWHERE 0
const pgl_state_op pgl_state_ops[PGL_LOP_COUNT] = {
#define PGL_LIST_OP(name, check, apply, where) \
    [PGL_LOP_##name] = {PGL_OP_##check, PGL_OP_##apply, PGL_OP_##where},
#define PGL_ENTRY(api, status, ret, name, params)
#include "api/entries.def"
};

GLenum pgl_state_check(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                       const char **why)
{
    const pgl_state_op *op = &pgl_state_ops[code];
    *why = NULL;
    if (!op->check)
        return GL_NO_ERROR;
    ctx->lists.checks++;
    return op->check(a, why);
}

void pgl_state_execute(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                       GLenum error, const char *why)
{
    const pgl_state_op *op = &pgl_state_ops[code];
    if (op->outside_only && ctx->begin_mode != PGL_NO_PRIMITIVE)
        pgl_error_why(ctx, GL_INVALID_OPERATION, PGL_WHY_INSIDE_BEGIN_END);
    else if (error != GL_NO_ERROR)
        pgl_error_why(ctx, error, why);
    else
        op->apply(ctx, a);
}

void pgl_state_call(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                    uint32_t n)
{
    const char *why;
    GLenum error = pgl_state_check(ctx, code, a, &why);
    if (ctx->lists.building) {
        int go_on = error == GL_NO_ERROR
                        ? pgl_list_save(ctx, code, a, n)
                        : pgl_list_save_error(ctx, error, pgl_state_ops[code].outside_only, why);
        if (!go_on)
            return;
    }
    pgl_state_execute(ctx, code, a, error, why);
}

void pgl_state_call_fv(pgl_context *ctx, pgl_list_opcode code, int n_enums, GLenum e0,
                       GLenum e1, const GLfloat *v, int count)
{
    pgl_list_arg a[6];
    memset(a, 0, sizeof a);
    a[0].u = e0;
    a[1].u = e1;
    for (int i = 0; i < count && i < 4; i++)
        a[n_enums + i].f = v[i];
    pgl_state_call(ctx, code, a, (uint32_t)n_enums + 4);
}
