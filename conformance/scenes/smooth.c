/* Scenes: antialiased lines (GL 1.1 sections 3.4.2, 3.10): coverage in alpha.
 *
 *   lines         a fan of segments at every angle and widths from 0.5 to 6, smooth
 *                 colours, blended with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over a
 *                 dark background; strips and a loop; a
 *                 polygon outlined in GL_LINE mode; depth-tested lines crossing a quad.
 *   lines_alpha   the same segments without blending, so that the coverage itself is
 *                 what the colour buffer's alpha holds.
 *   lines_stipple "lines" and stippled smooth lines of three widths: each dash a
 *                 rectangle of its own (section 3.4.2).
 *   lines_textured a fan of smooth lines textured with GL_REPLACE by an RGBA texture
 *                 whose alpha varies, blended: coverage multiplies the textured alpha,
 *                 after the texture environment (section 3.10).
 * Colours are interpolated along each segment (SMOOTH_COLOURS in scenes.cmake) and the
 * coverage is llvmpipe's approximation of the section 3.4.2 area (raster/smooth.c), which
 * PGL follows within a unit. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120 };

static void fan(float cx, float cy, float r0, float r1, int n, float width)
{
    glLineWidth(width);
    glBegin(GL_LINES);
    for (int i = 0; i < n; i++) {
        const float a = 6.2831853f * ((float)i + 0.37f) / (float)n;
        glColor4f(1.0f, 0.5f + 0.5f * cosf(a), 0.2f, 1.0f);
        glVertex3f(cx + r0 * cosf(a), cy + r0 * sinf(a), 0.3f);
        glColor4f(0.2f, 0.6f, 1.0f, 0.8f);
        glVertex3f(cx + r1 * cosf(a), cy + r1 * sinf(a), 0.3f);
    }
    glEnd();
}

static void scene_lines(int blend, int stipple)
{
    glClearColor(0.05f, 0.05f, 0.1f, blend ? 1.0f : 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    if (blend) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    glShadeModel(GL_SMOOTH);
    fan(35.0f, 35.0f, 4.0f, 30.0f, 24, 1.0f);
    fan(100.0f, 35.0f, 6.0f, 30.0f, 16, 2.5f);
    fan(35.0f, 90.0f, 3.0f, 25.0f, 12, 0.5f);
    fan(130.0f, 90.0f, 8.0f, 26.0f, 10, 6.0f);

    /* A strip, a loop, a stippled line. */
    glLineWidth(1.5f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 12; i++) {
        glColor3f(1.0f, 1.0f, (float)i / 12.0f);
        glVertex3f(62.0f + 4.3f * (float)i, 70.0f + 9.0f * sinf(0.9f * (float)i), 0.3f);
    }
    glEnd();
    glLineWidth(2.0f);
    glColor3f(0.3f, 1.0f, 0.4f);
    glBegin(GL_LINE_LOOP);
    glVertex3f(70.0f, 100.0f, 0.3f);
    glVertex3f(100.0f, 104.5f, 0.3f);
    glVertex3f(92.0f, 117.0f, 0.3f);
    glEnd();
    if (stipple) {
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(2, 0x3F3F);
        glColor3f(1.0f, 0.3f, 0.9f);
        for (int k = 0; k < 3; k++) {
            glLineWidth(1.0f + 1.5f * (float)k);
            glBegin(GL_LINES);
            glVertex3f(5.0f, 58.0f + 3.0f * (float)k, 0.3f);
            glVertex3f(155.0f, 60.0f + 5.0f * (float)k, 0.3f);
            glEnd();
        }
        glDisable(GL_LINE_STIPPLE);
    }

    /* A polygon outlined in GL_LINE mode is drawn as smooth lines too. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(1.0f);
    glColor3f(1.0f, 0.8f, 0.3f);
    glBegin(GL_TRIANGLES);
    glVertex3f(120.0f, 8.0f, 0.3f);
    glVertex3f(154.0f, 20.0f, 0.3f);
    glVertex3f(128.0f, 52.0f, 0.3f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Depth: lines in front of and behind a quad. */
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_LINE_SMOOTH);
    glColor4f(0.4f, 0.4f, 0.45f, 1.0f);
    glRectf(62.0f, 5.0f, 92.0f, 25.0f);
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3f(58.0f, 8.0f, 0.1f);
    glVertex3f(96.0f, 22.0f, 0.1f);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex3f(58.0f, 22.0f, -0.5f);
    glVertex3f(96.0f, 8.0f, -0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

static void scene_textured(void)
{
    static const unsigned char texels[8][4] = {
        {255, 64, 64, 255}, {64, 255, 64, 200}, {64, 64, 255, 150}, {255, 255, 64, 255},
        {255, 64, 255, 100}, {64, 255, 255, 255}, {255, 160, 64, 220}, {200, 200, 200, 180},
    };
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int k = 0; k < 3; k++) {
        glLineWidth(1.0f + 1.5f * (float)k);
        glBegin(GL_LINES);
        for (int i = 0; i < 10; i++) {
            const float a = 6.2831853f * ((float)i + 0.29f) / 10.0f;
            const float cx = 30.0f + 50.0f * (float)k, cy = 60.0f;
            glTexCoord2f(0.0f, 0.5f);
            glVertex2f(cx + 3.0f * cosf(a), cy + 3.0f * sinf(a));
            glTexCoord2f(1.0f, 0.5f);
            glVertex2f(cx + 24.0f * cosf(a), cy + 40.0f * sinf(a));
        }
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png lines|lines_alpha|lines_stipple|lines_textured\n",
                argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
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
    const char *which = argv[2];
    if (strcmp(which, "lines_textured") == 0)
        scene_textured();
    else
        scene_lines(strcmp(which, "lines_alpha") != 0, strcmp(which, "lines_stipple") == 0);
    glFinish();
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        fprintf(stderr, "GL error 0x%04x\n", error);
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status || error != GL_NO_ERROR ? 1 : 0;
}
