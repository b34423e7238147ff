/* Scene: glCopyPixels (GL 1.1 section 4.3.3), one variant per argument:
 *   color    a drawn pattern copied elsewhere, zoomed (2, 1/3, negative), overlapping
 *            its source, cut by the window's edges, with scale and bias, and compiled
 *            into a display list;
 *   depth    a depth ramp drawn, its depth copied elsewhere (with the raster colour,
 *            scaled and biased), then a quad depth-tested against both;
 *   stencil  stencil values made by drawing, copied (zoomed, through the write mask),
 *            then quads drawn where the stencil test passes (the index offset:
 *            api.differences, Mesa 22 differs).
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120 };

static void window_coords(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void pattern(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex2i(2, 2);
    glColor3f(0.1f, 1.0f, 0.2f);
    glVertex2i(30, 4);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex2i(12, 26);
    glEnd();
    glColor3f(1.0f, 1.0f, 0.0f);
    glRecti(20, 16, 28, 24);
}

static void quad(float z, float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3f(0.0f, 0.0f, z);
    glVertex3f((float)W, 0.0f, z);
    glVertex3f((float)W, (float)H, z);
    glVertex3f(0.0f, (float)H, z);
    glEnd();
}

static void variant_color(void)
{
    window_coords();
    pattern();
    glRasterPos2i(40, 2);
    glCopyPixels(0, 0, 32, 28, GL_COLOR);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(80, 2);
    glCopyPixels(0, 0, 32, 28, GL_COLOR);
    glPixelZoom(-1.0f, 1.0f / 3);
    glRasterPos2i(70, 40);
    glCopyPixels(0, 0, 32, 28, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    /* Overlapping its source: the copy reads what was there before it. */
    glRasterPos2i(10, 10);
    glCopyPixels(0, 0, 32, 28, GL_COLOR);
    /* Partly outside the window: only the part inside is copied (the rest undefined,
     * so none of it is drawn here). */
    glRasterPos2i(4, 60);
    glCopyPixels(-10, 0, 30, 20, GL_COLOR);
    glRasterPos2i(140, 100);
    glCopyPixels(0, 0, 32, 28, GL_COLOR);
    /* Transfer. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.5f);
    glRasterPos2i(40, 60);
    glCopyPixels(0, 0, 32, 28, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    /* A display list: copies when it runs. */
    glNewList(1, GL_COMPILE);
    glCopyPixels(40, 2, 16, 16, GL_COLOR);
    glEndList();
    glRasterPos2i(120, 60);
    glCallList(1);
    glRasterPos2i(120, 80);
    glCallList(1);
}

static void variant_depth(void)
{
    window_coords();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    /* A depth ramp across a rectangle. */
    glBegin(GL_QUADS);
    glColor3f(0.8f, 0.8f, 0.8f);
    glVertex3f(4.0f, 4.0f, -0.9f);
    glVertex3f(44.0f, 4.0f, 0.9f);
    glVertex3f(44.0f, 34.0f, 0.9f);
    glVertex3f(4.0f, 34.0f, -0.9f);
    glEnd();
    glColor3f(1.0f, 0.5f, 0.0f);
    glRasterPos2i(60, 4);
    glCopyPixels(4, 4, 40, 30, GL_DEPTH);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glColor3f(0.0f, 0.5f, 1.0f);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(4, 50);
    glCopyPixels(4, 4, 40, 30, GL_DEPTH);
    glPixelZoom(1.0f, 1.0f);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glDepthFunc(GL_LESS);
    quad(0.0f, 0.7f, 0.1f, 0.3f);
}

static void variant_stencil(void)
{
    window_coords();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (int k = 0; k < 4; k++)
        glRecti(4 + 4 * k, 4 + 3 * k, 40 - 3 * k, 30 - 2 * k);
    glDisable(GL_STENCIL_TEST);
    glRasterPos2i(60, 4);
    glCopyPixels(4, 4, 40, 30, GL_STENCIL);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(4, 50);
    glCopyPixels(4, 4, 40, 30, GL_STENCIL);
    glPixelZoom(1.0f, 1.0f);
    glStencilMask(0x02);
    glRasterPos2i(110, 4);
    glCopyPixels(4, 4, 40, 30, GL_STENCIL);
    glStencilMask(0xff);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 2, 0xff);
    quad(0.0f, 0.2f, 1.0f, 0.2f);
    glStencilFunc(GL_EQUAL, 3, 0xff);
    quad(0.0f, 1.0f, 0.2f, 0.2f);
    glStencilFunc(GL_LESS, 3, 0xff); /* 3 < stencil */
    quad(0.0f, 0.2f, 0.2f, 1.0f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png color|depth|stencil\n", argv[0]);
        return 2;
    }
    const char *v = argv[2];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (!strcmp(v, "color")) {
        variant_color();
    } else if (!strcmp(v, "depth")) {
        variant_depth();
    } else if (!strcmp(v, "stencil")) {
        variant_stencil();
    } else {
        fprintf(stderr, "unknown variant %s\n", v);
        return 2;
    }
    glFinish();
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
