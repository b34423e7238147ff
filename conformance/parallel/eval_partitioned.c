/* Partitioned streams with evaluators (issue 16): every rank evaluates its own patches
 * and curves with maps of its own.
 *
 *   eval_partitioned split OUT
 *
 * Object i of the scene sits in cell i of a 6 x 4 grid of the window (no two overlap, so
 * the picture cannot depend on who drew what): a bicubic patch with a colour map by
 * glEvalMesh2 (filled, outlined or as points), or a rational curve by glEvalMesh1, its
 * control points made from i. One rank draws it, chosen differently in each of three
 * frames, and only that rank defines its maps (in frame 2 inside a display list that
 * the rank compiles, then redefines the maps before calling it), so the ranks' maps all
 * differ. The frames must agree with each other, and (run_compare.cmake) with a
 * one-rank run drawing everything, at every rank count and exchange setting, byte for
 * byte. Rank 0 writes the colour image followed by the depth image to OUT. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 96, H = 64, COLUMNS = 6, ROWS = 4, OBJECTS = COLUMNS * ROWS };

/* Object i's maps: its vertex map over its cell, its colour map. */
static void define_maps(int i)
{
    uint64_t s = 0x9E3779B97F4A7C15ull ^ (uint64_t)(i + 1) * 0x100000001B3ull;
    const float cw = (float)W / COLUMNS, ch = (float)H / ROWS;
    const float x0 = (float)(i % COLUMNS) * cw + 1.0f, y0 = (float)(i / COLUMNS) * ch + 1.0f;
    GLfloat patch[4][4][3];
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) {
            patch[a][b][0] = x0 + (cw - 2.0f) * (float)a / 3.0f + (float)(par_random(&s) % 5) * 0.4f - 0.8f;
            patch[a][b][1] = y0 + (ch - 2.0f) * (float)b / 3.0f + (float)(par_random(&s) % 5) * 0.4f - 0.8f;
            patch[a][b][2] = -0.5f + (float)(par_random(&s) % 100) / 100.0f;
        }
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    GLfloat colors[2][2][4];
    for (int k = 0; k < 4; k++) {
        uint8_t c[3];
        par_palette(i * 4 + k, c);
        for (int j = 0; j < 3; j++)
            colors[k / 2][k % 2][j] = (float)c[j] / 255.0f;
        colors[k / 2][k % 2][3] = 1.0f;
    }
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
    GLfloat curve[5][4];
    for (int k = 0; k < 5; k++) {
        const float w = 1.0f + (float)(par_random(&s) % 3) * 0.5f;
        curve[k][0] = (x0 + (cw - 2.0f) * (float)k / 4.0f) * w;
        curve[k][1] = (y0 + (float)(par_random(&s) % (unsigned)(ch - 2.0f))) * w;
        curve[k][2] = 0.0f;
        curve[k][3] = w;
    }
    glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 5, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
}

static void draw_object(int i)
{
    switch (i % 4) {
    case 0: glEvalMesh2(GL_FILL, 0, 8, 0, 6); break;
    case 1: glEvalMesh2(GL_LINE, 0, 8, 0, 6); break;
    case 2: glEvalMesh2(GL_POINT, 1, 7, 0, 6); break;
    default: glEvalMesh1(GL_LINE, 0, 20); break;
    }
}

static int owner(int i, int f)
{
    switch (f) {
    case 0: return i % par_size;
    case 1: return (i * par_size) / OBJECTS;
    default: return (i * 5 + 2) % par_size;
    }
}

static void draw_frame(int frame)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    par_pixel_space(W, H);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid2f(8, 0.0f, 1.0f, 6, 0.0f, 1.0f);
    glMapGrid1f(20, 0.0f, 1.0f);
    for (int i = 0; i < OBJECTS; i++) {
        if (owner(i, frame) != par_rank)
            continue;
        if (frame < 2) {
            define_maps(i);
            draw_object(i);
            continue;
        }
        /* The list holds the maps it was compiled with; the object drawn next with
         * another's maps current must still show its own. */
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        define_maps(i);
        draw_object(i);
        glEndList();
        define_maps((i + 1) % OBJECTS);
        glCallList(list);
        glDeleteLists(list, 1);
    }
    glFinish();
}

static void read_frame(uint8_t *color, GLuint *depth)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, color);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    CHECK(glGetError() == GL_NO_ERROR, "a GL error in the frame");
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    if (argc != 3 || strcmp(argv[1], "split") != 0) {
        fprintf(stderr, "usage: eval_partitioned split OUT\n");
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    pglStreams(PGL_PARTITIONED);
    par_ctx c;
    par_ctx_open(&c, W, H);
    const size_t cbytes = (size_t)W * H * 4, dbytes = (size_t)W * H * sizeof(GLuint);
    uint8_t *first = malloc(cbytes + dbytes), *now = malloc(cbytes + dbytes);
    for (int f = 0; f < 3; f++) {
        draw_frame(f);
        read_frame(now, (GLuint *)(void *)(now + cbytes));
        if (par_rank != 0)
            continue;
        if (f == 0)
            memcpy(first, now, cbytes + dbytes);
        else
            CHECK(memcmp(first, now, cbytes + dbytes) == 0,
                  "frame %d differs from frame 0 (same scene, other ranks evaluating)", f);
    }
    if (par_rank == 0) {
        int drawn = 0;
        for (size_t p = 0; p < cbytes; p += 4)
            drawn += first[p] > 40 || first[p + 1] > 40;
        CHECK(drawn > W * H / 8, "the picture is nearly blank (%d pixels drawn)", drawn);
        FILE *out = fopen(argv[2], "wb");
        CHECK(out && fwrite(first, 1, cbytes + dbytes, out) == cbytes + dbytes,
              "cannot write %s", argv[2]);
        if (out)
            fclose(out);
    }
    free(first);
    free(now);
    par_ctx_close(&c);
    return par_finish();
}
