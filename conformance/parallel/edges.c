/* Edge cases of the decomposition, in both stream modes (docs/parallel.md):
 *
 *   empty_rank  a rank that draws nothing (partitioned), with and without a clear, and
 *               after a change of cooperative state that only others draw under
 *   one_band    every primitive on one rank's rows (strips with the geometry in one
 *               band; interleaved rows with one-row geometry)
 *   tiny        more ranks than rows: a 7x2 window and a 1x1 window
 *   nothing     a frame with nothing drawn keeps the previous picture
 *   frames      200 small frames: the last picture, and no growth of the recorded
 *               stream or of the process between frame 10 and frame 200
 *   readpixels  glReadPixels and OSMesaGetDepthBuffer on every rank: replicated, the
 *               same picture everywhere; partitioned, rank 0 gets it and the others'
 *               buffers are left untouched
 *   split       pglSetCommunicator with MPI_COMM_WORLD split in two: each group
 *               renders its own picture
 * Pictures are flat rectangles in window coordinates, compared with par_image. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const uint8_t BG[4] = {10, 20, 30, 255};

/* Draws (on the ranks that own them) and expects rectangles; returns the picture's
 * check on rank 0, or on every rank with replicated streams. */
typedef struct scene {
    int w, h, n;
    par_rect r[16];
    int owner[16];      /* partitioned: the rank drawing r[i] */
} scene;

static void draw_scene(const scene *s, int partitioned, int clear)
{
    par_pixel_space(s->w, s->h);
    glDisable(GL_DEPTH_TEST);
    glClearColor(BG[0] / 255.0f, BG[1] / 255.0f, BG[2] / 255.0f, 1.0f);
    if (clear)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < s->n; i++)
        if (!partitioned || s->owner[i] == par_rank)
            par_draw_rect(&s->r[i]);
    glFinish();
}

static int check_scene(const scene *s, const uint8_t *buf, int partitioned, const char *what)
{
    if (partitioned && par_rank != 0)
        return 1;
    par_image want;
    par_image_init(&want, s->w, s->h, BG);
    float *dep = malloc(sizeof(float) * (size_t)(s->w * s->h));
    for (int i = 0; i < s->w * s->h; i++)
        dep[i] = 1.0f;
    for (int i = 0; i < s->n; i++)
        par_image_rect(&want, dep, GL_LESS, &s->r[i]);
    int ok = par_same_image(buf, &want, what);
    free(dep);
    par_image_free(&want);
    return ok;
}

static void add(scene *s, int x0, int y0, int x1, int y1, float z, int owner)
{
    par_rect *r = &s->r[s->n];
    *r = (par_rect){x0, y0, x1, y1, {0, 0, 0}, z};
    par_palette(s->n + 1, r->rgb);
    s->owner[s->n] = owner % par_size;
    s->n++;
}

static void empty_rank(void)
{
    par_ctx c;
    par_ctx_open(&c, 19, 13);
    pglStreams(PGL_PARTITIONED);
    const int empty = par_size > 1 ? 1 : -1;
    scene s = {19, 13, 0, {{0}}, {0}};
    for (int i = 0; i < 6; i++)
        add(&s, i * 3, i, i * 3 + 5, i + 7, -0.5f + 0.1f * (float)i,
            empty >= 0 && i % par_size == empty ? 0 : i);
    draw_scene(&s, 1, 1);
    check_scene(&s, c.buf, 1, "empty rank, with a clear");
    CHECK(glGetError() == GL_NO_ERROR, "empty rank: a GL error");
    /* No clear: the rank with nothing records no command at all. */
    draw_scene(&s, 1, 0);
    check_scene(&s, c.buf, 1, "empty rank, no clear");
    CHECK(glGetError() == GL_NO_ERROR, "empty rank, no clear: a GL error");
    /* A change of depth function after which only rank 0 draws. */
    par_pixel_space(19, 13);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    if (par_rank == 0)
        par_draw_rect(&s.r[0]);
    glDepthFunc(GL_LEQUAL);
    if (par_rank == 0)
        par_draw_rect(&s.r[1]);
    glDepthFunc(GL_LESS);
    glFinish();
    GLenum e = glGetError();
    CHECK(e == GL_NO_ERROR, "empty rank after a state change: error 0x%x (%s)", e,
          pglLastMessage());
    par_ctx_close(&c);
}

static void one_band(void)
{
    const int W = 16, H = 24;
    for (int mode = 0; mode < 4; mode++) {
        const int partitioned = mode & 1, strips = mode & 2;
        pglStreams(partitioned ? PGL_PARTITIONED : PGL_REPLICATED);
        pglRowOwnership(strips ? PGL_STRIPS : PGL_INTERLEAVED);
        par_ctx c;
        par_ctx_open(&c, W, H);
        scene s = {W, H, 0, {{0}}, {0}};
        /* Strips: everything in the last rank's band (its rows start at ceil(H/p) * r).
         * Interleaved: everything on row 1, rank 1's. */
        int per = (H + par_size - 1) / par_size;
        int y0 = strips ? per * (par_size - 1) : 1, y1 = strips ? H : 2;
        for (int i = 0; i < 5; i++)
            add(&s, i * 3, y0, i * 3 + 4, y1, 0.1f * (float)i, i);
        draw_scene(&s, partitioned, 1);
        char what[64];
        snprintf(what, sizeof what, "one band (%s, %s)", partitioned ? "partitioned" : "replicated",
                 strips ? "strips" : "interleaved");
        check_scene(&s, c.buf, partitioned, what);
        par_ctx_close(&c);
    }
    pglRowOwnership(PGL_INTERLEAVED);
}

static void tiny(void)
{
    static const int sizes[][2] = {{7, 2}, {1, 1}, {2, 7}};
    for (int k = 0; k < 3; k++)
        for (int mode = 0; mode < 4; mode++) {
            const int partitioned = mode & 1;
            pglStreams(partitioned ? PGL_PARTITIONED : PGL_REPLICATED);
            pglRowOwnership(mode & 2 ? PGL_STRIPS : PGL_INTERLEAVED);
            const int w = sizes[k][0], h = sizes[k][1];
            par_ctx c;
            par_ctx_open(&c, w, h);
            scene s = {w, h, 0, {{0}}, {0}};
            add(&s, 0, 0, w, h, 0.0f, 0);
            add(&s, 1, 0, w, 1, 0.5f, 1);
            add(&s, 0, h - 1, 1, h, 0.2f, 2);
            draw_scene(&s, partitioned, 1);
            char what[64];
            snprintf(what, sizeof what, "%dx%d on %d ranks (mode %d)", w, h, par_size, mode);
            check_scene(&s, c.buf, partitioned, what);
            CHECK(glGetError() == GL_NO_ERROR, "%s: a GL error", what);
            par_ctx_close(&c);
        }
    pglRowOwnership(PGL_INTERLEAVED);
}

static void nothing(void)
{
    for (int partitioned = 0; partitioned < 2; partitioned++) {
        pglStreams(partitioned ? PGL_PARTITIONED : PGL_REPLICATED);
        par_ctx c;
        par_ctx_open(&c, 9, 11);
        glFinish(); /* the very first frame, empty */
        CHECK(glGetError() == GL_NO_ERROR, "an empty first frame gave an error");
        scene s = {9, 11, 0, {{0}}, {0}};
        add(&s, 2, 2, 7, 9, 0.0f, 1);
        draw_scene(&s, partitioned, 1);
        memset(c.buf, 0x5A, (size_t)9 * 11 * 4);
        glFinish(); /* nothing drawn: the framebuffer persists */
        check_scene(&s, c.buf, partitioned, "a frame with nothing drawn");
        glFlush();
        check_scene(&s, c.buf, partitioned, "glFlush with nothing drawn");
        CHECK(glGetError() == GL_NO_ERROR, "empty frames gave an error");
        par_ctx_close(&c);
    }
}

static void frames(void)
{
    for (int partitioned = 0; partitioned < 2; partitioned++) {
        pglStreams(partitioned ? PGL_PARTITIONED : PGL_REPLICATED);
        par_ctx c;
        par_ctx_open(&c, 20, 15);
        PGLframestats at10 = {0}, last = {0};
        size_t rss10 = 0;
        scene s = {20, 15, 0, {{0}}, {0}};
        for (int f = 1; f <= 200; f++) {
            s.n = 0;
            /* The same owners every frame, so that every frame records as much. */
            add(&s, f % 14, f % 9, f % 14 + 6, f % 9 + 6, 0.0f, 1);
            add(&s, 0, 0, 3, 15, 0.5f, 2);
            draw_scene(&s, partitioned, 1);
            if (f == 10) {
                pglGetFrameStats(&at10);
                rss10 = par_rss_bytes();
            }
        }
        pglGetFrameStats(&last);
        check_scene(&s, c.buf, partitioned, "frame 200");
        CHECK(last.frame >= 200 && last.frame - at10.frame == 190,
              "frames counted %lu and %lu", at10.frame, last.frame);
        CHECK(last.stream_bytes == at10.stream_bytes,
              "the recorded stream grew from %zu to %zu bytes", at10.stream_bytes,
              last.stream_bytes);
        CHECK(last.exchange_bytes == at10.exchange_bytes &&
                  last.framebuffer_bytes == at10.framebuffer_bytes,
              "exchange or framebuffer memory changed over the frames");
        /* 9 bytes a pixel of this rank's rows: colour, 24-bit depth, 8-bit stencil (the
         * rows interleaved, or in strips where the environment asks for them). */
        const size_t inter = (size_t)((15 - par_rank + par_size - 1) / par_size);
        const size_t per = (size_t)((15 + par_size - 1) / par_size);
        const size_t strip = 15 > par_rank * (int)per
                                 ? (15 - par_rank * per < per ? 15 - par_rank * per : per)
                                 : 0;
        CHECK(last.framebuffer_bytes == 20 * 9 * inter ||
                  last.framebuffer_bytes == 20 * 9 * strip,
              "framebuffer memory %zu is not 9 bytes a pixel of this rank's rows",
              last.framebuffer_bytes);
        size_t rss = par_rss_bytes();
        CHECK(rss <= rss10 + (2u << 20), "resident memory grew from %zu to %zu bytes", rss10,
              rss);
        par_ctx_close(&c);
    }
}

static void readpixels(void)
{
    const int W = 12, H = 10;
    for (int partitioned = 0; partitioned < 2; partitioned++) {
        pglStreams(partitioned ? PGL_PARTITIONED : PGL_REPLICATED);
        par_ctx c;
        par_ctx_open(&c, W, H);
        scene s = {W, H, 0, {{0}}, {0}};
        add(&s, 1, 1, 8, 6, 0.5f, 1);   /* depth (1 + 0.5) / 2 = 0.75 */
        add(&s, 5, 3, 11, 9, -0.5f, 2); /* 0.25, in front of the first where they overlap */
        memset(c.buf, 0xAB, (size_t)W * H * 4);
        par_pixel_space(W, H);
        glClearColor(BG[0] / 255.0f, BG[1] / 255.0f, BG[2] / 255.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        for (int i = 0; i < s.n; i++)
            if (!partitioned || s.owner[i] == par_rank)
                par_draw_rect(&s.r[i]);
        /* glReadPixels ends the frame itself. */
        uint8_t *px = malloc((size_t)W * H * 4);
        float *dz = malloc(sizeof(float) * (size_t)(W * H));
        memset(px, 0xCD, (size_t)W * H * 4);
        for (int i = 0; i < W * H; i++)
            dz[i] = -7.0f;
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, dz);
        GLint dw = 0, dh = 0, bpv = 0;
        void *db = NULL;
        GLboolean have = OSMesaGetDepthBuffer(c.ctx, &dw, &dh, &bpv, &db);
        CHECK(glGetError() == GL_NO_ERROR, "readpixels: a GL error");
        const int receives = !partitioned || par_rank == 0;
        const char *mode = partitioned ? "partitioned" : "replicated";
        if (receives) {
            char what[64];
            snprintf(what, sizeof what, "glReadPixels (%s)", mode);
            check_scene(&s, px, 0, what);
            snprintf(what, sizeof what, "the OSMesa buffer (%s)", mode);
            check_scene(&s, c.buf, 0, what);
            int bad = 0;
            for (int y = 0; y < H && !bad; y++)
                for (int x = 0; x < W && !bad; x++) {
                    float want = 1.0f;
                    if (x >= 5 && x < 11 && y >= 3 && y < 9)
                        want = 0.25f;
                    else if (x >= 1 && x < 8 && y >= 1 && y < 6)
                        want = 0.75f;
                    float got = dz[y * W + x];
                    uint32_t raw = have && bpv == 4 ? ((uint32_t *)db)[y * W + x] : 0;
                    float from_buffer = (float)((double)raw / 16777215.0);
                    if (got < want - 1e-5f || got > want + 1e-5f || !have || dw != W ||
                        dh != H || from_buffer < want - 1e-5f || from_buffer > want + 1e-5f) {
                        CHECK(0, "depth (%s) at (%d, %d): glReadPixels %g, OSMesa %g (%d), want %g",
                              mode, x, y, got, from_buffer, have, want);
                        bad = 1;
                    }
                }
        } else {
            int untouched = 1;
            for (int i = 0; i < W * H * 4; i++)
                untouched &= c.buf[i] == 0xAB && px[i] == 0xCD;
            for (int i = 0; i < W * H; i++)
                untouched &= dz[i] == -7.0f;
            CHECK(untouched, "partitioned: rank %d's buffers were written", par_rank);
        }
        if (!partitioned) {
            /* Every rank read the same. */
            uint8_t *root = malloc((size_t)W * H * 4);
            memcpy(root, px, (size_t)W * H * 4);
            MPI_Bcast(root, W * H * 4, MPI_BYTE, 0, MPI_COMM_WORLD);
            CHECK(memcmp(root, px, (size_t)W * H * 4) == 0, "replicated: rank %d read other pixels",
                  par_rank);
            free(root);
        }
        free(px);
        free(dz);
        par_ctx_close(&c);
    }
}

/* Runs before any context: pglSetCommunicator must come first. */
static void split(void)
{
    MPI_Comm half;
    const int group = par_rank % 2;
    MPI_Comm_split(MPI_COMM_WORLD, group, par_rank, &half);
    CHECK(pglSetCommunicator(half) == 0, "pglSetCommunicator failed");
    pglStreams(PGL_PARTITIONED);
    par_ctx c;
    par_ctx_open(&c, 10, 9);
    int hr, hs;
    MPI_Comm_rank(half, &hr);
    MPI_Comm_size(half, &hs);
    CHECK(pglRank() == hr && pglSize() == hs, "pglRank/pglSize %d/%d, not %d/%d", pglRank(),
          pglSize(), hr, hs);
    /* Group g draws rectangles of its own; within a group, each rank draws one. */
    scene s = {10, 9, 0, {{0}}, {0}};
    for (int i = 0; i < 2; i++) {
        par_rect *r = &s.r[s.n];
        *r = (par_rect){i * 5, group * 4, i * 5 + 4, group * 4 + 5, {0, 0, 0}, 0.0f};
        par_palette(10 * group + i + 1, r->rgb);
        s.owner[s.n++] = i % hs;
    }
    par_pixel_space(10, 9);
    glClearColor(BG[0] / 255.0f, BG[1] / 255.0f, BG[2] / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < s.n; i++)
        if (s.owner[i] == hr)
            par_draw_rect(&s.r[i]);
    glFinish();
    if (hr == 0) {
        char what[48];
        snprintf(what, sizeof what, "group %d's picture", group);
        par_image want;
        par_image_init(&want, 10, 9, BG);
        for (int i = 0; i < s.n; i++)
            par_image_rect(&want, NULL, GL_LESS, &s.r[i]);
        par_same_image(c.buf, &want, what);
        par_image_free(&want);
    }
    par_ctx_close(&c);
    MPI_Comm_free(&half);
}

/* Whether the arguments name mode (or "all"; no argument is "all"). Several modes may be
 * given, to keep the test's MPI launches few. */
static int wanted(int argc, char **argv, const char *mode)
{
    if (argc < 2)
        return 1;
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "all") == 0 || strcmp(argv[i], mode) == 0)
            return 1;
    return 0;
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    if (argc > 1 && strcmp(argv[1], "split") == 0) {
        split();
        return par_finish();
    }
    if (wanted(argc, argv, "empty_rank"))
        empty_rank();
    if (wanted(argc, argv, "one_band"))
        one_band();
    if (wanted(argc, argv, "tiny"))
        tiny();
    if (wanted(argc, argv, "nothing"))
        nothing();
    if (wanted(argc, argv, "frames"))
        frames();
    if (wanted(argc, argv, "readpixels"))
        readpixels();
    return par_finish();
}
