/* Scene: face culling, glCullFace and glFrontFace (GL 1.1 section 3.5.1).
 *
 * Six cells, each drawing the same two triangles, one wound counter-clockwise and one
 * clockwise in window coordinates, with culling settings:
 *   culling off | cull back, CCW front | cull front, CCW front
 *   cull back, CW front | cull front, CW front | cull front-and-back (nothing)
 * A quad and a polygon are added in every cell to check that their facing is decided
 * by the whole polygon's signed area, and a mirroring glScale(-1) in the last row flips
 * window-space winding.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 150, H = 100 };

static void shapes(void)
{
    glColor3f(0.2f, 0.8f, 0.2f); /* counter-clockwise */
    glBegin(GL_TRIANGLES);
    glVertex2f(2.25f, 2.25f);
    glVertex2f(22.25f, 2.25f);
    glVertex2f(2.25f, 22.25f);
    glEnd();
    glColor3f(0.8f, 0.2f, 0.2f); /* clockwise */
    glBegin(GL_TRIANGLES);
    glVertex2f(26.25f, 2.25f);
    glVertex2f(26.25f, 22.25f);
    glVertex2f(46.25f, 2.25f);
    glEnd();
    glColor3f(0.3f, 0.5f, 1.0f); /* counter-clockwise quad */
    glBegin(GL_QUADS);
    glVertex2f(2.25f, 26.25f);
    glVertex2f(22.25f, 26.25f);
    glVertex2f(22.25f, 46.25f);
    glVertex2f(2.25f, 46.25f);
    glEnd();
    glColor3f(1.0f, 0.8f, 0.2f); /* clockwise pentagon */
    glBegin(GL_POLYGON);
    glVertex2f(36.25f, 26.25f);
    glVertex2f(26.25f, 34.25f);
    glVertex2f(30.25f, 46.25f);
    glVertex2f(44.25f, 46.25f);
    glVertex2f(46.25f, 34.25f);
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
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    struct { int cull; GLenum face, front; } cells[6] = {
        { 0, GL_BACK, GL_CCW }, { 1, GL_BACK, GL_CCW }, { 1, GL_FRONT, GL_CCW },
        { 1, GL_BACK, GL_CW }, { 1, GL_FRONT, GL_CW }, { 1, GL_FRONT_AND_BACK, GL_CCW },
    };
    for (int i = 0; i < 6; i++) {
        glLoadIdentity();
        if (i < 3) {
            glTranslatef(50.0f * i, 50.0f, 0.0f);
        } else {
            /* mirrored in x: what was counter-clockwise is now clockwise on screen */
            glTranslatef(50.0f * (i - 3) + 48.5f, 0.0f, 0.0f);
            glScalef(-1.0f, 1.0f, 1.0f);
        }
        if (cells[i].cull)
            glEnable(GL_CULL_FACE);
        else
            glDisable(GL_CULL_FACE);
        glCullFace(cells[i].face);
        glFrontFace(cells[i].front);
        shapes();
    }
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
