/* Disagreeing cooperative state under partitioned streams (docs/parallel.md: every rank
 * gets GL_INVALID_OPERATION and a message naming the state and the ranks).
 *
 * Each case makes one frame in which some ranks set a piece of cooperative state (the
 * depth function, the clear colour, the viewport, the number of clears, the
 * framebuffer's size, the depth mask, the stencil function, operation, write mask and
 * clear value) differently from rank 0. Every rank must then get
 * GL_INVALID_OPERATION from glGetError after glFinish (once: the next glGetError is
 * GL_NO_ERROR), pglLastMessage must name the state and the disagreeing ranks, no rank may
 * hang (the test has a timeout), and the next frame, in which the ranks agree, must
 * render exactly. "height" rebinds the disagreeing ranks at another height and back,
 * so that their exchange is made anew while the others keep theirs.
 *
 * The settings cases give the disagreeing ranks another GL/pgl.h setting (stream mode,
 * row ownership, message length, exchange memory, transport, batch size) before every
 * rank rebinds, so that their exchange is made with it: without the check a rank on
 * messages skips the others' shared-memory set-up, and the frame hangs. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 23, H = 17 };

typedef struct scase {
    const char *name;
    const char *field;  /* what the message must name */
} scase;

static const scase cases[] = {
    {"depthfunc", "glDepthFunc"},   {"clearcolor", "glClearColor"},
    {"viewport", "glViewport"},     {"clears", "glClear"},
    {"size", "framebuffer size"},   {"depthmask", "glDepthMask"},
    {"two_ranks", "glDepthFunc"},   {"height", "framebuffer size"},
    {"streams", "stream mode"},     {"rows", "row ownership"},
    {"spans", "message length"},    {"memory", "exchange memory"},
    {"transport", "transport"},     {"batch", "batch size"},
    /* The stencil buffer */
    {"stencilfunc", "glStencilFunc"}, {"stencilop", "glStencilOp"},
    {"stencilmask", "glStencilMask"}, {"clearstencil", "glClearStencil"},
};

/* The settings every rank starts from and returns to; the environment's are not used. */
static void same_settings(void)
{
    pglStreams(PGL_PARTITIONED);
    pglRowOwnership(PGL_INTERLEAVED);
    pglMessageSpans(512);
    pglExchangeBytes(8u << 20);
    pglRouting(PGL_DIRECT);
    pglTransport(PGL_SHARED_MEMORY);
    pglBatchSize(256);
}

/* The disagreeing ranks' setting in a settings case. */
static void other_setting(const scase *c)
{
    if (strcmp(c->name, "streams") == 0)
        pglStreams(PGL_REPLICATED);
    else if (strcmp(c->name, "rows") == 0)
        pglRowOwnership(PGL_STRIPS);
    else if (strcmp(c->name, "spans") == 0)
        pglMessageSpans(7);
    else if (strcmp(c->name, "memory") == 0)
        pglExchangeBytes(1u << 20);
    else if (strcmp(c->name, "transport") == 0)
        pglTransport(PGL_MESSAGES);
    else if (strcmp(c->name, "batch") == 0)
        pglBatchSize(3);
}

/* The ranks that disagree in a case: the last rank, or in "two_ranks" every rank but 0. */
static int disagrees(const scase *c, int rank)
{
    if (strcmp(c->name, "two_ranks") == 0)
        return rank != 0;
    return rank == par_size - 1;
}

/* Rank r's rectangle: a band of its own, so that the image shows every rank drew. */
static par_rect rank_rect(int r)
{
    par_rect q = {1 + 3 * r, 2, 4 + 3 * r, H - 2, {0, 0, 0}, 0.25f * (float)(r % 3)};
    par_palette(r + 3, q.rgb);
    return q;
}

static void bad_frame(const scase *c, par_ctx *ctx, uint8_t *other)
{
    const int bad = disagrees(c, par_rank);
    /* Every rank rebinds (that is collective), the disagreeing ones at another size, or
     * with their other setting in force: their exchange is made anew with it. */
    if (bad)
        other_setting(c);
    const int size = strcmp(c->name, "size") == 0, height = strcmp(c->name, "height") == 0;
    if (bad && (size || height))
        OSMesaMakeCurrent(ctx->ctx, other, GL_UNSIGNED_BYTE, size ? W + 2 : W,
                          height ? H + 3 : H);
    else
        OSMesaMakeCurrent(ctx->ctx, ctx->buf, GL_UNSIGNED_BYTE, W, H);
    par_pixel_space(W, H);
    if (strcmp(c->name, "viewport") == 0 && bad)
        glViewport(0, 0, W - 1, H);
    glClearColor(0.5f, 0.25f, 0.75f, 1.0f);
    if (strcmp(c->name, "clearcolor") == 0 && bad)
        glClearColor(0.5f, 0.25f, 0.7f, 1.0f);
    /* The stencil cases: the stencil buffer cleared with the others, then the test on
     * for the rectangles. */
    glStencilMask(strcmp(c->name, "stencilmask") == 0 && bad ? 0x0F : 0xFF);
    glClearStencil(strcmp(c->name, "clearstencil") == 0 && bad ? 2 : 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (strcmp(c->name, "clears") == 0 && bad)
        glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_LEQUAL, strcmp(c->name, "stencilfunc") == 0 && bad ? 2 : 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, strcmp(c->name, "stencilop") == 0 && bad ? GL_INCR : GL_KEEP);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc((strcmp(c->name, "depthfunc") == 0 || strcmp(c->name, "two_ranks") == 0) &&
                        bad
                    ? GL_LEQUAL
                    : GL_LESS);
    glDepthMask(strcmp(c->name, "depthmask") == 0 && bad ? GL_FALSE : GL_TRUE);
    par_rect q = rank_rect(par_rank);
    par_draw_rect(&q);
    glFinish();
}

static void check_error(const scase *c)
{
    GLenum e = glGetError();
    CHECK(e == GL_INVALID_OPERATION, "%s: glGetError gave 0x%x, not GL_INVALID_OPERATION",
          c->name, e);
    e = glGetError();
    CHECK(e == GL_NO_ERROR, "%s: a second glGetError gave 0x%x", c->name, e);
    const char *msg = pglLastMessage();
    CHECK(msg && strstr(msg, c->field), "%s: the message does not name %s: \"%s\"", c->name,
          c->field, msg ? msg : "(null)");
    for (int r = 1; r < par_size; r++) {
        char who[32];
        snprintf(who, sizeof who, "rank %d ", r);
        int named = msg && strstr(msg, who) != NULL;
        CHECK(named == disagrees(c, r), "%s: the message %s rank %d: \"%s\"", c->name,
              named ? "names" : "does not name", r, msg ? msg : "(null)");
    }
}

/* The agreeing frame after a disagreeing one. */
static void good_frame(const scase *c, par_ctx *ctx)
{
    /* Cooperative state is compared from the frame's first clear or primitive on, so
     * the state the disagreeing frame left is set again before the clear. */
    same_settings();
    OSMesaMakeCurrent(ctx->ctx, ctx->buf, GL_UNSIGNED_BYTE, W, H);
    par_pixel_space(W, H);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xFF);
    glClearStencil(0);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    par_rect q = rank_rect(par_rank);
    par_draw_rect(&q);
    glFinish();
    GLenum e = glGetError();
    CHECK(e == GL_NO_ERROR, "%s: the agreeing frame gave error 0x%x", c->name, e);
    if (par_rank != 0)
        return;
    const uint8_t blue[4] = {0, 0, 255, 255};
    par_image want;
    par_image_init(&want, W, H, blue);
    for (int r = 0; r < par_size; r++) {
        par_rect s = rank_rect(r);
        par_image_rect(&want, NULL, GL_LESS, &s);
    }
    char what[64];
    snprintf(what, sizeof what, "%s: the agreeing frame", c->name);
    par_same_image(ctx->buf, &want, what);
    par_image_free(&want);
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    same_settings();
    par_ctx ctx;
    par_ctx_open(&ctx, W, H);
    uint8_t *other = calloc((size_t)(W + 2) * (H + 3), 4);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const scase *c = &cases[i];
        if (argc > 1 && strcmp(argv[1], c->name) != 0)
            continue;
        if (strcmp(c->name, "two_ranks") == 0 && par_size < 3)
            continue;
        bad_frame(c, &ctx, other);
        check_error(c);
        good_frame(c, &ctx);
    }
    free(other);
    par_ctx_close(&ctx);
    return par_finish();
}
