/* Vertex arrays (GL 1.1 section 2.8): the pointer calls, client states, glArrayElement,
 * glDrawArrays, glDrawElements, glInterleavedArrays, glGetPointerv; and pglArraysStable.
 *
 * The pointer calls and client states are client state: executed at once even while a
 * list is compiled. The draw calls are compiled as the glBegin, attribute, glVertex and
 * glEnd calls they stand for (the arrays are read at compile time, as GL says).
 *
 * Executed, a draw call becomes one primitive whose vertices are a vertex source
 * (record/vsource.h): by GL's rule the array contents are captured at the call, so the
 * elements drawn are copied into the stream as they are (their own types, packed, in
 * drawing order); with pglArraysStable(GL_TRUE) the stream references the
 * application's arrays and indices instead, and nothing is copied. Either way the
 * conversion to floats happens once, at the frame's end, block by block.
 *
 * Errors follow Mesa's order: stride, then type, then size for the pointers; count,
 * then mode, then index type for the draws. Client state is not changed between
 * glBegin and glEnd either: section 2.6.3 allows only the vertex, attribute, material,
 * list and glArrayElement commands there, and Mesa refuses the others too. */
#include "api/arrays.h"

#include <GL/gl.h>
#include <GL/pgl.h>
#include <string.h>

#include "pgl_visibility.h"
#include "record/list.h"
#include "record/record.h"
#include "record/vsource.h"

void pgl_array_state_init(pgl_array_state *s)
{
    memset(s, 0, sizeof *s);
    /* Table 6.6: sizes 4 for vertices, colours and texture coordinates. */
    static const int sizes[PGL_VATTR_COUNT] = {4, 4, 3, 4, 1};
    for (int a = 0; a < PGL_VATTR_COUNT; a++) {
        s->arrays[a].size = sizes[a];
        s->arrays[a].type = a == PGL_VATTR_EDGE ? GL_UNSIGNED_BYTE : GL_FLOAT;
        s->arrays[a].stride = pgl_varray_element_bytes(s->arrays[a].type, sizes[a]);
    }
    s->index_type = GL_FLOAT;
}

/* Which types each array takes (GL 1.1 section 2.8, table 2.4). */
static int type_ok(int attr, GLenum type)
{
    switch (type) {
    case GL_SHORT: case GL_INT: case GL_FLOAT: case GL_DOUBLE:
        return 1;
    case GL_BYTE:
        return attr == PGL_VATTR_NORMAL || attr == PGL_VATTR_COLOR;
    case GL_UNSIGNED_BYTE: case GL_UNSIGNED_SHORT: case GL_UNSIGNED_INT:
        return attr == PGL_VATTR_COLOR;
    default:
        return 0;
    }
}

static int size_ok(int attr, GLint size)
{
    switch (attr) {
    case PGL_VATTR_VERTEX: return size >= 2 && size <= 4;
    case PGL_VATTR_COLOR: return size == 3 || size == 4;
    case PGL_VATTR_TEXCOORD: return size >= 1 && size <= 4;
    default: return size == 3;
    }
}

static void set_pointer(int attr, GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    PGL_GET_CONTEXT_FOR(ctx, "gl*Pointer");
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (stride < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "stride is negative (2.8)");
        return;
    }
    if (attr != PGL_VATTR_EDGE && !type_ok(attr, type)) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "type is not a type this array takes (2.8, table 2.4)");
        return;
    }
    if (!size_ok(attr, size) && attr != PGL_VATTR_EDGE) {
        pgl_error_why(ctx, GL_INVALID_VALUE,
                      "size is not a size this array takes (2.8, table 2.4)");
        return;
    }
    pgl_varray *a = &ctx->arrays.arrays[attr];
    a->ptr = ptr;
    a->size = size;
    a->type = type;
    a->stride = stride ? (size_t)stride : pgl_varray_element_bytes(type, size);
    ctx->arrays.user_stride[attr] = stride;
}

PGL_API void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    set_pointer(PGL_VATTR_VERTEX, size, type, stride, ptr);
}

PGL_API void glNormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    set_pointer(PGL_VATTR_NORMAL, 3, type, stride, ptr);
}

PGL_API void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    set_pointer(PGL_VATTR_COLOR, size, type, stride, ptr);
}

PGL_API void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    set_pointer(PGL_VATTR_TEXCOORD, size, type, stride, ptr);
}

PGL_API void glEdgeFlagPointer(GLsizei stride, const GLvoid *ptr)
{
    set_pointer(PGL_VATTR_EDGE, 1, GL_UNSIGNED_BYTE, stride, ptr);
}

int pgl_client_array_of(GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: return PGL_VATTR_VERTEX;
    case GL_COLOR_ARRAY: return PGL_VATTR_COLOR;
    case GL_NORMAL_ARRAY: return PGL_VATTR_NORMAL;
    case GL_TEXTURE_COORD_ARRAY: return PGL_VATTR_TEXCOORD;
    case GL_EDGE_FLAG_ARRAY: return PGL_VATTR_EDGE;
    case GL_INDEX_ARRAY: return PGL_VATTR_COUNT;
    default: return -1;
    }
}

int *pgl_client_state_flag(pgl_context *ctx, GLenum cap)
{
    const int attr = pgl_client_array_of(cap);
    if (attr < 0)
        return NULL;
    /* The index array is state like the others (GL 1.1 section 2.8, table 6.6), but
     * without colour-index mode nothing reads it. */
    return attr == PGL_VATTR_COUNT ? &ctx->arrays.index_enabled : &ctx->arrays.arrays[attr].enabled;
}

static void client_state(GLenum cap, int enabled)
{
    PGL_GET_CONTEXT_FOR(ctx, enabled ? "glEnableClientState" : "glDisableClientState");
    PGL_OUTSIDE_BEGIN_END(ctx);
    int *flag = pgl_client_state_flag(ctx, cap);
    if (!flag) {
        pgl_error_why(ctx, GL_INVALID_ENUM, "array is not a client array (2.8)");
        return;
    }
    *flag = enabled;
}

PGL_API void glEnableClientState(GLenum cap) { client_state(cap, 1); }
PGL_API void glDisableClientState(GLenum cap) { client_state(cap, 0); }

/* The arrays as a source, with the current values for the disabled ones. */
static void source_of(const pgl_context *ctx, pgl_vsource *src)
{
    memset(src, 0, sizeof *src);
    src->kind = PGL_VSRC_ARRAYS;
    src->current = ctx->gl.current;
    memcpy(src->arrays, ctx->arrays.arrays, sizeof src->arrays);
}

/* Whether an enabled array has a NULL pointer: GL 1.1 has no buffer objects, so it
 * points at nothing the program gave, and a draw from it draws nothing (Mesa draws
 * nothing and gives no error for such a glDrawArrays, and crashes compiling it or in
 * glArrayElement: docs/differences.md). */
static int reads_null(const pgl_varray *arrays)
{
    for (int a = 0; a < PGL_VATTR_COUNT; a++)
        if (arrays[a].enabled && !arrays[a].ptr)
            return 1;
    return 0;
}

/* Element i through the attribute and vertex entry points, as glArrayElement is
 * defined: so that compiling and glBegin/glEnd see ordinary calls. */
static void element(const pgl_vsource *src, GLint i)
{
    pgl_rvertex v;
    pgl_vsource one = *src;
    one.first = (uint32_t)i;
    pgl_vsource_gather(&one, 0, 1, &v);
    const pgl_varray *a = src->arrays;
    if (a[PGL_VATTR_EDGE].enabled)
        glEdgeFlag(v.edge);
    if (a[PGL_VATTR_TEXCOORD].enabled)
        glTexCoord4fv(v.texcoord);
    if (a[PGL_VATTR_COLOR].enabled)
        glColor4fv(v.color);
    if (a[PGL_VATTR_NORMAL].enabled)
        glNormal3fv(v.normal);
    if (a[PGL_VATTR_VERTEX].enabled)
        glVertex4fv(v.obj);
}

PGL_API void glArrayElement(GLint i)
{
    PGL_GET_CONTEXT(ctx);
    /* A negative i names no element of an array the program gave (element i is at
     * ptr + i * stride, i from 0; GL 1.1 section 2.8): nothing is read or sent. Mesa
     * reads before the array instead (docs/differences.md). */
    if (i < 0 || reads_null(ctx->arrays.arrays))
        return;
    pgl_vsource src;
    source_of(ctx, &src);
    element(&src, i);
}

/* Element numbers of a draw call: first + k, or indices[k]. */
static GLuint element_at(GLint first, const void *indices, GLenum type, GLsizei k)
{
    if (!indices)
        return (GLuint)first + (GLuint)k;
    switch (type) {
    case GL_UNSIGNED_BYTE: return ((const GLubyte *)indices)[k];
    case GL_UNSIGNED_SHORT: return ((const GLushort *)indices)[k];
    default: return ((const GLuint *)indices)[k];
    }
}

/* A draw call compiled into a list: the calls it stands for. */
static void compile_draw(pgl_context *ctx, GLenum mode, GLint first, GLsizei count,
                         const void *indices, GLenum type)
{
    pgl_vsource src;
    source_of(ctx, &src);
    glBegin(mode);
    for (GLsizei k = 0; k < count; k++)
        element(&src, (GLint)element_at(first, indices, type, k));
    glEnd();
}

/* An executed draw call: one primitive over the arrays (see the file comment). */
static void draw(pgl_context *ctx, GLenum mode, GLint first, GLsizei count,
                 const void *indices, GLenum type)
{
    if (!ctx->arrays.arrays[PGL_VATTR_VERTEX].enabled || count == 0)
        return;
    pgl_vsource src;
    source_of(ctx, &src);
    if (ctx->arrays_stable) {
        src.indices = indices;
        src.index_type = type;
        src.first = (uint32_t)first;
        pgl_record_primitive_ref(ctx, mode, NULL, (size_t)count, &src);
        return;
    }
    for (int a = 0; a < PGL_VATTR_COUNT; a++) {
        pgl_varray *va = &src.arrays[a];
        if (!va->enabled)
            continue;
        size_t bytes = pgl_varray_element_bytes(va->type, va->size);
        unsigned char *copy = pgl_stream_alloc(&ctx->stream, bytes * (size_t)count);
        if (!copy) {
            ctx->stream.out_of_memory = 1;
            pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                          "no memory to copy the arrays the call draws from");
            return;
        }
        if (!indices && va->stride == bytes) {
            memcpy(copy, va->ptr + (size_t)first * bytes, bytes * (size_t)count);
        } else {
            for (GLsizei k = 0; k < count; k++)
                memcpy(copy + (size_t)k * bytes,
                       va->ptr + (size_t)element_at(first, indices, type, k) * va->stride,
                       bytes);
        }
        va->ptr = copy;
        va->stride = bytes;
    }
    pgl_record_primitive_ref(ctx, mode, NULL, (size_t)count, &src);
}

/* The common part of glDrawArrays and glDrawElements. elements tells them apart: a
 * type of 0 is glDrawElements' bad enum, not glDrawArrays (whose type is 0 too). */
static void draw_call(int elements, GLenum mode, GLint first, GLsizei count, GLenum type,
                      const void *indices)
{
    PGL_GET_CONTEXT_FOR(ctx, elements ? "glDrawElements" : "glDrawArrays");
    GLenum error = GL_NO_ERROR;
    const char *why = NULL;
    /* While compiling, between a glBegin and glEnd of the list: there the call will be
     * executed, so it is kept as that error (and under GL_COMPILE_AND_EXECUTE the list's
     * glBegin has been executed too, so the call also errs now). */
    const int inside = ctx->lists.building ? ctx->lists.compile.open == 1
                                           : ctx->begin_mode != PGL_NO_PRIMITIVE;
    /* GL 1.1 fixes no order between two errors. Mesa's: the count before the mode,
     * except for a glDrawArrays compiled into a list (probe.api_fuzz). */
    const int mode_first = ctx->lists.building && !elements;
    if (inside)
        error = GL_INVALID_OPERATION, why = PGL_WHY_INSIDE_BEGIN_END;
    else if (mode_first && mode > GL_POLYGON)
        error = GL_INVALID_ENUM, why = "mode is not one of the ten primitive types (2.8)";
    else if (count < 0)
        error = GL_INVALID_VALUE, why = "count is negative (2.8)";
    else if (mode > GL_POLYGON)
        error = GL_INVALID_ENUM, why = "mode is not one of the ten primitive types (2.8)";
    else if (elements && type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT &&
             type != GL_UNSIGNED_INT)
        error = GL_INVALID_ENUM,
        why = "type is not GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT (2.8)";
    if (error == GL_NO_ERROR && elements && !indices)
        return;
    /* GL 1.1 says nothing of a negative first and Mesa gives no error, but elements
     * first .. first + count - 1 then start before the array: the call draws nothing
     * rather than read memory the program did not give (docs/differences.md). */
    if (error == GL_NO_ERROR && ((!elements && first < 0) || reads_null(ctx->arrays.arrays)))
        return;
    if (ctx->lists.building) {
        if (error != GL_NO_ERROR) {
            if (!pgl_list_save_error(ctx, error, 1, why))
                return;
        } else {
            /* Under GL_COMPILE_AND_EXECUTE these calls also execute. */
            compile_draw(ctx, mode, first, count, indices, type);
            return;
        }
    }
    if (error != GL_NO_ERROR) {
        pgl_error_why(ctx, error, why);
        return;
    }
    draw(ctx, mode, first, count, indices, type);
}

PGL_API void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    draw_call(0, mode, first, count, 0, NULL);
}

PGL_API void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    draw_call(1, mode, 0, count, type, indices);
}

/* GL 1.1 table 2.5: which arrays each interleaved format enables, their sizes, the
 * colour type and the offsets, in bytes with f = sizeof(GLfloat) and c = 4 bytes of
 * GLubyte colour. */
typedef struct interleaved {
    GLenum format;
    uint8_t tsize, csize, vsize, normal;
    GLenum ctype;
    uint8_t pc, pn, pv, stride;
} interleaved;

#define F 4
static const interleaved formats[] = {
    { GL_V2F, 0, 0, 2, 0, 0, 0, 0, 0, 2 * F },
    { GL_V3F, 0, 0, 3, 0, 0, 0, 0, 0, 3 * F },
    { GL_C4UB_V2F, 0, 4, 2, 0, GL_UNSIGNED_BYTE, 0, 0, 4, 4 + 2 * F },
    { GL_C4UB_V3F, 0, 4, 3, 0, GL_UNSIGNED_BYTE, 0, 0, 4, 4 + 3 * F },
    { GL_C3F_V3F, 0, 3, 3, 0, GL_FLOAT, 0, 0, 3 * F, 6 * F },
    { GL_N3F_V3F, 0, 0, 3, 1, 0, 0, 0, 3 * F, 6 * F },
    { GL_C4F_N3F_V3F, 0, 4, 3, 1, GL_FLOAT, 0, 4 * F, 7 * F, 10 * F },
    { GL_T2F_V3F, 2, 0, 3, 0, 0, 0, 0, 2 * F, 5 * F },
    { GL_T4F_V4F, 4, 0, 4, 0, 0, 0, 0, 4 * F, 8 * F },
    { GL_T2F_C4UB_V3F, 2, 4, 3, 0, GL_UNSIGNED_BYTE, 2 * F, 0, 4 + 2 * F, 4 + 5 * F },
    { GL_T2F_C3F_V3F, 2, 3, 3, 0, GL_FLOAT, 2 * F, 0, 5 * F, 8 * F },
    { GL_T2F_N3F_V3F, 2, 0, 3, 1, 0, 0, 2 * F, 5 * F, 8 * F },
    { GL_T2F_C4F_N3F_V3F, 2, 4, 3, 1, GL_FLOAT, 2 * F, 6 * F, 9 * F, 12 * F },
    { GL_T4F_C4F_N3F_V4F, 4, 4, 4, 1, GL_FLOAT, 4 * F, 8 * F, 11 * F, 15 * F },
};
#undef F

PGL_API void glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid *pointer)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (stride < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "stride is negative (2.8)");
        return;
    }
    const interleaved *f = NULL;
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++)
        if (formats[i].format == format)
            f = &formats[i];
    if (!f) {
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "format is not one of the 14 interleaved formats (2.8, table 2.5)");
        return;
    }
    /* The pointers are computed as integers: a NULL pointer gives the offsets
     * themselves, as Mesa's glGetPointerv answers, without arithmetic on NULL. The
     * array at offset 0 is then NULL, so a draw from them draws nothing. */
    uintptr_t p = (uintptr_t)pointer;
    GLsizei s = stride ? stride : f->stride;
    pgl_array_state *st = &ctx->arrays;
    st->arrays[PGL_VATTR_EDGE].enabled = 0;
    st->arrays[PGL_VATTR_TEXCOORD].enabled = f->tsize != 0;
    if (f->tsize)
        glTexCoordPointer(f->tsize, GL_FLOAT, s, (const void *)p);
    st->arrays[PGL_VATTR_COLOR].enabled = f->csize != 0;
    if (f->csize)
        glColorPointer(f->csize, f->ctype, s, (const void *)(p + f->pc));
    st->arrays[PGL_VATTR_NORMAL].enabled = f->normal;
    if (f->normal)
        glNormalPointer(GL_FLOAT, s, (const void *)(p + f->pn));
    st->arrays[PGL_VATTR_VERTEX].enabled = 1;
    glVertexPointer(f->vsize, GL_FLOAT, s, (const void *)(p + f->pv));
}

PGL_API void glGetPointerv(GLenum pname, GLvoid **params)
{
    PGL_GET_CONTEXT(ctx);
    int attr;
    switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: attr = PGL_VATTR_VERTEX; break;
    case GL_NORMAL_ARRAY_POINTER: attr = PGL_VATTR_NORMAL; break;
    case GL_COLOR_ARRAY_POINTER: attr = PGL_VATTR_COLOR; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: attr = PGL_VATTR_TEXCOORD; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: attr = PGL_VATTR_EDGE; break;
    case GL_INDEX_ARRAY_POINTER: /* api/color_index.c */
        if (params)
            *params = (GLvoid *)(uintptr_t)ctx->arrays.index_ptr;
        return;
    case GL_SELECTION_BUFFER_POINTER: /* select/select.h */
        if (params)
            *params = ctx->select.select_buffer;
        return;
    case GL_FEEDBACK_BUFFER_POINTER:
        if (params)
            *params = ctx->select.feedback_buffer;
        return;
    default:
        pgl_error_why(ctx, GL_INVALID_ENUM, "pname is not an array pointer (6.1.11)");
        return;
    }
    if (params)
        *params = (GLvoid *)(uintptr_t)ctx->arrays.arrays[attr].ptr;
}

PGL_API void pglArraysStable(GLboolean stable)
{
    PGL_GET_CONTEXT(ctx);
    ctx->arrays_stable = stable ? GL_TRUE : GL_FALSE;
}
