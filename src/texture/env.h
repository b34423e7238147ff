/* The texture environment (GL 1.1 section 3.8.5, table 3.18, with GL_REPLACE).
 *
 * Per textured fragment. The texture value comes from sample.h with its components
 * stored as texture.h describes (luminance in R, G and B, intensity in all four), so
 * the function reads Lt as tex[0], It as tex[0] (alpha = tex[3] = It too), Ct as
 * tex[0..2] and At as tex[3], and the base format decides which of them exist.
 *
 * GL_DECAL is defined only for RGB and RGBA (table 3.18 leaves the others undefined):
 * for them the fragment passes unchanged, as Mesa's fixed-function texenv does. */
#ifndef PGL_TEXTURE_ENV_H
#define PGL_TEXTURE_ENV_H

#include <stdint.h>

#include "texture/texture.h"

/* Applies the texture environment: frag[] is the incoming fragment colour (Cf, Af),
 * replaced by the result. */
void pgl_tex_env(GLenum mode, pgl_tex_base base, const float env_color[4], const float tex[4],
                 float frag[4]);

/* The same for pixels 0 ... n-1, with the mode and format decided once. */
void pgl_tex_env_run(GLenum mode, pgl_tex_base base, const float env_color[4],
                     const float (*tex)[4], float (*frag)[4], int32_t n);

#endif
