/* Scene: the ten glBegin primitive types, one per cell of a 4 x 3 grid, flat colours.
 *
 * Coordinates are window pixels (glOrtho over the whole window). Vertices sit a quarter
 * pixel off the pixel grid so that no polygon edge passes through a pixel centre and
 * coverage is fixed by the point-sampling rule of GL 1.1 section 3.5.1 alone; the
 * points and lines use pixel centres, where sections 3.3 and 3.4.1 say exactly which
 * fragments they make. The last two cells repeat the triangle strip and fan with
 * an odd vertex count, whose incomplete last primitive must be ignored (section 2.6.1).
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 160, H = 120, CELL = 40 };

/* Draws one cell's primitive; (x, y) is the cell's lower left corner. */
static void cell(int index, float x, float y)
{
    float a = 4.25f, b = CELL - 4.25f, m = CELL / 2.0f + 0.25f;
    glColor3f(1.0f, 1.0f, 1.0f);
    switch (index) {
    case 0:
        glBegin(GL_POINTS);
        for (int i = 0; i < 6; i++)
            glVertex2f(x + 5.5f + 5 * i, y + 5.5f + 5 * i);
        glEnd();
        break;
    case 1:
        glBegin(GL_LINES); /* two separate segments: an x-major and a y-major one */
        glVertex2f(x + 3.5f, y + 6.5f);
        glVertex2f(x + 36.5f, y + 15.5f);
        glVertex2f(x + 8.5f, y + 20.5f);
        glVertex2f(x + 17.5f, y + 37.5f);
        glEnd();
        break;
    case 2:
        glBegin(GL_LINE_STRIP);
        glVertex2f(x + 3.5f, y + 3.5f);
        glVertex2f(x + 36.5f, y + 10.5f);
        glVertex2f(x + 6.5f, y + 24.5f);
        glVertex2f(x + 30.5f, y + 36.5f);
        glEnd();
        break;
    case 3:
        glBegin(GL_LINE_LOOP); /* the closing segment from the last vertex to the first */
        glVertex2f(x + 5.5f, y + 5.5f);
        glVertex2f(x + 34.5f, y + 8.5f);
        glVertex2f(x + 20.5f, y + 35.5f);
        glEnd();
        break;
    case 4:
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.2f, 0.2f);
        glVertex2f(x + a, y + a);
        glVertex2f(x + b, y + a);
        glVertex2f(x + a, y + m);
        glColor3f(0.2f, 1.0f, 0.2f);
        glVertex2f(x + b, y + m);
        glVertex2f(x + b, y + b);
        glVertex2f(x + a + 6, y + b);
        glEnd();
        break;
    case 5:
    case 10:
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < (index == 5 ? 6 : 7); i++) {
            glColor3f(0.3f + 0.1f * i, 0.5f, 1.0f - 0.1f * i);
            glVertex2f(x + a + 5.5f * i, y + ((i & 1) ? b : a));
        }
        glEnd();
        break;
    case 6:
    case 11:
        glBegin(GL_TRIANGLE_FAN);
        glVertex2f(x + m, y + a);
        for (int i = 0; i < (index == 6 ? 5 : 6); i++) {
            glColor3f(1.0f - 0.15f * i, 0.2f + 0.15f * i, 0.4f);
            float t = i / 4.0f;
            glVertex2f(x + b - (b - a) * t * (i < 3 ? 0.3f : 1.0f), y + a + (b - a) * (i < 3 ? t : 1.0f));
        }
        glEnd();
        break;
    case 7:
        glBegin(GL_QUADS);
        glColor3f(1.0f, 1.0f, 0.0f);
        glVertex2f(x + a, y + a);
        glVertex2f(x + m - 2, y + a);
        glVertex2f(x + m - 2, y + b);
        glVertex2f(x + a, y + b - 8);
        glColor3f(0.0f, 1.0f, 1.0f);
        glVertex2f(x + m + 2, y + a + 3);
        glVertex2f(x + b, y + a);
        glVertex2f(x + b, y + b);
        glVertex2f(x + m + 2, y + b);
        glEnd();
        break;
    case 8:
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i < 4; i++) {
            glColor3f(0.2f * i, 0.9f - 0.2f * i, 0.6f);
            glVertex2f(x + a + 10 * i, y + a + (i & 1) * 3);
            glVertex2f(x + a + 10 * i, y + b - (i & 1) * 5);
        }
        glEnd();
        break;
    case 9:
        glBegin(GL_POLYGON); /* a convex hexagon */
        glColor3f(1.0f, 0.5f, 0.0f);
        glVertex2f(x + 12.25f, y + a);
        glVertex2f(x + 28.25f, y + a);
        glVertex2f(x + b, y + m);
        glVertex2f(x + 28.25f, y + b);
        glVertex2f(x + 12.25f, y + b);
        glVertex2f(x + a, y + m);
        glEnd();
        break;
    }
}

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

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    for (int i = 0; i < 12; i++)
        cell(i, (float)(i % 4) * CELL, (float)(2 - i / 4) * CELL);
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
