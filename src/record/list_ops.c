/* Executing display lists (see list.h).
 *
 * A state call was checked when it was compiled, so it goes straight to its apply
 * function (api/state_ops.h), the one an immediate call ends in, with the glBegin/glEnd
 * rule as the only test; geometry, errors and list calls have a replay function here. A
 * PRIMITIVE op puts a stream command pointing at the list's vertices (no copy), with a
 * small PATCH source when some vertices inherit current attributes from the call. */
#include "record/list.h"

#include <stdlib.h>
#include <string.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "record/record.h"
#include "record/vsource.h"

typedef void (*replay_fn)(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n);

static int inherits(const pgl_list_arg *inherit)
{
    return inherit[0].u | inherit[1].u | inherit[2].u | inherit[3].u;
}

static void patch_source(const pgl_context *ctx, const pgl_rvertex *v,
                         const pgl_list_arg *inherit, pgl_vsource *src)
{
    memset(src, 0, sizeof *src);
    src->kind = PGL_VSRC_PATCH;
    src->current = ctx->gl.current;
    src->vertices = v;
    for (int i = 0; i < 4; i++)
        src->inherit[i] = inherit[i].u;
}

/* Appends vertices to the primitive glBegin opened, as the glVertex calls would. */
static void append_open(pgl_context *ctx, const pgl_rvertex *v, uint32_t count,
                        const pgl_list_arg *inherit)
{
    if (ctx->begin_mode == PGL_NO_PRIMITIVE || count == 0)
        return;
    pgl_vsource src;
    patch_source(ctx, v, inherit, &src);
    /* Like a glVertex, each takes the materials set so far inside this glBegin/glEnd:
     * a compiled glMaterial between the list's glBegin and glEnd splits the primitive
     * into runs, and this is how the runs after it see the material it set. One at a
     * time, since glBegin's cut may keep only some (context.h). */
    const uint16_t material = (uint16_t)ctx->begin_material_count;
    for (uint32_t i = 0; i < count; i++) {
        pgl_rvertex *out = pgl_begin_next_vertex(ctx);
        if (!out) {
            pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                          "no memory for the vertices of this glBegin/glEnd");
            return;
        }
        pgl_vsource_gather(&src, i, 1, out);
        out->material = material;
    }
}

static float *args_to_floats(float *v, const pgl_list_arg *a, int count)
{
    for (int i = 0; i < count; i++)
        v[i] = a[i].f;
    return v;
}

static void r_error(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)l; (void)n;
    /* The entry point that runs is glCallList; the reason is the compiled call's. */
    if (a[1].u && ctx->begin_mode != PGL_NO_PRIMITIVE)
        pgl_error_why(ctx, GL_INVALID_OPERATION,
                      "a list run between glBegin and glEnd holds a command not allowed "
                      "there (2.6.3, 5.4)");
    else
        pgl_error_why(ctx, a[0].u, a[2].why);
}

static void r_set_current(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)l; (void)n;
    unsigned mask = a[0].u;
    float v[4];
    if (mask & (1u << PGL_VATTR_COLOR))
        pgl_current_color(ctx, args_to_floats(v, a + 1, 4));
    if (mask & (1u << PGL_VATTR_NORMAL))
        pgl_current_normal(ctx, args_to_floats(v, a + 5, 3));
    if (mask & (1u << PGL_VATTR_TEXCOORD))
        pgl_current_texcoord(ctx, args_to_floats(v, a + 8, 4));
    if (mask & (1u << PGL_VATTR_EDGE))
        pgl_current_edge(ctx, (GLboolean)a[12].u);
}

static void r_primitive(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)n;
    GLenum mode = a[0].u;
    const pgl_rvertex *v = l->vertices + a[1].u;
    uint32_t count = a[2].u;
    if (ctx->begin_mode != PGL_NO_PRIMITIVE) {
        /* A primitive the list holds whole: a glRect, glDrawArrays or glDrawElements,
         * or a glBegin/glEnd with only vertices and their attributes between. Each is
         * one drawing command, refused between glBegin and glEnd and then without any
         * effect, as glRect or glDrawArrays made there directly: the primitive open
         * at the call goes on untouched. Mesa does the same (also for a compiled
         * glBegin/glEnd, where the letter of 5.4 would have its vertices join the
         * open primitive: docs/differences.md). A glBegin whose primitive the list
         * splits is a BEGIN op instead, replayed call by call. */
        pgl_error_why(ctx, GL_INVALID_OPERATION,
                      "a list run between glBegin and glEnd draws a primitive (glBegin, "
                      "glRect, glDrawArrays or glDrawElements) (2.6.3, 5.4)");
        return;
    }
    if (count == 0)
        return;
    if (inherits(a + 3)) {
        pgl_vsource src;
        patch_source(ctx, v, a + 3, &src);
        pgl_record_primitive_ref(ctx, mode, NULL, count, &src);
    } else {
        pgl_record_primitive_ref(ctx, mode, v, count, NULL);
    }
    l->drawn_in = ctx->stream.frame + 1;
}

static void r_vertices(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)n;
    append_open(ctx, l->vertices + a[0].u, a[1].u, a + 2);
}

static void r_call_list(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)l; (void)n;
    pgl_list_execute(ctx, a[0].u);
}

static void r_call_lists(pgl_context *ctx, pgl_list *l, const pgl_list_arg *a, uint32_t n)
{
    (void)l;
    /* The base is the one current when the list runs (GL 1.1 section 5.4). */
    for (uint32_t i = 0; i < n; i++)
        pgl_list_execute(ctx, ctx->gl.list.base + a[i].u);
}

static const replay_fn replay[PGL_LOP_COUNT] = {
    [PGL_LOP_ERROR] = r_error,
    [PGL_LOP_SET_CURRENT] = r_set_current,
    [PGL_LOP_PRIMITIVE] = r_primitive,
    [PGL_LOP_VERTICES] = r_vertices,
    [PGL_LOP_CALL_LIST] = r_call_list,
    [PGL_LOP_CALL_LISTS] = r_call_lists,
};

void pgl_list_execute(pgl_context *ctx, GLuint name)
{
    /* Once the frame could not record (GL_OUT_OF_MEMORY was given, GL 1.1 section 2.5:
     * what the commands do is undefined), lists are not executed: a nest of lists calling
     * each other many times over then unwinds at once instead of running for ever. */
    if (ctx->lists.depth >= PGL_MAX_LIST_NESTING || ctx->stream.out_of_memory)
        return;
    pgl_list *l = pgl_list_lookup(&ctx->lists.table, name);
    if (!l)
        return;
    pgl_list *building = ctx->lists.building;
    ctx->lists.building = NULL;
    ctx->lists.depth++;
    for (size_t at = 0; at < l->used;) {
        const pgl_list_op *op = (const pgl_list_op *)(const void *)&l->ops[at];
        const pgl_state_op *state = &pgl_state_ops[op->code];
        /* A state call was checked when compiled: only apply it. */
        if (state->apply)
            pgl_state_replay(ctx, state, &l->ops[at + 1]);
        else
            replay[op->code](ctx, l, &l->ops[at + 1], op->n);
        at += 1 + op->n;
    }
    ctx->lists.depth--;
    ctx->lists.building = building;
}
