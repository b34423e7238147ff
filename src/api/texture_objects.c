/* Texture objects (GL 1.1 section 3.8.8): glGenTextures, glDeleteTextures,
 * glBindTexture, glIsTexture, glAreTexturesResident, glPrioritizeTextures.
 *
 * glBindTexture and glPrioritizeTextures are compiled into display lists; the others
 * are executed at once even while a list is compiled (section 5.4). A name becomes used
 * at glGenTextures and becomes an object of one dimensionality at its first
 * glBindTexture, which need not follow a glGenTextures. Every texture PGL has is
 * resident: there is no other memory to be in. */
#include <GL/gl.h>

#include "api/state_ops.h"
#include "context/context.h"
#include "math/convert.h"
#include "pgl_visibility.h"

static int target_dims(GLenum target)
{
    return target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_2D ? 2 : 0;
}

GLenum pgl_check_bind_texture(const pgl_list_arg *a, const char **why)
{
    if (!target_dims(a[0].u))
        return pgl_reject(why, GL_INVALID_ENUM,
                          "target is not GL_TEXTURE_1D or GL_TEXTURE_2D (3.8.8)");
    return GL_NO_ERROR;
}

void pgl_apply_bind_texture(pgl_context *ctx, const pgl_list_arg *a)
{
    const int dims = target_dims(a[0].u);
    const GLuint name = a[1].u;
    GLuint *binding = dims == 2 ? &ctx->gl.texture.binding_2d : &ctx->gl.texture.binding_1d;
    if (name != 0) {
        pgl_tex_object *obj = pgl_tex_lookup(&ctx->textures, name);
        if (!obj && !(obj = pgl_tex_create(&ctx->textures, name))) {
            pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for a new texture object");
            return;
        }
        if (obj->dims == 0)
            obj->dims = dims;
        if (obj->dims != dims) {
            pgl_error_why(ctx, GL_INVALID_OPERATION,
                          "texture is an object of the other dimensionality (3.8.8)");
            return;
        }
    }
    if (*binding == name)
        return;
    *binding = name;
    pgl_draw_state_changed(ctx);
}

PGL_API void glBindTexture(GLenum target, GLuint texture)
{
    PGL_GET_CONTEXT(ctx);
    PGL_STATE_CALL(ctx, PGL_LOP_BIND_TEXTURE, {.u = target}, {.u = texture});
}

PGL_API void glGenTextures(GLsizei n, GLuint *textures)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "n is negative (3.8.8)");
        return;
    }
    if (n == 0 || !textures)
        return;
    GLuint first = pgl_tex_find_names(&ctx->textures, (GLuint)n);
    if (first == 0) {
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no block of unused texture names that long");
        return;
    }
    for (GLsizei i = 0; i < n; i++) {
        if (!pgl_tex_create(&ctx->textures, first + (GLuint)i)) {
            for (GLsizei k = 0; k < i; k++)
                pgl_tex_delete(&ctx->textures, first + (GLuint)k);
            pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory for the texture names");
            return;
        }
    }
    for (GLsizei i = 0; i < n; i++)
        textures[i] = first + (GLuint)i;
}

PGL_API void glDeleteTextures(GLsizei n, const GLuint *textures)
{
    PGL_GET_CONTEXT(ctx);
    PGL_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "n is negative (3.8.8)");
        return;
    }
    if (!textures)
        return;
    pgl_texture_state *ts = &ctx->gl.texture;
    for (GLsizei i = 0; i < n; i++) {
        const GLuint name = textures[i];
        if (name == 0)
            continue;
        /* A deleted bound texture leaves its target bound to 0. */
        if (ts->binding_1d == name) {
            ts->binding_1d = 0;
            pgl_draw_state_changed(ctx);
        }
        if (ts->binding_2d == name) {
            ts->binding_2d = 0;
            pgl_draw_state_changed(ctx);
        }
        pgl_tex_delete(&ctx->textures, name);
    }
}

PGL_API GLboolean glIsTexture(GLuint texture)
{
    PGL_GET_CONTEXT_OR(ctx, GL_FALSE);
    PGL_OUTSIDE_BEGIN_END_OR(ctx, GL_FALSE);
    const pgl_tex_object *obj = pgl_tex_lookup(&ctx->textures, texture);
    return obj && obj->dims != 0 ? GL_TRUE : GL_FALSE;
}

PGL_API GLboolean glAreTexturesResident(GLsizei n, const GLuint *textures,
                                        GLboolean *residences)
{
    PGL_GET_CONTEXT_OR(ctx, GL_FALSE);
    PGL_OUTSIDE_BEGIN_END_OR(ctx, GL_FALSE);
    if (n < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "n is negative (3.8.8)");
        return GL_FALSE;
    }
    if (!textures)
        return GL_FALSE;
    for (GLsizei i = 0; i < n; i++) {
        const pgl_tex_object *obj = pgl_tex_lookup(&ctx->textures, textures[i]);
        if (!obj || obj->dims == 0) {
            pgl_error_why(ctx, GL_INVALID_VALUE,
                          "a name is zero or not a texture object (3.8.8)");
            return GL_FALSE;
        }
    }
    /* All resident: GL_TRUE, and residences is left as it was (3.8.8). */
    (void)residences;
    return GL_TRUE;
}

void pgl_apply_tex_priority(pgl_context *ctx, const pgl_list_arg *a)
{
    pgl_tex_object *obj = pgl_tex_lookup(&ctx->textures, a[0].u);
    if (obj)
        obj->params.priority = pgl_clamp01f(a[1].f);
}

PGL_API void glPrioritizeTextures(GLsizei n, const GLuint *textures, const GLclampf *priorities)
{
    PGL_GET_CONTEXT(ctx);
    /* Refused between glBegin and glEnd as a whole, as Mesa does, even when no name
     * would be changed; compiled, each name is an operation of its own. */
    if (!ctx->lists.building)
        PGL_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        pgl_error_why(ctx, GL_INVALID_VALUE, "n is negative (3.8.8)");
        return;
    }
    if (!textures || !priorities)
        return;
    /* Names 0 and names without an object are ignored (3.8.8). */
    for (GLsizei i = 0; i < n; i++)
        if (textures[i] != 0)
            PGL_STATE_CALL(ctx, PGL_LOP_TEX_PRIORITY, {.u = textures[i]}, {.f = priorities[i]});
}
