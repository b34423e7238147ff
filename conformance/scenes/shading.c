/* Scene: flat versus smooth shading, and which vertex gives a flat primitive its colour.
 *
 *   shading flat     every primitive type with a different colour at each vertex, under
 *                    GL_FLAT: each primitive must take the colour of its provoking
 *                    vertex (GL 1.1 section 2.13.8, table 2.8): the second vertex of an
 *                    independent line, vertex i+1 of a strip or loop segment, the third
 *                    of an independent triangle, vertex i+2 of a strip or fan triangle,
 *                    the fourth of an independent quad, vertex 2i+2 of a quad strip
 *                    quad, and the FIRST vertex of a polygon.
 *   shading smooth   the same geometry under GL_SMOOTH.
 *
 * Window-pixel coordinates; polygon vertices a quarter pixel off the grid so coverage is
 * unambiguous, line vertices at pixel centres. Lines are drawn 1 pixel wide over a dark
 * background, each vertex colour distinct so the provoking vertex is visible.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 192, H = 96, CELL = 48 };

/* A palette of vertex colours, each easily told from the others. */
static void colour(int i)
{
    static const float palette[8][3] = {
        { 1.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, { 0.0f, 0.0f, 1.0f }, { 1.0f, 1.0f, 0.0f },
        { 1.0f, 0.0f, 1.0f }, { 0.0f, 1.0f, 1.0f }, { 1.0f, 0.5f, 0.0f }, { 0.5f, 0.0f, 1.0f },
    };
    glColor3fv(palette[i % 8]);
}

static void vertex(int i, float x, float y)
{
    colour(i);
    glVertex2f(x, y);
}

static void cell(int index, float x, float y)
{
    const float lo = 4.25f, hi = CELL - 4.25f;
    switch (index) {
    case 0: /* lines, strip and loop in one cell, each a few vertices */
        glBegin(GL_LINES);
        vertex(0, x + 3.5f, y + 40.5f);
        vertex(1, x + 44.5f, y + 44.5f);
        glEnd();
        glBegin(GL_LINE_STRIP);
        vertex(2, x + 3.5f, y + 30.5f);
        vertex(3, x + 20.5f, y + 36.5f);
        vertex(4, x + 44.5f, y + 28.5f);
        glEnd();
        glBegin(GL_LINE_LOOP);
        vertex(5, x + 6.5f, y + 4.5f);
        vertex(6, x + 42.5f, y + 6.5f);
        vertex(7, x + 24.5f, y + 22.5f);
        glEnd();
        break;
    case 1:
        glBegin(GL_TRIANGLES);
        vertex(0, x + lo, y + lo);
        vertex(1, x + hi, y + lo);
        vertex(2, x + lo, y + 23.25f);
        vertex(3, x + hi, y + 25.25f);
        vertex(4, x + hi, y + hi);
        vertex(5, x + lo, y + hi);
        glEnd();
        break;
    case 2:
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < 6; i++)
            vertex(i, x + lo + 7.75f * i, y + ((i & 1) ? hi : lo));
        glEnd();
        break;
    case 3:
        glBegin(GL_TRIANGLE_FAN);
        vertex(0, x + lo, y + lo);
        vertex(1, x + hi, y + lo);
        vertex(2, x + hi, y + 20.25f);
        vertex(3, x + 30.25f, y + hi);
        vertex(4, x + lo, y + hi);
        glEnd();
        break;
    case 4:
        glBegin(GL_QUADS);
        vertex(0, x + lo, y + lo);
        vertex(1, x + 22.25f, y + lo);
        vertex(2, x + 22.25f, y + hi);
        vertex(3, x + lo, y + hi);
        vertex(4, x + 25.75f, y + lo);
        vertex(5, x + hi, y + lo);
        vertex(6, x + hi, y + hi);
        vertex(7, x + 25.75f, y + hi);
        glEnd();
        break;
    case 5:
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i < 4; i++) {
            vertex(2 * i, x + lo + 13.125f * i, y + lo);
            vertex(2 * i + 1, x + lo + 13.125f * i, y + hi);
        }
        glEnd();
        break;
    case 6:
        glBegin(GL_POLYGON);
        vertex(0, x + 16.25f, y + lo);
        vertex(1, x + 32.25f, y + lo);
        vertex(2, x + hi, y + 24.25f);
        vertex(3, x + 32.25f, y + hi);
        vertex(4, x + 16.25f, y + hi);
        vertex(5, x + lo, y + 24.25f);
        glEnd();
        break;
    case 7: /* points: flat and smooth alike take the vertex's own colour */
        glPointSize(3.0f);
        glBegin(GL_POINTS);
        for (int i = 0; i < 8; i++)
            vertex(i, x + 6.5f + 5 * i, y + 6.5f + 4 * i);
        glEnd();
        glPointSize(1.0f);
        break;
    }
}

int main(int argc, char **argv)
{
    if (argc < 3 || (strcmp(argv[2], "flat") && strcmp(argv[2], "smooth"))) {
        fprintf(stderr, "usage: %s out.png flat|smooth\n", argv[0]);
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
    glShadeModel(strcmp(argv[2], "flat") ? GL_SMOOTH : GL_FLAT);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 8; i++)
        cell(i, (float)(i % 4) * CELL, (float)(1 - i / 4) * CELL);
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
