/* State-setting GL commands split in two: a check of the arguments and the change it
 * makes, shared by the immediate call and display-list replay.
 *
 * Each command that a display list compiles as one operation has a row in
 * pgl_state_ops, indexed by its list opcode (record/list.h), with its arguments in the
 * same pgl_list_arg layout the list stores:
 *   - check: a pure function of the arguments (enums, ranges), the errors GL 1.1 fixes
 *     whatever the state. It runs once per call: in an immediate call, or when a list
 *     compiles the call. A list keeps the call only when it passed, and otherwise keeps
 *     the error it found instead (an ERROR op), which is generated when the list runs,
 *     as section 5.4 requires of a compiled command.
 *   - apply: the change itself, with only the errors that depend on the state met at
 *     execution (a full or empty stack, glEnd outside glBegin), which it records itself
 *     with their reasons (pgl_error_why).
 *   - outside_only: the command is GL_INVALID_OPERATION between glBegin and glEnd; that
 *     is state at execution too, so replay tests it before apply, as the immediate call
 *     does before raising its check's error.
 * So an immediate call is check + apply, and a list replays apply alone: there is one
 * implementation of each state change, and a list called many times validates nothing
 * again. ctx->lists.checks counts the checks run (tests read it). */
#ifndef PGL_API_STATE_OPS_H
#define PGL_API_STATE_OPS_H

#include <GL/gl.h>
#include <stdint.h>

#include "context/context.h"
#include "record/list.h"

/* A check returns the error and, with it, sets *why to a static string that names the
 * argument and the rule it breaks (context/debug.h). */
typedef GLenum (*pgl_state_check_fn)(const pgl_list_arg *a, const char **why);
typedef void (*pgl_state_apply_fn)(pgl_context *ctx, const pgl_list_arg *a);

typedef struct pgl_state_op {
    pgl_state_check_fn check;   /* NULL: every argument is valid */
    pgl_state_apply_fn apply;   /* NULL: not a state op (geometry, list calls) */
    uint8_t outside_only;
} pgl_state_op;

extern const pgl_state_op pgl_state_ops[PGL_LOP_COUNT];

/* In a check: returns error, with its reason. */
static inline GLenum pgl_reject(const char **why, GLenum error, const char *reason)
{
    *why = reason;
    return error;
}

/* The error check finds in a (GL_NO_ERROR when none) and its reason, counted in
 * ctx->lists.checks. */
GLenum pgl_state_check(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                       const char **why);
/* Executes a call whose check answered error (for why): the glBegin/glEnd rule, then
 * error or apply. */
void pgl_state_execute(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                       GLenum error, const char *why);
/* What replay does with a state op of a list (its check passed when compiled): the
 * glBegin/glEnd rule, then apply. Inline: this is the whole per-op cost of replay. */
static inline void pgl_state_replay(pgl_context *ctx, const pgl_state_op *op,
                                    const pgl_list_arg *a)
{
    if (op->outside_only && ctx->begin_mode != PGL_NO_PRIMITIVE)
        pgl_error_why(ctx, GL_INVALID_OPERATION, PGL_WHY_INSIDE_BEGIN_END);
    else
        op->apply(ctx, a);
}
/* A whole state call from an entry point: check; compile it into the list being built
 * (the call, or its error); execute it unless the list is GL_COMPILE only. */
void pgl_state_call(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                    uint32_t n);
/* The same for the vector forms of glLight, glLightModel, glMaterial and glFog: n_enums
 * (1 or 2) enums e0, e1, then count (at most 4) values of v, stored as four (the rest
 * zero) so that apply gets a full vector whatever the parameter; only count values are
 * read from v (a scalar parameter may come from a pointer to one value). */
void pgl_state_call_fv(pgl_context *ctx, pgl_list_opcode code, int n_enums, GLenum e0,
                       GLenum e1, const GLfloat *v, int count);

#define PGL_STATE_CALL(ctx, code, ...)                                                  \
    do {                                                                                \
        const pgl_list_arg state_args_[] = {__VA_ARGS__};                               \
        pgl_state_call((ctx), (code), state_args_,                                      \
                       (uint32_t)(sizeof state_args_ / sizeof state_args_[0]));         \
    } while (0)
#define PGL_STATE_CALL0(ctx, code) pgl_state_call((ctx), (code), NULL, 0)

/* The check and apply functions the entry table names, each defined by the file that
 * owns its state (transform.c, lighting.c, ...). A check shared by two operations is
 * declared twice, which C allows. */
#define PGL_DECLARE_CHECK(stem) GLenum pgl_check_##stem(const pgl_list_arg *a, const char **why);
#define PGL_DECLARE_NO_CHECK
#define PGL_DECLARE_APPLY(stem) void pgl_apply_##stem(pgl_context *ctx, const pgl_list_arg *a);
#define PGL_DECLARE_REPLAYED
#define PGL_LIST_OP(name, check, apply, where) PGL_DECLARE_##check PGL_DECLARE_##apply
#define PGL_ENTRY(api, status, ret, name, params)
#include "api/entries.def"
#undef PGL_DECLARE_CHECK
#undef PGL_DECLARE_NO_CHECK
#undef PGL_DECLARE_APPLY
#undef PGL_DECLARE_REPLAYED

/* api/begin_end.c: the current attributes a list sets (its SET_CURRENT op) as glColor,
 * glNormal, glTexCoord and glEdgeFlag set them. */
void pgl_current_color(pgl_context *ctx, const float c[4]);
void pgl_current_normal(pgl_context *ctx, const float n[3]);
void pgl_current_texcoord(pgl_context *ctx, const float t[4]);
void pgl_current_edge(pgl_context *ctx, GLboolean flag);

#endif
