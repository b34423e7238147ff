/* Client images into texels: glTexImage's and glTexSubImage's unpacking (GL 1.1
 * section 3.6.3, as section 3.8.1 applies it to textures).
 *
 * Pure functions of the client image, the unpack parameters and the internal format;
 * no GL context, so display lists can size a copy with pgl_tex_unpack_bytes and the
 * tests can run them alone. Output texels are 4 bytes each, as texture/texture.h
 * stores them, client row 0 = texel row 0. */
#ifndef PGL_TEXTURE_UNPACK_H
#define PGL_TEXTURE_UNPACK_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdint.h>

#include "context/state.h" /* pgl_pixel_store */
#include "texture/texture.h"

/* glTexImage/glTexSubImage's format and type check (reference pages of glTexImage2D,
 * GL 1.1): GL_NO_ERROR, or GL_INVALID_ENUM with *why set to a static reason naming the
 * section. Formats: GL_COLOR_INDEX, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB,
 * GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA; types GL_UNSIGNED_BYTE, GL_BYTE,
 * GL_BITMAP (with GL_COLOR_INDEX only), GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT,
 * GL_INT, GL_FLOAT. */
GLenum pgl_tex_check_format_type(GLenum format, GLenum type, const char **why);

/* Bytes from pixels that a w x h client image reads, laid out by unpack: from the
 * first byte to the last one a component of the image occupies (0 when w or h is not
 * positive). format and type have passed the check above. */
size_t pgl_tex_unpack_bytes(const pgl_pixel_store *unpack, GLsizei w, GLsizei h, GLenum format,
                            GLenum type);

/* The colour-index-to-RGBA pixel maps (GL_PIXEL_MAP_I_TO_R, _G, _B, _A; table 3.3),
 * index 0 ... 3 = R, G, B, A. size[k] is a power of two; an index is masked by
 * size[k] - 1, then looks up map[k] (values in [0, 1]). */
typedef struct pgl_tex_index_maps {
    int32_t size[4];
    const float *map[4];
} pgl_tex_index_maps;

/* The maps' initial state: size 1, value 0.0, so every index becomes (0, 0, 0, 0). */
extern const pgl_tex_index_maps pgl_tex_initial_index_maps;

/* Converts a w x h client image at pixels (laid out by unpack: alignment, row length,
 * skip rows/pixels, swap bytes, lsb first for GL_BITMAP) into w * h texels of fmt at
 * dst: unpack, conversion to float, colour indices through the maps (initial state),
 * RGBA completion, the internal format's components, clamped and quantized as Mesa
 * stores fmt (texture/unpack.c). Pixel-transfer scale and bias are the identity. */
void pgl_tex_unpack(const pgl_pixel_store *unpack, GLsizei w, GLsizei h, GLenum format,
                    GLenum type, const void *pixels, const pgl_tex_format *fmt, uint8_t *dst);

/* The same with the given index maps (for when glPixelMap exists, and for the tests). */
void pgl_tex_unpack_mapped(const pgl_pixel_store *unpack, GLsizei w, GLsizei h, GLenum format,
                           GLenum type, const void *pixels, const pgl_tex_format *fmt,
                           const pgl_tex_index_maps *maps, uint8_t *dst);

/* glDrawPixels' unpacking (GL 1.1 section 3.6.3), before the pixel transfer, for the
 * formats of table 3.5 and GL_STENCIL_INDEX, GL_DEPTH_COMPONENT (one element a group).
 * pgl_tex_unpack_draw_bytes: as pgl_tex_unpack_bytes, for these formats too.
 * pgl_tex_unpack_draw_color: row j of a w-wide image as RGBA floats, converted and
 * completed as above but not clamped (a colour format; GL_DEPTH_COMPONENT gives its
 * value in out[i][0]). pgl_tex_unpack_draw_index: row j's colour or stencil indices, as
 * above, unmasked (GL_COLOR_INDEX, GL_STENCIL_INDEX, either with GL_BITMAP). */
size_t pgl_tex_unpack_draw_bytes(const pgl_pixel_store *unpack, GLsizei w, GLsizei h,
                                 GLenum format, GLenum type);
void pgl_tex_unpack_draw_color(const pgl_pixel_store *unpack, GLsizei w, GLenum format,
                               GLenum type, const void *pixels, GLsizei j, float (*out)[4]);
void pgl_tex_unpack_draw_index(const pgl_pixel_store *unpack, GLsizei w, GLenum format,
                               GLenum type, const void *pixels, GLsizei j, uint32_t *out);

#endif
