/* Partitioned streams with GLU quadrics (issue 16): a molecule viewer whose ranks each
 * draw their own atoms.
 *
 *   quadrics_partitioned split OUT
 *
 * Cell i of a 6 x 4 grid holds one lit "atom" (a sphere) and its "bond" (a cylinder),
 * drawn by rank i mod size with a quadric object of that rank's own, in a draw style,
 * normal mode, orientation and texture flag chosen from i; half the cells call display
 * lists the drawing rank compiled. No two cells overlap, so the picture cannot depend on
 * who drew what: it must equal (run_compare.cmake) a one-rank run drawing every cell, at
 * every rank count and exchange setting, byte for byte; a second frame with the cells
 * dealt to other ranks must give the same picture.
 *
 * Rank 0 writes the colour image to OUT. */
#include "par.h"

#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 96, H = 64, COLS = 6, ROWS = 4 };

static void lights(void)
{
    const GLfloat position[4] = { -0.5f, 0.7f, 1.0f, 0.0f };
    const GLfloat specular[4] = { 0.5f, 0.5f, 0.5f, 1.0f };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
}

static void draw_cell(int i)
{
    static const GLenum styles[] = { GLU_FILL, GLU_FILL, GLU_LINE, GLU_POINT };
    static const GLenum normals[] = { GLU_SMOOTH, GLU_FLAT, GLU_SMOOTH };
    GLUquadric *q = gluNewQuadric();
    CHECK(q != NULL, "a quadric");
    if (!q)
        return;
    const GLenum style = styles[i % 4];
    gluQuadricDrawStyle(q, style);
    /* GLU_FLAT is left out of points: there Mesa's GLU has no defined normals. */
    gluQuadricNormals(q, style == GLU_POINT ? GLU_SMOOTH : normals[(i / 4) % 3]);
    gluQuadricOrientation(q, i % 7 == 3 ? GLU_INSIDE : GLU_OUTSIDE);
    gluQuadricTexture(q, (GLboolean)(i % 5 == 1));

    uint8_t rgb[3];
    par_palette(i, rgb);
    const GLfloat diffuse[4] = { rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f, 1.0f };
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    /* GLU_FLAT fans start with the current normal, which each rank has of its own: set
     * it, so that a cell does not depend on which cell its rank drew before. */
    glNormal3f(0.0f, 0.0f, 1.0f);
    glLoadIdentity();
    glTranslatef(-5.0f + 2.0f * (float)(i % COLS), -3.0f + 2.0f * (float)(i / COLS), -12.0f);
    glRotatef(20.0f * (float)i, 0.3f, 1.0f, 0.2f);

    GLuint list = 0;
    if (i & 1) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
    }
    gluSphere(q, 0.55, 10 + i % 5, 6 + i % 4);
    gluCylinder(q, 0.2, 0.1, 0.9, 8, 2);
    if (list) {
        glEndList();
        glCallList(list);
        glDeleteLists(list, 1);
    }
    gluDeleteQuadric(q);
}

static void draw_frame(int frame)
{
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    lights();
    for (int i = 0; i < COLS * ROWS; i++)
        if ((i + frame) % par_size == par_rank)
            draw_cell(i);
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    if (argc != 3 || strcmp(argv[1], "split") != 0) {
        fprintf(stderr, "usage: quadrics_partitioned split OUT\n");
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    pglStreams(PGL_PARTITIONED);
    par_ctx c;
    par_ctx_open(&c, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.4, 0.4, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    const size_t bytes = (size_t)W * H * 4;
    uint8_t *first = malloc(bytes), *now = malloc(bytes);
    CHECK(first && now, "memory for two pictures");
    for (int f = 0; f < 2 && first && now; f++) {
        draw_frame(f);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, now);
        if (par_rank != 0)
            continue;
        if (f == 0)
            memcpy(first, now, bytes);
        else
            CHECK(memcmp(first, now, bytes) == 0,
                  "frame 1 differs from frame 0 (the same cells, drawn by other ranks)");
    }
    if (par_rank == 0 && first) {
        size_t lit = 0;
        for (size_t k = 0; k < bytes; k += 4)
            lit += first[k] != first[0] || first[k + 1] != first[1];
        CHECK(lit > (size_t)W * H / 10, "the picture is nearly blank (%zu pixels drawn)", lit);
        FILE *out = fopen(argv[2], "wb");
        CHECK(out && fwrite(first, 1, bytes, out) == bytes, "cannot write %s", argv[2]);
        if (out)
            fclose(out);
    }
    free(first);
    free(now);
    par_ctx_close(&c);
    return par_finish();
}
