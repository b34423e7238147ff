/* OSMesaMakeCurrent ends a pending frame on every rank together, also when only some
 * ranks have drawn in it (partitioned streams: rank 0 draws, the others have nothing):
 * what was drawn for the old buffer goes into the old buffer, and no rank is left
 * waiting in a frame end the others never make.
 *
 *   rebind     every rank binds a second buffer: rank 0's first buffer holds its
 *              rectangle, and the frame drawn next lands in the second buffer.
 *   release    every rank releases the context (OSMesaMakeCurrent(NULL, NULL, ...)) and
 *              makes it current again on the same buffer.
 * Without glClear: a frame that clears has a command on every rank anyway. */
#include "par.h"

#include <stdlib.h>
#include <string.h>

enum { W = 19, H = 13 };

static const uint8_t black[4] = {0, 0, 0, 255};

static void clear_frame(void)
{
    par_pixel_space(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
}

static void check_rect(const uint8_t *buf, const par_rect *r, const char *what)
{
    if (par_rank != 0)
        return;
    par_image want;
    par_image_init(&want, W, H, black);
    if (r)
        par_image_rect(&want, NULL, GL_LESS, r);
    par_same_image(buf, &want, what);
    par_image_free(&want);
}

static void run(const char *mode, par_ctx *ctx, uint8_t *second)
{
    clear_frame();
    par_rect a = {2, 3, 9, 10, {0, 0, 0}, 0.0f};
    par_palette(1, a.rgb);
    if (par_rank == 0) /* the others record nothing in this frame */
        par_draw_rect(&a);
    uint8_t *next = ctx->buf;
    if (strcmp(mode, "rebind") == 0) {
        memset(second, 0, (size_t)W * H * 4);
        CHECK(OSMesaMakeCurrent(ctx->ctx, second, GL_UNSIGNED_BYTE, W, H), "rebind failed");
        next = second;
    } else {
        CHECK(OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0), "release failed");
        CHECK(OSMesaMakeCurrent(ctx->ctx, ctx->buf, GL_UNSIGNED_BYTE, W, H), "bind failed");
    }
    check_rect(ctx->buf, &a, strcmp(mode, "rebind") == 0 ? "rebind: the old buffer"
                                                          : "release: the buffer");
    /* The next frame, drawn by every rank, lands in the buffer bound now. */
    clear_frame();
    par_rect b = {5, 1, 14, 6, {0, 0, 0}, 0.0f};
    par_palette(2, b.rgb);
    if (par_rank == par_size - 1)
        par_draw_rect(&b);
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR, "%s: a GL error", mode);
    check_rect(next, &b, strcmp(mode, "rebind") == 0 ? "rebind: the new buffer"
                                                      : "release: the next frame");
    if (next != ctx->buf)
        OSMesaMakeCurrent(ctx->ctx, ctx->buf, GL_UNSIGNED_BYTE, W, H);
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    pglStreams(PGL_PARTITIONED);
    par_ctx ctx;
    par_ctx_open(&ctx, W, H);
    uint8_t *second = calloc((size_t)W * H, 4);
    const char *modes[] = {"rebind", "release"};
    for (size_t i = 0; i < 2; i++)
        if (argc < 2 || strcmp(argv[1], modes[i]) == 0)
            run(modes[i], &ctx, second);
    free(second);
    par_ctx_close(&ctx);
    return par_finish();
}
