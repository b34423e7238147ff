/* Out of memory at a frame end (GL 1.1 section 2.5: GL_OUT_OF_MEMORY, the command that
 * ran out has no effect), under real mpirun, with the test-only failing allocator
 * (src/exchange/fault.h): CMake sets PGL_TEST_FAIL_ALLOC so that one allocation site of
 * the library fails during frame 2, on one rank or on every rank.
 *
 *   par_oom oom RANK PHRASE   frame 2 must give GL_OUT_OF_MEMORY on every rank (once: the
 *                             next glGetError is GL_NO_ERROR), and pglLastMessage must say
 *                             "out of memory", name rank RANK (the lowest rank that ran
 *                             out) and contain PHRASE, on every rank;
 *   par_oom ok                frame 2 must render as if nothing had failed (a fallback).
 *
 * Every rank must come through: no abort, no exit, no rank waiting in a collective the
 * others skipped (the test has a timeout). Frame 1 draws the scene without a fault; its
 * image is kept. Frame 3 draws it again into a scribbled-over buffer and must give frame
 * 1's bytes: the failure left nothing behind. With one rank none of the sites exists
 * (there is nothing to agree on and no exchange), so every frame must simply render.
 *
 * Between frames 1 and 2 the last rank rebinds at another height and back, so that its
 * exchange is made anew while the others keep theirs: frame 2 then sets the
 * shared-memory exchange up again on every rank, giving back the segments and making the
 * private queues again (the shm_* sites). Frame 2 itself has more glClear calls than the
 * segment list held (the segment_list site), all of the background's colour, so its
 * picture is frame 1's. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 29, H = 19, CLEARS = 40 };

static par_rect rank_rect(int r)
{
    par_rect q = {1 + 3 * r, 2 + r, 5 + 3 * r, H - 2, {0, 0, 0}, 0.2f * (float)(r % 4) - 0.3f};
    par_palette(r + 5, q.rgb);
    return q;
}

static void draw_scene(int many_clears)
{
    par_pixel_space(W, H);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (many_clears) {
        glEnable(GL_SCISSOR_TEST);
        for (int i = 0; i < CLEARS; i++) {
            glScissor(i % W, 0, 1, H);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        glDisable(GL_SCISSOR_TEST);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    par_rect q = rank_rect(par_rank);
    par_draw_rect(&q);
    glFinish();
}

static int receives_image(void)
{
    return par_rank == 0; /* partitioned streams */
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    int expect_oom = argc > 1 && strcmp(argv[1], "oom") == 0;
    const int named = argc > 2 ? atoi(argv[2]) : 0;
    const char *phrase = argc > 3 ? argv[3] : "";
    if (!expect_oom && !(argc > 1 && strcmp(argv[1], "ok") == 0)) {
        CHECK(0, "usage: par_oom oom RANK PHRASE | par_oom ok");
        return par_finish();
    }
    if (par_size == 1 || named >= par_size)
        expect_oom = 0; /* the site is never reached */

    pglStreams(PGL_PARTITIONED);
    par_ctx ctx;
    par_ctx_open(&ctx, W, H);
    const size_t bytes = (size_t)W * H * 4;
    uint8_t *reference = malloc(bytes);
    uint8_t *other = calloc((size_t)W * (H + 3), 4);

    /* Frame 1: the scene, no fault. */
    draw_scene(0);
    GLenum e = glGetError();
    CHECK(e == GL_NO_ERROR, "frame 1 gave 0x%x", e);
    memcpy(reference, ctx.buf, bytes);
    if (receives_image()) {
        const uint8_t bg[4] = {64, 128, 191, 255};
        par_image want;
        par_image_init(&want, W, H, bg);
        float *dep = malloc((size_t)W * H * sizeof *dep);
        for (int i = 0; i < W * H; i++)
            dep[i] = 1.0f;
        for (int r = 0; r < par_size; r++) {
            par_rect s = rank_rect(r);
            par_image_rect(&want, dep, GL_LESS, &s);
        }
        par_same_image(ctx.buf, &want, "frame 1");
        free(dep);
        par_image_free(&want);
    }

    /* The last rank's exchange is made anew (collective rebinds, no frame pending). */
    if (par_size > 1) {
        const int last = par_rank == par_size - 1;
        OSMesaMakeCurrent(ctx.ctx, last ? other : ctx.buf, GL_UNSIGNED_BYTE, W,
                          last ? H + 3 : H);
        OSMesaMakeCurrent(ctx.ctx, ctx.buf, GL_UNSIGNED_BYTE, W, H);
    }

    /* Frame 2: the fault. */
    memset(ctx.buf, 0x5a, bytes);
    draw_scene(1);
    e = glGetError();
    const char *msg = pglLastMessage();
    if (expect_oom) {
        CHECK(e == GL_OUT_OF_MEMORY, "frame 2 gave 0x%x, not GL_OUT_OF_MEMORY", e);
        e = glGetError();
        CHECK(e == GL_NO_ERROR, "a second glGetError after frame 2 gave 0x%x", e);
        char who[32];
        snprintf(who, sizeof who, "rank %d ", named);
        CHECK(msg && strstr(msg, "out of memory") && strstr(msg, who) && strstr(msg, phrase),
              "the message does not say out of memory, \"%s\" and \"%s\": \"%s\"", who,
              phrase, msg ? msg : "(null)");
    } else {
        CHECK(e == GL_NO_ERROR, "frame 2 gave 0x%x", e);
        if (receives_image())
            CHECK(memcmp(ctx.buf, reference, bytes) == 0,
                  "frame 2 differs from frame 1 (the same picture)");
    }

    /* Frame 3: as frame 1, into a scribbled-over buffer. */
    memset(ctx.buf, 0xa5, bytes);
    draw_scene(0);
    e = glGetError();
    CHECK(e == GL_NO_ERROR, "frame 3 gave 0x%x", e);
    if (receives_image())
        CHECK(memcmp(ctx.buf, reference, bytes) == 0,
              "frame 3 differs from frame 1, drawn without the fault");

    free(other);
    free(reference);
    par_ctx_close(&ctx);
    return par_finish();
}
