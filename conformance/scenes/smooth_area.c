/* Scenes: antialiased points and polygons (GL 1.1 sections 3.3.1, 3.5.1, 3.10), whose
 * coverage is the area of the point's disc or the polygon within each pixel square.
 *
 *   points     smooth points of sizes 1 to 12 at sub-pixel positions, blended with
 *              GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over an opaque background (alpha
 *              writes off, so the background's alpha stays 1).
 *   polygons   smooth triangles, a quad, a thin sliver and a GL_POLYGON with the
 *              technique the GL 1.1 reference pages give for polygon antialiasing:
 *              GL_SRC_ALPHA_SATURATE, GL_ONE over black with destination alpha 0, so
 *              that the triangles a polygon is cut into add their coverage along the
 *              edges they share and no seam shows.
 *   points_ref, polygons_ref   the reference, for the Mesa side: Mesa 22 draws smooth
 *              points and polygons without coverage (docs/differences.md), so the
 *              reference draws the same regions without antialiasing in a framebuffer
 *              16 times larger each way (each disc a polygon of 256 sides) and averages
 *              every 16 x 16 block: Mesa's coverage of the specification's regions on a
 *              grid of 256 samples a pixel, and blending over the background is that
 *              average. PGL counts the same samples (raster/smooth_area.c).
 * Primitives do not overlap, so blending each one alone is the average. Within +-2: the
 * blend rounds the coverage to 8 bits first (llvmpipe's unorm8 blending). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120, SCALE = 16 };

typedef struct point {
    float x, y, size;
    float rgb[3];
} point;

static const point points[] = {
    {10.5f, 10.5f, 1.0f, {1.0f, 1.0f, 1.0f}},  {20.3f, 10.7f, 1.7f, {1.0f, 0.3f, 0.3f}},
    {30.0f, 10.0f, 2.0f, {0.3f, 1.0f, 0.3f}},  {40.25f, 11.1f, 2.5f, {0.4f, 0.5f, 1.0f}},
    {52.8f, 10.4f, 3.3f, {1.0f, 1.0f, 0.2f}},  {66.5f, 11.5f, 5.0f, {1.0f, 0.4f, 1.0f}},
    {84.1f, 12.9f, 7.5f, {0.3f, 1.0f, 1.0f}},  {108.0f, 16.0f, 12.0f, {1.0f, 0.7f, 0.3f}},
    {135.37f, 15.62f, 9.1f, {0.8f, 0.8f, 0.8f}}, {20.0f, 40.0f, 6.0f, {0.9f, 0.2f, 0.5f}},
    {40.6f, 40.2f, 4.4f, {0.2f, 0.9f, 0.5f}},  {60.1f, 39.9f, 1.2f, {1.0f, 1.0f, 1.0f}},
    {3.0f, 60.0f, 5.0f, {1.0f, 0.5f, 0.0f}},   {157.4f, 60.5f, 7.0f, {0.0f, 0.5f, 1.0f}},
    {80.5f, 118.7f, 6.0f, {0.7f, 1.0f, 0.2f}},
};

static void draw_points(int reference)
{
    for (size_t i = 0; i < sizeof points / sizeof points[0]; i++) {
        const point *p = &points[i];
        glColor4f(p->rgb[0], p->rgb[1], p->rgb[2], 1.0f);
        if (reference) {
            glBegin(GL_POLYGON);
            for (int k = 0; k < 256; k++) {
                const double a = 6.283185307179586 * (k + 0.5) / 256.0;
                glVertex2d(p->x + 0.5 * p->size * cos(a), p->y + 0.5 * p->size * sin(a));
            }
            glEnd();
        } else {
            glPointSize(p->size);
            glBegin(GL_POINTS);
            glVertex2f(p->x, p->y);
            glEnd();
        }
    }
}

static void draw_polygons(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.3f, 0.3f, 1.0f);
    glVertex2f(10.2f, 10.7f);
    glVertex2f(60.9f, 18.3f);
    glVertex2f(25.4f, 55.1f);
    glColor4f(0.3f, 1.0f, 0.4f, 1.0f); /* clockwise */
    glVertex2f(70.3f, 10.1f);
    glVertex2f(95.6f, 52.2f);
    glVertex2f(110.7f, 14.4f);
    glColor4f(0.9f, 0.9f, 0.9f, 1.0f); /* a sliver */
    glVertex2f(5.1f, 70.2f);
    glVertex2f(150.3f, 74.9f);
    glVertex2f(5.4f, 71.6f);
    glEnd();
    glColor4f(0.4f, 0.5f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(118.5f, 10.25f);
    glVertex2f(152.75f, 12.5f);
    glVertex2f(149.1f, 50.2f);
    glVertex2f(121.3f, 47.9f);
    glEnd();
    glColor4f(1.0f, 0.9f, 0.2f, 1.0f);
    glBegin(GL_POLYGON);
    for (int k = 0; k < 7; k++) {
        const float a = 6.2831853f * ((float)k + 0.2f) / 7.0f;
        glVertex2f(60.0f + 22.0f * cosf(a), 97.0f + 18.5f * sinf(a));
    }
    glEnd();
}

/* The average of every SCALE x SCALE block of big (W SCALE x H SCALE) into out (W x H). */
static void downsample(const unsigned char *big, unsigned char *out)
{
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int ch = 0; ch < 4; ch++) {
                unsigned sum = 0;
                for (int j = 0; j < SCALE; j++)
                    for (int i = 0; i < SCALE; i++)
                        sum += big[(((size_t)(y * SCALE + j) * W * SCALE) + (size_t)(x * SCALE + i)) * 4 + ch];
                out[((size_t)y * W + x) * 4 + ch] =
                    (unsigned char)((sum + SCALE * SCALE / 2) / (SCALE * SCALE));
            }
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png points|polygons|points_ref|polygons_ref\n", argv[0]);
        return 2;
    }
    const char *which = argv[2];
    const int reference = strstr(which, "_ref") != NULL;
    const int scale = reference ? SCALE : 1;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4 * scale * scale);
    unsigned char *picture = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !picture ||
        !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W * scale, H * scale)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, W * scale, H * scale);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    const int pts = strncmp(which, "points", 6) == 0;
    if (pts) {
        glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    } else {
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    if (!reference) {
        glEnable(GL_BLEND);
        if (pts)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        else
            glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
        glEnable(GL_POINT_SMOOTH);
        glEnable(GL_POLYGON_SMOOTH);
        glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
        glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
    }
    if (pts)
        draw_points(reference);
    else
        draw_polygons();
    glFinish();
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        fprintf(stderr, "GL error 0x%04x\n", error);
    if (reference)
        downsample(buffer, picture);
    else
        memcpy(picture, buffer, (size_t)W * H * 4);
    int status = scene_png_write_rgba(argv[1], W, H, picture, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    free(picture);
    return status || error != GL_NO_ERROR ? 1 : 0;
}
