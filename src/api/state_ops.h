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
 *     execution (a full or empty stack, glEnd outside glBegin).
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

typedef GLenum (*pgl_state_check_fn)(const pgl_list_arg *a);
typedef GLenum (*pgl_state_apply_fn)(pgl_context *ctx, const pgl_list_arg *a);

typedef struct pgl_state_op {
    pgl_state_check_fn check;   /* NULL: every argument is valid */
    pgl_state_apply_fn apply;   /* NULL: not a state op (geometry, list calls) */
    uint8_t outside_only;
} pgl_state_op;

extern const pgl_state_op pgl_state_ops[PGL_LOP_COUNT];

/* The error check finds in a (GL_NO_ERROR when none), counted in ctx->lists.checks. */
GLenum pgl_state_check(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a);
/* Executes a call whose check answered error: the glBegin/glEnd rule, then error or
 * apply. Replay passes GL_NO_ERROR: a list holds only calls that passed. */
void pgl_state_execute(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                       GLenum error);
/* What replay does with a state op of a list (its check passed when compiled): the
 * glBegin/glEnd rule, then apply. Inline: this is the whole per-op cost of replay. */
static inline void pgl_state_replay(pgl_context *ctx, const pgl_state_op *op,
                                    const pgl_list_arg *a)
{
    GLenum error = op->outside_only && ctx->begin_mode != PGL_NO_PRIMITIVE
                       ? (GLenum)GL_INVALID_OPERATION
                       : op->apply(ctx, a);
    if (error != GL_NO_ERROR)
        pgl_error(ctx, error);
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

/* The check and apply functions of the table, by the file that owns the state. */
/* api/transform.c */
GLenum pgl_check_matrix_mode(const pgl_list_arg *a);
GLenum pgl_apply_matrix_mode(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_load_identity(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_load_matrix(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_mult_matrix(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_push_matrix(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_pop_matrix(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_rotate(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_scale(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_translate(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_frustum(const pgl_list_arg *a);
GLenum pgl_apply_frustum(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_ortho(const pgl_list_arg *a);
GLenum pgl_apply_ortho(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_viewport(const pgl_list_arg *a);
GLenum pgl_apply_viewport(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_depth_range(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_clip_plane(const pgl_list_arg *a);
GLenum pgl_apply_clip_plane(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_shade_model(const pgl_list_arg *a);
GLenum pgl_apply_shade_model(pgl_context *ctx, const pgl_list_arg *a);
/* api/rasterization.c */
GLenum pgl_check_positive_size(const pgl_list_arg *a); /* glPointSize, glLineWidth */
GLenum pgl_apply_point_size(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_line_width(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_cull_face(const pgl_list_arg *a);
GLenum pgl_apply_cull_face(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_front_face(const pgl_list_arg *a);
GLenum pgl_apply_front_face(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_polygon_mode(const pgl_list_arg *a);
GLenum pgl_apply_polygon_mode(pgl_context *ctx, const pgl_list_arg *a);
/* api/framebuffer.c */
GLenum pgl_check_scissor(const pgl_list_arg *a);
GLenum pgl_apply_scissor(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_depth_func(const pgl_list_arg *a);
GLenum pgl_apply_depth_func(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_depth_mask(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_color_mask(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_clear(const pgl_list_arg *a);
GLenum pgl_apply_clear(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_clear_color(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_clear_depth(pgl_context *ctx, const pgl_list_arg *a);
/* api/get.c */
GLenum pgl_check_hint(const pgl_list_arg *a);
GLenum pgl_apply_hint(pgl_context *ctx, const pgl_list_arg *a);
/* api/enable.c */
GLenum pgl_check_enable(const pgl_list_arg *a);
GLenum pgl_apply_enable(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_disable(pgl_context *ctx, const pgl_list_arg *a);
/* api/attrib.c */
GLenum pgl_apply_push_attrib(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_pop_attrib(pgl_context *ctx, const pgl_list_arg *a);
/* api/lists.c */
GLenum pgl_apply_list_base(pgl_context *ctx, const pgl_list_arg *a);
/* api/lighting.c: the enums, then four floats (pgl_state_call_fv). */
GLenum pgl_check_light(const pgl_list_arg *a);
GLenum pgl_apply_light(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_light_model(const pgl_list_arg *a);
GLenum pgl_apply_light_model(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_material(const pgl_list_arg *a);
GLenum pgl_apply_material(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_check_color_material(const pgl_list_arg *a);
GLenum pgl_apply_color_material(pgl_context *ctx, const pgl_list_arg *a);
/* api/fog.c */
GLenum pgl_check_fog(const pgl_list_arg *a);
GLenum pgl_apply_fog(pgl_context *ctx, const pgl_list_arg *a);
/* api/begin_end.c: glBegin (mode) and glEnd, and the current attributes a list sets
 * (its SET_CURRENT op) as glColor, glNormal, glTexCoord and glEdgeFlag set them. */
GLenum pgl_check_begin(const pgl_list_arg *a);
GLenum pgl_apply_begin(pgl_context *ctx, const pgl_list_arg *a);
GLenum pgl_apply_end(pgl_context *ctx, const pgl_list_arg *a);
void pgl_current_color(pgl_context *ctx, const float c[4]);
void pgl_current_normal(pgl_context *ctx, const float n[3]);
void pgl_current_texcoord(pgl_context *ctx, const float t[4]);
void pgl_current_edge(pgl_context *ctx, GLboolean flag);

#endif
