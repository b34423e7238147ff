/* Scene: points of several sizes and lines of several widths (GL 1.1 sections 3.3, 3.4).
 *
 * Rows from the bottom: points of size 1..8 at the pixel centre, then the same sizes at
 * positions a third of a pixel off (a non-antialiased point of size w covers the w x w
 * square around the truncated or rounded centre, depending on whether w is odd or even);
 * fractional sizes 2.4 and 3.6 (rounded to the nearest integer, section 3.3); then lines of width 1..5 at
 * x-major and y-major slopes, horizontal and vertical, whose wide form is the segment
 * replicated across the minor axis (section 3.4.2). Flat colours throughout.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 160, H = 128 };

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.png\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glColor3f(1.0f, 1.0f, 0.0f);
    for (int size = 1; size <= 8; size++) {
        glPointSize((float)size);
        glBegin(GL_POINTS);
        glVertex2f(10.5f + 18 * (size - 1), 8.5f);
        glVertex2f(10.5f + 18 * (size - 1) + 0.33f, 24.5f + 0.33f);
        glVertex2f(10.5f + 18 * (size - 1) - 0.33f, 40.5f - 0.33f);
        glEnd();
    }
    glColor3f(0.0f, 1.0f, 1.0f);
    glPointSize(2.4f);
    glBegin(GL_POINTS);
    glVertex2f(150.5f, 8.5f);
    glVertex2f(150.2f, 24.7f);
    glEnd();
    glPointSize(3.6f);
    glBegin(GL_POINTS);
    glVertex2f(150.5f, 40.5f);
    glEnd();
    glPointSize(1.0f);

    for (int width = 1; width <= 5; width++) {
        float x = 4.5f + 31 * (width - 1);
        glLineWidth((float)width);
        glColor3f(1.0f, 0.3f + 0.15f * width, 0.3f);
        glBegin(GL_LINES);
        glVertex2f(x, 52.5f); /* x-major, shallow */
        glVertex2f(x + 26, 61.5f);
        glVertex2f(x + 2, 66.5f); /* y-major, steep */
        glVertex2f(x + 11, 96.5f);
        glVertex2f(x + 14, 70.5f); /* vertical */
        glVertex2f(x + 14, 96.5f);
        glVertex2f(x + 1, 104.5f); /* horizontal */
        glVertex2f(x + 25, 104.5f);
        glVertex2f(x + 25, 110.5f); /* diagonal, right to left */
        glVertex2f(x + 3, 123.5f);
        glEnd();
    }
    glLineWidth(1.0f);
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
