/* Partitioned streams with textures (issue 14, "Parallel"): every rank textures its
 * own primitives with texture objects of its own.
 *
 *   textures_partitioned split OUT
 *
 * Object i of the scene is a textured quad or triangle at a depth of its own, drawn by
 * one rank (chosen differently in each of three frames). Its texture is image i (a
 * small image made from i, 1D or 2D, NEAREST or LINEAR, REPEAT or CLAMP, MODULATE or
 * REPLACE or DECAL), which only the rank drawing it creates, under a name that depends
 * on the rank and the frame, so that ranks bind different objects with different
 * images and no rank has the others' textures. Within a frame an object's texture is
 * also changed after its first draw and drawn again elsewhere (texturing happens at the
 * rasterizing rank: the change must reach only the second draw). No two primitives tie
 * in depth, so the picture cannot depend on who drew what: the frames must agree with
 * each other here, and (run_compare.cmake) with a one-rank run drawing everything with
 * the same textures, at every rank count and exchange setting, byte for byte.
 *
 * Rank 0 writes the colour image followed by the depth image (GL_UNSIGNED_INT) to OUT. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 67, H = 53, OBJECTS = 40 };

static uint64_t object_seed(int i)
{
    uint64_t s = 0x243F6A8885A308D3ull ^ (uint64_t)(i + 1) * 0x100000001B3ull;
    for (int k = 0; k < 4; k++)
        par_random(&s);
    return s;
}

/* Image i (variant v: 0 before the in-frame change, 1 after), size x size RGBA. */
static void make_image(int i, int v, int size, uint8_t *px)
{
    uint8_t a[3], b[3];
    par_palette(2 * i + v, a);
    par_palette(2 * i + v + 17, b);
    for (int t = 0; t < size; t++)
        for (int s = 0; s < size; s++) {
            const uint8_t *c = ((s + t + v) & 1) ? a : b;
            uint8_t *p = px + (t * size + s) * 4;
            p[0] = c[0];
            p[1] = (uint8_t)(c[1] ^ (uint8_t)(s * 16));
            p[2] = (uint8_t)(c[2] ^ (uint8_t)(t * 8));
            p[3] = (uint8_t)(128 + 127 * ((s * t) & 1));
        }
}

/* Creates object i's texture under name and leaves it bound and enabled. */
static GLenum make_texture(int i, GLuint name, int v)
{
    uint64_t s = object_seed(i);
    GLenum target = (par_random(&s) % 4) == 0 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    int size = 2 << (par_random(&s) % 3);
    uint8_t px[8 * 8 * 4];
    make_image(i, v, size, px);
    glBindTexture(target, name);
    if (target == GL_TEXTURE_1D)
        glTexImage1D(target, 0, GL_RGBA, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    else
        glTexImage2D(target, 0, (par_random(&s) & 1) ? GL_RGB : GL_RGBA, size, size, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, px);
    GLint filter = (par_random(&s) & 1) ? GL_LINEAR : GL_NEAREST;
    GLint wrap = (par_random(&s) & 1) ? GL_CLAMP : GL_REPEAT;
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap);
    static const GLint modes[3] = {GL_MODULATE, GL_REPLACE, GL_DECAL};
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[par_random(&s) % 3]);
    glDisable(target == GL_TEXTURE_1D ? GL_TEXTURE_2D : GL_TEXTURE_1D);
    glEnable(target);
    return target;
}

/* Object i's primitive, shifted by dx: a quad or a triangle with texture coordinates
 * beyond [0, 1], smooth colours, at its own depth (levels 1/64 apart, shuffled). */
static void draw_shape(int i, int dx)
{
    uint64_t s = object_seed(i) ^ 0x5555;
    for (int k = 0; k < 3; k++)
        par_random(&s);
    float z = -0.9f + 1.8f * (float)((i * 37) % 64) / 64.0f;
    float x0 = (float)(par_random(&s) % (W / 2 - 4)) + (float)dx + 0.3f;
    float y0 = (float)(par_random(&s) % (H - 6)) + 0.2f;
    float x1 = x0 + 4.0f + (float)(par_random(&s) % 14), y1 = y0 + 4.0f + (float)(par_random(&s) % 16);
    uint8_t c[3];
    par_palette(i + 5, c);
    glShadeModel(GL_SMOOTH);
    if (i % 3 == 0) {
        glBegin(GL_TRIANGLES);
        glColor3ub(c[0], c[1], c[2]);
        glTexCoord2f(-0.3f, -0.2f);
        glVertex3f(x0, y0, -z);
        glColor3ub(c[2], c[0], c[1]);
        glTexCoord2f(1.6f, 0.1f);
        glVertex3f(x1, y0 + 1.7f, -z);
        glColor3ub(255, 255, 255);
        glTexCoord2f(0.5f, 1.4f);
        glVertex3f((x0 + x1) * 0.5f, y1, -z);
        glEnd();
    } else {
        glBegin(GL_QUADS);
        glColor3ub(c[0], c[1], c[2]);
        glTexCoord2f(0.0f, 0.0f);
        glVertex3f(x0, y0, -z);
        glTexCoord2f(1.25f, 0.0f);
        glVertex3f(x1, y0, -z);
        glColor3ub(255, 255, 255);
        glTexCoord2f(1.25f, 1.0f);
        glVertex3f(x1, y1, -z);
        glTexCoord2f(0.0f, 1.0f);
        glVertex3f(x0, y1, -z);
        glEnd();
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
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    par_pixel_space(W, H);
    GLuint names[OBJECTS];
    int count = 0;
    for (int i = 0; i < OBJECTS; i++) {
        if (owner(i, frame) != par_rank)
            continue;
        /* Names differ between ranks and frames; a one-rank run uses yet others. */
        GLuint name = (GLuint)(1000 * (par_rank + 1) + 100 * frame + i + 1);
        make_texture(i, name, 0);
        draw_shape(i, 0);
        /* The same object's texture re-specified, drawn again on the right half. */
        make_texture(i, name, 1);
        draw_shape(i, W / 2);
        names[count++] = name;
    }
    glDeleteTextures(count, names);
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_2D);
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
        fprintf(stderr, "usage: textures_partitioned split OUT\n");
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
                  "frame %d differs from frame 0 (same scene, other ranks texturing)", f);
    }
    if (par_rank == 0) {
        /* Textured at all: the two halves differ (the second draws have other texels). */
        CHECK(memcmp(first, first + 4, 4) != 0 || memcmp(first, first + cbytes / 2, 4) != 0,
              "the picture is blank");
        CHECK(memcmp(c.buf, first, cbytes) == 0, "the OSMesa buffer differs from glReadPixels");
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
