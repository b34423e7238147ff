/* Selection and feedback (GL 1.1 sections 5.2 and 5.3): the render modes GL_SELECT and
 * GL_FEEDBACK, the name stack, and what they hand back to the application.
 *
 * Conventions:
 *   - A primitive drawn while the render mode is not GL_RENDER is recorded as any other
 *     (so arrays, lists and materials are captured as usual), then run at once through
 *     the geometry stage (transform, light, clip, cull, polygon mode; no rasterization)
 *     with its feedback hook (geometry.h, pgl_geometry_feedback), and taken out of the
 *     frame again with the state commands recorded for it (pgl_select_mark). Nothing
 *     drawn in these modes reaches the framebuffer, and the result depends only on what
 *     was current at the call, as deferred rendering requires.
 *   - What a mode produces goes into this rank's log (select/log.c): feedback values,
 *     or hit records with their minimum and maximum window z as floats. glRenderMode
 *     leaving the mode writes the log into the application's buffer (select/output.c).
 *   - Several ranks. Replicated streams: every rank keeps every vertex while the mode
 *     is not GL_RENDER (context.c, pgl_begin_cut_start), so each rank's log is the
 *     one-rank log and nothing is exchanged: selection is for small picking passes,
 *     where drawing everything on every rank costs less than a merge. Partitioned
 *     streams: each rank logs its own primitives, keyed by their batch (numbered as the
 *     frame numbers them, docs/parallel.md) or, for hits, by the name-stack epoch (the
 *     count of hit-closing events since the mode was entered); glRenderMode gathers
 *     every rank's log and merges it on every rank (select/merge.c).
 *   - glRenderMode is collective on several ranks: it ends a pending frame like
 *     glFinish, and with partitioned streams gathers the logs.
 *
 * Workload: picking passes of a few hundred primitives; feedback of small models. */
#ifndef PGL_SELECT_H
#define PGL_SELECT_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdint.h>

/* GL_MAX_NAME_STACK_DEPTH, as Mesa 22's. */
#define PGL_MAX_NAME_STACK_DEPTH 64

struct osmesa_context;

/* One item of a rank's log: a hit record, a primitive batch's feedback values, or a
 * glPassThrough. key orders items across ranks (batch or epoch); values[offset ..
 * offset + stored) are its values (as 32-bit patterns: floats for feedback; for a hit
 * the name count, the minimum and maximum z as float bits, then the names); full is
 * how many it had before the log stopped storing (see log.c). */
typedef struct pgl_select_item {
    uint64_t key;
    uint32_t rank;
    uint32_t offset, stored, full;
} pgl_select_item;

typedef struct pgl_select_log {
    pgl_select_item *items;
    size_t item_count, item_capacity;
    uint32_t *values;
    size_t value_count, value_capacity;
    uint64_t total;             /* values produced, stored or not */
    uint64_t cap;               /* values worth storing: the buffer's size */
    int out_of_memory;          /* some values could not be stored */
    int skipping;               /* the open item began past the buffer: not kept */
} pgl_select_log;

/* Where the stream stood before a primitive was recorded in these modes: the primitive
 * and the state commands recorded for it are taken out again, so that the frame holds
 * on every rank what it would hold had nothing been drawn (with partitioned streams a
 * draw state only one rank recorded would make the ranks' frames disagree). */
typedef struct pgl_select_mark {
    struct pgl_cmd *tail;
    size_t commands;
    const struct pgl_cmd_state *last_state;
    uint64_t next_batch;
} pgl_select_mark;

typedef struct pgl_select_state {
    GLenum mode;                /* GL_RENDER, GL_SELECT or GL_FEEDBACK */
    /* glSelectBuffer */
    GLuint *select_buffer;
    GLsizei select_size;
    int select_given;           /* glSelectBuffer has been called (5.2) */
    /* The name stack and the hit being gathered since the last hit-closing event. */
    GLuint names[PGL_MAX_NAME_STACK_DEPTH];
    int name_depth;
    int hit;
    float hit_min, hit_max;
    uint64_t epoch;
    uint64_t hits;              /* hit records made this pass */
    /* glFeedbackBuffer */
    GLfloat *feedback_buffer;
    GLsizei feedback_size;
    GLenum feedback_type;
    int feedback_given;
    /* Partitioned streams: the batches this rank has drawn in the mode so far. */
    uint64_t batches;
    pgl_select_log log;
    pgl_select_mark begin_mark; /* at glBegin, for its glEnd */
} pgl_select_state;

/* Sets a context's selection and feedback state to GL's initial values. */
void pgl_select_init(pgl_select_state *s);
/* Releases the log (select/log.c). */
void pgl_select_free(pgl_select_state *s);

/* Whether primitives must go to selection or feedback instead of the frame. */
static inline int pgl_select_active(const pgl_select_state *s)
{
    return s->mode != GL_RENDER;
}

/* Before a primitive is recorded while the mode is not GL_RENDER (at glBegin, and in
 * record_ref.c): where the stream stands. */
void pgl_select_mark_stream(struct osmesa_context *ctx, pgl_select_mark *mark);
/* After it was recorded: runs the stream's last command, when it is a primitive
 * recorded since mark, through selection or feedback, then takes everything recorded
 * since mark out of the frame. */
void pgl_select_take_primitive(struct osmesa_context *ctx, const pgl_select_mark *mark);

/* Hooks for the raster position and pixel rectangles (glRasterPos, glBitmap,
 * glDrawPixels, glCopyPixels: their entry points call these, and draw nothing while
 * pgl_select_active). window: the current raster position's x, y (GL window
 * coordinates), z and clip w; color, texcoord: its colour and texture coordinates;
 * valid: GL_CURRENT_RASTER_POSITION_VALID. In GL_SELECT a valid glRasterPos is a hit
 * at window[2] (pgl_select_raster_pos; the pixel commands are none); in GL_FEEDBACK
 * pgl_select_pixel_token writes token
 * (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or GL_COPY_PIXEL_TOKEN) and the vertex in the
 * feedback type's layout (measured, Mesa 22: glBitmap's vertex is the raster position
 * before the bitmap moves it; an invalid raster position writes nothing and is no
 * hit). Both do nothing in GL_RENDER or when valid is 0. */
void pgl_select_raster_pos(struct osmesa_context *ctx, int valid, const float window[4]);
void pgl_select_pixel_token(struct osmesa_context *ctx, GLenum token, int valid,
                            const float window[4], const float color[4],
                            const float texcoord[4]);

/* select/log.c: the log. */
void pgl_select_log_reset(pgl_select_log *log, uint64_t cap);
/* Starts an item of key; then append its values. */
void pgl_select_log_begin(pgl_select_log *log, uint64_t key);
void pgl_select_log_value(pgl_select_log *log, uint32_t value);
void pgl_select_log_float(pgl_select_log *log, float value);
/* Ends the open item (dropped when empty). */
void pgl_select_log_end(pgl_select_log *log);

/* select/log.c: the hit flag. A vertex at window depth z reached the end of the
 * geometry stage in GL_SELECT. */
void pgl_select_hit(pgl_select_state *s, float z);
/* Closes the hit being gathered into a hit record, if any (a name-stack change,
 * glRenderMode). */
void pgl_select_close_hit(pgl_select_state *s);

/* select/merge.c: with partitioned streams on several ranks, replaces the log by the
 * merge of every rank's (collective). Returns 0, or -1 when some rank ran short of
 * memory (every rank then answers the overflow). */
int pgl_select_merge(pgl_select_state *s, int is_select);

/* select/output.c: writes the log into the application's buffer; returns what
 * glRenderMode returns for the mode left. */
GLint pgl_select_write(pgl_select_state *s, GLenum mode_left, int short_of_memory);

/* Window depth in [0, 1] to a hit record's unsigned value: z (2^32 - 1), rounded to
 * the nearest (5.2). */
GLuint pgl_select_depth_value(float z);

#endif
