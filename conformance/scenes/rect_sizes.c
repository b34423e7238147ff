/* Scene: glRect in all its forms, on windows of hostile sizes.
 *
 *   rect_sizes out.png WIDTHxHEIGHT
 *
 * The projection maps the window to the unit square, so the same drawing fits any size:
 * glRectf/d/i/s and their vector forms, one with its corners given in reverse order
 * (which makes it clockwise, GL 1.1 section 2.9, visible here as it is culled), a
 * triangle and a line across the window, and points at the corners. Sizes such as
 * 1x1, 1x300 and 37x23 catch edge cases in scanline distribution and row handling.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

int main(int argc, char **argv)
{
    int w = 0, h = 0;
    if (argc < 3 || sscanf(argv[2], "%dx%d", &w, &h) != 2 || w < 1 || h < 1) {
        fprintf(stderr, "usage: %s out.png WIDTHxHEIGHT\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    unsigned char *buffer = malloc((size_t)w * h * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.2f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Integer and short forms need integer units: scale them to tenths of the window. */
    glColor3f(1.0f, 0.3f, 0.3f);
    glRectf(0.03f, 0.03f, 0.47f, 0.31f);
    glColor3f(0.3f, 1.0f, 0.3f);
    glRectd(0.53, 0.03, 0.97, 0.31);
    glPushMatrix();
    glScalef(0.1f, 0.1f, 1.0f);
    glColor3f(0.3f, 0.3f, 1.0f);
    glRecti(0, 4, 5, 7);
    glColor3f(1.0f, 1.0f, 0.3f);
    glRects(5, 4, 10, 7);
    static const GLint iv0[2] = { 1, 8 }, iv1[2] = { 4, 10 };
    glColor3f(0.3f, 1.0f, 1.0f);
    glRectiv(iv0, iv1);
    glPopMatrix();
    static const GLfloat fv0[2] = { 0.45f, 0.75f }, fv1[2] = { 0.65f, 0.98f };
    glColor3f(1.0f, 0.3f, 1.0f);
    glRectfv(fv0, fv1);

    /* Reversed corners: the same rectangle wound clockwise, so culling removes it. */
    glEnable(GL_CULL_FACE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(0.95f, 0.95f, 0.7f, 0.72f);
    glRectf(0.7f, 0.72f, 0.8f, 0.8f); /* counter-clockwise: kept */
    glDisable(GL_CULL_FACE);

    glColor3f(1.0f, 0.6f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.1f, 0.35f);
    glVertex2f(0.9f, 0.4f);
    glVertex2f(0.3f, 0.7f);
    glEnd();
    glColor3f(0.8f, 0.8f, 0.8f);
    glBegin(GL_LINES);
    glVertex2f(0.01f, 0.99f);
    glVertex2f(0.99f, 0.01f);
    glEnd();
    glBegin(GL_POINTS); /* corner pixel centres */
    glVertex2f(0.5f / w, 0.5f / h);
    glVertex2f(1.0f - 0.5f / w, 1.0f - 0.5f / h);
    glEnd();
    glFinish();

    int status = scene_png_write_rgba(argv[1], w, h, buffer, (size_t)w * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
