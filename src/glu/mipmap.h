/* The pure image arithmetic behind GLU's gluScaleImage and gluBuild*Mipmaps (GLU 1.3
 * sections 3.1-3.2), kept apart from the entry points so that tests can run it without a
 * GL context. Every function here reproduces the SGI sample implementation's arithmetic
 * (Mesa's libGLU), which PGL's images are compared against, quirks included.
 *
 * Two representations are used, as SGI's GLU does:
 *   - 16-bit: every component widened to an unsigned short (gluScaleImage, the 1D builder
 *     and GL_BITMAP images), tightly packed, rows bottom-up, `components` per pixel;
 *   - typed: the caller's element type kept (the 2D builder for every other type), a
 *     row `row_bytes` apart, elements optionally byte-swapped. */
#ifndef PGL_GLU_MIPMAP_H
#define PGL_GLU_MIPMAP_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

/* The pixel-store modes of one direction (pack or unpack), as glGetIntegerv returns them. */
typedef struct pgl_glu_store {
    GLint alignment, row_length, skip_rows, skip_pixels, lsb_first, swap_bytes;
} pgl_glu_store;

/* Components per pixel of a GL 1.1 format, 0 when GLU does not know the format. */
int pgl_glu_format_components(GLenum format);
/* Bytes per element of a GL 1.1 type, 0 for GL_BITMAP and for unknown types. */
int pgl_glu_type_bytes(GLenum type);
bool pgl_glu_legal_type(GLenum type);
/* Formats whose values are indices, not colours: kept as integers, never rescaled. */
bool pgl_glu_is_index_format(GLenum format);

/* SGI's rounding of a size to a power of two: down, except that a value whose two
 * leading bits are both set rounds up (3 -> 4, 6 -> 8, 5 -> 4). 0 for 0; at most 2^30. */
int pgl_glu_nearest_power(unsigned value);
/* log2 of a power of two; -1 for anything else. */
int pgl_glu_log2_exact(unsigned value);

/* Bytes between the starts of two rows of a client image under `store`. */
size_t pgl_glu_row_stride(const pgl_glu_store *store, int width, GLenum format, GLenum type);

/* Reads a client image (unpack modes) into 16-bit components. */
void pgl_glu_unpack16(const pgl_glu_store *store, int width, int height, GLenum format,
                      GLenum type, const void *src, GLushort *out);
/* Writes 16-bit components into a client image (pack modes); bytes between the written
 * elements are left alone. */
void pgl_glu_pack16(const pgl_glu_store *store, int width, int height, GLenum format,
                    GLenum type, const GLushort *in, void *dst);
/* Box-filters a 16-bit image to another size (an exact halving when it is one). */
void pgl_glu_scale16(int components, int width_in, int height_in, const GLushort *in,
                     int width_out, int height_out, GLushort *out);

/* A typed image as the 2D builder walks it. */
typedef struct pgl_glu_typed {
    const void *data;
    int width, height, components;
    GLenum type;       /* GL_UNSIGNED_BYTE ... GL_FLOAT, not GL_BITMAP */
    size_t row_bytes;  /* >= width * components * element bytes */
    bool swap_bytes;
} pgl_glu_typed;

/* Halves a typed image (2x2 boxes; pairs when one side is 1) into `out`, tightly packed.
 * The image must not be 1x1. */
void pgl_glu_halve_typed(const pgl_glu_typed *in, void *out);
/* Box-filters a typed image to width_out x height_out into `out`, tightly packed. */
void pgl_glu_scale_typed(const pgl_glu_typed *in, int width_out, int height_out, void *out);

#endif
