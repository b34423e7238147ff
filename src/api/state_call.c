/* The table of state commands (api/state_ops.h) and the one path every state call
 * takes: check once, compile, execute.
 *
 * Workload: every state call of the application goes through pgl_state_call; a list's
 * replay goes through pgl_state_execute alone, with nothing to check again. */
#include "api/state_ops.h"

#include <string.h>

#define OUT 1 /* outside_only */
const pgl_state_op pgl_state_ops[PGL_LOP_COUNT] = {
    [PGL_LOP_BEGIN] = {pgl_check_begin, pgl_apply_begin, OUT},
    [PGL_LOP_END] = {NULL, pgl_apply_end, 0},
    [PGL_LOP_LIST_BASE] = {NULL, pgl_apply_list_base, OUT},
    [PGL_LOP_MATRIX_MODE] = {pgl_check_matrix_mode, pgl_apply_matrix_mode, OUT},
    [PGL_LOP_LOAD_IDENTITY] = {NULL, pgl_apply_load_identity, OUT},
    [PGL_LOP_LOAD_MATRIX] = {NULL, pgl_apply_load_matrix, OUT},
    [PGL_LOP_MULT_MATRIX] = {NULL, pgl_apply_mult_matrix, OUT},
    [PGL_LOP_PUSH_MATRIX] = {NULL, pgl_apply_push_matrix, OUT},
    [PGL_LOP_POP_MATRIX] = {NULL, pgl_apply_pop_matrix, OUT},
    [PGL_LOP_ROTATE] = {NULL, pgl_apply_rotate, OUT},
    [PGL_LOP_SCALE] = {NULL, pgl_apply_scale, OUT},
    [PGL_LOP_TRANSLATE] = {NULL, pgl_apply_translate, OUT},
    [PGL_LOP_FRUSTUM] = {pgl_check_frustum, pgl_apply_frustum, OUT},
    [PGL_LOP_ORTHO] = {pgl_check_ortho, pgl_apply_ortho, OUT},
    [PGL_LOP_VIEWPORT] = {pgl_check_viewport, pgl_apply_viewport, OUT},
    [PGL_LOP_DEPTH_RANGE] = {NULL, pgl_apply_depth_range, OUT},
    [PGL_LOP_CLIP_PLANE] = {pgl_check_clip_plane, pgl_apply_clip_plane, OUT},
    [PGL_LOP_SHADE_MODEL] = {pgl_check_shade_model, pgl_apply_shade_model, OUT},
    [PGL_LOP_POINT_SIZE] = {pgl_check_positive_size, pgl_apply_point_size, OUT},
    [PGL_LOP_LINE_WIDTH] = {pgl_check_positive_size, pgl_apply_line_width, OUT},
    [PGL_LOP_CULL_FACE] = {pgl_check_cull_face, pgl_apply_cull_face, OUT},
    [PGL_LOP_FRONT_FACE] = {pgl_check_front_face, pgl_apply_front_face, OUT},
    [PGL_LOP_POLYGON_MODE] = {pgl_check_polygon_mode, pgl_apply_polygon_mode, OUT},
    [PGL_LOP_SCISSOR] = {pgl_check_scissor, pgl_apply_scissor, OUT},
    [PGL_LOP_DEPTH_FUNC] = {pgl_check_depth_func, pgl_apply_depth_func, OUT},
    [PGL_LOP_DEPTH_MASK] = {NULL, pgl_apply_depth_mask, OUT},
    [PGL_LOP_COLOR_MASK] = {NULL, pgl_apply_color_mask, OUT},
    [PGL_LOP_CLEAR] = {pgl_check_clear, pgl_apply_clear, OUT},
    [PGL_LOP_CLEAR_COLOR] = {NULL, pgl_apply_clear_color, OUT},
    [PGL_LOP_CLEAR_DEPTH] = {NULL, pgl_apply_clear_depth, OUT},
    [PGL_LOP_HINT] = {pgl_check_hint, pgl_apply_hint, OUT},
    [PGL_LOP_ENABLE] = {pgl_check_enable, pgl_apply_enable, OUT},
    [PGL_LOP_DISABLE] = {pgl_check_enable, pgl_apply_disable, OUT},
    [PGL_LOP_PUSH_ATTRIB] = {NULL, pgl_apply_push_attrib, OUT},
    [PGL_LOP_POP_ATTRIB] = {NULL, pgl_apply_pop_attrib, OUT},
    [PGL_LOP_LIGHT] = {pgl_check_light, pgl_apply_light, OUT},
    [PGL_LOP_LIGHT_MODEL] = {pgl_check_light_model, pgl_apply_light_model, OUT},
    /* The one state call GL allows between glBegin and glEnd. */
    [PGL_LOP_MATERIAL] = {pgl_check_material, pgl_apply_material, 0},
    [PGL_LOP_COLOR_MATERIAL] = {pgl_check_color_material, pgl_apply_color_material, OUT},
    [PGL_LOP_FOG] = {pgl_check_fog, pgl_apply_fog, OUT},
};
#undef OUT

GLenum pgl_state_check(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a)
{
    const pgl_state_op *op = &pgl_state_ops[code];
    if (!op->check)
        return GL_NO_ERROR;
    ctx->lists.checks++;
    return op->check(a);
}

void pgl_state_execute(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                       GLenum error)
{
    const pgl_state_op *op = &pgl_state_ops[code];
    if (op->outside_only && ctx->begin_mode != PGL_NO_PRIMITIVE)
        error = GL_INVALID_OPERATION;
    else if (error == GL_NO_ERROR)
        error = op->apply(ctx, a);
    if (error != GL_NO_ERROR)
        pgl_error(ctx, error);
}

void pgl_state_call(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *a,
                    uint32_t n)
{
    GLenum error = pgl_state_check(ctx, code, a);
    if (ctx->lists.building) {
        int go_on = error == GL_NO_ERROR
                        ? pgl_list_save(ctx, code, a, n)
                        : pgl_list_save_error(ctx, error, pgl_state_ops[code].outside_only);
        if (!go_on)
            return;
    }
    pgl_state_execute(ctx, code, a, error);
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
