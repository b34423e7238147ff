/* Partitioned streams with bitmaps and pixel rectangles (issue 16): every rank draws
 * its own glBitmap glyphs and glDrawPixels images (colour with zoom and transfer, depth
 * and stencil images), then all ranks make one glCopyPixels (collective: rank 0 draws
 * it, once).
 *
 *   pixels_partitioned split OUT
 *
 * Object i is drawn by one rank, chosen differently in each of three frames, at a depth
 * of its own (depth test LESS, no ties), so the picture cannot depend on who drew what:
 * the frames must agree with each other here, and (run_compare.cmake) with a one-rank
 * run drawing everything, at every rank count and exchange setting, byte for byte.
 *
 * Rank 0 writes the colour image, then the depth image (GL_UNSIGNED_INT), then the
 * stencil image to OUT. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 71, H = 57, OBJECTS = 36, IW = 9, IH = 7 };

static int owner(int i, int f)
{
    switch (f) {
    case 0: return i % par_size;
    case 1: return (i * par_size) / OBJECTS;
    default: return (i * 5 + 2) % par_size;
    }
}

static void draw_object(int i)
{
    uint64_t s = 0x9E3779B97F4A7C15ull ^ (uint64_t)(i + 1) * 0x100000001B3ull;
    for (int k = 0; k < 3; k++)
        par_random(&s);
    const float x = (float)(par_random(&s) % (W - 12)), y = (float)(par_random(&s) % (H - 10));
    const float z = -0.95f + 1.9f * (float)i / (float)OBJECTS;
    uint8_t c[3];
    par_palette(i + 3, c);
    glColor3ub(c[0], c[1], c[2]);
    glRasterPos3f(x, y, z);
    switch (i % 4) {
    case 0: {
        GLubyte bits[IH * 2];
        for (int k = 0; k < IH * 2; k++)
            bits[k] = (GLubyte)par_random(&s);
        glBitmap(IW, IH, 0.0f, 0.0f, 3.0f, 1.0f, bits);
        glBitmap(IW, IH, 0.0f, 0.0f, 0.0f, 0.0f, bits); /* moved by the first */
        break;
    }
    case 1: case 2: {
        GLubyte px[IW * IH * 4];
        for (int k = 0; k < IW * IH * 4; k++)
            px[k] = (GLubyte)par_random(&s);
        if (i % 4 == 2) {
            glPixelZoom(1.5f, -2.0f);
            glPixelTransferf(GL_RED_SCALE, 0.5f);
        }
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, px);
        memset(px, 0, sizeof px); /* after the call: must not show */
        glPixelZoom(1.0f, 1.0f);
        glPixelTransferf(GL_RED_SCALE, 1.0f);
        break;
    }
    default: {
        GLfloat d[IW * IH];
        GLubyte st[IW * IH];
        for (int k = 0; k < IW * IH; k++) {
            d[k] = (1.0f - z) * 0.5f + (float)(k % 5) * 1e-3f; /* near its window z */
            st[k] = 0x5A; /* one value: overlapping images agree in any order */
        }
        glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, d);
        glRasterPos3f(x + 2.0f, y + 2.0f, z);
        glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
        break;
    }
    }
}

static void draw_frame(int frame)
{
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    par_pixel_space(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* the images' rows are tightly packed */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < OBJECTS; i++)
        if (owner(i, frame) == par_rank)
            draw_object(i);
    /* Every rank: a copy of the lower left corner to the upper right, drawn once. */
    glDisable(GL_DEPTH_TEST);
    glRasterPos2i(W - 20, H - 16);
    glCopyPixels(0, 0, 20, 16, GL_COLOR);
    glFinish();
}

static void read_frame(uint8_t *color, GLuint *depth, uint8_t *stencil)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, color);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    CHECK(glGetError() == GL_NO_ERROR, "a GL error in the frame");
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    if (argc != 3 || strcmp(argv[1], "split") != 0) {
        fprintf(stderr, "usage: pixels_partitioned split OUT\n");
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    pglStreams(PGL_PARTITIONED);
    par_ctx c;
    par_ctx_open(&c, W, H);
    const size_t cbytes = (size_t)W * H * 4, dbytes = (size_t)W * H * sizeof(GLuint);
    const size_t sbytes = (size_t)W * H, all = cbytes + dbytes + sbytes;
    uint8_t *first = malloc(all), *now = malloc(all);
    for (int f = 0; f < 3; f++) {
        draw_frame(f);
        read_frame(now, (GLuint *)(void *)(now + cbytes), now + cbytes + dbytes);
        if (par_rank != 0)
            continue;
        if (f == 0) {
            memcpy(first, now, all);
        } else if (memcmp(first, now, all) != 0) {
            size_t k = 0;
            while (first[k] == now[k])
                k++;
            CHECK(0, "frame %d differs from frame 0 (same scene, other ranks drawing) first "
                  "at byte %zu of %zu (%s)", f, k, all,
                  k < cbytes ? "colour" : k < cbytes + dbytes ? "depth" : "stencil");
        }
    }
    if (par_rank == 0) {
        int drawn = 0;
        for (size_t k = 0; k < sbytes; k++)
            drawn |= first[cbytes + dbytes + k] != 0;
        CHECK(drawn, "no stencil image was drawn");
        FILE *out = fopen(argv[2], "wb");
        CHECK(out && fwrite(first, 1, all, out) == all, "cannot write %s", argv[2]);
        if (out)
            fclose(out);
    }
    free(first);
    free(now);
    par_ctx_close(&c);
    return par_finish();
}
