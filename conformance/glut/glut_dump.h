/* The GLUT test programs' one addition to a classic GLUT program: when the key 'p' asks
 * for it, the display callback saves the frame it just drew to $GLUT_TEST_DUMP (a PNG)
 * before swapping, and the program ends. The programs are otherwise built unchanged
 * against freeglut on Mesa and against PGL's GLUT, and the two pictures are compared.
 * Under mpirun every rank saves its own copy (path.rankK for rank K > 0), so that the
 * test can hold the ranks to the same bytes. A window without alpha reads alpha as 1
 * (GL 1.1 section 4.3.2), whatever the implementation stores. */
#ifndef GLUT_DUMP_H
#define GLUT_DUMP_H

#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

static int glut_dump_requested;

static void glut_dump_frame(void)
{
    const char *path = getenv("GLUT_TEST_DUMP");
    const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *pixels = malloc((size_t)w * (size_t)h * 4);
    if (!path || !pixels) {
        fprintf(stderr, "glut test: no GLUT_TEST_DUMP or no memory\n");
        exit(2);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    if (glutGet(GLUT_WINDOW_ALPHA_SIZE) == 0)
        for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
            pixels[4 * i + 3] = 255;
    int rc = scene_png_write_rgba(path, w, h, pixels, (size_t)w * 4, 1);
    free(pixels);
    exit(rc == 0 ? 0 : 2);
}

/* At the end of the display callback, before glutSwapBuffers. */
static void glut_dump_if_requested(void)
{
    if (glut_dump_requested)
        glut_dump_frame();
}

#endif
