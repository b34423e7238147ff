/* Internal formats of glTexImage (GL 1.1 tables 3.15 and 3.16): what each one becomes,
 * for glTexImage's validation, glGetTexLevelParameter's sizes and the texel
 * conversion of texture/unpack.c.
 *
 * PGL keeps every texel in 8 bits a component (texture/texture.h); a format is
 * nevertheless quantized to the bits Mesa 22 (llvmpipe) stores it in, so that its
 * texels read back as Mesa's do. pgl_tex_storage says what that storage is. */
#ifndef PGL_TEXTURE_FORMAT_H
#define PGL_TEXTURE_FORMAT_H

#include "texture/texture.h"

/* internalformat of glTexImage (1, 2, 3, 4 or a token of tables 3.15/3.16) -> its
 * pgl_tex_format. Returns 0 for any other value (glTexImage then gives
 * GL_INVALID_VALUE). */
int pgl_tex_format_lookup(GLint internalformat, pgl_tex_format *out);

/* How Mesa lays a format's texels out, which decides their rounding (texture/unpack.c):
 * a byte or a short a component, components of up to 5 bits packed into 8 or 16 bits
 * a texel (R3G3B2, 4444, 5551, 555X, L4A4), or 10-10-10-2 in 32 bits. */
typedef enum pgl_tex_layout {
    PGL_TEX_LAYOUT_ARRAY,
    PGL_TEX_LAYOUT_PACKED_SMALL,
    PGL_TEX_LAYOUT_PACKED_10,
} pgl_tex_layout;

/* How Mesa stores a format's texels (measured, see format.c): the bits of the colour
 * components (R, G, B, or L, or I) and of alpha, 0 for a component the base format
 * lacks, and the layout. Blue may have fewer bits than red (R3_G3_B2). */
typedef struct pgl_tex_storage {
    uint8_t red, green, blue, alpha;
    pgl_tex_layout layout;
} pgl_tex_storage;

/* The storage of a format pgl_tex_format_lookup returned. */
pgl_tex_storage pgl_tex_format_storage(const pgl_tex_format *fmt);

#endif
