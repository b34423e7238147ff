/* glEnable, glDisable, glIsEnabled (GL 1.1 sections 2.10.3 ... 4.1, 6.1.1) over the one
 * list of capabilities in pgl_enable_flag.
 *
 * Setting a cap to the value it has changes nothing and leaves the draw state clean, so
 * that redundant glEnable calls, common in real programs, cost no state capture. */
#include "api/enable.h"

#include "api/arrays.h"

#include "api/lighting.h"
#include "pgl_visibility.h"
#include "record/list.h"

GLboolean *pgl_enable_flag(pgl_context *ctx, GLenum cap, unsigned *clip_bit)
{
    *clip_bit = 0;
    switch (cap) {
    case GL_DEPTH_TEST: return &ctx->gl.depth.test;
    case GL_CULL_FACE: return &ctx->gl.polygon.cull_enabled;
    case GL_SCISSOR_TEST: return &ctx->gl.scissor.enabled;
    case GL_DITHER: return &ctx->gl.color.dither;
    case GL_LIGHTING: return &ctx->gl.lighting.enabled;
    case GL_LIGHT0: case GL_LIGHT1: case GL_LIGHT2: case GL_LIGHT3:
    case GL_LIGHT4: case GL_LIGHT5: case GL_LIGHT6: case GL_LIGHT7:
        return &ctx->gl.lighting.light[cap - GL_LIGHT0].enabled;
    case GL_NORMALIZE: return &ctx->gl.transform.normalize;
    case GL_COLOR_MATERIAL: return &ctx->gl.lighting.color_material;
    case GL_FOG: return &ctx->gl.fog.enabled;
    case GL_CLIP_PLANE0: case GL_CLIP_PLANE1: case GL_CLIP_PLANE2:
    case GL_CLIP_PLANE3: case GL_CLIP_PLANE4: case GL_CLIP_PLANE5:
        *clip_bit = 1u << (cap - GL_CLIP_PLANE0);
        return NULL;
    default:
        return NULL;
    }
}

int pgl_enable_get(pgl_context *ctx, GLenum cap, GLboolean *enabled)
{
    unsigned clip_bit;
    GLboolean *flag = pgl_enable_flag(ctx, cap, &clip_bit);
    if (flag)
        *enabled = *flag ? GL_TRUE : GL_FALSE;
    else if (clip_bit)
        *enabled = (ctx->gl.transform.clip_enabled & clip_bit) ? GL_TRUE : GL_FALSE;
    else
        return 0;
    return 1;
}

GLenum pgl_enable_set(pgl_context *ctx, GLenum cap, GLboolean enabled)
{
    unsigned clip_bit;
    GLboolean *flag = pgl_enable_flag(ctx, cap, &clip_bit);
    if (flag) {
        if (*flag == enabled)
            return GL_NO_ERROR;
        *flag = enabled;
        /* Enabling colour material makes the tracked parameters the current colour. */
        if (cap == GL_COLOR_MATERIAL && enabled)
            pgl_lighting_track_color(ctx);
    } else if (clip_bit) {
        unsigned mask = ctx->gl.transform.clip_enabled;
        unsigned updated = enabled ? mask | clip_bit : mask & ~clip_bit;
        if (updated == mask)
            return GL_NO_ERROR;
        ctx->gl.transform.clip_enabled = updated;
    } else {
        return GL_INVALID_ENUM;
    }
    pgl_draw_state_changed(ctx);
    return GL_NO_ERROR;
}

static void enable(GLenum cap, GLboolean value)
{
    PGL_GET_CONTEXT(ctx);
    PGL_LIST_SAVE(ctx, value ? PGL_LOP_ENABLE : PGL_LOP_DISABLE, PGL_LU(cap));
    PGL_OUTSIDE_BEGIN_END(ctx);
    GLenum error = pgl_enable_set(ctx, cap, value);
    if (error != GL_NO_ERROR)
        pgl_error(ctx, error);
}

PGL_API void glEnable(GLenum cap)
{
    enable(cap, GL_TRUE);
}

PGL_API void glDisable(GLenum cap)
{
    enable(cap, GL_FALSE);
}

PGL_API GLboolean glIsEnabled(GLenum cap)
{
    PGL_GET_CONTEXT_OR(ctx, GL_FALSE);
    PGL_OUTSIDE_BEGIN_END_OR(ctx, GL_FALSE);
    /* GL 1.1 section 6.1.1: glIsEnabled answers for the client arrays too. */
    const int *client = pgl_client_state_flag(ctx, cap);
    if (client)
        return *client ? GL_TRUE : GL_FALSE;
    GLboolean enabled;
    if (!pgl_enable_get(ctx, cap, &enabled)) {
        pgl_error(ctx, GL_INVALID_ENUM);
        return GL_FALSE;
    }
    return enabled;
}
