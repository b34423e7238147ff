/* glEnable, glDisable, glIsEnabled (GL 1.1 sections 2.10.3 ... 4.1, 6.1.1) over the one
 * list of capabilities in pgl_enable_flag.
 *
 * The client arrays (GL_VERTEX_ARRAY ... GL_INDEX_ARRAY) are taken by glEnable and
 * glDisable too, as glEnableClientState and glDisableClientState, because Mesa takes
 * them so and legacy programs rely on it (GL 1.1 section 2.8 names only the client
 * calls: docs/differences.md). As Mesa: such a glEnable is compiled into a display list
 * like any other (where glEnableClientState is executed at once), it is refused between
 * glBegin and glEnd, and GL_ENABLE_BIT does not hold the arrays (glPushClientAttrib
 * does), for they are not in pgl_gl_state.
 *
 * Setting a cap to the value it has changes nothing and leaves the draw state clean, so
 * that redundant glEnable calls, common in real programs, cost no state capture. */
#include "api/enable.h"

#include "api/arrays.h"

#include "api/lighting.h"
#include "api/state_ops.h"
#include "pgl_visibility.h"

/* The flag of cap in gl (see pgl_enable_flag). */
static GLboolean *state_flag(pgl_gl_state *gl, GLenum cap, pgl_enable_bit *bit)
{
    bit->mask = NULL;
    bit->bit = 0;
    switch (cap) {
    case GL_DEPTH_TEST: return &gl->depth.test;
    case GL_CULL_FACE: return &gl->polygon.cull_enabled;
    case GL_SCISSOR_TEST: return &gl->scissor.enabled;
    case GL_DITHER: return &gl->color.dither;
    case GL_LIGHTING: return &gl->lighting.enabled;
    case GL_LIGHT0: case GL_LIGHT1: case GL_LIGHT2: case GL_LIGHT3:
    case GL_LIGHT4: case GL_LIGHT5: case GL_LIGHT6: case GL_LIGHT7:
        return &gl->lighting.light[cap - GL_LIGHT0].enabled;
    case GL_NORMALIZE: return &gl->transform.normalize;
    case GL_RESCALE_NORMAL_EXT: return &gl->transform.rescale_normal;
    case GL_COLOR_MATERIAL: return &gl->lighting.color_material;
    case GL_FOG: return &gl->fog.enabled;
    case GL_TEXTURE_1D: return &gl->texture.enabled_1d;
    case GL_TEXTURE_2D: return &gl->texture.enabled_2d;
    /* Colour operations (api/blend.c). GL_LOGIC_OP is GL_INDEX_LOGIC_OP. */
    case GL_ALPHA_TEST: return &gl->color.ops.alpha_test;
    case GL_BLEND: return &gl->color.ops.blend;
    case GL_COLOR_LOGIC_OP: return &gl->color.ops.color_logic_op;
    case GL_INDEX_LOGIC_OP: return &gl->color.ops.index_logic_op;
    /* The stencil buffer */
    case GL_STENCIL_TEST: return &gl->stencil.test;
    /* Polygon offset and the stipples (api/rastops.c). */
    case GL_POLYGON_OFFSET_FILL: return &gl->polygon.offset_fill;
    case GL_POLYGON_OFFSET_LINE: return &gl->polygon.offset_line;
    case GL_POLYGON_OFFSET_POINT: return &gl->polygon.offset_point;
    case GL_POLYGON_STIPPLE: return &gl->polygon.stipple_enabled;
    case GL_LINE_STIPPLE: return &gl->line.stipple_enabled;
    /* Antialiasing (raster/smooth.c). */
    case GL_LINE_SMOOTH: return &gl->line.smooth;
    case GL_POINT_SMOOTH: return &gl->point.smooth;
    case GL_POLYGON_SMOOTH: return &gl->polygon.smooth;
    case GL_CLIP_PLANE0: case GL_CLIP_PLANE1: case GL_CLIP_PLANE2:
    case GL_CLIP_PLANE3: case GL_CLIP_PLANE4: case GL_CLIP_PLANE5:
        bit->mask = &gl->transform.clip_enabled;
        bit->bit = 1u << (cap - GL_CLIP_PLANE0);
        return NULL;
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
        bit->mask = &gl->texture.gen.enabled;
        bit->bit = 1u << (cap - GL_TEXTURE_GEN_S);
        return NULL;
    /* Evaluators (api/eval_*.c): the maps' enables as bits, one per target. */
    case GL_AUTO_NORMAL: return &gl->eval.auto_normal;
    case GL_MAP1_COLOR_4: case GL_MAP1_INDEX: case GL_MAP1_NORMAL:
    case GL_MAP1_TEXTURE_COORD_1: case GL_MAP1_TEXTURE_COORD_2: case GL_MAP1_TEXTURE_COORD_3:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP1_VERTEX_3: case GL_MAP1_VERTEX_4:
        bit->mask = &gl->eval.map1;
        bit->bit = 1u << (cap - GL_MAP1_COLOR_4);
        return NULL;
    case GL_MAP2_COLOR_4: case GL_MAP2_INDEX: case GL_MAP2_NORMAL:
    case GL_MAP2_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_3:
    case GL_MAP2_TEXTURE_COORD_4: case GL_MAP2_VERTEX_3: case GL_MAP2_VERTEX_4:
        bit->mask = &gl->eval.map2;
        bit->bit = 1u << (cap - GL_MAP2_COLOR_4);
        return NULL;
    default:
        return NULL;
    }
}

GLboolean *pgl_enable_flag(pgl_context *ctx, GLenum cap, pgl_enable_bit *bit)
{
    return state_flag(&ctx->gl, cap, bit);
}

int pgl_enable_get(pgl_context *ctx, GLenum cap, GLboolean *enabled)
{
    pgl_enable_bit bit;
    GLboolean *flag = pgl_enable_flag(ctx, cap, &bit);
    if (flag)
        *enabled = *flag ? GL_TRUE : GL_FALSE;
    else if (bit.mask)
        *enabled = (*bit.mask & bit.bit) ? GL_TRUE : GL_FALSE;
    else
        return 0;
    return 1;
}

GLenum pgl_enable_set(pgl_context *ctx, GLenum cap, GLboolean enabled)
{
    /* Client state: what a draw call reads when it is made, not draw state. */
    int *client = pgl_client_state_flag(ctx, cap);
    if (client) {
        *client = enabled ? 1 : 0;
        return GL_NO_ERROR;
    }
    pgl_enable_bit bit;
    GLboolean *flag = pgl_enable_flag(ctx, cap, &bit);
    if (flag) {
        if (*flag == enabled)
            return GL_NO_ERROR;
        *flag = enabled;
        /* Enabling colour material makes the tracked parameters the current colour. */
        if (cap == GL_COLOR_MATERIAL && enabled)
            pgl_lighting_track_color(ctx);
    } else if (bit.mask) {
        unsigned mask = *bit.mask;
        unsigned updated = enabled ? mask | bit.bit : mask & ~bit.bit;
        if (updated == mask)
            return GL_NO_ERROR;
        *bit.mask = updated;
    } else {
        return GL_INVALID_ENUM;
    }
    pgl_draw_state_changed(ctx);
    return GL_NO_ERROR;
}

/* glEnable, glDisable: the cap. Whether a cap is known does not depend on the state:
 * the flag's address in any state answers it (nothing is read there). */
GLenum pgl_check_enable(const pgl_list_arg *a, const char **why)
{
    pgl_gl_state any;
    pgl_enable_bit bit;
    if (!state_flag(&any, a[0].u, &bit) && !bit.mask &&
        pgl_client_array_of(a[0].u) < 0)
        return pgl_reject(why, GL_INVALID_ENUM,
                          "cap is not a capability PGL implements (2.5; table in README)");
    return GL_NO_ERROR;
}

/* The check has accepted the cap, so pgl_enable_set knows it. */
void pgl_apply_enable(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_enable_set(ctx, a[0].u, GL_TRUE);
}

void pgl_apply_disable(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_enable_set(ctx, a[0].u, GL_FALSE);
}

PGL_API void glEnable(GLenum cap)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_ENABLE, PGL_LU(cap));
}

PGL_API void glDisable(GLenum cap)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_DISABLE, PGL_LU(cap));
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
        pgl_error_why(ctx, GL_INVALID_ENUM,
                      "cap is not a capability PGL implements (2.5; table in README)");
        return GL_FALSE;
    }
    return enabled;
}
