/* The colour-index entry points in an RGBA context (GL 1.1 sections 2.7, 2.8, 4.2.2,
 * 4.2.3): glIndex{sifdub}[v], glIndexMask, glClearIndex, glIndexPointer.
 *
 * PGL, like every OSMesa context, has no colour-index mode (GL_INDEX_MODE is false), so
 * nothing reads these values; they are accepted, kept and answered as Mesa 22 keeps
 * them (probed): the current index is a float taken as given (GL_CURRENT_INDEX,
 * GL_CURRENT_BIT, initially 1); the index write mask all 32 bits (GL_INDEX_WRITEMASK);
 * the clear index truncated to an integer when set (glClearIndex(2.5) reads back 2.0,
 * GL_INDEX_CLEAR_VALUE), both in GL_COLOR_BUFFER_BIT; the index array's type (GL_FLOAT
 * initially; GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE, table 2.4),
 * stride and pointer, client state.
 *
 * glIndex is allowed between glBegin and glEnd and compiled into display lists, as are
 * glIndexMask and glClearIndex (outside glBegin/glEnd only); glIndexPointer is client
 * state, executed at once. */
#include <GL/gl.h>
#include <math.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"

void pgl_apply_index(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.current.index = a[0].f;
}

static void set_index(GLfloat c)
{
    PGL_GET_CONTEXT_FOR(ctx, "glIndex");
    PGL_STATE_CALL(ctx, PGL_LOP_INDEX, PGL_LF(c));
}

PGL_API void glIndexf(GLfloat c) { set_index(c); }
PGL_API void glIndexd(GLdouble c) { set_index((GLfloat)c); }
PGL_API void glIndexi(GLint c) { set_index((GLfloat)c); }
PGL_API void glIndexs(GLshort c) { set_index((GLfloat)c); }
PGL_API void glIndexub(GLubyte c) { set_index((GLfloat)c); }
/* The vector forms read one value; a NULL pointer holds none, where Mesa crashes. */
PGL_API void glIndexfv(const GLfloat *c) { if (c) set_index(c[0]); }
PGL_API void glIndexdv(const GLdouble *c) { if (c) set_index((GLfloat)c[0]); }
PGL_API void glIndexiv(const GLint *c) { if (c) set_index((GLfloat)c[0]); }
PGL_API void glIndexsv(const GLshort *c) { if (c) set_index((GLfloat)c[0]); }
PGL_API void glIndexubv(const GLubyte *c) { if (c) set_index((GLfloat)c[0]); }

void pgl_apply_index_mask(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.color.index_mask = a[0].u;
}

PGL_API void glIndexMask(GLuint mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_INDEX_MASK, PGL_LU(mask));
}

void pgl_apply_clear_index(pgl_context *ctx, const pgl_list_arg *a)
{
    /* Mesa keeps the clear index as an unsigned integer. */
    const float c = a[0].f;
    ctx->gl.color.index_clear = c >= 0.0f && c < 4294967296.0f ? (float)(GLuint)c : 0.0f;
}

PGL_API void glClearIndex(GLfloat c)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_CLEAR_INDEX, PGL_LF(c));
}

PGL_API void glIndexPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (stride < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "stride is negative (2.8)");
        return;
    }
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_INT: case GL_FLOAT: case GL_DOUBLE:
        break;
    default:
        pgl_error_why(ctx, GL_INVALID_ENUM, "type is not a type the index array takes (2.8, table 2.4)");
        return;
    }
    ctx->arrays.index_type = type;
    ctx->arrays.index_stride = stride;
    ctx->arrays.index_ptr = ptr;
}
