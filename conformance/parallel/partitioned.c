/* Partitioned streams: each rank draws its own subset of a scene, with the same
 * cooperative state everywhere (docs/parallel.md, "Partitioned streams").
 *
 *   partitioned split OUT   a scene of rectangles, triangles, lines and points at distinct
 *                           depths; object i is drawn by one rank, chosen differently in
 *                           each of three frames. No two primitives tie in depth, so the
 *                           picture must not depend on who drew what: the frames must
 *                           agree with each other, and (checked by run_compare.cmake) with
 *                           a one-rank run drawing everything and with runs at other rank
 *                           counts and exchange settings.
 *   partitioned ties OUT    every rank draws overlapping rectangles at one and the same
 *                           depth. PGL's rule (src/frame/frame.c) cuts each rank's
 *                           primitives into batches (pglBatchSize, 2 quads here) numbered
 *                           through the rank's frame, and orders batch k of rank r as
 *                           k * p + r: the streams interleave round-robin, batch 0 of every
 *                           rank in rank order, then batch 1, and so on. The first pass
 *                           draws one rectangle per glBegin (a batch each), the second all
 *                           of a rank's rectangles in one glBegin (cut into batches).
 *                           Under GL_LESS the first in that order wins a tie, under
 *                           GL_LEQUAL the last. The picture is checked against that rule
 *                           here, and run_compare.cmake checks it is the same bytes run
 *                           after run.
 *
 * Rank 0 writes the colour image followed by the depth image (GL_UNSIGNED_INT) to OUT. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 61, H = 47, OBJECTS = 60 };

/* Object i of the scene: its kind picks the primitive, its depth is unique. */
static void draw_object(int i)
{
    uint64_t s = 0x9E3779B97F4A7C15ull ^ (uint64_t)(i + 1) * 0x100000001B3ull;
    for (int k = 0; k < 4; k++)
        par_random(&s);
    uint8_t rgb[3];
    par_palette(i, rgb);
    /* Depth levels 1/64 apart, shuffled by a step coprime with 64: never equal. */
    float z = -0.9f + 1.8f * (float)((i * 37) % 64) / 64.0f;
    int x0 = (int)(par_random(&s) % (W - 4)), y0 = (int)(par_random(&s) % (H - 4));
    int x1 = x0 + 3 + (int)(par_random(&s) % 25), y1 = y0 + 3 + (int)(par_random(&s) % 20);
    switch (i % 4) {
    case 0: {
        par_rect r = {x0, y0, x1, y1, {rgb[0], rgb[1], rgb[2]}, z};
        par_draw_rect(&r);
        break;
    }
    case 1:
        glShadeModel(GL_SMOOTH);
        glBegin(GL_TRIANGLES);
        glColor3ub(rgb[0], rgb[1], rgb[2]);
        glVertex3f((float)x0 + 0.3f, (float)y0 + 0.1f, -z);
        glColor3ub(rgb[2], rgb[0], rgb[1]);
        glVertex3f((float)x1 + 0.2f, (float)y0 + 2.7f, -z);
        glColor3ub(rgb[1], rgb[2], rgb[0]);
        glVertex3f((float)(x0 + x1) * 0.5f, (float)y1 + 0.4f, -z);
        glEnd();
        glShadeModel(GL_FLAT);
        break;
    case 2:
        glColor3ub(rgb[0], rgb[1], rgb[2]);
        glBegin(GL_LINE_STRIP);
        glVertex3f((float)x0 + 0.5f, (float)y0 + 0.5f, -z);
        glVertex3f((float)x1 + 0.5f, (float)y1 + 0.5f, -z);
        glVertex3f((float)x1 + 0.5f, (float)y0 + 0.5f, -z);
        glEnd();
        break;
    default:
        glColor3ub(rgb[0], rgb[1], rgb[2]);
        glPointSize(3.0f);
        glBegin(GL_POINTS);
        glVertex3f((float)x0 + 1.5f, (float)y0 + 1.5f, -z);
        glVertex3f((float)x1 - 0.5f, (float)y1 - 0.5f, -z);
        glEnd();
        glPointSize(1.0f);
        break;
    }
}

/* Which rank draws object i in frame f (every rank: one rank draws everything). */
static int owner(int i, int f)
{
    switch (f) {
    case 0: return i % par_size;                    /* round robin */
    case 1: return (i * par_size) / OBJECTS;        /* contiguous blocks */
    default: return (i * 7 + 3) % par_size;         /* scattered */
    }
}

/* The frame: two passes separated by a scissored depth clear and a change of depth
 * function, so that the exchange sees segments; cooperative calls are made by every
 * rank, drawing only by the owner. */
static void draw_split(int frame)
{
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClearDepth(1.0);
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    par_pixel_space(W, H);
    for (int i = 0; i < OBJECTS / 2; i++)
        if (owner(i, frame) == par_rank)
            draw_object(i);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 5, 30, 30);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glDepthFunc(GL_LEQUAL);
    for (int i = OBJECTS / 2; i < OBJECTS; i++)
        if (owner(i, frame) == par_rank)
            draw_object(i);
    glFinish();
}

/* Tie-breaking: rank r draws rank_quads(r) rectangles, all at depth 0, each shifted so
 * that at most pixels several of them overlap. */
static int rank_quads(int r)
{
    return par_size - r + 3;
}

/* Rectangle c of rank r in a pass. The second pass scatters smaller rectangles, so that
 * rectangles of one batch overlap those of other ranks' neighbouring batches where no
 * later rectangle covers them: a rule that ordered by command instead would show. */
static par_rect tie_rect(int r, int c, int x_base)
{
    par_rect q;
    if (x_base == 1) {
        q.x0 = x_base + 2 * c + r;
        q.y0 = 3 * r + c;
        q.x1 = q.x0 + 14;
        q.y1 = q.y0 + 20;
    } else {
        q.x0 = x_base + (c * 5 + r * 3) % 17;
        q.y0 = (c * 11 + r * 7) % 31;
        q.x1 = q.x0 + 10;
        q.y1 = q.y0 + 12;
    }
    q.z = 0.0f;
    par_palette(r * 16 + c + 1, q.rgb);
    return q;
}

static void draw_ties(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    par_pixel_space(W, H);
    glDepthFunc(GL_LESS);
    for (int c = 0; c < rank_quads(par_rank); c++) {
        par_rect q = tie_rect(par_rank, c, 1);
        par_draw_rect(&q);
    }
    glDepthFunc(GL_LEQUAL);
    glBegin(GL_QUADS);
    for (int c = 0; c < rank_quads(par_rank); c++) {
        par_rect q = tie_rect(par_rank, c, 31);
        glColor3ub(q.rgb[0], q.rgb[1], q.rgb[2]);
        glVertex3f((float)q.x0, (float)q.y0, -q.z);
        glVertex3f((float)q.x1, (float)q.y0, -q.z);
        glVertex3f((float)q.x1, (float)q.y1, -q.z);
        glVertex3f((float)q.x0, (float)q.y1, -q.z);
    }
    glEnd();
    glFinish();
}

enum { TIE_BATCH = 2 }; /* quads per batch in the ties test */

/* What the rule gives. Keys are (segment, k * p + r), k counting a rank's batches over
 * the whole frame: the first pass gives rank r batches 0 .. rank_quads(r) - 1, one per
 * rectangle; in the second (a segment of its own, opened by the change of depth
 * function) rectangle c is in batch rank_quads(r) + c / TIE_BATCH, so ranks that drew
 * fewer in the first pass come earlier in the second, and pairs of rectangles share a
 * key. */
typedef struct keyed {
    int pass;
    long key;
    par_rect q;
} keyed;

static int by_key(const void *a, const void *b)
{
    const keyed *x = a, *y = b;
    if (x->pass != y->pass)
        return x->pass - y->pass;
    return (x->key > y->key) - (x->key < y->key);
}

static void expect_ties(par_image *im)
{
    const uint8_t black[4] = {0, 0, 0, 255};
    par_image_init(im, W, H, black);
    float *dep = malloc(sizeof(float) * W * H);
    for (int i = 0; i < W * H; i++)
        dep[i] = 1.0f;
    keyed *all = malloc(sizeof *all * (size_t)(2 * par_size * (par_size + 3)));
    size_t n = 0;
    for (int r = 0; r < par_size; r++)
        for (int pass = 0; pass < 2; pass++)
            for (int c = 0; c < rank_quads(r); c++) {
                long batch = pass ? rank_quads(r) + c / TIE_BATCH : c;
                all[n].pass = pass;
                /* Within a batch, stream order: c breaks the tie of a shared key. */
                all[n].key = (batch * par_size + r) * 64 + c;
                all[n].q = tie_rect(r, c, pass ? 31 : 1);
                n++;
            }
    qsort(all, n, sizeof *all, by_key);
    for (size_t i = 0; i < n; i++)
        par_image_rect(im, dep, all[i].pass ? GL_LEQUAL : GL_LESS, &all[i].q);
    free(all);
    free(dep);
}

/* Colour, then depth, of the whole window; valid on rank 0. */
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
    if (argc != 3 || (strcmp(argv[1], "split") != 0 && strcmp(argv[1], "ties") != 0)) {
        fprintf(stderr, "usage: partitioned split|ties OUT\n");
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    const int ties = strcmp(argv[1], "ties") == 0;
    pglStreams(PGL_PARTITIONED);
    if (ties)
        pglBatchSize(TIE_BATCH);
    par_ctx c;
    par_ctx_open(&c, W, H);

    const size_t cbytes = (size_t)W * H * 4, dbytes = (size_t)W * H * sizeof(GLuint);
    uint8_t *first = malloc(cbytes + dbytes), *now = malloc(cbytes + dbytes);
    for (int f = 0; f < 3; f++) {
        if (ties)
            draw_ties();
        else
            draw_split(f);
        read_frame(now, (GLuint *)(void *)(now + cbytes));
        if (par_rank != 0)
            continue;
        if (f == 0)
            memcpy(first, now, cbytes + dbytes);
        else
            CHECK(memcmp(first, now, cbytes + dbytes) == 0,
                  "frame %d differs from frame 0 (same scene, other ranks drawing)", f);
    }
    if (par_rank == 0) {
        if (ties) {
            par_image want;
            expect_ties(&want);
            par_same_image(first, &want, "depth ties against the interleaving rule");
            par_image_free(&want);
        }
        /* The buffer the frame went to holds the same image as glReadPixels. */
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
