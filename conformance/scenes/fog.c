/* Scene: fog (GL 1.1 section 3.9), one variant per mode: linear, exp, exp2, and
 * linear_lit (fog over lit, flat-shaded geometry: the fog coordinate is interpolated
 * even when colour is not).
 *
 * A checkered floor and a row of posts running away from the viewer under a perspective
 * projection, so that the eye distance, and with it the fog factor, changes across every
 * primitive; points and lines are fogged too.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120 };

static void floor_and_posts(void)
{
    glBegin(GL_QUADS);
    for (int i = 0; i < 10; i++)
        for (int k = 0; k < 14; k++) {
            float x = -5.0f + (float)i, z = -2.0f - 2.0f * (float)k;
            if ((i + k) & 1)
                glColor3f(0.9f, 0.9f, 0.8f);
            else
                glColor3f(0.2f, 0.5f, 0.3f);
            glNormal3f(0.0f, 1.0f, 0.0f);
            glVertex3f(x, -1.5f, z);
            glVertex3f(x + 1.0f, -1.5f, z);
            glColor3f(0.8f, 0.3f, 0.2f);
            glVertex3f(x + 1.0f, -1.5f, z - 2.0f);
            glVertex3f(x, -1.5f, z - 2.0f);
        }
    glEnd();
    for (int k = 0; k < 6; k++) {
        float z = -3.0f - 4.5f * (float)k;
        glColor3f(0.3f, 0.4f, 1.0f);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 4; j++) {
            float x = 2.0f + 0.3f * (float)(j & 1), zz = z - 0.3f * (float)(j >> 1);
            glNormal3f((j & 1) ? 1.0f : -0.5f, 0.0f, (j >> 1) ? -1.0f : 0.5f);
            glVertex3f(x, 1.5f, zz);
            glVertex3f(x, -1.5f, zz);
        }
        glEnd();
    }
    glColor3f(1.0f, 1.0f, 0.3f);
    glBegin(GL_LINES);
    for (int k = 0; k < 8; k++) {
        glVertex3f(-3.0f, 1.0f, -2.0f - 3.0f * (float)k);
        glVertex3f(-1.0f, 0.5f, -3.0f - 3.0f * (float)k);
    }
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int k = 0; k < 10; k++)
        glVertex3f(0.5f, 1.0f, -2.0f - 2.5f * (float)k);
    glEnd();
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png linear|exp|exp2|linear_lit\n", argv[0]);
        return 2;
    }
    const char *v = argv[2];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)W / H, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    const GLfloat fog_color[4] = { 0.6f, 0.65f, 0.7f, 1.0f };
    glClearColor(0.6f, 0.65f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glHint(GL_FOG_HINT, GL_NICEST);
    if (!strcmp(v, "linear") || !strcmp(v, "linear_lit")) {
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 3.0f);
        glFogf(GL_FOG_END, 25.0f);
    } else if (!strcmp(v, "exp")) {
        glFogi(GL_FOG_MODE, GL_EXP);
        glFogf(GL_FOG_DENSITY, 0.08f);
    } else if (!strcmp(v, "exp2")) {
        glFogi(GL_FOG_MODE, GL_EXP2);
        glFogf(GL_FOG_DENSITY, 0.07f);
    } else {
        fprintf(stderr, "unknown variant %s\n", v);
        return 2;
    }
    if (!strcmp(v, "linear_lit")) {
        const GLfloat pos[4] = { -0.3f, 1.0f, 0.5f, 0.0f };
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glEnable(GL_COLOR_MATERIAL);
        glShadeModel(GL_FLAT);
    }
    floor_and_posts();
    glFinish();
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
