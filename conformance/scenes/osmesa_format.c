/* Scene: the OSMesa buffer layouts.
 *
 *   osmesa_format out.png FORMAT Y_UP ROW_LENGTH
 *     FORMAT      RGBA | BGRA | ARGB | RGB | BGR (the OSMesaCreateContextExt format)
 *     Y_UP        1: row 0 of the buffer is the bottom of the picture (the default),
 *                 0: it is the top (OSMesaPixelStore(OSMESA_Y_UP, 0))
 *     ROW_LENGTH  0 for rows of exactly the width, else the row length in pixels set
 *                 with OSMesaPixelStore(OSMESA_ROW_LENGTH)
 *     opaque      optional: write alpha as 255 (as the 3-byte formats always do), so
 *                 that a 4-byte picture can stand for a 3-byte one
 *
 * The program reads its own buffer back the way the format says and writes all of it,
 * including the padding at the end of each row (pre-filled with a pattern the library
 * must not touch), as RGBA; so a wrong channel order, flip or stride shows.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 61, H = 40 };

int main(int argc, char **argv)
{
    static const struct { const char *name; GLenum format; int bytes, r, g, b, a; } layouts[] = {
        { "RGBA", OSMESA_RGBA, 4, 0, 1, 2, 3 }, { "BGRA", OSMESA_BGRA, 4, 2, 1, 0, 3 },
        { "ARGB", OSMESA_ARGB, 4, 1, 2, 3, 0 }, { "RGB", OSMESA_RGB, 3, 0, 1, 2, -1 },
        { "BGR", OSMESA_BGR, 3, 2, 1, 0, -1 },
    };
    int which = -1, opaque = argc >= 6 && !strcmp(argv[5], "opaque");
    for (int i = 0; argc >= 5 && i < 5; i++)
        if (!strcmp(argv[2], layouts[i].name))
            which = i;
    if (which < 0) {
        fprintf(stderr, "usage: %s out.png RGBA|BGRA|ARGB|RGB|BGR Y_UP ROW_LENGTH\n", argv[0]);
        return 2;
    }
    int y_up = atoi(argv[3]), row_length = atoi(argv[4]);
    int stride_px = row_length > W ? row_length : W;
    int bpp = layouts[which].bytes;

    OSMesaContext ctx = OSMesaCreateContextExt(layouts[which].format, 16, 0, 0, NULL);
    size_t size = (size_t)stride_px * H * bpp;
    unsigned char *buffer = malloc(size);
    if (!ctx || !buffer) {
        fprintf(stderr, "could not create an OSMesa context\n");
        return 1;
    }
    /* The padding pattern goes by pixel, not byte, so it reads the same in any layout. */
    for (size_t i = 0; i < size; i++)
        buffer[i] = (unsigned char)(0x40 + (i / bpp % 7) * 0x10);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    if (row_length)
        OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
    OSMesaPixelStore(OSMESA_Y_UP, y_up);

    /* Something whose top, bottom, left and right are all different. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glRectf(0.0f, 0.0f, 20.0f, 10.0f); /* bottom left red */
    glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
    glRectf(41.0f, 30.0f, 61.0f, 40.0f); /* top right green, half alpha */
    glColor4f(0.0f, 0.0f, 1.0f, 0.8f);
    glBegin(GL_TRIANGLES);
    glVertex2f(10.25f, 20.25f);
    glVertex2f(50.25f, 12.25f);
    glVertex2f(14.25f, 36.25f);
    glEnd();
    glFinish();

    /* Read the buffer back as its layout says, every byte of every row. */
    unsigned char *rgba = malloc((size_t)stride_px * H * 4);
    if (!rgba)
        return 1;
    for (size_t p = 0; p < (size_t)stride_px * H; p++) {
        const unsigned char *src = buffer + p * bpp;
        rgba[4 * p + 0] = src[layouts[which].r];
        rgba[4 * p + 1] = src[layouts[which].g];
        rgba[4 * p + 2] = src[layouts[which].b];
        rgba[4 * p + 3] = layouts[which].a >= 0 && !opaque ? src[layouts[which].a] : 255;
    }
    int status = scene_png_write_rgba(argv[1], stride_px, H, rgba, (size_t)stride_px * 4, y_up);
    OSMesaDestroyContext(ctx);
    free(rgba);
    free(buffer);
    return status ? 1 : 0;
}
