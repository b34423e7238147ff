/* GLUT's bitmap fonts: glutBitmapCharacter, glutBitmapString and the metrics.
 *
 * The font handles are the addresses of freeglut's exported variables (glutBitmap8By13
 * ...), so binaries built against freeglut pass handles this library knows. A glyph is
 * drawn with glBitmap at the raster position, which then advances by the glyph's
 * width; the unpacking state is saved and set to glBitmap's plain layout around it and
 * restored after, so the program's pixel-store settings neither change nor matter.
 * glutBitmapString starts a new line at '\n', back to where the line began and one
 * line height down. Codes 1 to 255 are characters (Latin-1); 0 and others draw
 * nothing. The stroke fonts are not here: Debian ships the Hershey fonts, but not in
 * freeglut's form. */
#include <stdint.h>

#include "glut/fonts.h"
#include "glut/glut_internal.h"
#include "pgl_visibility.h"

/* glBitmap is the pixels stage's (GL 1.1 section 3.6); until GL/gl.h declares it, the
 * library's exported entry point is declared here (a compatible redeclaration after). */
GLAPI void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
                               GLfloat xmove, GLfloat ymove, const GLubyte *bitmap);

/* freeglut's font variables: only their addresses mean anything. */
PGL_API void *glutBitmap9By15 = (void *)&pgl_glut_font_9x15;
PGL_API void *glutBitmap8By13 = (void *)&pgl_glut_font_8x13;
PGL_API void *glutBitmapTimesRoman10 = (void *)&pgl_glut_font_times_10;
PGL_API void *glutBitmapTimesRoman24 = (void *)&pgl_glut_font_times_24;
PGL_API void *glutBitmapHelvetica10 = (void *)&pgl_glut_font_helvetica_10;
PGL_API void *glutBitmapHelvetica12 = (void *)&pgl_glut_font_helvetica_12;
PGL_API void *glutBitmapHelvetica18 = (void *)&pgl_glut_font_helvetica_18;

static const pgl_glut_bitmap_font *bitmap_font(const void *handle, const char *caller)
{
    if (handle == &glutBitmap9By15) return &pgl_glut_font_9x15;
    if (handle == &glutBitmap8By13) return &pgl_glut_font_8x13;
    if (handle == &glutBitmapTimesRoman10) return &pgl_glut_font_times_10;
    if (handle == &glutBitmapTimesRoman24) return &pgl_glut_font_times_24;
    if (handle == &glutBitmapHelvetica10) return &pgl_glut_font_helvetica_10;
    if (handle == &glutBitmapHelvetica12) return &pgl_glut_font_helvetica_12;
    if (handle == &glutBitmapHelvetica18) return &pgl_glut_font_helvetica_18;
    pgl_glut_warn("%s: not a bitmap font", caller);
    return NULL;
}

static const pgl_glut_glyph *glyph(const pgl_glut_bitmap_font *f, int character)
{
    if (character < 1 || character > 255)
        return NULL;
    return &f->glyphs[character];
}

/* Draws glyphs with the unpacking state glBitmap's layout needs, then restores it. */
static void with_plain_unpacking(int begin)
{
    if (begin) {
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    } else {
        glPopClientAttrib();
    }
}

static void draw_glyph(const pgl_glut_bitmap_font *f, const pgl_glut_glyph *g)
{
    glBitmap(g->width, g->height, (GLfloat)g->xorig, (GLfloat)g->yorig, (GLfloat)g->advance,
             0.0f, f->bits ? f->bits + g->offset : NULL);
}

PGL_API void glutBitmapCharacter(void *font, int character)
{
    const pgl_glut_bitmap_font *f = bitmap_font(font, "glutBitmapCharacter");
    const pgl_glut_glyph *g = f ? glyph(f, character) : NULL;
    if (!g)
        return;
    with_plain_unpacking(1);
    draw_glyph(f, g);
    with_plain_unpacking(0);
}

PGL_API void glutBitmapString(void *font, const unsigned char *string)
{
    const pgl_glut_bitmap_font *f = bitmap_font(font, "glutBitmapString");
    if (!f || !string)
        return;
    with_plain_unpacking(1);
    int line_width = 0;
    for (const unsigned char *c = string; *c; c++) {
        if (*c == '\n') {
            glBitmap(0, 0, 0.0f, 0.0f, (GLfloat)-line_width, (GLfloat)-f->height, NULL);
            line_width = 0;
            continue;
        }
        const pgl_glut_glyph *g = glyph(f, *c);
        draw_glyph(f, g);
        line_width += g->advance;
    }
    with_plain_unpacking(0);
}

PGL_API int glutBitmapWidth(void *font, int character)
{
    const pgl_glut_bitmap_font *f = bitmap_font(font, "glutBitmapWidth");
    const pgl_glut_glyph *g = f ? glyph(f, character) : NULL;
    return g ? g->advance : 0;
}

/* The widest line, as freeglut measures a string with newlines. */
PGL_API int glutBitmapLength(void *font, const unsigned char *string)
{
    const pgl_glut_bitmap_font *f = bitmap_font(font, "glutBitmapLength");
    if (!f || !string)
        return 0;
    int widest = 0, line = 0;
    for (const unsigned char *c = string; *c; c++) {
        if (*c == '\n') {
            line = 0;
            continue;
        }
        line += f->glyphs[*c].advance;
        if (line > widest)
            widest = line;
    }
    return widest;
}

PGL_API int glutBitmapHeight(void *font)
{
    const pgl_glut_bitmap_font *f = bitmap_font(font, "glutBitmapHeight");
    return f ? f->height : 0;
}
