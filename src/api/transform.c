/* Coordinate transformations and clipping planes (GL 1.1 sections 2.10 and 2.11).
 *
 * Matrices are float, as Mesa keeps them; double arguments are converted at this edge.
 * Each change marks draw state dirty: the next primitive records a snapshot. */
#include <GL/gl.h>

#include <math.h>
#include <string.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "math/matrix.h"
#include "pgl_visibility.h"

static void changed(pgl_context *ctx)
{
    pgl_draw_state_changed(ctx);
}

/* Each call below is a check of its arguments, an apply function (api/state_ops.h)
 * and an entry point that runs the two through pgl_state_call. */

GLenum pgl_check_matrix_mode(const pgl_list_arg *a, const char **why)
{
    GLenum mode = a[0].u;
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
        return pgl_reject(why, GL_INVALID_ENUM,
                          "mode is not GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE (2.10.2)");
    return GL_NO_ERROR;
}

void pgl_apply_matrix_mode(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.transform.matrix_mode = a[0].u;
}

PGL_API void glMatrixMode(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_MATRIX_MODE, PGL_LU(mode));
}

void pgl_apply_load_identity(pgl_context *ctx, const pgl_list_arg *a)
{
    (void)a;
    pgl_mat4_identity(pgl_stack_top(pgl_current_stack(ctx)));
    changed(ctx);
}

PGL_API void glLoadIdentity(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL0(ctx, PGL_LOP_LOAD_IDENTITY);
}

/* A matrix argument: its 16 values, one slot each. */
static void matrix_args(pgl_list_arg a[16], const GLfloat *m)
{
    for (int i = 0; i < 16; i++)
        a[i].f = m[i];
}

void pgl_apply_load_matrix(pgl_context *ctx, const pgl_list_arg *a)
{
    float *top = pgl_stack_top(pgl_current_stack(ctx));
    for (int i = 0; i < 16; i++)
        top[i] = a[i].f;
    changed(ctx);
}

/* A NULL matrix is nothing to compile or apply; the glBegin/glEnd rule still holds. */
static void matrix_call(pgl_context *ctx, pgl_list_opcode code, const GLfloat *m)
{
    if (!m) {
        if (!ctx->lists.building)
            PGL_OUTSIDE_BEGIN_END(ctx);
        return;
    }
    pgl_list_arg a[16];
    matrix_args(a, m);
    pgl_state_call(ctx, code, a, 16);
}

PGL_API void glLoadMatrixf(const GLfloat *m)
{
    PGL_GET_CONTEXT(ctx);
    matrix_call(ctx, PGL_LOP_LOAD_MATRIX, m);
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

void pgl_apply_mult_matrix(pgl_context *ctx, const pgl_list_arg *a)
{
    float m[16];
    for (int i = 0; i < 16; i++)
        m[i] = a[i].f;
    float *top = pgl_stack_top(pgl_current_stack(ctx));
    pgl_mat4_multiply(top, top, m);
    changed(ctx);
}

PGL_API void glMultMatrixf(const GLfloat *m)
{
    PGL_GET_CONTEXT(ctx);
    matrix_call(ctx, PGL_LOP_MULT_MATRIX, m);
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

void pgl_apply_push_matrix(pgl_context *ctx, const pgl_list_arg *a)
{
    (void)a;
    pgl_matrix_stack *s = pgl_current_stack(ctx);
    if (s->depth >= s->max_depth) {
        pgl_error_why(ctx, GL_STACK_OVERFLOW,
                      "the stack of the current matrix mode is full (2.10.2)");
        return;
    }
    memcpy(s->m[s->depth], s->m[s->depth - 1], sizeof s->m[0]);
    s->depth++;
}

PGL_API void glPushMatrix(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL0(ctx, PGL_LOP_PUSH_MATRIX);
}

void pgl_apply_pop_matrix(pgl_context *ctx, const pgl_list_arg *a)
{
    (void)a;
    pgl_matrix_stack *s = pgl_current_stack(ctx);
    if (s->depth <= 1) {
        pgl_error_why(ctx, GL_STACK_UNDERFLOW,
                      "the stack of the current matrix mode holds one matrix only (2.10.2)");
        return;
    }
    s->depth--;
    changed(ctx);
}

PGL_API void glPopMatrix(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL0(ctx, PGL_LOP_POP_MATRIX);
}

void pgl_apply_rotate(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_mat4_rotate(pgl_stack_top(pgl_current_stack(ctx)), a[0].f, a[1].f, a[2].f, a[3].f);
    changed(ctx);
}

PGL_API void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_ROTATE, PGL_LF(angle), PGL_LF(x), PGL_LF(y), PGL_LF(z));
}

PGL_API void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    glRotatef((float)angle, (float)x, (float)y, (float)z);
}

void pgl_apply_scale(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_mat4_scale(pgl_stack_top(pgl_current_stack(ctx)), a[0].f, a[1].f, a[2].f);
    changed(ctx);
}

PGL_API void glScalef(GLfloat x, GLfloat y, GLfloat z)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_SCALE, PGL_LF(x), PGL_LF(y), PGL_LF(z));
}

PGL_API void glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    glScalef((float)x, (float)y, (float)z);
}

void pgl_apply_translate(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_mat4_translate(pgl_stack_top(pgl_current_stack(ctx)), a[0].f, a[1].f, a[2].f);
    changed(ctx);
}

PGL_API void glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_TRANSLATE, PGL_LF(x), PGL_LF(y), PGL_LF(z));
}

PGL_API void glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    glTranslatef((float)x, (float)y, (float)z);
}

/* glFrustum and glOrtho: left, right, bottom, top, near, far. */
GLenum pgl_check_frustum(const pgl_list_arg *a, const char **why)
{
    if (a[4].d <= 0.0 || a[5].d <= 0.0)
        return pgl_reject(why, GL_INVALID_VALUE, "n or f is not positive (2.10.2)");
    if (a[0].d == a[1].d || a[2].d == a[3].d || a[4].d == a[5].d)
        return pgl_reject(why, GL_INVALID_VALUE, "l = r, b = t or n = f (2.10.2)");
    return GL_NO_ERROR;
}

static void multiply_current(pgl_context *ctx, const float m[16])
{
    float *cur = pgl_stack_top(pgl_current_stack(ctx));
    pgl_mat4_multiply(cur, cur, m);
    changed(ctx);
}

void pgl_apply_frustum(pgl_context *ctx, const pgl_list_arg *a)
{
    float m[16];
    pgl_mat4_frustum(m, (float)a[0].d, (float)a[1].d, (float)a[2].d, (float)a[3].d,
                     (float)a[4].d, (float)a[5].d);
    multiply_current(ctx, m);
}

PGL_API void glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                       GLdouble near_val, GLdouble far_val)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_FRUSTUM, PGL_LD(left), PGL_LD(right), PGL_LD(bottom),
                   PGL_LD(top), PGL_LD(near_val), PGL_LD(far_val));
}

GLenum pgl_check_ortho(const pgl_list_arg *a, const char **why)
{
    if (a[0].d == a[1].d || a[2].d == a[3].d || a[4].d == a[5].d)
        return pgl_reject(why, GL_INVALID_VALUE, "l = r, b = t or n = f (2.10.2)");
    return GL_NO_ERROR;
}

void pgl_apply_ortho(pgl_context *ctx, const pgl_list_arg *a)
{
    float m[16];
    pgl_mat4_ortho(m, (float)a[0].d, (float)a[1].d, (float)a[2].d, (float)a[3].d,
                   (float)a[4].d, (float)a[5].d);
    multiply_current(ctx, m);
}

PGL_API void glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                     GLdouble near_val, GLdouble far_val)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_ORTHO, PGL_LD(left), PGL_LD(right), PGL_LD(bottom),
                   PGL_LD(top), PGL_LD(near_val), PGL_LD(far_val));
}

GLenum pgl_check_viewport(const pgl_list_arg *a, const char **why)
{
    if (a[2].i < 0 || a[3].i < 0)
        return pgl_reject(why, GL_INVALID_VALUE, "width or height is negative (2.10.1)");
    return GL_NO_ERROR;
}

void pgl_apply_viewport(pgl_context *ctx, const pgl_list_arg *a)
{
    /* Section 2.10.1: the size is silently clamped to GL_MAX_VIEWPORT_DIMS. */
    pgl_viewport_state *v = &ctx->gl.viewport;
    v->x = a[0].i;
    v->y = a[1].i;
    v->width = a[2].i < PGL_MAX_VIEWPORT ? a[2].i : PGL_MAX_VIEWPORT;
    v->height = a[3].i < PGL_MAX_VIEWPORT ? a[3].i : PGL_MAX_VIEWPORT;
    pgl_draw_state_changed(ctx);
}

PGL_API void glViewport(GLint x, GLint y, GLsizei width, GLsizei height)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_VIEWPORT, PGL_LI(x), PGL_LI(y), PGL_LI(width), PGL_LI(height));
}

/* Clamped to [0, 1] and kept in float precision, as Mesa keeps the depth range (so
 * glGetDoublev answers what Mesa answers). */
static double clamp01(double v)
{
    return (double)(float)(v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0);
}

void pgl_apply_depth_range(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.viewport.near_val = clamp01(a[0].d);
    ctx->gl.viewport.far_val = clamp01(a[1].d);
    pgl_draw_state_changed(ctx);
}

PGL_API void glDepthRange(GLclampd near_val, GLclampd far_val)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_DEPTH_RANGE, PGL_LD(near_val), PGL_LD(far_val));
}

static int clip_plane_valid(GLenum plane)
{
    return plane >= GL_CLIP_PLANE0 && plane < GL_CLIP_PLANE0 + PGL_MAX_CLIP_PLANES;
}

/* glClipPlane: the plane, then the equation's four doubles. */
GLenum pgl_check_clip_plane(const pgl_list_arg *a, const char **why)
{
    if (!clip_plane_valid(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM, "plane is not GL_CLIP_PLANE0 ... GL_CLIP_PLANE5 (2.11)");
    return GL_NO_ERROR;
}

void pgl_apply_clip_plane(pgl_context *ctx, const pgl_list_arg *a)
{
    /* Section 2.11: the plane is transformed by the inverse of the modelview matrix
     * current now, p_eye = p M^-1, and stored in eye coordinates. */
    float inv[16];
    pgl_mat4_invert(inv, pgl_stack_top(&ctx->modelview));
    double *eq = ctx->gl.transform.clip_plane[a[0].u - GL_CLIP_PLANE0];
    float p[4] = {(float)a[1].d, (float)a[2].d, (float)a[3].d, (float)a[4].d};
    for (int c = 0; c < 4; c++)
        eq[c] = p[0] * inv[c * 4 + 0] + p[1] * inv[c * 4 + 1] + p[2] * inv[c * 4 + 2] +
                p[3] * inv[c * 4 + 3];
    pgl_draw_state_changed(ctx);
}

PGL_API void glClipPlane(GLenum plane, const GLdouble *equation)
{
    PGL_GET_CONTEXT(ctx);
    if (!equation) {
        /* Nothing to set or compile; the errors still hold for an immediate call. */
        if (ctx->lists.building)
            return;
        PGL_OUTSIDE_BEGIN_END(ctx);
        if (!clip_plane_valid(plane))
            pgl_error_why(ctx, GL_INVALID_ENUM,
                          "plane is not GL_CLIP_PLANE0 ... GL_CLIP_PLANE5 (2.11)");
        return;
    }
    PGL_STATE_CALL(ctx, PGL_LOP_CLIP_PLANE, PGL_LU(plane), PGL_LD(equation[0]),
                   PGL_LD(equation[1]), PGL_LD(equation[2]), PGL_LD(equation[3]));
}

PGL_API void glGetClipPlane(GLenum plane, GLdouble *equation)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (!clip_plane_valid(plane)) {
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "plane is not GL_CLIP_PLANE0 ... GL_CLIP_PLANE5 (6.1.3)");
        return;
    }
    if (!equation)
        return;
    memcpy(equation, ctx->gl.transform.clip_plane[plane - GL_CLIP_PLANE0], 4 * sizeof *equation);
}

GLenum pgl_check_shade_model(const pgl_list_arg *a, const char **why)
{
    if (a[0].u != GL_FLAT && a[0].u != GL_SMOOTH)
        return pgl_reject(why, GL_INVALID_ENUM, "mode is not GL_FLAT or GL_SMOOTH (2.13.7)");
    return GL_NO_ERROR;
}

void pgl_apply_shade_model(pgl_context *ctx, const pgl_list_arg *a)
{
    ctx->gl.shading.shade_model = a[0].u;
    pgl_draw_state_changed(ctx);
}

PGL_API void glShadeModel(GLenum mode)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_SHADE_MODEL, PGL_LU(mode));
}
