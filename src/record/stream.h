/* The command stream: one rank's record of a frame (docs/architecture.md, stage 1).
 *
 * Commands live in a chunked arena and form a list in call order. A primitive refers to
 * the draw state it is drawn with; draw state is captured by value, once per change, not
 * re-executed later. The stream is replayed by the frame stage at the frame's end and
 * then reset, keeping its chunks for the next frame (no per-frame allocation once the
 * largest frame has been seen). */
#ifndef PGL_RECORD_STREAM_H
#define PGL_RECORD_STREAM_H

#include <stddef.h>
#include <stdint.h>

#include "context/state.h"

/* A vertex as recorded: object coordinates and the current attributes at glVertex. */
typedef struct pgl_rvertex {
    float obj[4];
    float color[4];
    float normal[3];
    float texcoord[4];
    uint8_t edge;
    uint16_t material;  /* 0, or k: the k-th material set between glBegin and glEnd */
} pgl_rvertex;

/* What a primitive is drawn with: the transform, raster and fragment state of the
 * moment it was specified. */
typedef struct pgl_draw_state {
    float modelview[16];
    float projection[16];
    pgl_viewport_state viewport;
    float clip_plane[PGL_MAX_CLIP_PLANES][4];
    unsigned clip_enabled;
    pgl_point_state point;
    pgl_line_state line;
    pgl_polygon_state polygon;
    pgl_shading_state shading;
    pgl_scissor_state scissor;
    pgl_depth_state depth;
    GLboolean color_mask[4];
    GLenum perspective_hint;
    /* Lighting and fog. materials[k - 1] is the front and back material of vertices
     * whose material is k (glMaterial between glBegin and glEnd); NULL when none. */
    pgl_lighting_state lighting;
    GLboolean normalize, rescale_normal;
    pgl_fog_state fog;
    const pgl_material (*materials)[2];
    uint32_t material_count;
} pgl_draw_state;

typedef enum pgl_cmd_kind {
    PGL_CMD_STATE,      /* later commands are drawn with this state */
    PGL_CMD_PRIMITIVE,  /* one glBegin/glEnd (or glRect) */
    PGL_CMD_CLEAR,      /* glClear, with the state current at the call */
} pgl_cmd_kind;

typedef struct pgl_cmd {
    struct pgl_cmd *next;
    pgl_cmd_kind kind;
} pgl_cmd;

typedef struct pgl_cmd_state {
    pgl_cmd hdr;
    pgl_draw_state state;
} pgl_cmd_state;

/* vertices: count recorded vertices (the stream's copy, or a display list's array that
 * outlives the frame); or, when source is not NULL, the vertices come from there
 * (record/vsource.h: list vertices with inherited attributes, vertex arrays).
 *
 * Replicated streams (record/share.h): the primitive's batches are first_batch,
 * first_batch + 1, ... of batch units each, cut from its units (pgl_geometry_units of
 * the mode and the vertex count the application gave). With mine_only, vertices holds
 * only this rank's batches, one after the other (count is then what was kept): a rank
 * does not keep what other ranks draw. */
struct pgl_vsource;
typedef struct pgl_cmd_primitive {
    pgl_cmd hdr;
    GLenum mode;
    uint32_t count;
    const pgl_rvertex *vertices;
    const struct pgl_vsource *source;
    uint64_t first_batch;
    uint32_t units;
    uint32_t batch;
    int mine_only;
} pgl_cmd_primitive;

typedef struct pgl_cmd_clear {
    pgl_cmd hdr;
    GLbitfield mask;
    float color[4];
    double depth;
} pgl_cmd_clear;

typedef struct pgl_stream_chunk pgl_stream_chunk;

/* Something the frame's commands refer to, released when the frame is over (a display
 * list deleted or redefined while this frame still draws its vertices). */
typedef struct pgl_stream_deferred {
    struct pgl_stream_deferred *next;
    void (*release)(void *object);
    void *object;
} pgl_stream_deferred;

typedef struct pgl_stream {
    pgl_stream_chunk *chunks;   /* all chunks, the one in use first */
    pgl_stream_chunk *current;
    pgl_cmd *head, *tail;
    size_t commands;
    size_t bytes;               /* bytes handed out this frame */
    int out_of_memory;          /* an allocation failed this frame: GL_OUT_OF_MEMORY given */
    uint64_t frame;             /* frames reset so far: tells whether an object is in use */
    pgl_stream_deferred *deferred;
    /* The frame's last state command (record.c compares cooperative state with it), and
     * a copy of it kept over the reset (without its materials, which lived in the
     * frame): the state a frame in which a rank records nothing ran under
     * (frame/segments.c). */
    const pgl_cmd_state *last_state;
    pgl_draw_state start;
    int has_start;
    /* Replicated streams: batches numbered so far this frame (record/share.h). */
    uint64_t next_batch;
} pgl_stream;

void pgl_stream_init(pgl_stream *stream);
void pgl_stream_free(pgl_stream *stream);
/* Forgets the frame's commands, keeping the memory. */
void pgl_stream_reset(pgl_stream *stream);
/* Memory for a command's payload (aligned for any member), or NULL when out of memory. */
void *pgl_stream_alloc(pgl_stream *stream, size_t bytes);
/* Calls release(object) when the frame ends (reset or free). Returns -1 when out of
 * memory, and then releases nothing: the caller must keep the object. */
int pgl_stream_defer(pgl_stream *stream, void (*release)(void *object), void *object);
/* Appends a command allocated with pgl_stream_alloc. */
void pgl_stream_append(pgl_stream *stream, pgl_cmd *cmd, pgl_cmd_kind kind);

#endif
