/* Display lists (GL 1.1 section 5.4): what a list stores and how it is replayed.
 *
 * A list is a compact sequence of operations, each an opcode with its arguments as the
 * application gave them, plus one vertex array that the list owns. Calling the list
 * runs the operations in order with the state current at the call. A state call is
 * checked once, when it is compiled (api/state_ops.h): the list keeps either the call,
 * which replay hands straight to the same apply function an immediate call ends in, or
 * the error its check found, an ERROR op that generates it at execution (GL 1.1
 * section 5.4: a compiled command's errors belong to its execution; a glEnable of a
 * bad cap in a GL_COMPILE list gives GL_INVALID_ENUM at each glCallList). Only what
 * depends on the state at execution is found then: glBegin/glEnd, stack depths. A
 * glBegin/glEnd compiled whole becomes one PRIMITIVE operation whose stream command
 * points at the list's vertices, so a list called a thousand times under a thousand
 * transforms holds its geometry once.
 *
 * Current attributes: a vertex of a list carries the colour (normal, ...) that the list
 * set before it; a vertex before the list's first glColor takes the colour current at
 * the call. Such vertices are always a leading run of a primitive (the list can only
 * learn an attribute, except through a called list or glPopAttrib, which end the run),
 * so a primitive records, per attribute, how many of its first vertices inherit it.
 * Attribute calls are recorded once, at the end of their run, as one SET_CURRENT, so
 * that the current state after the list is what the last calls left.
 *
 * Lifetime: a stream command may point at a list's vertices until the frame ends, so a
 * list deleted or redefined during a frame that drew it is released at the frame's end
 * (pgl_stream_defer). */
#ifndef PGL_RECORD_LIST_H
#define PGL_RECORD_LIST_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdint.h>

#include "context/state.h"
#include "record/stream.h"

#define PGL_MAX_LIST_NESTING 64

typedef struct osmesa_context pgl_list_context;

/* One argument of a recorded call. */
typedef union pgl_list_arg {
    GLfloat f;
    GLdouble d;
    GLint i;
    GLuint u;
    const char *why;    /* an ERROR op's reason (context/debug.h): a static string */
    const void *p;      /* client data (pixels): the application's in an immediate call,
                         * the list's own copy (pgl_list.blobs) in a compiled one */
} pgl_list_arg;

/* Opcodes, PGL_LOP_<NAME>, one for each PGL_LIST_OP row of the entry table
 * (api/entries.def), which says what each one's arguments are; list_ops.c replays them. */
typedef enum pgl_list_opcode {
#define PGL_LIST_OP(name, check, apply, where) PGL_LOP_##name,
#define PGL_ENTRY(api, status, ret, name, params)
#include "api/entries.def"
    PGL_LOP_COUNT
} pgl_list_opcode;

/* An operation: this header, then n arguments. */
typedef struct pgl_list_op {
    uint16_t code;
    uint16_t reserved;
    uint32_t n;
} pgl_list_op;

typedef struct pgl_list {
    GLuint name;
    pgl_list_arg *ops;          /* headers and arguments, each one 8-byte slot */
    size_t used, capacity;      /* in slots */
    pgl_rvertex *vertices;
    size_t vertex_count, vertex_capacity;
    uint64_t drawn_in;          /* stream frame + 1 in which its vertices were referenced */
    void **blobs;               /* copies of client data its operations point at */
    size_t blob_count, blob_capacity;
} pgl_list;

/* The attributes a list knows, as bits 1 << PGL_VATTR_* (record/vsource.h). */
typedef struct pgl_list_compile {
    pgl_list *list;             /* the list being built, NULL when none */
    GLenum mode;                /* GL_COMPILE or GL_COMPILE_AND_EXECUTE */
    unsigned known;             /* attributes the list has set so far */
    unsigned dirty;             /* set since the last SET_CURRENT */
    pgl_current_state current;  /* their values */
    int open;                   /* 1: a compiled glBegin awaits its glEnd; 2: loose vertices */
    GLenum prim_mode;
    size_t begin_op;            /* slot of the BEGIN/PRIMITIVE op of the open primitive */
    int run_only;               /* nothing but vertices since that glBegin */
    size_t run_first;           /* first vertex of the run not yet recorded */
    uint32_t run_inherit[4];
} pgl_list_compile;

/* Names first .. last that glGenLists made used without a list behind them yet. */
typedef struct pgl_name_range {
    GLuint first, last;
} pgl_name_range;

/* Names to lists: open addressing, linear probing, power-of-two capacity. Names
 * glGenLists hands out are kept as ranges, so that a name costs nothing until a list
 * is compiled under it (glGenLists(INT_MAX) must not make INT_MAX objects). */
typedef struct pgl_list_table {
    pgl_list **slots;           /* NULL: empty; PGL_LIST_TOMBSTONE: deleted */
    size_t capacity, count, tombstones;
    GLuint max_name;            /* the largest name ever used */
    pgl_name_range *reserved;   /* disjoint ranges, in no order */
    size_t reserved_count, reserved_capacity;
} pgl_list_table;

typedef struct pgl_lists {
    pgl_list_table table;
    pgl_list_compile compile;
    /* The list being built while compiling; NULL while one is executed (so that a
     * list called under GL_COMPILE_AND_EXECUTE is run, not recorded again). */
    pgl_list *building;
    int depth;                  /* execution nesting */
    uint64_t checks;            /* state-call checks run (api/state_ops.h); tests read it */
} pgl_lists;

/* Name table. */
pgl_list *pgl_list_lookup(const pgl_list_table *t, GLuint name);
/* Puts list under its name, releasing (or deferring the release of) the one there.
 * Returns -1 when out of memory. */
int pgl_list_insert(pgl_list_context *ctx, pgl_list *list);
void pgl_list_remove(pgl_list_context *ctx, GLuint name);
/* Removes every list named first ... last, and makes those names unused. */
void pgl_list_remove_range(pgl_list_context *ctx, GLuint first, GLuint last);
/* Makes the unused names first ... last used (glGenLists); -1 when out of memory. */
int pgl_list_reserve(pgl_list_table *t, GLuint first, GLuint last);
/* Whether name is used: a list, or reserved by glGenLists (GL 1.1 section 5.4). */
int pgl_list_name_used(const pgl_list_table *t, GLuint name);
/* The first of range consecutive unused names, the lowest such block; 0 when there is
 * none, or when out of memory (which it records). */
GLuint pgl_list_find_gap(pgl_list_context *ctx, GLuint range);

pgl_list *pgl_list_new(GLuint name);
/* Releases a list now, or at the end of the frame when the frame drew from it. */
void pgl_list_release(pgl_list_context *ctx, pgl_list *list);
void pgl_lists_free(pgl_list_context *ctx);

/* Recording (list.c). Each returns whether the entry point should go on and execute
 * the call now (GL_COMPILE_AND_EXECUTE), after recording it. */
int pgl_list_save(pgl_list_context *ctx, pgl_list_opcode code, const pgl_list_arg *args,
                  uint32_t n);
/* Gives the list being built a copy of bytes bytes of client data (glTexImage's pixels),
 * freed with the list. The copy, or NULL when out of memory (which it records). */
const void *pgl_list_keep_data(pgl_list_context *ctx, const void *data, size_t bytes);
int pgl_list_save_attr(pgl_list_context *ctx, int attr, const float *value);
int pgl_list_save_vertex(pgl_list_context *ctx, const float obj[4]);
/* A glBegin whose check found error (GL_NO_ERROR or GL_INVALID_ENUM, for why). */
int pgl_list_save_begin(pgl_list_context *ctx, GLenum mode, GLenum error, const char *why);
int pgl_list_save_end(pgl_list_context *ctx);
/* Records a call whose check found error, to be generated at execution; outside_only:
 * the command may not be executed between glBegin and glEnd (GL_INVALID_OPERATION
 * then, as the command itself would answer first). */
int pgl_list_save_error(pgl_list_context *ctx, GLenum error, int outside_only,
                        const char *why);
/* Ends the list being built: flushes what is pending. */
void pgl_list_finish(pgl_list_context *ctx);

/* Executes list name (list_ops.c), ignoring unknown names and calls beyond the nesting
 * limit, as GL 1.1 section 5.4 says. */
void pgl_list_execute(pgl_list_context *ctx, GLuint name);

/* In an entry point that is not a state call (glCallList), right after
 * PGL_GET_CONTEXT: while a list is built, records the call and returns unless the list
 * is GL_COMPILE_AND_EXECUTE. Arguments are pgl_list_arg initialisers: PGL_LF(x),
 * PGL_LD(x), PGL_LI(x), PGL_LU(x). */
#define PGL_LF(x) { .f = (GLfloat)(x) }
#define PGL_LD(x) { .d = (GLdouble)(x) }
#define PGL_LI(x) { .i = (GLint)(x) }
#define PGL_LU(x) { .u = (GLuint)(x) }
#define PGL_LIST_SAVE(ctx, code, ...)                                                \
    do {                                                                             \
        if ((ctx)->lists.building) {                                                 \
            const pgl_list_arg list_args_[] = {__VA_ARGS__};                         \
            if (!pgl_list_save((ctx), (code), list_args_,                            \
                               (uint32_t)(sizeof list_args_ / sizeof list_args_[0]))) \
                return;                                                              \
        }                                                                            \
    } while (0)

#endif
