/* hello: the first program to run with PGL.
 *
 * A plain OpenGL 1.1 + GLU + OSMesa program, with nothing PGL-specific in it: it draws a
 * small still life (a colour cube resting on a hue-wheel disc, a twisted ribbon around
 * it, a floor grid, an orbit ring and a scatter of points, over a graded sky) into an
 * offscreen buffer and writes the picture as a PNG.
 *
 *   hello [out.png [width height]]      default hello.png, 800x600
 *
 * The same source builds against Mesa's OSMesa and against PGL. Under mpirun every rank
 * runs this whole program (PGL then renders the frame with all of them); only rank 0
 * writes the file, and that is the single place the program knows which library it got. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, in samples/common/sample_util.h */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <png.h>

/* Only PGL's gl.h defines PGL_GL_H, so a build against Mesa never looks for pgl.h. */
#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif

#include "sample_util.h"

static const double PI = 3.14159265358979323846;

/* Hue in turns (0..1) at full saturation and value: the rainbow used for the disc, the
 * ribbon and the points. */
static void hue_colour(double hue, double lum)
{
    double h = (hue - floor(hue)) * 6.0;
    double f = h - floor(h);
    double r, g, b;
    switch ((int)h) {
    case 0: r = 1; g = f; b = 0; break;
    case 1: r = 1 - f; g = 1; b = 0; break;
    case 2: r = 0; g = 1; b = f; break;
    case 3: r = 0; g = 1 - f; b = 1; break;
    case 4: r = f; g = 0; b = 1; break;
    default: r = 1; g = 0; b = 1 - f; break;
    }
    glColor3d(r * lum, g * lum, b * lum);
}

/* Drawn first with depth testing off and identity matrices, so it stays behind
 * everything: a full-window quad, deep blue at the top fading to a pale horizon. */
static void draw_sky(void)
{
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(0.55f, 0.62f, 0.75f);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glColor3f(0.05f, 0.08f, 0.22f);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
}

/* Floor grid in the y = 0 plane, fading with distance from the centre. */
static void draw_grid(void)
{
    const int n = 10;
    const float step = 0.5f;
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    for (int i = -n; i <= n; i++) {
        float t = (float)i * step, e = (float)n * step;
        float shade = 0.45f - 0.03f * (float)abs(i);
        glColor3f(shade, shade, shade + 0.1f);
        glVertex3f(t, 0, -e);
        glVertex3f(t, 0, e);
        glVertex3f(-e, 0, t);
        glVertex3f(e, 0, t);
    }
    glEnd();
}

/* Pedestal: a triangle fan with a white centre and the hue wheel on its rim, slightly
 * above the grid so the two never fight for the same depth. */
static void draw_disc(void)
{
    const int segments = 64;
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex3f(0, 0.01f, 0);
    for (int i = 0; i <= segments; i++) {
        double a = 2 * PI * i / segments;
        hue_colour((double)i / segments, 0.9);
        glVertex3d(1.6 * cos(a), 0.01, -1.6 * sin(a));
    }
    glEnd();
}

/* The RGB cube: each corner's colour is its position, so the six faces show the
 * familiar smooth blends and depth testing sorts the hidden ones away. */
static void draw_cube(void)
{
    static const GLubyte faces[6][4] = {
        {1, 5, 7, 3}, {0, 2, 6, 4}, /* x = 1, x = 0 */
        {2, 3, 7, 6}, {0, 4, 5, 1}, /* y = 1, y = 0 */
        {4, 6, 7, 5}, {0, 1, 3, 2}, /* z = 1, z = 0 */
    };
    glPushMatrix();
    glTranslatef(0, 0.57f, 0); /* resting on the disc */
    glRotatef(-10, 0, 1, 0);
    glScalef(1.1f, 1.1f, 1.1f);
    glTranslatef(-0.5f, -0.5f, -0.5f);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++)
        for (int k = 0; k < 4; k++) {
            int c = faces[f][k];
            float x = (float)(c & 1), y = (float)((c >> 1) & 1), z = (float)((c >> 2) & 1);
            glColor3f(x, y, z);
            glVertex3f(x, y, z);
        }
    glEnd();
    glPopMatrix();
}

/* A band that circles the cube, rising and falling twice per turn and twisting as it
 * goes: one long triangle strip whose two edges carry the rainbow at two brightnesses. */
static void draw_ribbon(void)
{
    const int steps = 180;
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= steps; i++) {
        double t = 2 * PI * i / steps;
        double r = 1.3, y = 0.75 + 0.2 * sin(2 * t);
        double twist = 0.06 * cos(3 * t);
        double x = r * cos(t), z = r * sin(t);
        hue_colour((double)i / steps + 0.5, 1.0);
        glVertex3d(x * (1 + twist), y + 0.08, z * (1 + twist));
        hue_colour((double)i / steps + 0.5, 0.55);
        glVertex3d(x * (1 - twist), y - 0.08, z * (1 - twist));
    }
    glEnd();
}

/* A tilted orbit ring (line loop) with a string of bright points strung along a second,
 * wider orbit. */
static void draw_orbits(void)
{
    const int segments = 96;
    glPushMatrix();
    glTranslatef(0, 0.9f, 0);
    glRotatef(20, 1, 0, 0);
    glLineWidth(2.0f);
    glColor3f(1.0f, 0.85f, 0.3f);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < segments; i++) {
        double a = 2 * PI * i / segments;
        glVertex3d(2.0 * cos(a), 0, 2.0 * sin(a));
    }
    glEnd();
    glRotatef(-35, 0, 0, 1);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 40; i++) {
        double a = 2 * PI * i / 40;
        hue_colour((double)i / 40, 1.0);
        glVertex3d(2.4 * cos(a), 0.1 * sin(5 * a), 2.4 * sin(a));
    }
    glEnd();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "hello.png";
    int width = argc > 3 ? atoi(argv[2]) : 800;
    int height = argc > 3 ? atoi(argv[3]) : 600;
    if (width <= 0 || height <= 0 || argc == 3 || argc > 4) {
        fprintf(stderr, "usage: %s [out.png [width height]]\n", argv[0]);
        return 2;
    }

    /* RGBA with a 24-bit depth buffer, no stencil or accumulation buffer. */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    GLubyte *pixels = malloc((size_t)width * (size_t)height * 4);
    if (!ctx || !pixels || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "hello: cannot create an OSMesa context of %dx%d\n", width, height);
        return 1;
    }

    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glDepthFunc(GL_LESS);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / height, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.6, 2.6, 5.2, 0, 0.6, 0, 0, 1, 0);

    draw_sky();
    draw_grid();
    draw_disc();
    draw_cube();
    draw_ribbon();
    draw_orbits();
    glFinish();

    GLenum err = glGetError();
    if (err != GL_NO_ERROR)
        fprintf(stderr, "hello: GL error 0x%04x\n", (unsigned)err);

    int writer = 1;
#ifdef PGL_H
    writer = pglRank() == 0;
#endif
    int status = err == GL_NO_ERROR ? 0 : 1;
    if (writer) {
        if (sample_write_png(path, pixels, width, height) != 0)
            status = 1;
        else
            printf("hello: wrote %s (%dx%d)\n", path, width, height);
    }

    OSMesaDestroyContext(ctx);
    free(pixels);
    return status;
}
