/* The texture environment functions of table 3.18 (see env.h). Cc, Ac are the
 * environment colour; the products and blends are computed in float in the order the
 * table writes them, as Mesa's fixed-function fragment program does before the colour
 * is rounded to the framebuffer. */
#include "texture/env.h"

/* C = Cf (1 - Ct) + Cc Ct, per component: the GL_BLEND colour. */
static inline float blend(float cf, float ct, float cc)
{
    return cf * (1.0f - ct) + cc * ct;
}

static inline void env_one(GLenum mode, pgl_tex_base base, const float env_color[4],
                           const float tex[4], float frag[4])
{
    int has_color = base != PGL_TEX_ALPHA;      /* L, LA, I, RGB, RGBA give a colour */
    int has_alpha = base == PGL_TEX_ALPHA || base == PGL_TEX_LUMINANCE_ALPHA
                 || base == PGL_TEX_INTENSITY || base == PGL_TEX_RGBA;
    switch (mode) {
    case GL_REPLACE:
        if (has_color)
            for (int c = 0; c < 3; c++)
                frag[c] = tex[c];
        if (has_alpha)
            frag[3] = tex[3];
        break;
    case GL_MODULATE:
        if (has_color)
            for (int c = 0; c < 3; c++)
                frag[c] *= tex[c];
        if (has_alpha)
            frag[3] *= tex[3];
        break;
    case GL_DECAL:
        if (base == PGL_TEX_RGB) {
            for (int c = 0; c < 3; c++)
                frag[c] = tex[c];
        } else if (base == PGL_TEX_RGBA) {
            for (int c = 0; c < 3; c++)
                frag[c] = frag[c] * (1.0f - tex[3]) + tex[c] * tex[3];
        }
        break;
    case GL_BLEND:
        if (has_color)
            for (int c = 0; c < 3; c++)
                frag[c] = blend(frag[c], tex[c], env_color[c]);
        if (base == PGL_TEX_INTENSITY)
            frag[3] = blend(frag[3], tex[3], env_color[3]);
        else if (has_alpha)
            frag[3] *= tex[3];
        break;
    default:
        break;
    }
}

void pgl_tex_env(GLenum mode, pgl_tex_base base, const float env_color[4], const float tex[4],
                 float frag[4])
{
    env_one(mode, base, env_color, tex, frag);
}

/* The common modes get loops of their own (the same expressions as env_one, so the same
 * values); the rest take env_one per pixel. */
void pgl_tex_env_run(GLenum mode, pgl_tex_base base, const float env_color[4],
                     const float (*tex)[4], float (*frag)[4], int32_t n)
{
    if (mode == GL_MODULATE && base == PGL_TEX_RGBA) {
        for (int32_t i = 0; i < n; i++)
            for (int c = 0; c < 4; c++)
                frag[i][c] *= tex[i][c];
    } else if (mode == GL_MODULATE && base == PGL_TEX_RGB) {
        for (int32_t i = 0; i < n; i++)
            for (int c = 0; c < 3; c++)
                frag[i][c] *= tex[i][c];
    } else if (mode == GL_REPLACE && base == PGL_TEX_RGBA) {
        for (int32_t i = 0; i < n; i++)
            for (int c = 0; c < 4; c++)
                frag[i][c] = tex[i][c];
    } else {
        for (int32_t i = 0; i < n; i++)
            env_one(mode, base, env_color, tex[i], frag[i]);
    }
}
