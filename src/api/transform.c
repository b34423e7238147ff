/* Coordinate transformations and clipping planes (GL 1.1 sections 2.10 and 2.11).
 *
 * Matrices are float, as Mesa keeps them; double arguments are converted at this edge.
 * Each change marks draw state dirty: the next primitive records a snapshot. */
#include <GL/gl.h>

#include <math.h>
#include <string.h>

#include "context/context.h"
#include "math/matrix.h"
#include "pgl_visibility.h"
#include "record/list.h"

static void changed(pgl_context *ctx)
{
    /* Texture matrices do not affect drawing until texturing exists. */
    if (ctx->gl.transform.matrix_mode != GL_TEXTURE)
        pgl_draw_state_changed(ctx);
}

PGL_API void glMatrixMode(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_MATRIX_MODE, PGL_LU(mode));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->gl.transform.matrix_mode = mode;
}

PGL_API void glLoadIdentity(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE0(ctx, PGL_LOP_LOAD_IDENTITY);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_mat4_identity(pgl_stack_top(pgl_current_stack(ctx)));
    changed(ctx);
}

/* A matrix argument into a list: its 16 values. Returns pgl_list_save's answer. */
static int save_matrix(pgl_context *ctx, pgl_list_opcode code, const GLfloat *m)
{
    pgl_list_arg a[16];
    for (int i = 0; i < 16; i++)
        a[i].f = m[i];
    return pgl_list_save(ctx, code, a, 16);
}

PGL_API void glLoadMatrixf(const GLfloat *m)
{
    PGL_GET_CONTEXT(ctx);
    if (ctx->lists.building && m && !save_matrix(ctx, PGL_LOP_LOAD_MATRIX, m))
        return;
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    memcpy(pgl_stack_top(pgl_current_stack(ctx)), m, 16 * sizeof *m);
    changed(ctx);
}

PGL_API void glLoadMatrixd(const GLdouble *m)
{
    if (!m)
        return;
    float f[16];
    for (int i = 0; i < 16; i++)
        f[i] = (float)m[i];
    glLoadMatrixf(f);
}

PGL_API void glMultMatrixf(const GLfloat *m)
{
    PGL_GET_CONTEXT(ctx);
    if (ctx->lists.building && m && !save_matrix(ctx, PGL_LOP_MULT_MATRIX, m))
        return;
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    float *top = pgl_stack_top(pgl_current_stack(ctx));
    pgl_mat4_multiply(top, top, m);
    changed(ctx);
}

PGL_API void glMultMatrixd(const GLdouble *m)
{
    if (!m)
        return;
    float f[16];
    for (int i = 0; i < 16; i++)
        f[i] = (float)m[i];
    glMultMatrixf(f);
}

PGL_API void glPushMatrix(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE0(ctx, PGL_LOP_PUSH_MATRIX);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_matrix_stack *s = pgl_current_stack(ctx);
    if (s->depth >= s->max_depth) {
        pgl_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    memcpy(s->m[s->depth], s->m[s->depth - 1], sizeof s->m[0]);
    s->depth++;
}

PGL_API void glPopMatrix(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE0(ctx, PGL_LOP_POP_MATRIX);
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_matrix_stack *s = pgl_current_stack(ctx);
    if (s->depth <= 1) {
        pgl_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    s->depth--;
    changed(ctx);
}

PGL_API void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_ROTATE, PGL_LF(angle), PGL_LF(x), PGL_LF(y), PGL_LF(z));
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_mat4_rotate(pgl_stack_top(pgl_current_stack(ctx)), angle, x, y, z);
    changed(ctx);
}

PGL_API void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    glRotatef((float)angle, (float)x, (float)y, (float)z);
}

PGL_API void glScalef(GLfloat x, GLfloat y, GLfloat z)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_SCALE, PGL_LF(x), PGL_LF(y), PGL_LF(z));
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_mat4_scale(pgl_stack_top(pgl_current_stack(ctx)), x, y, z);
    changed(ctx);
}

PGL_API void glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    glScalef((float)x, (float)y, (float)z);
}

PGL_API void glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_TRANSLATE, PGL_LF(x), PGL_LF(y), PGL_LF(z));
    PGL_OUTSIDE_BEGIN_END(ctx);
    pgl_mat4_translate(pgl_stack_top(pgl_current_stack(ctx)), x, y, z);
    changed(ctx);
}

PGL_API void glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    glTranslatef((float)x, (float)y, (float)z);
}

PGL_API void glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                       GLdouble near_val, GLdouble far_val)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_FRUSTUM, PGL_LD(left), PGL_LD(right), PGL_LD(bottom), PGL_LD(top),
                  PGL_LD(near_val), PGL_LD(far_val));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (near_val <= 0.0 || far_val <= 0.0 || left == right || bottom == top ||
        near_val == far_val) {
        pgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    float m[16];
    pgl_mat4_frustum(m, (float)left, (float)right, (float)bottom, (float)top, (float)near_val,
                     (float)far_val);
    float *cur = pgl_stack_top(pgl_current_stack(ctx));
    pgl_mat4_multiply(cur, cur, m);
    changed(ctx);
}

PGL_API void glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                     GLdouble near_val, GLdouble far_val)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_ORTHO, PGL_LD(left), PGL_LD(right), PGL_LD(bottom), PGL_LD(top),
                  PGL_LD(near_val), PGL_LD(far_val));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (left == right || bottom == top || near_val == far_val) {
        pgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    float m[16];
    pgl_mat4_ortho(m, (float)left, (float)right, (float)bottom, (float)top, (float)near_val,
                   (float)far_val);
    float *cur = pgl_stack_top(pgl_current_stack(ctx));
    pgl_mat4_multiply(cur, cur, m);
    changed(ctx);
}

PGL_API void glViewport(GLint x, GLint y, GLsizei width, GLsizei height)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_VIEWPORT, PGL_LI(x), PGL_LI(y), PGL_LI(width), PGL_LI(height));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        pgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    /* Section 2.10.1: the size is silently clamped to GL_MAX_VIEWPORT_DIMS. */
    pgl_viewport_state *v = &ctx->gl.viewport;
    v->x = x;
    v->y = y;
    v->width = width < PGL_MAX_VIEWPORT ? width : PGL_MAX_VIEWPORT;
    v->height = height < PGL_MAX_VIEWPORT ? height : PGL_MAX_VIEWPORT;
    pgl_draw_state_changed(ctx);
}

/* Clamped to [0, 1] and kept in float precision, as Mesa keeps the depth range (so
 * glGetDoublev answers what Mesa answers). */
static double clamp01(double v)
{
    return (double)(float)(v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0);
}

PGL_API void glDepthRange(GLclampd near_val, GLclampd far_val)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_DEPTH_RANGE, PGL_LD(near_val), PGL_LD(far_val));
    PGL_OUTSIDE_BEGIN_END(ctx);
    ctx->gl.viewport.near_val = clamp01(near_val);
    ctx->gl.viewport.far_val = clamp01(far_val);
    pgl_draw_state_changed(ctx);
}

PGL_API void glClipPlane(GLenum plane, const GLdouble *equation)
{
    PGL_GET_CONTEXT(ctx);
    if (equation)
        PGL_LIST_SAVE(ctx, PGL_LOP_CLIP_PLANE, PGL_LU(plane), PGL_LD(equation[0]),
                      PGL_LD(equation[1]), PGL_LD(equation[2]), PGL_LD(equation[3]));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + PGL_MAX_CLIP_PLANES) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!equation)
        return;
    /* Section 2.11: the plane is transformed by the inverse of the modelview matrix
     * current now, p_eye = p M^-1, and stored in eye coordinates. */
    float inv[16];
    pgl_mat4_invert(inv, pgl_stack_top(&ctx->modelview));
    double *eq = ctx->gl.transform.clip_plane[plane - GL_CLIP_PLANE0];
    float p[4] = {(float)equation[0], (float)equation[1], (float)equation[2], (float)equation[3]};
    for (int c = 0; c < 4; c++)
        eq[c] = p[0] * inv[c * 4 + 0] + p[1] * inv[c * 4 + 1] + p[2] * inv[c * 4 + 2] +
                p[3] * inv[c * 4 + 3];
    pgl_draw_state_changed(ctx);
}

PGL_API void glGetClipPlane(GLenum plane, GLdouble *equation)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + PGL_MAX_CLIP_PLANES) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!equation)
        return;
    memcpy(equation, ctx->gl.transform.clip_plane[plane - GL_CLIP_PLANE0], 4 * sizeof *equation);
}

PGL_API void glShadeModel(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, PGL_LOP_SHADE_MODEL, PGL_LU(mode));
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FLAT && mode != GL_SMOOTH) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->gl.shading.shade_model = mode;
    pgl_draw_state_changed(ctx);
}
