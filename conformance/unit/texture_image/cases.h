/* The uploads and readbacks that test_texture_image runs through Mesa and through PGL
 * (see CMakeLists.txt): one driver, two sides. The driver prints every result as text;
 * a side only uploads one image and reads it back, as glTexImage2D and glGetTexImage
 * would. Built against the system's GL headers on the Mesa side and PGL's on the
 * other, so it uses nothing but GL 1.1 tokens. */
#ifndef TEXTURE_IMAGE_CASES_H
#define TEXTURE_IMAGE_CASES_H

#include <GL/gl.h>

/* Pixel-store parameters, for unpacking or packing. */
typedef struct case_store {
    int swap_bytes, lsb_first, row_length, skip_rows, skip_pixels, alignment;
} case_store;

/* The index-to-RGBA maps every upload runs with (Mesa's glPixelMapfv, PGL's
 * pgl_tex_index_maps): sizes a power of two, values in [0, 1]. */
extern const int case_map_size[4];
extern const float *const case_map[4];

typedef struct side {
    /* glTexImage2D(GL_TEXTURE_2D, 0, ...) of a w x h image at pixels, unpacked by
     * store; returns the GL error. On success the image is the one read next. */
    GLenum (*upload)(GLint internal, int w, int h, GLenum format, GLenum type,
                     const case_store *store, const void *pixels);
    /* glGetTexImage of the last image uploaded, packed by store into dst. */
    void (*readback)(GLenum format, GLenum type, const case_store *store, void *dst);
    /* GL_TEXTURE_RED_SIZE, _GREEN_, _BLUE_, _ALPHA_, _LUMINANCE_, _INTENSITY_SIZE and
     * GL_TEXTURE_INTERNAL_FORMAT of the last image uploaded. */
    void (*sizes)(int out[7]);
} side;

/* Runs every case on s and prints the results. Returns 0. */
int run_cases(const side *s);

#endif
