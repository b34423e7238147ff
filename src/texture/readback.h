/* glGetTexImage's packing (GL 1.1 section 6.1.4): a level's texels, border included,
 * returned in client memory as glReadPixels returns colour. Pure; no GL context. */
#ifndef PGL_TEXTURE_READBACK_H
#define PGL_TEXTURE_READBACK_H

#include <GL/gl.h>

#include "context/state.h" /* pgl_pixel_store */
#include "texture/texture.h"

/* Writes image's width x height texels into dst as format (GL_RED ... GL_RGBA,
 * GL_LUMINANCE, GL_LUMINANCE_ALPHA) and type (GL_UNSIGNED_BYTE ... GL_FLOAT), laid out
 * by pack; the caller has validated both and that the level is specified. */
void pgl_tex_readback(const pgl_tex_image *image, GLenum format, GLenum type,
                      const pgl_pixel_store *pack, void *dst);

#endif
