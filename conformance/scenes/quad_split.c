/* Scene: how quads and polygons are shaded across their area.
 *
 * Each quad has one vertex of a strongly different colour, so the diagonal along which
 * the quad is cut into triangles shows in the smooth-shaded interior. GL 1.1 section
 * 3.5.1 asks of a polygon with more than three edges only that each fragment gets some
 * convex combination of the vertex values, so a different cut is conforming; PGL aims
 * at Mesa's picture, so this scene checks that it cuts as Mesa does (a fan from the
 * first vertex). Shapes: quads (both windings), a quad strip, a convex pentagon, and a
 * quad whose odd vertex moves round all four corners.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 128, H = 96 };

static void quad(float x, float y, float size, int odd_corner)
{
    static const float corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        if (i == odd_corner)
            glColor3f(1.0f, 1.0f, 1.0f);
        else
            glColor3f(0.1f, 0.2f + 0.2f * i, 0.6f);
        glVertex2f(x + 0.25f + size * corner[i][0], y + 0.25f + size * corner[i][1]);
    }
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
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    for (int c = 0; c < 4; c++)
        quad(4.0f + 30.0f * c, 66.0f, 26.0f, c);

    /* The same quad wound clockwise: vertices listed in the other order. */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(4.25f, 34.25f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(4.25f, 60.25f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(40.25f, 60.25f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(40.25f, 34.25f);
    glEnd();

    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 4; i++) {
        glColor3f(i & 1 ? 1.0f : 0.0f, 0.3f, i & 1 ? 0.0f : 1.0f);
        glVertex2f(46.25f + 12.0f * i, 34.25f);
        glColor3f(0.0f, i & 1 ? 0.0f : 1.0f, 0.5f);
        glVertex2f(46.25f + 12.0f * i, 60.25f);
    }
    glEnd();

    glBegin(GL_POLYGON);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(24.25f, 4.25f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(60.25f, 4.25f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(70.25f, 18.25f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(42.25f, 30.25f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(14.25f, 18.25f);
    glEnd();

    /* A non-planar-in-colour quad drawn as GL_POLYGON, to compare with GL_QUADS above. */
    glBegin(GL_POLYGON);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(96.25f, 4.25f);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(124.25f, 4.25f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(124.25f, 60.25f);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(96.25f, 60.25f);
    glEnd();
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
