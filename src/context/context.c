/* Context bookkeeping: the current context, error recording, initial state.
 *
 * The current context is per thread, as OSMesa's is. */
#include "context/context.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "context/process.h"
#include "geometry/geometry.h"

/* Every GL call reads it first, a million times a frame in immediate mode: the
 * initial-exec model makes that one load from the thread pointer instead of a call to
 * __tls_get_addr, which the default model for a shared library needs. It assumes
 * libpgl is loaded with the program (linked, as a GL library is), not dlopen'ed late;
 * glibc keeps static TLS room for a few such variables even then. */
static _Thread_local pgl_context *current_context __attribute__((tls_model("initial-exec")));

pgl_context *pgl_current_context(void)
{
    return current_context;
}

void pgl_set_current_context(pgl_context *ctx)
{
    current_context = ctx;
}

pgl_matrix_stack *pgl_current_stack(pgl_context *ctx)
{
    switch (ctx->gl.transform.matrix_mode) {
    case GL_PROJECTION: return &ctx->projection;
    case GL_TEXTURE: return &ctx->texture;
    default: return &ctx->modelview;
    }
}

static void identity(float m[16])
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = m[5] = m[10] = m[15] = 1.0f;
}

/* Initial values from the state tables of GL 1.1 chapter 6. */
void pgl_state_init(pgl_gl_state *s, int width, int height)
{
    memset(s, 0, sizeof *s);
    s->current.color[0] = s->current.color[1] = s->current.color[2] = s->current.color[3] = 1.0f;
    s->current.normal[2] = 1.0f;
    s->current.texcoord[3] = 1.0f;
    s->current.edge_flag = GL_TRUE;
    s->viewport.width = width;
    s->viewport.height = height;
    s->viewport.far_val = 1.0;
    s->transform.matrix_mode = GL_MODELVIEW;
    s->point.size = 1.0f;
    s->line.width = 1.0f;
    s->line.stipple_pattern = 0xFFFF;
    s->line.stipple_factor = 1;
    s->polygon.cull_face = GL_BACK;
    s->polygon.front_face = GL_CCW;
    s->polygon.mode_front = s->polygon.mode_back = GL_FILL;
    s->shading.shade_model = GL_SMOOTH;
    pgl_lighting_state_init(&s->lighting);
    pgl_fog_state_init(&s->fog);
    s->scissor.width = width;
    s->scissor.height = height;
    s->depth.func = GL_LESS;
    s->depth.mask = GL_TRUE;
    s->depth.clear = 1.0;
    s->color.mask[0] = s->color.mask[1] = s->color.mask[2] = s->color.mask[3] = GL_TRUE;
    s->color.dither = GL_TRUE;
    s->hint.perspective_correction = s->hint.point_smooth = s->hint.line_smooth =
        s->hint.polygon_smooth = s->hint.fog = GL_DONT_CARE;
    s->texture.env_mode = GL_MODULATE;
    pgl_texgen_init(&s->texture.gen);
    /* Colour operations and the buffers (GL 1.1 tables 6.15, 6.19). */
    s->color.ops.alpha_test = s->color.ops.blend = GL_FALSE;
    s->color.ops.alpha_func = GL_ALWAYS;
    s->color.ops.blend_src = GL_ONE;
    s->color.ops.blend_dst = GL_ZERO;
    s->color.ops.color_logic_op = s->color.ops.index_logic_op = GL_FALSE;
    s->color.ops.logic_op = GL_COPY;
    s->color.ops.draw_buffer = GL_FRONT;
    s->color.index_mask = 0xffffffffu;
    s->current.index = 1.0f;
    s->read_buffer = GL_FRONT;
    /* Stencil: the test passing, every outcome GL_KEEP, and both masks "all 1s" (table
     * 6.15) for the 8 bits a stencil buffer has, 0xff as Mesa 22 answers them. */
    s->stencil.func = GL_ALWAYS;
    s->stencil.value_mask = s->stencil.write_mask = 0xFFu;
    s->stencil.fail = s->stencil.zfail = s->stencil.zpass = GL_KEEP;
    for (int r = 0; r < 32; r++)
        s->polygon_stipple.rows[r] = 0xFFFFFFFFu;
    /* Evaluators (table 6.22): every map disabled, one-segment grids over [0, 1]. */
    s->eval.grid1_n = s->eval.grid2_n[0] = s->eval.grid2_n[1] = 1;
    s->eval.grid1_u[1] = s->eval.grid2_domain[1] = s->eval.grid2_domain[3] = 1.0f;
    pgl_pixel_state_init(s);
}

static void stack_init(pgl_matrix_stack *stack, float (*store)[16], int max_depth)
{
    stack->m = store;
    stack->depth = 1;
    stack->max_depth = max_depth;
    identity(store[0]);
}

void pgl_context_init(pgl_context *ctx)
{
    pgl_state_init(&ctx->gl, 0, 0);
    stack_init(&ctx->modelview, ctx->modelview_store, PGL_MAX_MODELVIEW_DEPTH);
    stack_init(&ctx->projection, ctx->projection_store, PGL_MAX_PROJECTION_DEPTH);
    stack_init(&ctx->texture, ctx->texture_store, PGL_MAX_TEXTURE_DEPTH);
    ctx->pack.alignment = ctx->unpack.alignment = 4;
    ctx->error = GL_NO_ERROR;
    pgl_debug_init(&ctx->debug);
    ctx->begin_mode = PGL_NO_PRIMITIVE;
    pgl_stream_init(&ctx->stream);
    ctx->draw_state_dirty = 1;
    ctx->y_up = GL_TRUE;
    pgl_array_state_init(&ctx->arrays);
    pgl_tex_table_init(&ctx->textures);
    pgl_select_init(&ctx->select);
    pgl_eval_maps_init(&ctx->eval_maps);
}

/* Growing the buffer again every frame is what costs: a 100,000-triangle glBegin/glEnd
 * is 20 MB of vertices, regrown by doubling into fresh pages (page faults, realloc
 * copies), which took longer than the frame's geometry. So the buffer stays from frame to
 * frame, as the stream's chunks do. Kept, it is a second copy of the largest primitive
 * (the stream holds the first); when a frame needed less than a quarter of it, it goes
 * back, so a huge primitive drawn once does not stay in memory twice. */
void pgl_context_trim_begin_buffer(pgl_context *ctx)
{
    const size_t keep_always = ((size_t)1 << 20) / sizeof(pgl_rvertex);
    if (ctx->begin_capacity > keep_always && ctx->begin_frame_peak < ctx->begin_capacity / 4 &&
        ctx->begin_mode == PGL_NO_PRIMITIVE) {
        free(ctx->begin_vertices);
        ctx->begin_vertices = NULL;
        ctx->begin_capacity = 0;
    }
    ctx->begin_frame_peak = 0;
}

void pgl_begin_cut_start(pgl_context *ctx, GLenum mode)
{
    ctx->begin_count = ctx->begin_kept = 0;
    pgl_share_current(&ctx->begin_cut.share, pgl_config_of(ctx->process));
    const pgl_share *s = &ctx->begin_cut.share;
    /* Strips, fans and polygons share vertices between units: kept whole. */
    const uint32_t k = pgl_geometry_unit_vertices(mode);
    /* In GL_SELECT and GL_FEEDBACK every rank keeps every vertex (select/select.h). */
    ctx->begin_cut.active = s->size > 1 && k > 0 && !pgl_select_active(&ctx->select);
    ctx->begin_cut.first_batch = ctx->begin_cut.batch = ctx->stream.next_batch;
    ctx->begin_cut.batch_vertices = s->batch * k;
    ctx->begin_cut.in_batch = 0;
    ctx->begin_cut.keep = !ctx->begin_cut.active || pgl_share_mine(s, ctx->begin_cut.batch);
}

pgl_rvertex *pgl_begin_grow(pgl_context *ctx)
{
    size_t cap = ctx->begin_capacity ? ctx->begin_capacity * 2 : 256;
    pgl_rvertex *v =
        cap <= SIZE_MAX / sizeof *v ? realloc(ctx->begin_vertices, cap * sizeof *v) : NULL;
    if (!v)
        return NULL;
    ctx->begin_vertices = v;
    ctx->begin_capacity = cap;
    return &ctx->begin_vertices[ctx->begin_kept++];
}

void pgl_begin_next_batch(pgl_context *ctx)
{
    ctx->begin_cut.in_batch = 0;
    ctx->begin_cut.batch++;
    ctx->begin_cut.keep = pgl_share_mine(&ctx->begin_cut.share, ctx->begin_cut.batch);
}
