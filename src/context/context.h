/* The rendering context: everything one OSMesa context owns.
 *
 * Entry points fetch the current context once (PGL_GET_CONTEXT) and pass it down as the
 * first parameter of everything below; no code under the API edge reads a global. */
#ifndef PGL_CONTEXT_H
#define PGL_CONTEXT_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdint.h>

#include "context/client.h"
#include "context/debug.h"
#include "context/eval_maps.h"
#include "context/state.h"
#include "fragment/fragment.h"
#include "record/list.h"
#include "record/share.h"
#include "select/select.h"
#include "record/stream.h"
#include "record/vsource.h"
#include "texture/object.h"

/* glBegin has not been called (GL's "outside glBegin/glEnd"). */
#define PGL_NO_PRIMITIVE 0xFFFFu

typedef struct pgl_matrix_stack {
    float (*m)[16];             /* m[0] is the bottom; m[depth - 1] the current matrix */
    int depth, max_depth;
} pgl_matrix_stack;

struct osmesa_context {
    pgl_gl_state gl;
    pgl_matrix_stack modelview, projection, texture;
    float modelview_store[PGL_MAX_MODELVIEW_DEPTH][16];
    float projection_store[PGL_MAX_PROJECTION_DEPTH][16];
    float texture_store[PGL_MAX_TEXTURE_DEPTH][16];
    pgl_pixel_store pack, unpack;

    GLenum error;               /* first unread error, GL_NO_ERROR when none */

    /* Vertex arrays and the attribute stacks (context/client.h); display lists
     * (record/list.h); arrays_stable: pglArraysStable, draw calls reference the
     * application's arrays instead of copying them. */
    pgl_array_state arrays;
    GLboolean arrays_stable;
    pgl_attrib_level attrib_stack[PGL_MAX_ATTRIB_DEPTH];
    int attrib_depth;
    pgl_client_level client_stack[PGL_MAX_CLIENT_ATTRIB_DEPTH];
    int client_depth;
    pgl_lists lists;
    pgl_vscratch vscratch;      /* replay-time conversion of vertex sources */
    pgl_tex_table textures;     /* texture objects (texture/object.h) */

    /* glBegin/glEnd in progress: mode, or PGL_NO_PRIMITIVE. begin_count counts the
     * vertices given, begin_kept those stored in begin_vertices: with replicated
     * streams a rank stores only the vertices of its own batches (record/share.h), as
     * the primitive's batches are known at glBegin (begin_cut). */
    GLenum begin_mode;
    pgl_rvertex *begin_vertices;
    size_t begin_count, begin_kept, begin_capacity;
    size_t begin_frame_peak;    /* the frame's most vertices stored by one glBegin/glEnd */
    struct {
        int active;             /* cutting: several ranks share and units are separate */
        pgl_share share;        /* as at glBegin */
        uint64_t first_batch;   /* the primitive's first batch */
        uint64_t batch;         /* the batch of the next vertex */
        uint32_t batch_vertices, in_batch;
        int keep;               /* the next vertex is in this rank's batch */
    } begin_cut;
    pgl_rvertex begin_discard;  /* where a vertex another rank draws goes */
    /* glMaterial between glBegin and glEnd (api/lighting.c): the materials after each
     * such call, front and back; a vertex records how many had been made before it. */
    pgl_material (*begin_materials)[2];
    size_t begin_material_count, begin_material_capacity;
    struct pgl_cmd_state *begin_state; /* the state command the primitive is drawn with */

    /* The frame being recorded. draw_state_dirty: GL state a primitive is drawn with
     * changed since the last PGL_CMD_STATE. */
    pgl_stream stream;
    int draw_state_dirty;

    /* The application's buffer (OSMesaMakeCurrent) and how to write into it. */
    GLenum format;              /* OSMESA_RGBA, ... */
    int depth_bits, stencil_bits, accum_bits;
    void *buffer;
    GLsizei width, height;
    GLint user_row_length;      /* OSMESA_ROW_LENGTH, 0: the width */
    GLboolean y_up;             /* OSMESA_Y_UP */
    int bound_once;             /* the viewport and scissor took the first buffer's size */

    /* The rows of the framebuffer this rank owns, and what the frame stage keeps
     * between frames (exchange, assembled image, statistics: frame/frame.c). */
    pgl_band band;
    struct pgl_frame_data *frame;
    /* The whole depth buffer in OSMesa's layout, made on demand by OSMesaGetDepthBuffer. */
    void *depth_export;
    size_t depth_export_bytes;

    /* The debug channel (context/debug.h): the entry point being run, as
     * PGL_GET_CONTEXT names it, and the last message. */
    const char *entry;
    pgl_debug debug;
    /* The process the context renders in (context/process.h), set at creation; the
     * frame layer hands its parts down from here. */
    struct pgl_process *process;
    /* Selection and feedback: the render mode, the name stack, the buffers and this
     * rank's log of the pass (select/select.h). */
    pgl_select_state select;
    /* The evaluators' maps (context/eval_maps.h), their control points copied at glMap. */
    pgl_eval_maps eval_maps;
};

typedef struct osmesa_context pgl_context;

/* Sets a zeroed context to GL's initial state (no buffer bound yet). */
void pgl_context_init(pgl_context *ctx);

/* At the end of a frame: keeps the glBegin/glEnd vertex buffer for the next frame when
 * this frame needed about as much, gives it back when it is far larger. */
void pgl_context_trim_begin_buffer(pgl_context *ctx);

/* glBegin's side of the cut: which of the primitive's vertices this rank stores. */
void pgl_begin_cut_start(pgl_context *ctx, GLenum mode);
/* The slow paths of pgl_begin_next_vertex: growing the buffer (the new slot, or NULL),
 * and the step to the next batch. */
pgl_rvertex *pgl_begin_grow(pgl_context *ctx);
void pgl_begin_next_batch(pgl_context *ctx);

/* Where the primitive's next vertex goes: a slot of begin_vertices when this rank keeps
 * it, else begin_discard; NULL when memory is short. Counts it either way. Inline: every
 * rank of a replicated stream comes here for every vertex of the frame. */
static inline pgl_rvertex *pgl_begin_next_vertex(pgl_context *ctx)
{
    pgl_rvertex *slot;
    if (!ctx->begin_cut.keep)
        slot = &ctx->begin_discard;
    else if (ctx->begin_kept < ctx->begin_capacity)
        slot = &ctx->begin_vertices[ctx->begin_kept++];
    else if (!(slot = pgl_begin_grow(ctx)))
        return NULL;
    ctx->begin_count++;
    if (ctx->begin_cut.active && ++ctx->begin_cut.in_batch == ctx->begin_cut.batch_vertices)
        pgl_begin_next_batch(ctx);
    return slot;
}

/* The texture object bound to the 1D (dims 1) or 2D (dims 2) target. A deleted bound
 * object's binding reverts to 0 (texture/object.h), so a binding always names one. */
static inline pgl_tex_object *pgl_tex_bound(pgl_context *ctx, int dims)
{
    const GLuint name = dims == 2 ? ctx->gl.texture.binding_2d : ctx->gl.texture.binding_1d;
    pgl_tex_object *obj = name ? pgl_tex_lookup(&ctx->textures, name) : NULL;
    if (obj)
        return obj;
    return dims == 2 ? &ctx->textures.default_2d : &ctx->textures.default_1d;
}

/* The calling thread's current context, or NULL. */
pgl_context *pgl_current_context(void);
void pgl_set_current_context(pgl_context *ctx);

/* Records error unless an earlier one is still unread (GL 1.1 section 2.5), and reports
 * it with section 2.5's general meaning; pgl_error_why (context/debug.h) says more. */
static inline void pgl_error(pgl_context *ctx, GLenum error)
{
    pgl_error_why(ctx, error, NULL);
}

/* The matrix stack glMatrixMode selects, and its current matrix. */
pgl_matrix_stack *pgl_current_stack(pgl_context *ctx);
static inline float *pgl_stack_top(pgl_matrix_stack *stack)
{
    return stack->m[stack->depth - 1];
}

/* Marks state that primitives are drawn with as changed; a change of cooperative state
 * is recorded at once (record/record.h). Called after the state was set. */
void pgl_record_cooperative(pgl_context *ctx);
static inline void pgl_draw_state_changed(pgl_context *ctx)
{
    ctx->draw_state_dirty = 1;
    pgl_record_cooperative(ctx);
}

/* Ends the frame: replays the stream through every stage, then writes the image into
 * the application's buffer. Collective over the context's ranks. */
void pgl_frame_finish(pgl_context *ctx);

/* Entry-point prologues. GL calls with no current context do nothing (return from the
 * entry point); the context notes which entry point runs, for the debug channel. Most
 * calls are errors between glBegin and glEnd. */
#define PGL_GET_CONTEXT_FOR_OR(ctx, name, value) \
    pgl_context *ctx = pgl_current_context();     \
    if (!ctx)                                     \
        return value;                             \
    ctx->entry = (name)
#define PGL_GET_CONTEXT_OR(ctx, value) PGL_GET_CONTEXT_FOR_OR(ctx, __func__, value)
#define PGL_GET_CONTEXT(ctx) PGL_GET_CONTEXT_FOR_OR(ctx, __func__, )
/* In a static helper that several entry points share: names the family instead. */
#define PGL_GET_CONTEXT_FOR(ctx, name) PGL_GET_CONTEXT_FOR_OR(ctx, name, )
#define PGL_OUTSIDE_BEGIN_END_OR(ctx, value)      \
    do {                                          \
        if ((ctx)->begin_mode != PGL_NO_PRIMITIVE) { \
            pgl_error_why((ctx), GL_INVALID_OPERATION, PGL_WHY_INSIDE_BEGIN_END); \
            return value;                         \
        }                                         \
    } while (0)
#define PGL_OUTSIDE_BEGIN_END(ctx) PGL_OUTSIDE_BEGIN_END_OR(ctx, )



/* After pgl_frame_finish: whether the application's buffer holds the frame (on every
 * rank that receives the image; glReadPixels reads colour from it). */
int pgl_frame_color_in_buffer(pgl_context *ctx);
/* The depth values of window rows [ya, yb), delivered a row at a time (width values in
 * buffer units, see pgl_band.depth_max) on the ranks that receive the image, gathered in
 * bounded chunks: no whole depth image is made. Collective; every rank passes the same
 * rows. Returns 0, or -1 without a depth buffer or memory. */
typedef void (*pgl_depth_row_fn)(void *user, int32_t y, const uint32_t *values);
int pgl_frame_read_depth(pgl_context *ctx, int32_t ya, int32_t yb, pgl_depth_row_fn row,
                         void *user);
/* The colours of window rows [ya, yb) as RGBA8 (width pixels a row), delivered a row at
 * a time on every rank, whatever the stream mode (glCopyTexImage: each rank's texture
 * takes the whole framebuffer's pixels), gathered in the same bounded chunks.
 * Collective; every rank passes the same rows. Returns 0, or -1 without memory. */
typedef void (*pgl_color_row_fn)(void *user, int32_t y, const uint8_t *rgba);
/* The stencil values of window rows [ya, yb) (width bytes a row), as
 * pgl_frame_read_depth delivers depth: on the ranks that receive the image, in bounded
 * chunks, collectively. Returns 0, or -1 without a stencil buffer or memory. */
typedef void (*pgl_stencil_row_fn)(void *user, int32_t y, const uint8_t *values);
int pgl_frame_read_stencil(pgl_context *ctx, int32_t ya, int32_t yb, pgl_stencil_row_fn row,
                           void *user);
int pgl_frame_read_color(pgl_context *ctx, int32_t ya, int32_t yb, pgl_color_row_fn row,
                         void *user);
#endif
