/* Partitioned streams and the stencil buffer: the result of stencil operations depends
 * on the order in which fragments reach a pixel, and PGL's order is documented
 * (src/frame/frame.c): batch k of rank r is applied with key k * p + r, after every batch
 * with a smaller key.
 *
 *   stencil_order order OUT   every rank draws rectangles of its own at depths of its
 *                             own, one glRecti each (a batch each, pglBatchSize 1),
 *                             under GL_LESS with depth writes and a stencil operation
 *                             that counts the depth passes (GL_INCR on zpass, GL_KEEP on
 *                             zfail). How many of a pixel's fragments pass depends on
 *                             their order. The stencil buffer read back must be what the
 *                             rule gives, computed here in that order, in each of three
 *                             frames; run_compare.cmake checks it is the same bytes run
 *                             after run, whatever the exchange settings.
 * The stencil state is the same on every rank, as partitioned streams require of
 * cooperative state.
 *
 * Rank 0 writes the stencil values (GL_UNSIGNED_BYTE, row 0 first) to OUT. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 53, H = 41, QUADS = 12 };

/* Rectangle c of rank r: [q0, q2) x [q1, q3), at depth level *level of 64 (distinct
 * for every rectangle of a run up to 5 ranks). */
static void quad_of(int r, int c, int q[4], int *level)
{
    uint64_t s = 0xD1B54A32D192ED03ull ^ (uint64_t)(r * 64 + c + 1) * 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < 3; k++)
        par_random(&s);
    q[0] = (int)(par_random(&s) % (W - 8));
    q[1] = (int)(par_random(&s) % (H - 8));
    q[2] = q[0] + 8 + (int)(par_random(&s) % 24);
    q[3] = q[1] + 8 + (int)(par_random(&s) % 20);
    if (q[2] > W)
        q[2] = W;
    if (q[3] > H)
        q[3] = H;
    *level = ((r * QUADS + c) * 37) % 64;
}

static float depth_z(int level)
{
    return -0.9f + 1.8f * (float)level / 64.0f;
}

static void draw(void)
{
    par_pixel_space(W, H);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (int c = 0; c < QUADS; c++) {
        int q[4], level;
        quad_of(par_rank, c, q, &level);
        par_rect r = {q[0], q[1], q[2], q[3], {255, 255, 255}, depth_z(level)};
        par_draw_rect(&r);
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glFinish();
}

/* The rule: rectangle c of rank r has key c * p + r; in key order, a fragment nearer
 * than the pixel's depth passes, writes its depth and adds one. */
static void expect(uint8_t *want)
{
    int *depth = malloc(sizeof(int) * W * H);
    for (int i = 0; i < W * H; i++) {
        depth[i] = 64;
        want[i] = 0;
    }
    for (int c = 0; c < QUADS; c++)
        for (int r = 0; r < par_size; r++) {
            int q[4], level;
            quad_of(r, c, q, &level);
            for (int y = q[1]; y < q[3]; y++)
                for (int x = q[0]; x < q[2]; x++)
                    if (level < depth[y * W + x]) {
                        depth[y * W + x] = level;
                        want[y * W + x]++;
                    }
        }
    free(depth);
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    if (argc != 3 || strcmp(argv[1], "order") != 0) {
        fprintf(stderr, "usage: stencil_order order OUT\n");
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    pglStreams(PGL_PARTITIONED);
    pglBatchSize(1);
    par_ctx c;
    par_ctx_open(&c, W, H);
    uint8_t first[W * H], now[W * H], want[W * H];
    for (int f = 0; f < 3; f++) {
        draw();
        memset(now, 0xEE, sizeof now);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, now);
        CHECK(glGetError() == GL_NO_ERROR, "a GL error in frame %d", f);
        if (par_rank != 0)
            continue;
        if (f == 0)
            memcpy(first, now, sizeof now);
        else
            CHECK(memcmp(first, now, sizeof now) == 0, "frame %d differs from frame 0", f);
    }
    if (par_rank == 0) {
        expect(want);
        int wrong = 0, counted_twice = 0;
        for (int i = 0; i < W * H; i++) {
            wrong += first[i] != want[i];
            counted_twice += want[i] >= 2;
        }
        CHECK(wrong == 0, "%d stencil values differ from the ordering rule", wrong);
        /* The test means something only where a later fragment passed again. */
        CHECK(counted_twice > W * H / 20, "only %d pixels passed twice", counted_twice);
        FILE *out = fopen(argv[2], "wb");
        CHECK(out && fwrite(first, 1, sizeof first, out) == sizeof first, "cannot write %s",
              argv[2]);
        if (out)
            fclose(out);
    }
    par_ctx_close(&c);
    return par_finish();
}
