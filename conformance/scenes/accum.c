/* Scenes: the accumulation buffer (GL 1.1 section 4.2.4), one idiom per argument.
 *
 *   blur         motion blur: a flat-shaded pinwheel drawn at eight positions along its
 *                path, each picture cleared, drawn under a depth test and added with
 *                GL_ACCUM 1/8 (the first with GL_LOAD), then returned, all in one frame.
 *   blur_frames  the same with a frame end (glFinish, glFlush, a glReadPixels) after
 *                every picture, so the buffer carries the sum from frame to frame, and
 *                the result returned in a frame of its own. Mesa 22 does not copy a
 *                frame whose only change is a RETURN into the application's buffer
 *                (docs/differences.md), so this picture is the one glReadPixels reads.
 *   jitter       antialiasing by jittered projections: the scene drawn eight times with
 *                sub-pixel offsets of the projection, averaged in the buffer.
 *   ops          every operation under scissor boxes and with negative values: a picture
 *                loaded; MULT by -1 in one box, ADD -0.3 in another, ACCUM of a second
 *                picture at -0.5 in a third, a scissored accumulation clear to
 *                negative values; returned at -1 in one box, 1.5 in another (clamped),
 *                and through a colour mask in a third.
 * Flat colours and edges of whole or half-integer coordinates, or the jittered edges of
 * the same rasterization rules: every pixel is fixed by GL 1.1's rules and Mesa's
 * accumulation arithmetic (probe.accum), so the threshold is strict. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120 };

static void projection(float dx, float dy)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(dx, W + dx, dy, H + dy, 0.0, -1.0); /* z = depth */
    glMatrixMode(GL_MODELVIEW);
}

/* A pinwheel of coloured blades around (cx, cy), turned by angle radians, at depth z. */
static void pinwheel(float cx, float cy, float r, float angle, float z)
{
    static const float colors[][3] = {
        {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.3f}, {0.3f, 0.4f, 1.0f},
        {1.0f, 0.9f, 0.2f}, {0.9f, 0.3f, 1.0f}, {0.2f, 0.9f, 0.9f},
    };
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; i++) {
        const float a = angle + 6.2831853f * (float)i / 6.0f;
        glColor3fv(colors[i]);
        glVertex3f(cx, cy, z);
        glVertex3f(cx + r * cosf(a), cy + r * sinf(a), z);
        glVertex3f(cx + 0.6f * r * cosf(a + 0.7f), cy + 0.6f * r * sinf(a + 0.7f), z);
    }
    glEnd();
}

/* One picture of the moving scene, at step k of n. */
static void picture(int k, int n)
{
    glClearColor(0.05f, 0.05f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const float t = (float)k / (float)n;
    glColor3f(0.5f, 0.5f, 0.5f);
    glRectf(0.0f, 50.0f, (float)W, 70.0f); /* a still bar, behind */
    pinwheel(40.0f + 70.0f * t, 60.0f, 32.0f, 1.2f * t, 0.5f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(20.0f + 100.0f * t, 10.0f, 34.0f + 100.0f * t, 24.0f); /* a moving square */
}

static void scene_blur(int frame_ends)
{
    enum { N = 8 };
    glEnable(GL_DEPTH_TEST);
    for (int k = 0; k < N; k++) {
        picture(k, N);
        glAccum(k == 0 ? GL_LOAD : GL_ACCUM, 1.0f / N);
        if (frame_ends) {
            if (k % 3 == 0) {
                glFinish();
            } else if (k % 3 == 1) {
                glFlush();
            } else {
                unsigned char px[4];
                glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            }
        }
    }
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT); /* RETURN overwrites every pixel */
    if (frame_ends)
        glFinish();
    glAccum(GL_RETURN, 1.0f);
}

static void scene_jitter(void)
{
    enum { N = 8 };
    static const float jitter[N][2] = {
        {0.0625f, 0.4375f}, {0.3125f, 0.6875f}, {0.5625f, 0.1875f}, {0.8125f, 0.9375f},
        {0.9375f, 0.5625f}, {0.6875f, 0.0625f}, {0.4375f, 0.8125f}, {0.1875f, 0.3125f},
    };
    glEnable(GL_DEPTH_TEST);
    for (int k = 0; k < N; k++) {
        projection(jitter[k][0] - 0.5f, jitter[k][1] - 0.5f);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        pinwheel(80.0f, 60.0f, 50.0f, 0.3f, 0.5f);
        glColor3f(1.0f, 1.0f, 1.0f);
        glBegin(GL_TRIANGLES);
        glVertex3f(5.0f, 5.0f, 0.2f);
        glVertex3f(150.0f, 20.0f, 0.2f);
        glVertex3f(20.0f, 30.0f, 0.2f);
        glEnd();
        glAccum(k == 0 ? GL_LOAD : GL_ACCUM, 1.0f / N);
    }
    glAccum(GL_RETURN, 1.0f);
}

static void scene_ops(void)
{
    picture(3, 8);
    glAccum(GL_LOAD, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 50, 40);
    glAccum(GL_MULT, -1.0f);
    glScissor(40, 70, 80, 40);
    glAccum(GL_ADD, -0.3f);
    glDisable(GL_SCISSOR_TEST);
    picture(6, 8);
    glEnable(GL_SCISSOR_TEST);
    glScissor(90, 5, 60, 60);
    glAccum(GL_ACCUM, -0.5f);
    glScissor(130, 80, 25, 35);
    glClearAccum(-0.25f, -0.75f, 0.5f, -1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 70, 60);
    glAccum(GL_RETURN, -1.0f);
    glScissor(80, 0, 80, 60);
    glAccum(GL_RETURN, 1.5f);
    glScissor(0, 60, 100, 60);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE);
    glAccum(GL_RETURN, -2.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glScissor(125, 75, 35, 45);
    glAccum(GL_RETURN, -1.0f);
    glDisable(GL_SCISSOR_TEST);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png blur|blur_frames|jitter|ops\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    projection(0.0f, 0.0f);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    const char *which = argv[2];
    if (strcmp(which, "blur") == 0)
        scene_blur(0);
    else if (strcmp(which, "blur_frames") == 0)
        scene_blur(1);
    else if (strcmp(which, "jitter") == 0)
        scene_jitter();
    else
        scene_ops();
    glFinish();
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        fprintf(stderr, "GL error 0x%04x\n", error);
    if (strcmp(which, "blur_frames") == 0)
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, buffer);
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status || error != GL_NO_ERROR ? 1 : 0;
}
