/* Scene: bitmaps (GL 1.1 sections 2.12, 3.7), one variant per argument:
 *   text     labels drawn glyph by glyph with glBitmap over a lit, depth-tested scene:
 *            raster positions in 3D (depth-tested against the scene, one behind a
 *            surface), clipped positions (nothing drawn, the move lost), glyphs cut by
 *            the window's edges, the zero-size move idiom, glyphs from display lists by
 *            glCallLists, the raster colour taken at glRasterPos (a glColor after it
 *            changes nothing), lit raster colours;
 *   unpack   one bitmap under every unpack setting (GL_UNPACK_LSB_FIRST, ROW_LENGTH,
 *            SKIP_ROWS, SKIP_PIXELS, ALIGNMENT 1, 2, 4, 8), and the client's bytes
 *            overwritten after each call (deferred rendering must not see it);
 *   ops      bitmaps through the fragment operations: the alpha test, blending, the
 *            stencil test, the scissor, the colour mask, a texture at the raster
 *            texture coordinates (fog: docs/differences.md).
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120 };

/* An 8 x 10 glyph per letter of "PGL+X#", row 0 the bottom. */
static const GLubyte glyphs[6][10] = {
    {0x60, 0x60, 0x60, 0x60, 0x7c, 0x66, 0x66, 0x66, 0x7c, 0x00},          /* P */
    {0x3c, 0x66, 0x66, 0x6e, 0x60, 0x60, 0x60, 0x66, 0x3c, 0x00},          /* G */
    {0x7e, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60, 0x00},          /* L */
    {0x00, 0x18, 0x18, 0x18, 0xff, 0xff, 0x18, 0x18, 0x18, 0x00},          /* + */
    {0xc3, 0x66, 0x3c, 0x18, 0x18, 0x3c, 0x66, 0xc3, 0x81, 0x00},          /* X */
    {0x24, 0x24, 0xff, 0x24, 0x24, 0xff, 0x24, 0x24, 0x00, 0x00},          /* # */
};

static void text(const char *s)
{
    for (; *s; s++) {
        const char *letters = "PGL+X#";
        const char *at = strchr(letters, *s);
        if (*s == ' ' || !at) {
            glBitmap(0, 0, 0.0f, 0.0f, 9.0f, 0.0f, NULL);
            continue;
        }
        glBitmap(8, 10, 0.0f, 0.0f, 9.0f, 0.0f, glyphs[at - letters]);
    }
}

/* A point in the bottom left corner. Mesa 22 keeps glyphs in a cache it draws at the
 * next primitive (or frame end) with the state of then, not the state of the glBitmap
 * call (docs/differences.md): drawing something flushes the cache while the state still
 * holds. */
static void mark(void)
{
    glBegin(GL_POINTS);
    glVertex2f(0.0f, 0.0f);
    glEnd();
}

static void lit_scene(void)
{
    const GLfloat pos[4] = {0.5f, 1.0f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glShadeModel(GL_FLAT);
    glColor3f(0.3f, 0.6f, 0.9f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; i++) {
        float x = -1.6f + 0.4f * (float)i, z = (i & 1) ? -0.4f : 0.0f;
        glNormal3f((i & 1) ? 0.5f : -0.5f, 0.0f, 1.0f);
        glVertex3f(x, -0.8f, z - 3.0f);
        glVertex3f(x, 0.4f, z - 3.0f);
    }
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
}

static void variant_text(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)W / H, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    lit_scene();
    /* A label in front of the surface, lit: its colour is the lit raster colour. */
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRasterPos3f(-1.2f, 0.6f, -2.5f);
    text("PGL +X");
    glDisable(GL_LIGHTING);
    /* Behind the surface: depth-tested away where the surface is. */
    glColor3f(1.0f, 1.0f, 0.0f);
    glRasterPos3f(-1.0f, -0.2f, -4.5f);
    glColor3f(1.0f, 0.0f, 0.0f); /* too late for the raster colour */
    text("###X###");
    mark();
    /* In front: over the surface. */
    glColor3f(0.0f, 1.0f, 0.3f);
    glRasterPos3f(-1.3f, -0.6f, -2.0f);
    text("LG+P");

    /* Window coordinates for the rest. */
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.5f, 1.0f);
    /* Cut by the left and top edges, and one whose position is outside: nothing. */
    glRasterPos2i(0, H - 6);
    glBitmap(0, 0, 0.0f, 0.0f, -4.0f, 0.0f, NULL);
    text("PGL");
    glRasterPos2i(-5, 40);
    text("XXX");
    glRasterPos2f(6.0f, 6.0f);
    glBitmap(8, 10, 3.0f, 4.0f, 0.0f, 0.0f, glyphs[4]); /* the origin: 3, 4 to the left, down */
    glRasterPos2i(W - 20, 5);
    text("GGGG");
    glRasterPos2f(0.5f, 20.75f); /* fractional: floor(x - xorig) */
    text("P");
    /* Display lists, the text idiom: one list per glyph, glCallLists of a string. */
    GLuint base = glGenLists(6);
    for (int i = 0; i < 6; i++) {
        glNewList(base + (GLuint)i, GL_COMPILE);
        glBitmap(8, 10, 0.0f, 0.0f, 10.0f, 0.0f, glyphs[i]);
        glEndList();
    }
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(60, 100);
    const GLubyte msg[] = {0, 1, 2, 3, 4, 5, 0, 1};
    glListBase(base);
    glCallLists(8, GL_UNSIGNED_BYTE, msg);
    /* A position out of the view volume: invalid, so the glyphs and moves are lost. */
    glRasterPos2i(W + 10, 60);
    text("PPP");
    glBitmap(0, 0, 0.0f, 0.0f, -100.0f, 0.0f, NULL);
    text("GGG");
}

static void variant_unpack(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* A 13 x 11 pattern inside a 24-bit wide, 14-row client image. */
    GLubyte image[14 * 8];
    for (int i = 0; i < (int)sizeof image; i++)
        image[i] = (GLubyte)((i * 37 + 11) ^ (i >> 2));
    const int aligns[4] = {1, 2, 4, 8};
    for (int v = 0; v < 16; v++) {
        GLubyte copy[sizeof image];
        memcpy(copy, image, sizeof copy);
        glPixelStorei(GL_UNPACK_LSB_FIRST, v & 1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, aligns[(v >> 1) & 3]);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, (v & 8) ? 24 : 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, (v & 4) ? 2 : 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, (v & 8) ? 5 : (v & 2) ? 3 : 0);
        glColor3f((v & 1) ? 1.0f : 0.4f, (v & 2) ? 1.0f : 0.4f, (v & 4) ? 1.0f : 0.4f);
        glRasterPos2i(4 + (v % 8) * 19, 10 + (v / 8) * 50);
        glBitmap(13, 11, 0.0f, 0.0f, 0.0f, 0.0f, copy);
        memset(copy, 0xff, sizeof copy); /* after the call: must not show */
        glRasterPos2i(4 + (v % 8) * 19, 30 + (v / 8) * 50);
        glBitmap(13, 11, 0.0f, 0.0f, 0.0f, 0.0f, copy);
        memset(copy, 0x00, sizeof copy);
    }
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    /* A bitmap compiled into a list keeps the bytes and settings of the compilation. */
    GLubyte bytes[10];
    memcpy(bytes, glyphs[1], sizeof bytes);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glNewList(1, GL_COMPILE);
    glBitmap(8, 10, 0.0f, 0.0f, 12.0f, 0.0f, bytes);
    glEndList();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    memset(bytes, 0xff, sizeof bytes);
    glColor3f(1.0f, 0.8f, 0.2f);
    glRasterPos2i(10, 100);
    glCallList(1);
    glCallList(1);
    glCallList(1);
}

static void variant_ops(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* A background to blend with. */
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.2f, 0.6f);
    glVertex2i(0, 0);
    glVertex2i(W / 2, 0);
    glColor3f(0.6f, 0.2f, 0.2f);
    glVertex2i(W / 2, H);
    glVertex2i(0, H);
    glEnd();
    /* Blending with the raster alpha. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
    glRasterPos2i(4, 100);
    text("PGL+X# PGL");
    mark();
    glDisable(GL_BLEND);
    /* The alpha test: the first line passes, the second does not. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.3f);
    glColor4f(1.0f, 1.0f, 0.0f, 0.5f);
    glRasterPos2i(4, 86);
    text("XXXX");
    glColor4f(1.0f, 0.0f, 0.0f, 0.2f);
    glRasterPos2i(50, 86);
    text("XXXX");
    mark();
    glDisable(GL_ALPHA_TEST);
    /* The scissor cuts a line of glyphs. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 70, 40, 6);
    glColor3f(0.0f, 1.0f, 1.0f);
    glRasterPos2i(4, 68);
    text("######");
    mark();
    glDisable(GL_SCISSOR_TEST);
    /* The colour mask. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(80, 68);
    text("PPPP");
    mark();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* The stencil test: a rectangle writes 1, glyphs drawn where the stencil is 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRecti(20, 40, 60, 56);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 0.6f, 0.0f);
    glRasterPos2i(4, 44);
    text("########");
    mark();
    glDisable(GL_STENCIL_TEST);
    /* (Fog: Mesa 22 does not fog bitmaps, docs/differences.md; api.differences.) */
    /* A texture modulating the raster colour at the raster texture coordinates. */
    static const GLubyte texels[2 * 2 * 4] = {255, 0, 0, 255, 0, 255, 0, 255,
                                              0, 0, 255, 255, 255, 255, 0, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (int k = 0; k < 4; k++) {
        glTexCoord2f((k & 1) ? 0.75f : 0.25f, (k & 2) ? 0.75f : 0.25f);
        glRasterPos2i(4 + 30 * k, 16);
        text("##");
        mark();
    }
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png text|unpack|ops\n", argv[0]);
        return 2;
    }
    const char *v = argv[2];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    /* The glyphs' rows are one byte each, as text code packs them. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (!strcmp(v, "text")) {
        variant_text();
    } else if (!strcmp(v, "unpack")) {
        variant_unpack();
    } else if (!strcmp(v, "ops")) {
        variant_ops();
    } else {
        fprintf(stderr, "unknown variant %s\n", v);
        return 2;
    }
    glFinish();
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
