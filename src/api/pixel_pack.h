/* Packing framebuffer pixels into client memory, as glReadPixels returns them (GL 1.1
 * section 4.3.2, with the client layout of section 3.6.3 and the pack parameters).
 *
 * Pure functions of a whole-framebuffer image, a region, a format/type and the pack
 * parameters; no GL context, no MPI, so they are unit-tested on their own.
 *
 * Conventions: the source image has row 0 at the bottom (window y up), colour as RGBA8
 * unless the source describes another byte layout (glReadPixels reads the application's
 * OSMesa buffer in its own format), depth as integers in units of depth_max
 * (2^depth_bits - 1). Pixels of the region that
 * lie outside the framebuffer are not written at all: their client memory keeps what it
 * held, as Mesa leaves it. */
#ifndef PGL_API_PIXEL_PACK_H
#define PGL_API_PIXEL_PACK_H

#include <GL/gl.h>
#include <stddef.h>
#include <stdint.h>

#include "context/state.h"

/* The framebuffer being read. */
typedef struct pgl_pack_source {
    int32_t width, height;
    const uint8_t *color;       /* width * height RGBA8 pixels, or NULL */
    int color_has_alpha;        /* 0: the buffer has no alpha, which reads as 1.0 */
    const uint32_t *depth;      /* width * height depth values, or NULL */
    uint32_t depth_max;         /* 2^depth_bits - 1, depth_bits in 16..32 */
    /* The colour layout; all zero means RGBA8 rows of width pixels, row 0 at the bottom.
     * Otherwise: bytes a pixel (3 or 4), the byte offsets of R, G, B and A in a pixel (A
     * unused without alpha), bytes from one stored row to the next, and whether the
     * first stored row is the top of the image. */
    int color_bytes;
    uint8_t color_offset[4];
    size_t color_row_bytes;
    int color_top_first;
    const uint8_t *stencil;     /* width * height stencil values, or NULL */
    /* The pixel transfer (GL 1.1 section 4.3.2: scale and bias, GL_MAP_COLOR's maps; the
     * index arithmetic and GL_MAP_STENCIL for stencil), NULL when it changes nothing
     * (pgl_pack_transfer). */
    const pgl_pixel_state *transfer;
    const pgl_pixel_maps_state *maps;
} pgl_pack_source;

/* transfer when it changes the values of format (colour scale, bias or GL_MAP_COLOR;
 * depth scale or bias; index shift, offset or GL_MAP_STENCIL), else NULL. */
const pgl_pixel_state *pgl_pack_transfer(const pgl_pixel_state *transfer, GLenum format);

/* Components per pixel of a colour or depth format (GL_RED ... GL_LUMINANCE_ALPHA,
 * GL_DEPTH_COMPONENT), or 0 for any other format. */
int pgl_pack_format_components(GLenum format);

/* Bytes per component of GL_UNSIGNED_BYTE ... GL_FLOAT, or 0 for any other type. */
int pgl_pack_type_size(GLenum type);

/* Bytes from the start of one packed row to the next for a region width pixels wide:
 * the row length (pack->row_length, or width when 0) padded to pack->alignment as GL
 * pads it. Components and type size as above. */
size_t pgl_pack_row_stride(const pgl_pixel_store *pack, GLsizei width, int components,
                           int type_size);

/* Writes the part of the width x height region at window (x, y) that lies inside the
 * framebuffer into dst, laid out by pack. format is a colour or depth format and type
 * one of GL_UNSIGNED_BYTE ... GL_FLOAT (the caller has validated both, and that the
 * source has the buffer the format reads). */
void pgl_pack_pixels(const pgl_pack_source *src, GLint x, GLint y, GLsizei width,
                     GLsizei height, GLenum format, GLenum type,
                     const pgl_pixel_store *pack, void *dst);

/* The same for GL_STENCIL_INDEX (pixel_pack_stencil.c), for every type glReadPixels
 * takes with it, GL_BITMAP included; pgl_pack_pixels hands that format here. */
void pgl_pack_stencil(const pgl_pack_source *src, GLint x, GLint y, GLsizei width,
                      GLsizei height, GLenum type, const pgl_pixel_store *pack, void *dst);

#endif
