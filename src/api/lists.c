/* Display-list entry points (GL 1.1 section 5.4): glNewList, glEndList, glCallList,
 * glCallLists, glListBase, glGenLists, glDeleteLists, glIsList.
 *
 * glGenLists, glDeleteLists and glIsList are executed at once even while a list is
 * being compiled, as the specification lists them; glCallList, glCallLists and
 * glListBase are compiled like any other command. A list replaces the one of the same
 * name only at glEndList. */
#include <GL/gl.h>

#include <limits.h>
#include <stdlib.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"

PGL_API void glNewList(GLuint list, GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    /* Mesa's order of checks: a list being defined already first (probe.api_fuzz), then
     * the name, then the mode. */
    if (ctx->lists.compile.list) {
        pgl_error_why(ctx, GL_INVALID_OPERATION,
                      "a list is being defined already: glNewList without glEndList (5.4)");
        return;
    }
    if (list == 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "list is 0 (5.4)");
        return;
    }
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "mode is not GL_COMPILE or GL_COMPILE_AND_EXECUTE (5.4)");
        return;
    }
    pgl_list *l = pgl_list_new(list);
    if (!l) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a new display list");
        return;
    }
    pgl_list_compile *c = &ctx->lists.compile;
    *c = (pgl_list_compile){.list = l, .mode = mode};
    ctx->lists.building = l;
}

PGL_API void glEndList(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_list *l = ctx->lists.compile.list;
    if (!l) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, "glEndList without a glNewList (5.4)");
        return;
    }
    pgl_list_finish(ctx);
    ctx->lists.compile.list = NULL;
    ctx->lists.building = NULL;
    if (pgl_list_insert(ctx, l) != 0) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                      "no memory to store the display list; it was not defined");
        pgl_list_release(ctx, l);
    }
}

PGL_API void glCallList(GLuint list)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_CALL_LIST, PGL_LU(list));
    pgl_list_execute(ctx, list);
}

/* The i-th name of glCallLists' array, before the base is added (GL 1.1 table 5.1);
 * signed types wrap, as base + a negative offset does in GLuint arithmetic. */
static GLuint list_offset(GLenum type, const void *lists, GLsizei i)
{
    const GLubyte *b = lists;
    switch (type) {
    case GL_BYTE: return (GLuint)(GLint)((const GLbyte *)lists)[i];
    case GL_UNSIGNED_BYTE: return b[i];
    case GL_SHORT: return (GLuint)(GLint)((const GLshort *)lists)[i];
    case GL_UNSIGNED_SHORT: return ((const GLushort *)lists)[i];
    case GL_INT: return (GLuint)((const GLint *)lists)[i];
    case GL_UNSIGNED_INT: return ((const GLuint *)lists)[i];
    case GL_FLOAT: return (GLuint)(GLint)((const GLfloat *)lists)[i];
    case GL_2_BYTES: b += 2 * (size_t)i; return (GLuint)b[0] << 8 | b[1];
    case GL_3_BYTES: b += 3 * (size_t)i; return (GLuint)b[0] << 16 | (GLuint)b[1] << 8 | b[2];
    default: b += 4 * (size_t)i;
        return (GLuint)b[0] << 24 | (GLuint)b[1] << 16 | (GLuint)b[2] << 8 | b[3];
    }
}

static int call_lists_type(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT:
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT:
    case GL_2_BYTES: case GL_3_BYTES: case GL_4_BYTES:
        return 1;
    default:
        return 0;
    }
}

PGL_API void glCallLists(GLsizei n, GLenum type, const GLvoid *lists)
{
    PGL_GET_CONTEXT(ctx);
    /* The type first, then n: GL 1.1 fixes no order between two errors; this is
     * Mesa's (probe.api_fuzz). */
    GLenum error = !call_lists_type(type) ? GL_INVALID_ENUM : n < 0 ? GL_INVALID_VALUE
                                                                    : GL_NO_ERROR;
    const char *why = error == GL_INVALID_ENUM
                          ? "type is not one of the name types of glCallLists (5.4)"
                          : "n is negative (5.4)";
    if (ctx->lists.building) {
        int go_on;
        if (error != GL_NO_ERROR || !lists || n == 0) {
            go_on = error != GL_NO_ERROR ? pgl_list_save_error(ctx, error, 0, why)
                                         : pgl_list_save(ctx, PGL_LOP_CALL_LISTS, NULL, 0);
        } else {
            /* The names are taken now; the base is added at execution. */
            pgl_list_arg *args = malloc((size_t)n * sizeof *args);
            if (!args) {
                pgl_error_why(ctx, GL_OUT_OF_MEMORY,
                              "no memory to compile the names of glCallLists");
                return;
            }
            for (GLsizei i = 0; i < n; i++)
                args[i].u = list_offset(type, lists, i);
            go_on = pgl_list_save(ctx, PGL_LOP_CALL_LISTS, args, (uint32_t)n);
            free(args);
        }
        if (!go_on)
            return;
    }
    if (error != GL_NO_ERROR) {
        pgl_error_why(ctx, error, why);
        return;
    }
    if (!lists)
        return;
    for (GLsizei i = 0; i < n; i++)
        pgl_list_execute(ctx, ctx->gl.list.base + list_offset(type, lists, i));
}

void pgl_apply_list_base(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.list.base = a[0].u;
}

PGL_API void glListBase(GLuint base)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_LIST_BASE, PGL_LU(base));
}

/* The first of range consecutive unused names: after the largest name in use when
 * there is room, as Mesa answers; else the first gap big enough, or 0. */
static GLuint free_block(pgl_context *ctx, GLuint range)
{
    const pgl_list_table *t = &ctx->lists.table;
    if (t->max_name <= UINT_MAX - range)
        return t->max_name + 1;
    return pgl_list_find_gap(ctx, range);
}

PGL_API GLuint glGenLists(GLsizei range)
{
    PGL_GET_CONTEXT_OR(ctx, 0);
    PGL_OUTSIDE_BEGIN_END_OR(ctx, 0);
    if (range < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "range is negative (5.4)");
        return 0;
    }
    if (range == 0)
        return 0;
    GLuint first = free_block(ctx, (GLuint)range);
    if (first == 0)
        return 0;
    /* The names become used as one reserved range: no list exists until glNewList. */
    if (pgl_list_reserve(&ctx->lists.table, first, first + (GLuint)range - 1) != 0) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the display list names asked for");
        return 0;
    }
    return first;
}

PGL_API void glDeleteLists(GLuint list, GLsizei range)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (range < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "range is negative (5.4)");
        return;
    }
    if (range == 0)
        return;
    GLuint last = (GLuint)range - 1 > UINT_MAX - list ? UINT_MAX : list + (GLuint)range - 1;
    pgl_list_remove_range(ctx, list, last);
}

PGL_API GLboolean glIsList(GLuint list)
{
    PGL_GET_CONTEXT_OR(ctx, GL_FALSE);
    PGL_OUTSIDE_BEGIN_END_OR(ctx, GL_FALSE);
    /* Mesa answers GL_TRUE for a name glGenLists gave and no list was compiled under
     * (probe.arrays_errors): such a name is used (5.4). */
    return list && pgl_list_name_used(&ctx->lists.table, list) ? GL_TRUE : GL_FALSE;
}
