/* Display lists: the name table and compiling calls into a list (see list.h).
 *
 * Workload: compiling is done once per list, so it favours simplicity; the name table
 * is looked up at every glCallList and is a flat open-addressed hash. */
#include "record/list.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "context/context.h"
#include "record/vsource.h"

#define PGL_LIST_TOMBSTONE ((pgl_list *)&tombstone_marker)
static const char tombstone_marker;

/* ---- Lists ---- */

pgl_list *pgl_list_new(GLuint name)
{
    pgl_list *l = calloc(1, sizeof *l);
    if (l)
        l->name = name;
    return l;
}

static void list_free(void *object)
{
    pgl_list *l = object;
    free(l->ops);
    free(l->vertices);
    for (size_t i = 0; i < l->blob_count; i++)
        free(l->blobs[i]);
    free(l->blobs);
    free(l);
}

void pgl_list_release(pgl_context *ctx, pgl_list *list)
{
    if (!list)
        return;
    /* A frame being recorded may still point at its vertices. */
    if (list->drawn_in == ctx->stream.frame + 1 &&
        pgl_stream_defer(&ctx->stream, list_free, list) == 0)
        return;
    if (list->drawn_in == ctx->stream.frame + 1) {
        /* Cannot defer: keep the vertices alive by leaking the list rather than leave
         * a dangling pointer; out of memory has been reported already. */
        pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                      "no memory to keep a list the frame drew from until the frame ends");
        return;
    }
    list_free(list);
}

/* ---- Name table ---- */

static size_t slot_of(GLuint name, size_t capacity)
{
    return (size_t)(name * 2654435761u) & (capacity - 1);
}

pgl_list *pgl_list_lookup(const pgl_list_table *t, GLuint name)
{
    if (!t->capacity)
        return NULL;
    for (size_t i = slot_of(name, t->capacity);; i = (i + 1) & (t->capacity - 1)) {
        pgl_list *l = t->slots[i];
        if (!l)
            return NULL;
        if (l != PGL_LIST_TOMBSTONE && l->name == name)
            return l;
    }
}

static int grow(pgl_list_table *t)
{
    size_t cap = t->capacity ? t->capacity : 64;
    while ((t->count + 1) * 2 > cap)
        cap *= 2;
    pgl_list **slots = calloc(cap, sizeof *slots);
    if (!slots)
        return -1;
    for (size_t i = 0; i < t->capacity; i++) {
        pgl_list *l = t->slots[i];
        if (!l || l == PGL_LIST_TOMBSTONE)
            continue;
        size_t k = slot_of(l->name, cap);
        while (slots[k])
            k = (k + 1) & (cap - 1);
        slots[k] = l;
    }
    free(t->slots);
    t->slots = slots;
    t->capacity = cap;
    t->tombstones = 0;
    return 0;
}

int pgl_list_insert(pgl_context *ctx, pgl_list *list)
{
    pgl_list_table *t = &ctx->lists.table;
    if ((t->count + t->tombstones + 1) * 2 > t->capacity && grow(t) != 0)
        return -1;
    size_t free_slot = SIZE_MAX;
    for (size_t i = slot_of(list->name, t->capacity);; i = (i + 1) & (t->capacity - 1)) {
        pgl_list *l = t->slots[i];
        if (l == PGL_LIST_TOMBSTONE) {
            if (free_slot == SIZE_MAX)
                free_slot = i;
            continue;
        }
        if (!l) {
            if (free_slot == SIZE_MAX)
                free_slot = i;
            else
                t->tombstones--;
            t->slots[free_slot] = list;
            t->count++;
            break;
        }
        if (l->name == list->name) {
            t->slots[i] = list;
            pgl_list_release(ctx, l);
            break;
        }
    }
    if (list->name > t->max_name)
        t->max_name = list->name;
    return 0;
}

void pgl_list_remove(pgl_context *ctx, GLuint name)
{
    pgl_list_table *t = &ctx->lists.table;
    if (!t->capacity)
        return;
    for (size_t i = slot_of(name, t->capacity);; i = (i + 1) & (t->capacity - 1)) {
        pgl_list *l = t->slots[i];
        if (!l)
            return;
        if (l != PGL_LIST_TOMBSTONE && l->name == name) {
            t->slots[i] = PGL_LIST_TOMBSTONE;
            t->count--;
            t->tombstones++;
            pgl_list_release(ctx, l);
            return;
        }
    }
}

int pgl_list_reserve(pgl_list_table *t, GLuint first, GLuint last)
{
    if (last > t->max_name)
        t->max_name = last;
    /* Repeated glGenLists(1) calls extend one range rather than add one each. */
    if (t->reserved_count && t->reserved[t->reserved_count - 1].last + 1 == first &&
        first != 0) {
        t->reserved[t->reserved_count - 1].last = last;
        return 0;
    }
    if (t->reserved_count == t->reserved_capacity) {
        size_t cap = t->reserved_capacity ? 2 * t->reserved_capacity : 8;
        pgl_name_range *r = realloc(t->reserved, cap * sizeof *r);
        if (!r)
            return -1;
        t->reserved = r;
        t->reserved_capacity = cap;
    }
    t->reserved[t->reserved_count++] = (pgl_name_range){first, last};
    return 0;
}

static const pgl_name_range *reserved_range(const pgl_list_table *t, GLuint name)
{
    for (size_t i = 0; i < t->reserved_count; i++)
        if (name >= t->reserved[i].first && name <= t->reserved[i].last)
            return &t->reserved[i];
    return NULL;
}

int pgl_list_name_used(const pgl_list_table *t, GLuint name)
{
    return pgl_list_lookup(t, name) || reserved_range(t, name);
}

static int by_first(const void *a, const void *b)
{
    const pgl_name_range *x = a, *y = b;
    return x->first < y->first ? -1 : x->first > y->first;
}

GLuint pgl_list_find_gap(pgl_context *ctx, GLuint range)
{
    pgl_list_table *t = &ctx->lists.table;
    /* The used names as intervals, in order; the gaps between them are the unused
     * names. Linear in the lists and ranges, not in the 2^32 names. */
    size_t n = t->reserved_count + t->count;
    pgl_name_range *u = malloc((n ? n : 1) * sizeof *u);
    if (!u) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to look for unused list names");
        return 0;
    }
    size_t k = 0;
    for (size_t i = 0; i < t->reserved_count; i++)
        u[k++] = t->reserved[i];
    for (size_t i = 0; i < t->capacity; i++) {
        pgl_list *l = t->slots[i];
        if (l && l != PGL_LIST_TOMBSTONE)
            u[k++] = (pgl_name_range){l->name, l->name};
    }
    qsort(u, k, sizeof *u, by_first);
    GLuint end = 0; /* names 1 .. end are behind; 0 is never a list's name */
    GLuint found = 0;
    for (size_t i = 0; i < k && !found; i++) {
        if (u[i].first > end && u[i].first - 1 - end >= range)
            found = end + 1;
        if (u[i].last > end)
            end = u[i].last;
    }
    if (!found && UINT_MAX - end >= range)
        found = end + 1;
    free(u);
    return found;
}

/* Takes first .. last out of the reserved ranges. A range with names left on both
 * sides is split; when there is no memory for the second half, the whole range stays
 * reserved (its names still used, as glGenLists left them) and the error says so. */
static void unreserve(pgl_context *ctx, GLuint first, GLuint last)
{
    pgl_list_table *t = &ctx->lists.table;
    for (size_t i = 0; i < t->reserved_count;) {
        pgl_name_range r = t->reserved[i];
        if (r.last < first || r.first > last) {
            i++;
            continue;
        }
        GLuint lo = r.first > first ? r.first : first;
        GLuint hi = r.last < last ? r.last : last;
        if (r.first < lo && r.last > hi) {
            GLuint max = t->max_name; /* the split leaves the largest name as it was */
            if (pgl_list_reserve(t, hi + 1, r.last) != 0) {
                pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                              "no memory to split the range of names glGenLists gave; "
                              "its names stay in use");
                i++;
                continue;
            }
            t->max_name = max;
            t->reserved[i].last = lo - 1;
            i++;
        } else if (r.first < lo) {
            t->reserved[i++].last = lo - 1;
        } else if (r.last > hi) {
            t->reserved[i++].first = hi + 1;
        } else {
            t->reserved[i] = t->reserved[--t->reserved_count];
        }
    }
}

void pgl_list_remove_range(pgl_context *ctx, GLuint first, GLuint last)
{
    pgl_list_table *t = &ctx->lists.table;
    unreserve(ctx, first, last);
    if ((size_t)(last - first) < t->capacity) {
        for (GLuint name = first;; name++) {
            pgl_list_remove(ctx, name);
            if (name == last)
                return;
        }
    }
    /* A range wider than the table: walk the lists rather than the names. */
    for (size_t i = 0; i < t->capacity; i++) {
        pgl_list *l = t->slots[i];
        if (l && l != PGL_LIST_TOMBSTONE && l->name >= first && l->name <= last) {
            t->slots[i] = PGL_LIST_TOMBSTONE;
            t->count--;
            t->tombstones++;
            pgl_list_release(ctx, l);
        }
    }
}

void pgl_lists_free(pgl_context *ctx)
{
    pgl_list_table *t = &ctx->lists.table;
    for (size_t i = 0; i < t->capacity; i++)
        if (t->slots[i] && t->slots[i] != PGL_LIST_TOMBSTONE)
            list_free(t->slots[i]);
    free(t->slots);
    free(t->reserved);
    if (ctx->lists.compile.list)
        list_free(ctx->lists.compile.list);
    memset(&ctx->lists, 0, sizeof ctx->lists);
}

/* ---- Compiling ---- */

/* Appends an op with room for n arguments; returns its slot, or SIZE_MAX. */
static size_t append_op(pgl_context *ctx, pgl_list_opcode code, uint32_t n)
{
    pgl_list *l = ctx->lists.compile.list;
    size_t need = l->used + 1 + n;
    if (need > l->capacity) {
        size_t cap = l->capacity ? l->capacity : 16;
        while (cap < need)
            cap *= 2;
        pgl_list_arg *ops = realloc(l->ops, cap * sizeof *ops);
        if (!ops) {
            pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                          "no memory to compile the command into the display list");
            return SIZE_MAX;
        }
        l->ops = ops;
        l->capacity = cap;
    }
    size_t at = l->used;
    pgl_list_op *op = (pgl_list_op *)(void *)&l->ops[at];
    op->code = (uint16_t)code;
    op->reserved = 0;
    op->n = n;
    l->used = need;
    return at;
}

static void flush_current(pgl_context *ctx)
{
    pgl_list_compile *c = &ctx->lists.compile;
    if (!c->dirty)
        return;
    size_t at = append_op(ctx, PGL_LOP_SET_CURRENT, 1 + 15);
    if (at == SIZE_MAX)
        return;
    pgl_list_arg *a = &c->list->ops[at + 1];
    a[0].u = c->dirty;
    for (int i = 0; i < 4; i++) {
        a[1 + i].f = c->current.color[i];
        a[8 + i].f = c->current.texcoord[i];
    }
    for (int i = 0; i < 3; i++)
        a[5 + i].f = c->current.normal[i];
    a[12].u = c->current.edge_flag;
    a[13].u = a[14].u = a[15].u = 0;
    c->dirty = 0;
}

/* Records the vertices of the open run as a VERTICES op (the primitive is split). */
static void flush_run(pgl_context *ctx)
{
    pgl_list_compile *c = &ctx->lists.compile;
    pgl_list *l = c->list;
    if (!c->open)
        return;
    c->run_only = 0;
    size_t count = l->vertex_count - c->run_first;
    if (count) {
        size_t at = append_op(ctx, PGL_LOP_VERTICES, 6);
        if (at != SIZE_MAX) {
            pgl_list_arg *a = &l->ops[at + 1];
            a[0].u = (GLuint)c->run_first;
            a[1].u = (GLuint)count;
            for (int i = 0; i < 4; i++)
                a[2 + i].u = c->run_inherit[i];
        }
    }
    c->run_first = l->vertex_count;
    memset(c->run_inherit, 0, sizeof c->run_inherit);
    if (c->open == 2) /* a loose run ends where it is recorded */
        c->open = 0;
}

static int executes(const pgl_context *ctx)
{
    return ctx->lists.compile.mode == GL_COMPILE_AND_EXECUTE;
}

int pgl_list_save(pgl_context *ctx, pgl_list_opcode code, const pgl_list_arg *args, uint32_t n)
{
    pgl_list_compile *c = &ctx->lists.compile;
    flush_run(ctx);
    flush_current(ctx);
    size_t at = append_op(ctx, code, n);
    if (at != SIZE_MAX && n)
        memcpy(&c->list->ops[at + 1], args, n * sizeof *args);
    /* After these the list no longer knows the current attributes: a called list or a
     * popped GL_CURRENT_BIT may set them. */
    if (code == PGL_LOP_CALL_LIST || code == PGL_LOP_CALL_LISTS || code == PGL_LOP_POP_ATTRIB)
        c->known = 0;
    return executes(ctx);
}

const void *pgl_list_keep_data(pgl_context *ctx, const void *data, size_t bytes)
{
    pgl_list *l = ctx->lists.building;
    if (l->blob_count == l->blob_capacity) {
        size_t cap = l->blob_capacity ? 2 * l->blob_capacity : 4;
        void **b = realloc(l->blobs, cap * sizeof *b);
        if (!b) {
            pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to keep the pixels in the list");
            return NULL;
        }
        l->blobs = b;
        l->blob_capacity = cap;
    }
    void *copy = malloc(bytes ? bytes : 1);
    if (!copy) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to keep the pixels in the list");
        return NULL;
    }
    if (bytes)
        memcpy(copy, data, bytes);
    l->blobs[l->blob_count++] = copy;
    return copy;
}

int pgl_list_save_error(pgl_context *ctx, GLenum error, int outside_only, const char *why)
{
    const pgl_list_arg a[3] = {{.u = error}, {.u = outside_only ? 1u : 0u}, {.why = why}};
    return pgl_list_save(ctx, PGL_LOP_ERROR, a, 3);
}

int pgl_list_save_attr(pgl_context *ctx, int attr, const float *value)
{
    pgl_list_compile *c = &ctx->lists.compile;
    switch (attr) {
    case PGL_VATTR_COLOR: memcpy(c->current.color, value, 4 * sizeof *value); break;
    case PGL_VATTR_NORMAL: memcpy(c->current.normal, value, 3 * sizeof *value); break;
    case PGL_VATTR_TEXCOORD: memcpy(c->current.texcoord, value, 4 * sizeof *value); break;
    default: c->current.edge_flag = value[0] != 0.0f ? GL_TRUE : GL_FALSE; break;
    }
    c->known |= 1u << attr;
    c->dirty |= 1u << attr;
    return executes(ctx);
}

int pgl_list_save_vertex(pgl_context *ctx, const float obj[4])
{
    pgl_list_compile *c = &ctx->lists.compile;
    pgl_list *l = c->list;
    /* Vertices outside a compiled glBegin/glEnd form a loose run (open == 2): at
     * execution they go to whatever primitive is open then (a list of bare glVertex
     * calls called between glBegin and glEnd), or nowhere. */
    if (!c->open) {
        c->open = 2;
        c->run_only = 0;
        c->run_first = l->vertex_count;
        memset(c->run_inherit, 0, sizeof c->run_inherit);
    }
    if (l->vertex_count == l->vertex_capacity) {
        size_t cap = l->vertex_capacity ? l->vertex_capacity * 2 : 64;
        pgl_rvertex *v = realloc(l->vertices, cap * sizeof *v);
        if (!v) {
            pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the display list's vertices");
            return executes(ctx);
        }
        l->vertices = v;
        l->vertex_capacity = cap;
    }
    pgl_rvertex *v = &l->vertices[l->vertex_count++];
    memset(v, 0, sizeof *v); /* fields other stages add to pgl_rvertex start at zero */
    memcpy(v->obj, obj, sizeof v->obj);
    memcpy(v->color, c->current.color, sizeof v->color);
    memcpy(v->normal, c->current.normal, sizeof v->normal);
    memcpy(v->texcoord, c->current.texcoord, sizeof v->texcoord);
    v->edge = c->current.edge_flag;
    /* An attribute the list has not set yet comes from the call's current state. */
    uint32_t index = (uint32_t)(l->vertex_count - c->run_first);
    for (int a = PGL_VATTR_COLOR; a < PGL_VATTR_COUNT; a++)
        if (!(c->known & (1u << a)))
            c->run_inherit[a - 1] = index;
    return executes(ctx);
}

int pgl_list_save_begin(pgl_context *ctx, GLenum mode, GLenum error, const char *why)
{
    pgl_list_compile *c = &ctx->lists.compile;
    if (c->open == 2)
        flush_run(ctx);
    if (error != GL_NO_ERROR)
        return pgl_list_save_error(ctx, error, 1, why);
    if (c->open) {
        /* glBegin inside glBegin: its GL_INVALID_OPERATION belongs to execution. */
        const pgl_list_arg a[1] = {{.u = mode}};
        return pgl_list_save(ctx, PGL_LOP_BEGIN, a, 1);
    }
    flush_current(ctx);
    /* Room for the PRIMITIVE this becomes when glEnd follows directly. */
    size_t at = append_op(ctx, PGL_LOP_BEGIN, 7);
    if (at == SIZE_MAX)
        return executes(ctx);
    memset(&c->list->ops[at + 1], 0, 7 * sizeof(pgl_list_arg));
    c->list->ops[at + 1].u = mode;
    c->open = 1;
    c->prim_mode = mode;
    c->begin_op = at;
    c->run_only = 1;
    c->run_first = c->list->vertex_count;
    memset(c->run_inherit, 0, sizeof c->run_inherit);
    return executes(ctx);
}

int pgl_list_save_end(pgl_context *ctx)
{
    pgl_list_compile *c = &ctx->lists.compile;
    pgl_list *l = c->list;
    if (c->open == 1 && c->run_only) {
        /* The whole primitive in one run: one PRIMITIVE op over the list's vertices. */
        pgl_list_op *op = (pgl_list_op *)(void *)&l->ops[c->begin_op];
        pgl_list_arg *a = &l->ops[c->begin_op + 1];
        op->code = PGL_LOP_PRIMITIVE;
        a[0].u = c->prim_mode;
        a[1].u = (GLuint)c->run_first;
        a[2].u = (GLuint)(l->vertex_count - c->run_first);
        for (int i = 0; i < 4; i++)
            a[3 + i].u = c->run_inherit[i];
        c->open = 0;
        flush_current(ctx);
        return executes(ctx);
    }
    flush_run(ctx);
    c->open = 0;
    return pgl_list_save(ctx, PGL_LOP_END, NULL, 0);
}

void pgl_list_finish(pgl_context *ctx)
{
    flush_run(ctx);
    ctx->lists.compile.open = 0;
    flush_current(ctx);
}
