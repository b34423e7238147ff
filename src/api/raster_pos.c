/* The raster position entry points (GL 1.1 section 2.12): the 24 glRasterPos forms.
 *
 * Each form fills in the missing coordinates (z = 0, w = 1) and makes one state call,
 * RASTER_POS with four floats: the position is computed at once on the calling rank
 * (geometry/raster_pos.h) from the state and matrices current then, so glGet of the
 * GL_CURRENT_RASTER_* values answers immediately, and glRasterPos compiled into a
 * display list computes it when the list runs, with the state current then. Integer
 * and double forms convert to float as the vertex forms do. glRasterPos is
 * GL_INVALID_OPERATION between glBegin and glEnd; it changes no draw state (what
 * glBitmap and glDrawPixels draw takes the position from the context when called). */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "geometry/raster_pos.h"
#include "pgl_visibility.h"
#include "select/select.h"

void pgl_apply_raster_pos(pgl_context *ctx, const pgl_list_arg *a)
{
    const float obj[4] = {a[0].f, a[1].f, a[2].f, a[3].f};
    const pgl_raster_pos_matrices m = {
        .modelview = pgl_stack_top(&ctx->modelview),
        .projection = pgl_stack_top(&ctx->projection),
        .texture = pgl_stack_top(&ctx->texture),
        .fb_height = ctx->height,
    };
    pgl_raster_pos_compute(&ctx->gl, &m, obj, &ctx->gl.raster);
    /* In GL_SELECT a valid raster position is a hit (5.2); nothing in GL_RENDER. */
    pgl_select_raster_pos(ctx, ctx->gl.raster.valid, ctx->gl.raster.window);
}

static void raster_pos(GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    PGL_GET_CONTEXT_FOR(ctx, "glRasterPos");
    const pgl_list_arg a[4] = {{.f = x}, {.f = y}, {.f = z}, {.f = w}};
    pgl_state_call(ctx, PGL_LOP_RASTER_POS, a, 4);
}

/* The vector forms read nothing from NULL (a no-op where Mesa crashes). */
#define RASTER_POS_FORMS(suffix, type)                                                  \
    PGL_API void glRasterPos2##suffix(type x, type y)                                   \
    {                                                                                   \
        raster_pos((GLfloat)x, (GLfloat)y, 0.0f, 1.0f);                                 \
    }                                                                                   \
    PGL_API void glRasterPos3##suffix(type x, type y, type z)                           \
    {                                                                                   \
        raster_pos((GLfloat)x, (GLfloat)y, (GLfloat)z, 1.0f);                           \
    }                                                                                   \
    PGL_API void glRasterPos4##suffix(type x, type y, type z, type w)                   \
    {                                                                                   \
        raster_pos((GLfloat)x, (GLfloat)y, (GLfloat)z, (GLfloat)w);                     \
    }                                                                                   \
    PGL_API void glRasterPos2##suffix##v(const type *v)                                 \
    {                                                                                   \
        if (v)                                                                          \
            raster_pos((GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f);                       \
    }                                                                                   \
    PGL_API void glRasterPos3##suffix##v(const type *v)                                 \
    {                                                                                   \
        if (v)                                                                          \
            raster_pos((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f);              \
    }                                                                                   \
    PGL_API void glRasterPos4##suffix##v(const type *v)                                 \
    {                                                                                   \
        if (v)                                                                          \
            raster_pos((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]);     \
    }

RASTER_POS_FORMS(s, GLshort)
RASTER_POS_FORMS(i, GLint)
RASTER_POS_FORMS(f, GLfloat)
RASTER_POS_FORMS(d, GLdouble)
