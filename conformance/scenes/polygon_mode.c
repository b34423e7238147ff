/* Scene: glPolygonMode GL_LINE and GL_POINT, per face, with edge flags.
 *
 * Top row: the same pair of triangles (one counter-clockwise = front, one clockwise =
 * back) under front/back modes FILL/LINE, LINE/POINT, POINT/FILL. Outlines and points
 * are drawn with the line and point rasterization rules (GL 1.1 section 3.5.4) at
 * width 1 and size 3 (points), using the flat colour of the polygon.
 * Bottom row: a quad and a polygon in GL_LINE mode with glEdgeFlag(GL_FALSE) before some
 * vertices: the edge starting at a vertex flagged false is not drawn, nor its point in
 * GL_POINT mode (section 2.6.2). Vertices are at pixel centres so the outline
 * segments follow the exact diamond-exit rule of section 3.4.1.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 144, H = 96 };

static void triangle_pair(float x, float y)
{
    glColor3f(0.2f, 0.9f, 0.3f); /* front: counter-clockwise */
    glBegin(GL_TRIANGLES);
    glVertex2f(x + 2.5f, y + 4.5f);
    glVertex2f(x + 22.5f, y + 6.5f);
    glVertex2f(x + 10.5f, y + 40.5f);
    glEnd();
    glColor3f(0.9f, 0.3f, 0.2f); /* back: clockwise */
    glBegin(GL_TRIANGLES);
    glVertex2f(x + 26.5f, y + 4.5f);
    glVertex2f(x + 30.5f, y + 42.5f);
    glVertex2f(x + 45.5f, y + 10.5f);
    glEnd();
}

static void flagged_shapes(float x, float y)
{
    glColor3f(1.0f, 1.0f, 0.2f);
    glBegin(GL_QUADS);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x + 3.5f, y + 4.5f);
    glEdgeFlag(GL_FALSE); /* the bottom-right to top-right edge is hidden */
    glVertex2f(x + 20.5f, y + 4.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x + 20.5f, y + 40.5f);
    glVertex2f(x + 3.5f, y + 40.5f);
    glEnd();

    glColor3f(0.3f, 0.8f, 1.0f);
    glBegin(GL_POLYGON);
    glEdgeFlag(GL_FALSE);
    glVertex2f(x + 26.5f, y + 4.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x + 44.5f, y + 8.5f);
    glVertex2f(x + 44.5f, y + 36.5f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(x + 34.5f, y + 42.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x + 24.5f, y + 30.5f);
    glEnd();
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
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(3.0f);

    static const GLenum modes[3][2] = {
        { GL_FILL, GL_LINE }, { GL_LINE, GL_POINT }, { GL_POINT, GL_FILL } };
    for (int i = 0; i < 3; i++) {
        glPolygonMode(GL_FRONT, modes[i][0]);
        glPolygonMode(GL_BACK, modes[i][1]);
        triangle_pair(48.0f * i, 48.0f);
    }

    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    flagged_shapes(0.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    flagged_shapes(48.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL); /* edge flags do not matter when filled */
    flagged_shapes(96.0f, 0.0f);
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
