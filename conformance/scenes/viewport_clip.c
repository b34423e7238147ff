/* Scene: viewports, depth range and clipping.
 *
 *   viewport_clip viewport  four sub-rectangle viewports, one partly outside the window,
 *                           each with its own glDepthRange; a depth-tested quad pair
 *                           shows how window z was mapped (GL 1.1 section 2.10.1)
 *   viewport_clip planes    user clip planes (glClipPlane, section 2.11) in eye space,
 *                           one and several at once, with the modelview at the time of
 *                           the call transforming the plane
 *   viewport_clip near      a perspective view where quads and a fan cross the near
 *                           plane and reach behind the eye, which clipping must cut
 *                           off before the division by w (section 2.11)
 * Flat shading, so a clipped primitive keeps its provoking vertex's colour.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 128, H = 96 };

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

static void viewport_scene(void)
{
    static const int vp[4][4] = { { 0, 0, 64, 48 }, { 70, 4, 40, 30 }, { 8, 52, 50, 40 },
                                  { 90, 60, 64, 64 } };
    static const double range[4][2] = { { 0.0, 1.0 }, { 0.5, 1.0 }, { 0.0, 0.25 }, { 1.0, 0.0 } };
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 4; i++) {
        glViewport(vp[i][0], vp[i][1], vp[i][2], vp[i][3]);
        glDepthRange(range[i][0], range[i][1]);
        glColor3f(0.3f, 0.3f + 0.2f * i, 1.0f);
        quad(-0.9f, -0.9f, 0.9f, 0.9f, 0.1f);
        glColor3f(1.0f, 0.4f, 0.2f); /* nearer in a normal range, farther in the reversed one */
        quad(-0.5f, -0.5f, 0.5f, 0.5f, -0.2f);
    }
    /* Full window, depth 0.4 across: what each viewport's range left behind shows. */
    glViewport(0, 0, W, H);
    glDepthRange(0.0, 1.0);
    glColor3f(0.8f, 0.8f, 0.8f);
    quad(-1.0f, -0.05f, 1.0f, 0.05f, 0.2f);
}

static void planes_scene(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, W, 0.0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* One plane, keep x + y <= 70 (the plane keeps points where a x + b y + c z + d >= 0). */
    GLdouble diagonal[4] = { -1.0, -1.0, 0.0, 70.25 };
    glClipPlane(GL_CLIP_PLANE0, diagonal);
    glEnable(GL_CLIP_PLANE0);
    glColor3f(1.0f, 0.5f, 0.2f);
    quad(2.0f, 2.0f, 60.0f, 60.0f, 0.0f);
    glDisable(GL_CLIP_PLANE0);

    /* Two planes given under a translation: the plane moves with the modelview in force
     * when glClipPlane is called, not when drawing. */
    glPushMatrix();
    glTranslatef(96.0f, 48.0f, 0.0f);
    GLdouble right[4] = { 1.0, 0.0, 0.0, 0.25 };  /* x >= -0.25 around the centre */
    GLdouble below[4] = { 0.0, -1.0, 0.0, 20.25 }; /* y <= 20.25 */
    glClipPlane(GL_CLIP_PLANE1, right);
    glClipPlane(GL_CLIP_PLANE2, below);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE2);
    glColor3f(0.2f, 0.8f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(66.25f, 4.25f);
    glVertex2f(126.25f, 30.25f);
    glVertex2f(80.25f, 92.25f);
    glEnd();
    /* Lines and points are clipped too. */
    glColor3f(1.0f, 1.0f, 0.2f);
    glBegin(GL_LINES);
    glVertex2f(70.5f, 60.5f);
    glVertex2f(126.5f, 80.5f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 8; i++)
        glVertex2f(84.5f + 6 * i, 64.5f);
    glEnd();
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE2);

    /* All six planes together, boxing a region. */
    static const GLdouble box[6][4] = { { 1, 0, 0, -10.25 }, { -1, 0, 0, 50.25 },
                                        { 0, 1, 0, -66.25 }, { 0, -1, 0, 90.25 },
                                        { 1, 1, 0, -80.25 }, { 0, 0, 1, 1 } };
    for (int i = 0; i < 6; i++) {
        glClipPlane(GL_CLIP_PLANE0 + i, box[i]);
        glEnable(GL_CLIP_PLANE0 + i);
    }
    glColor3f(0.6f, 1.0f, 0.4f);
    quad(0.0f, 62.0f, 60.0f, 96.0f, 0.0f);
    for (int i = 0; i < 6; i++)
        glDisable(GL_CLIP_PLANE0 + i);
}

static void near_scene(void)
{
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(70.0, (double)W / H, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* A floor running from far in front to well behind the eye (eye z > 0). */
    glColor3f(0.3f, 0.3f, 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(-3.0f, -1.0f, 5.0f);
    glVertex3f(3.0f, -1.0f, 5.0f);
    glVertex3f(3.0f, -1.0f, -30.0f);
    glVertex3f(-3.0f, -1.0f, -30.0f);
    glEnd();
    /* A wall slanting through the near plane. */
    glColor3f(1.0f, 0.5f, 0.2f);
    glBegin(GL_QUADS);
    glVertex3f(0.5f, -1.0f, -0.2f);
    glVertex3f(2.5f, -1.0f, -8.0f);
    glVertex3f(2.5f, 1.5f, -8.0f);
    glVertex3f(0.5f, 1.5f, -0.2f);
    glEnd();
    /* A fan whose centre is behind the eye: only its far part may show. */
    glColor3f(0.2f, 1.0f, 0.4f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(-1.0f, 0.5f, 2.0f);
    glVertex3f(-2.0f, -0.5f, -6.0f);
    glVertex3f(-0.5f, 0.0f, -6.0f);
    glVertex3f(-1.0f, 1.5f, -6.0f);
    glEnd();
    /* A line from behind the eye into the scene. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex3f(0.2f, 0.3f, 3.0f);
    glVertex3f(0.0f, 0.0f, -10.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png viewport|planes|near\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!strcmp(argv[2], "viewport"))
        viewport_scene();
    else if (!strcmp(argv[2], "planes"))
        planes_scene();
    else if (!strcmp(argv[2], "near"))
        near_scene();
    else
        return 2;
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
