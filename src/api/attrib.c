/* The attribute stacks (GL 1.1 section 6.1.12): glPushAttrib, glPopAttrib,
 * glPushClientAttrib, glPopClientAttrib.
 *
 * A push saves the whole pgl_gl_state with its mask; a pop copies back the groups the
 * mask names, from the table below (state.h keeps each group in a struct of its own).
 * GL_ENABLE_BIT restores every capability glEnable knows (api/enable.h), wherever its
 * flag lives in pgl_gl_state, so a capability added there is covered without an edit
 * here. A group whose feature PGL lacks (pixel modes) is
 * accepted and has nothing to restore. GL_STENCIL_BUFFER_BIT is the stencil struct,
 * GL_STENCIL_TEST included.
 *
 * GL_TEXTURE_BIT is the texture struct (enables, bindings, environment, coordinate
 * generation) and the parameters of the two bound objects, which go back to the objects
 * bound at the push; one deleted since leaves its target bound to 0.
 *
 * GL_LIGHTING_BIT is two structs (shading, lighting): the shade model, and the lights,
 * materials, light model, colour-material state and the GL_LIGHTING and GL_LIGHTi
 * enables. Light positions and spot directions come back as the eye-space values they
 * were saved as, not transformed again; materials come back as saved even while
 * GL_COLOR_MATERIAL is on, as Mesa restores them. GL_FOG_BIT is the fog struct, GL_FOG
 * included; GL_NORMALIZE lives in the transform struct (GL 1.1 table 6.x lists it
 * under GL_TRANSFORM_BIT and GL_ENABLE_BIT).
 *
 * glPushAttrib and glPopAttrib are compiled into display lists; the client calls are
 * executed at once. */
#include <GL/gl.h>

#include <stddef.h>
#include <string.h>

#include "api/enable.h"
#include "api/lighting.h"
#include "api/state_ops.h"
#include "context/context.h"
#include "pgl_visibility.h"

typedef struct attrib_group {
    GLbitfield bit;
    size_t offset, size;
} attrib_group;

#define GROUP(bit, field) { bit, offsetof(pgl_gl_state, field), sizeof(((pgl_gl_state *)0)->field) }
static const attrib_group groups[] = {
    GROUP(GL_CURRENT_BIT, current),
    GROUP(GL_VIEWPORT_BIT, viewport),
    GROUP(GL_TRANSFORM_BIT, transform),
    GROUP(GL_POINT_BIT, point),
    GROUP(GL_LINE_BIT, line),
    GROUP(GL_POLYGON_BIT, polygon),
    GROUP(GL_LIGHTING_BIT, shading),
    GROUP(GL_LIGHTING_BIT, lighting),
    GROUP(GL_FOG_BIT, fog),
    GROUP(GL_SCISSOR_BIT, scissor),
    GROUP(GL_DEPTH_BUFFER_BIT, depth),
    GROUP(GL_COLOR_BUFFER_BIT, color),
    GROUP(GL_HINT_BIT, hint),
    GROUP(GL_LIST_BIT, list),
    GROUP(GL_TEXTURE_BIT, texture),
    /* The read buffer (api/draw_buffer.c); the rest of GL_PIXEL_MODE_BIT is not built. */
    GROUP(GL_PIXEL_MODE_BIT, read_buffer),
    /* The stencil buffer */
    GROUP(GL_STENCIL_BUFFER_BIT, stencil),
    /* The accumulation buffer's clear value (api/accum.c) */
    GROUP(GL_ACCUM_BUFFER_BIT, accum_clear),
    /* The polygon stipple (api/rastops.c). */
    GROUP(GL_POLYGON_STIPPLE_BIT, polygon_stipple),
    /* Evaluators: the map enables, GL_AUTO_NORMAL and the grids (api/eval_*.c). */
    GROUP(GL_EVAL_BIT, eval),
    /* The raster position; zoom, transfer and maps (api/raster_pos.c, pixel_transfer.c). */
    GROUP(GL_CURRENT_BIT, raster),
    GROUP(GL_PIXEL_MODE_BIT, pixel),
};
#undef GROUP

/* Every capability of GL 1.1's glEnable, and GL_RESCALE_NORMAL_EXT, whose extension puts
 * it in GL_ENABLE_BIT; the ones PGL lacks are skipped at run time. */
static const GLenum caps[] = {
    GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2,
    GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5, GL_COLOR_MATERIAL, GL_CULL_FACE,
    GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4,
    GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_LIGHTING, GL_LINE_SMOOTH, GL_LINE_STIPPLE,
    GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4,
    GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4,
    GL_NORMALIZE, GL_RESCALE_NORMAL_EXT, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_SCISSOR_TEST,
    GL_STENCIL_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_GEN_Q, GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
};

static void restore_enables(pgl_context *ctx, const pgl_gl_state *saved)
{
    const unsigned char *base = (const unsigned char *)&ctx->gl;
    for (size_t i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        pgl_enable_bit bit;
        GLboolean *flag = pgl_enable_flag(ctx, caps[i], &bit);
        if (bit.mask) {
            /* The same mask in the saved state. */
            const size_t offset =
                (size_t)((const unsigned char *)bit.mask - (const unsigned char *)&ctx->gl);
            unsigned was;
            memcpy(&was, (const unsigned char *)saved + offset, sizeof was);
            *bit.mask = (*bit.mask & ~bit.bit) | (was & bit.bit);
        } else if (flag && (const unsigned char *)flag >= base &&
                   (const unsigned char *)flag < base + sizeof ctx->gl) {
            size_t offset = (size_t)((const unsigned char *)flag - base);
            GLboolean was = *flag;
            *flag = *((const unsigned char *)saved + offset);
            /* As glEnable would: colour material turned back on takes the current
             * colour at once (glGetMaterial shows it). */
            if (caps[i] == GL_COLOR_MATERIAL && *flag && !was)
                pgl_lighting_track_color(ctx);
        }
    }
}

void pgl_apply_push_attrib(pgl_context *ctx, const pgl_list_arg *a)
{
    if (ctx->attrib_depth >= PGL_MAX_ATTRIB_DEPTH) {
        pgl_error_why(ctx, GL_STACK_OVERFLOW,
                      "the attribute stack is full (GL_MAX_ATTRIB_STACK_DEPTH levels) (6.1.12)");
        return;
    }
    pgl_attrib_level *level = &ctx->attrib_stack[ctx->attrib_depth++];
    level->mask = a[0].u;
    level->saved = ctx->gl;
    if (level->mask & GL_TEXTURE_BIT)
        for (int d = 1; d <= 2; d++)
            level->texture_params[d - 1] = pgl_tex_bound(ctx, d)->params;
}

static void restore_texture(pgl_context *ctx, const pgl_attrib_level *level)
{
    pgl_texture_state *t = &ctx->gl.texture;
    if (t->binding_1d && !pgl_tex_lookup(&ctx->textures, t->binding_1d))
        t->binding_1d = 0;
    if (t->binding_2d && !pgl_tex_lookup(&ctx->textures, t->binding_2d))
        t->binding_2d = 0;
    for (int d = 1; d <= 2; d++)
        pgl_tex_bound(ctx, d)->params = level->texture_params[d - 1];
}

PGL_API void glPushAttrib(GLbitfield mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_PUSH_ATTRIB, PGL_LU(mask));
}

void pgl_apply_pop_attrib(pgl_context *ctx, const pgl_list_arg *a)
{
    (void)a;
    if (ctx->attrib_depth <= 0) {
        pgl_error_why(ctx, GL_STACK_UNDERFLOW, "the attribute stack is empty (6.1.12)");
        return;
    }
    const pgl_attrib_level *level = &ctx->attrib_stack[--ctx->attrib_depth];
    unsigned char *to = (unsigned char *)&ctx->gl;
    const unsigned char *from = (const unsigned char *)&level->saved;
    for (size_t i = 0; i < sizeof groups / sizeof groups[0]; i++)
        if (level->mask & groups[i].bit)
            memcpy(to + groups[i].offset, from + groups[i].offset, groups[i].size);
    if (level->mask & GL_ENABLE_BIT)
        restore_enables(ctx, &level->saved);
    if (level->mask & GL_TEXTURE_BIT)
        restore_texture(ctx, level);
    pgl_draw_state_changed(ctx);
}

PGL_API void glPopAttrib(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL0(ctx, PGL_LOP_POP_ATTRIB);
}

PGL_API void glPushClientAttrib(GLbitfield mask)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx); /* section 2.6.3: not a command allowed there */
    if (ctx->client_depth >= PGL_MAX_CLIENT_ATTRIB_DEPTH) {
        pgl_error_why(ctx, GL_STACK_OVERFLOW, "the client attribute stack is full (6.1.12)");
        return;
    }
    pgl_client_level *level = &ctx->client_stack[ctx->client_depth++];
    level->mask = mask;
    level->pack = ctx->pack;
    level->unpack = ctx->unpack;
    level->arrays = ctx->arrays;
}

PGL_API void glPopClientAttrib(void)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (ctx->client_depth <= 0) {
        pgl_error_why(ctx, GL_STACK_UNDERFLOW, "the client attribute stack is empty (6.1.12)");
        return;
    }
    const pgl_client_level *level = &ctx->client_stack[--ctx->client_depth];
    if (level->mask & GL_CLIENT_PIXEL_STORE_BIT) {
        ctx->pack = level->pack;
        ctx->unpack = level->unpack;
    }
    if (level->mask & GL_CLIENT_VERTEX_ARRAY_BIT)
        ctx->arrays = level->arrays;
}
