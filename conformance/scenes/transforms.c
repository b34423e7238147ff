/* Scene: the matrix stack and projections.
 *
 *   transforms stack        glPushMatrix/glPopMatrix, glRotate/glTranslate/glScale,
 *                           glLoadMatrix and glMultMatrix (column-major, GL 1.1 section
 *                           2.10.2), on both the modelview and projection stacks
 *   transforms perspective  glFrustum, gluPerspective and gluLookAt with depth testing:
 *                           interpenetrating quads in a perspective view
 *   transforms ortho        glOrtho with a non-symmetric volume and gluOrtho2D
 * Flat shading everywhere, so only coverage and depth are compared.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 128, H = 128 };

/* A unit square centred on the origin in the z = 0 plane. */
static void square(float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0.5f, 0.5f);
    glVertex2f(-0.5f, 0.5f);
    glEnd();
}

static void stack_scene(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* A little hierarchy: each child is placed relative to its parent. */
    glPushMatrix();
    glTranslatef(-2.0f, 2.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.5f, 1.0f, 1.0f);
    square(1.0f, 0.3f, 0.3f);
    glPushMatrix();
    glTranslatef(1.0f, 0.0f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    square(1.0f, 1.0f, 0.3f);
    glPopMatrix();
    glTranslatef(0.0f, -1.0f, 0.0f); /* after the pop: relative to the red square */
    glScaled(0.5, 0.5, 1.0);
    square(0.3f, 1.0f, 0.3f);
    glPopMatrix();

    /* glLoadMatrix with a shear, then glMultMatrix with a translation. */
    static const GLfloat shear[16] = { 1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, 2, 2, 0, 1 };
    static const GLdouble shift[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -4, 0, 1 };
    glPushMatrix();
    glLoadMatrixf(shear);
    square(0.3f, 0.6f, 1.0f);
    glMultMatrixd(shift);
    square(1.0f, 0.3f, 1.0f);
    glPopMatrix();

    /* Rotation about an arbitrary axis, in doubles. */
    glPushMatrix();
    glTranslated(-2.0, -2.0, 0.0);
    glRotated(50.0, 1.0, 1.0, 1.0);
    glScalef(2.0f, 2.0f, 2.0f);
    square(0.3f, 1.0f, 1.0f);
    glPopMatrix();

    /* The projection stack: a zoomed copy inside a push/pop of GL_PROJECTION. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(5.0f, -5.0f, 0.0f);
    square(1.0f, 1.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(3.0f, 3.0f, 0.0f);
    square(0.6f, 0.6f, 0.6f); /* drawn with the restored projection */
}

static void perspective_scene(void)
{
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* left half of the window: glFrustum; right half: gluPerspective, same camera */
    for (int half = 0; half < 2; half++) {
        glViewport(half * W / 2, 0, W / 2, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (half == 0)
            glFrustum(-0.5, 0.5, -1.0, 1.0, 1.0, 20.0);
        else
            gluPerspective(60.0, 0.5, 1.5, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(2.0, 3.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        /* two quads that cut through each other, and a floor */
        square(1.0f, 0.3f, 0.3f);
        glPushMatrix();
        glRotatef(70.0f, 0.0f, 1.0f, 0.0f);
        glScalef(1.5f, 0.7f, 1.0f);
        square(0.3f, 1.0f, 0.3f);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(0.0f, -1.0f, 0.0f);
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
        glScalef(4.0f, 4.0f, 1.0f);
        square(0.3f, 0.3f, 1.0f);
        glPopMatrix();
    }
}

static void ortho_scene(void)
{
    glViewport(0, 0, W / 2, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 3.0, -2.0, 6.0, 2.0, -2.0); /* non-symmetric, z reversed */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    square(1.0f, 0.5f, 0.0f);
    glTranslatef(1.0f, 3.0f, 0.0f);
    glScalef(2.0f, 3.0f, 1.0f);
    square(0.0f, 0.5f, 1.0f);

    glViewport(W / 2, 0, W / 2, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 64.0, 0.0, 128.0); /* one unit per pixel */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(32.25f, 64.25f, 0.0f);
    glScalef(40.0f, 100.0f, 1.0f);
    square(0.8f, 0.8f, 0.2f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png stack|perspective|ortho\n", argv[0]);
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
    if (!strcmp(argv[2], "stack"))
        stack_scene();
    else if (!strcmp(argv[2], "perspective"))
        perspective_scene();
    else if (!strcmp(argv[2], "ortho"))
        ortho_scene();
    else
        return 2;
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
