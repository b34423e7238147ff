/* GLUT's bitmap fonts, as the build converts them from the X bitmap fonts Debian ships
 * (xfonts-base, xfonts-75dpi; tools/pcf_font.c writes glut_fonts.c in the build tree).
 *
 * A glyph is its ink box: width x height bits, rows bottom first, each row ceil(width /
 * 8) bytes with the leftmost pixel in the top bit (glBitmap's layout with
 * GL_UNPACK_LSB_FIRST false and alignment 1), placed xorig left of and yorig below the
 * raster position, which then advances by advance. A character the font lacks has
 * width, height and advance 0. */
#ifndef PGL_GLUT_FONTS_H
#define PGL_GLUT_FONTS_H

#include <stdint.h>

typedef struct pgl_glut_glyph {
    int16_t width, height, xorig, yorig, advance;
    uint32_t offset; /* into the font's bits */
} pgl_glut_glyph;

typedef struct pgl_glut_bitmap_font {
    const char *name;        /* the X font it was made from */
    int height;              /* glutBitmapHeight: the line's height */
    const pgl_glut_glyph *glyphs; /* 256, by Latin-1 code */
    const unsigned char *bits;
} pgl_glut_bitmap_font;

/* In the order of the font handles' table in glut/text.c. */
extern const pgl_glut_bitmap_font pgl_glut_font_8x13, pgl_glut_font_9x15,
    pgl_glut_font_times_10, pgl_glut_font_times_24, pgl_glut_font_helvetica_10,
    pgl_glut_font_helvetica_12, pgl_glut_font_helvetica_18;

#endif
