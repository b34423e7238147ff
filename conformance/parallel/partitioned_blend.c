/* Partitioned streams and blending (issue 15): every rank draws translucent rectangles
 * of its own that overlap the others' (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, alpha
 * 128), so the picture depends on the order in which the owner of a row applies them.
 * That order is the documented interleaving (docs/parallel.md, "Partitioned streams"):
 * a rank's primitives are cut into batches of pglBatchSize (one quad here) and batch k
 * of rank r comes at k * p + r. The program composes the expected picture in that order
 * with the 8-bit arithmetic of fragment/color_ops.h (each product a b rounded as
 * llvmpipe rounds it, the sum saturated) and compares byte for byte, in each of three
 * frames; run_compare.cmake requires the same bytes from run to run and under exchange
 * settings that change message timing, routing and transport.
 *
 *   partitioned_blend blend OUT    rank 0 writes the colour image to OUT */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 53, H = 41, ALPHA = 128 };

static int rank_quads(int r)
{
    return 3 + (r * 2) % 5;
}

/* Rectangle c of rank r: overlapping every other rank's near the middle. */
static par_rect blend_rect(int r, int c)
{
    par_rect q;
    q.x0 = (c * 7 + r * 5) % 29;
    q.y0 = (c * 5 + r * 11) % 23;
    q.x1 = q.x0 + 12 + (c + r) % 9;
    q.y1 = q.y0 + 10 + (c * 3 + r) % 7;
    q.z = 0.0f;
    par_palette(r * 16 + c + 1, q.rgb);
    return q;
}

static void draw_blend(void)
{
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    par_pixel_space(W, H);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_QUADS);
    for (int c = 0; c < rank_quads(par_rank); c++) {
        par_rect q = blend_rect(par_rank, c);
        glColor4ub(q.rgb[0], q.rgb[1], q.rgb[2], ALPHA);
        glVertex2i(q.x0, q.y0);
        glVertex2i(q.x1, q.y0);
        glVertex2i(q.x1, q.y1);
        glVertex2i(q.x0, q.y1);
    }
    glEnd();
    glDisable(GL_BLEND);
    glFinish();
}

static unsigned mul8(unsigned a, unsigned b)
{
    const unsigned t = a * b;
    return (t + (t >> 8) + 0x80u) >> 8;
}

/* The picture by the rule: batch k of rank r at k * p + r, one quad a batch. */
static void expect_blend(uint8_t *want)
{
    const uint8_t clear[4] = {51, 102, 153, 255};
    for (int i = 0; i < W * H; i++)
        memcpy(want + 4 * i, clear, 4);
    int most = 0;
    for (int r = 0; r < par_size; r++)
        most = rank_quads(r) > most ? rank_quads(r) : most;
    for (int k = 0; k < most; k++)
        for (int r = 0; r < par_size; r++) {
            if (k >= rank_quads(r))
                continue;
            const par_rect q = blend_rect(r, k);
            const uint8_t s[4] = {q.rgb[0], q.rgb[1], q.rgb[2], ALPHA};
            for (int y = q.y0; y < q.y1 && y < H; y++)
                for (int x = q.x0; x < q.x1 && x < W; x++) {
                    uint8_t *d = want + 4 * (y * W + x);
                    for (int ch = 0; ch < 4; ch++) {
                        unsigned v = mul8(s[ch], ALPHA) + mul8(d[ch], 255u - ALPHA);
                        d[ch] = (uint8_t)(v < 255u ? v : 255u);
                    }
                }
        }
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    if (argc != 3 || strcmp(argv[1], "blend") != 0) {
        fprintf(stderr, "usage: partitioned_blend blend OUT\n");
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    pglStreams(PGL_PARTITIONED);
    pglBatchSize(1);
    par_ctx c;
    par_ctx_open(&c, W, H);
    const size_t bytes = (size_t)W * H * 4;
    uint8_t *got = malloc(bytes), *want = malloc(bytes);
    expect_blend(want);
    for (int f = 0; f < 3; f++) {
        draw_blend();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, got);
        CHECK(glGetError() == GL_NO_ERROR, "a GL error in the frame");
        if (par_rank == 0)
            CHECK(memcmp(got, want, bytes) == 0,
                  "frame %d: the blended picture is not the interleaving rule's", f);
    }
    if (par_rank == 0) {
        FILE *out = fopen(argv[2], "wb");
        CHECK(out && fwrite(got, 1, bytes, out) == bytes, "cannot write %s", argv[2]);
        if (out)
            fclose(out);
    }
    free(got);
    free(want);
    par_ctx_close(&c);
    return par_finish();
}
