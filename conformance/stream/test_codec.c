/* Codec round trips, byte-exact: random, constant, noisy and rendered frame sequences,
 * each rank's rows coded on their own as on 1 to 4 ranks (interleaved rows and strips),
 * in every codec; then hostile segments (truncated, bit-flipped, random) must be refused
 * or decoded without touching memory they do not own (the sanitizer build checks).
 * Rendered frames come from PGL itself: a lit, turning shape, one rank. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "codec/codec.h"

static int failures;
#define CHECK(c, ...) do { if (!(c)) { failures++; fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); } } while (0)

static uint32_t rng = 12345;
static uint32_t rnd(void)
{
    rng = rng * 1664525u + 1013904223u;
    return rng >> 8;
}

typedef struct seq {
    const char *name;
    int w, h, n;
    uint8_t **frames;
} seq;

static void free_seq(seq *s)
{
    for (int i = 0; i < s->n; i++)
        free(s->frames[i]);
    free(s->frames);
}

static seq make_seq(const char *name, int w, int h, int n)
{
    seq s = {name, w, h, n, calloc((size_t)n, sizeof(uint8_t *))};
    for (int i = 0; i < n; i++)
        s.frames[i] = calloc((size_t)w * h, 4);
    return s;
}

/* Rows of a rank as the frame stage lays them out (frame/frame.c, exchange rows). */
static void rows_of(int strips, int p, int r, int h, int *y0, int *ystep, int *rows)
{
    if (!strips) {
        *y0 = r;
        *ystep = p;
        *rows = r < h ? (h - r + p - 1) / p : 0;
    } else {
        int per = (h + p - 1) / p;
        *y0 = r * per < h ? r * per : h;
        *ystep = 1;
        *rows = h - *y0 < per ? h - *y0 : per;
    }
}

static void extract(const uint8_t *img, int w, int y0, int ystep, int rows, uint8_t *band)
{
    for (int i = 0; i < rows; i++)
        memcpy(band + (size_t)i * w * 4, img + (size_t)(y0 + i * ystep) * w * 4, (size_t)w * 4);
}

/* Codes the sequence as p ranks would and decodes it as the viewer does; every frame
 * must come out equal. Every 5th frame is a key frame, and frame 3 is "dropped": the
 * next one is coded against frame 2, as the stream does. */
static void round_trip(const seq *s, int p, int strips, int codec, size_t *bytes_out)
{
    const int w = s->w, h = s->h;
    uint8_t *view = calloc((size_t)w * h, 4);
    uint8_t **prev = calloc((size_t)p, sizeof *prev), *band = malloc((size_t)w * h * 4);
    pgl_codec_scratch scratch = {0};
    size_t total = 0;
    for (int f = 0; f < s->n; f++) {
        if (f == 3 && s->n > 5)
            continue;
        const int key = f % 5 == 0;
        if (key)
            memset(view, 0, (size_t)w * h * 4);
        for (int r = 0; r < p; r++) {
            int y0, ystep, rows;
            rows_of(strips, p, r, h, &y0, &ystep, &rows);
            extract(s->frames[f], w, y0, ystep, rows, band);
            pgl_codec_rows cr = {w, h, y0, ystep, rows, band};
            size_t bound = pgl_segment_bound(&cr);
            uint8_t *out = malloc(bound), *scr = malloc(bound);
            long n = pgl_segment_encode(&cr, key ? NULL : prev[r], codec, out, bound, scr);
            CHECK(n >= 0, "%s p=%d codec=%d frame %d: encode failed", s->name, p, codec, f);
            long got = pgl_segment_decode(out, (size_t)n, codec, view, w, h, key, &scratch);
            CHECK(got >= 0 && got <= rows, "%s p=%d codec=%d frame %d rank %d: decode %ld",
                  s->name, p, codec, f, r, got);
            total += (size_t)n;
            free(prev[r]);
            prev[r] = malloc((size_t)rows * w * 4 + 1);
            memcpy(prev[r], band, (size_t)rows * w * 4);
            free(out);
            free(scr);
        }
        CHECK(memcmp(view, s->frames[f], (size_t)w * h * 4) == 0,
              "%s p=%d %s codec=%d frame %d differs after decoding", s->name, p,
              strips ? "strips" : "interleaved", codec, f);
    }
    for (int r = 0; r < p; r++)
        free(prev[r]);
    free(prev);
    free(band);
    free(view);
    pgl_codec_scratch_free(&scratch);
    if (bytes_out)
        *bytes_out = total;
}

/* A lit torus-like ring of quads turning, rendered by PGL (one rank). */
static seq rendered(int w, int h, int n)
{
    seq s = make_seq("rendered", w, h, n);
    uint8_t *buf = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "no PGL context\n");
        exit(1);
    }
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    for (int f = 0; f < n; f++) {
        glClearColor(0.1f, 0.1f, 0.2f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 2, 20);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0, 0, -6);
        glRotatef(7.0f * f, 0.3f, 1, 0.2f);
        glBegin(GL_QUADS);
        for (int i = 0; i < 24; i++) {
            for (int j = 0; j < 12; j++) {
                float a0 = i * 6.2832f / 24, a1 = (i + 1) * 6.2832f / 24;
                float b0 = j * 6.2832f / 12, b1 = (j + 1) * 6.2832f / 12;
                float c[4][2] = {{a0, b0}, {a1, b0}, {a1, b1}, {a0, b1}};
                glColor3f(0.5f + 0.5f * (i % 2), 0.4f, 0.5f + 0.5f * (j % 2));
                for (int k = 0; k < 4; k++) {
                    float a = c[k][0], b = c[k][1];
                    float ca = cosf(a), sa = sinf(a), cb = cosf(b), sb = sinf(b);
                    glNormal3f(ca * cb, sa * cb, sb);
                    glVertex3f((1.5f + 0.5f * cb) * ca, (1.5f + 0.5f * cb) * sa, 0.5f * sb);
                }
            }
        }
        glEnd();
        glFinish();
        memcpy(s.frames[f], buf, (size_t)w * h * 4);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return s;
}

/* Hostile segments: every truncation and many bit flips of a valid one, and noise. */
static void hostile(const seq *s, int codec)
{
    const int w = s->w, h = s->h;
    pgl_codec_rows cr = {w, h, 0, 1, h, s->frames[1]};
    size_t bound = pgl_segment_bound(&cr);
    uint8_t *out = malloc(bound), *scr = malloc(bound), *view = calloc((size_t)w * h, 4);
    pgl_codec_scratch scratch = {0};
    long n = pgl_segment_encode(&cr, s->frames[0], codec, out, bound, scr);
    CHECK(n > 0, "hostile: encode");
    for (long cut = 0; cut < n; cut += (n > 4000 ? n / 2000 : 1))
        (void)pgl_segment_decode(out, (size_t)cut, codec, view, w, h, 0, &scratch);
    uint8_t *m = malloc((size_t)n);
    for (int t = 0; t < 3000; t++) {
        memcpy(m, out, (size_t)n);
        m[rnd() % (uint32_t)n] ^= (uint8_t)(1u << (rnd() % 8));
        (void)pgl_segment_decode(m, (size_t)n, codec, view, w, h, t & 1, &scratch);
    }
    for (int t = 0; t < 3000; t++) {
        size_t len = rnd() % 200;
        for (size_t i = 0; i < len; i++)
            m[i % (size_t)n] = (uint8_t)rnd();
        (void)pgl_segment_decode(m, len < (size_t)n ? len : (size_t)n, codec, view, w, h,
                                 t & 1, &scratch);
    }
    /* A key frame may not refer to the previous one. */
    uint8_t skip[] = {0, 2, 63, 0};
    CHECK(pgl_segment_decode(skip, sizeof skip, PGL_CODEC_ID_RLE, view, w, h, 1, &scratch) < 0,
          "SKIP accepted in a key frame");
    /* Rows past the frame, and operations past the row, are refused. */
    uint8_t far[] = {0xFF, 0x7F, 1, 0x00};
    CHECK(pgl_segment_decode(far, sizeof far, PGL_CODEC_ID_RLE, view, w, h, 0, &scratch) < 0,
          "row beyond the frame accepted");
    free(m);
    free(out);
    free(scr);
    free(view);
    pgl_codec_scratch_free(&scratch);
}

int main(void)
{
    const int codecs[] = {PGL_CODEC_ID_RLE, PGL_CODEC_ID_ZLIB, PGL_CODEC_ID_LZ4};
    seq seqs[4];
    /* Random: every pixel new every frame. */
    seqs[0] = make_seq("random", 67, 41, 8);
    for (int f = 0; f < 8; f++)
        for (size_t i = 0; i < (size_t)67 * 41 * 4; i++)
            seqs[0].frames[f][i] = (uint8_t)rnd();
    /* Constant: one colour, then another. */
    seqs[1] = make_seq("constant", 300, 7, 8);
    for (int f = 0; f < 8; f++)
        for (size_t i = 0; i < (size_t)300 * 7; i++)
            memcpy(seqs[1].frames[f] + i * 4, f < 4 ? "\x10\x20\x30\xff" : "\0\0\0\0", 4);
    /* Noisy: a smooth picture with a little noise and a moving bar, rows over 64 wide
     * so that long counts are exercised. */
    seqs[2] = make_seq("noisy", 200, 33, 8);
    for (int f = 0; f < 8; f++)
        for (int y = 0; y < 33; y++)
            for (int x = 0; x < 200; x++) {
                uint8_t *px = seqs[2].frames[f] + ((size_t)y * 200 + x) * 4;
                int bar = x >= f * 20 && x < f * 20 + 30;
                px[0] = (uint8_t)(x + (rnd() % 8 == 0 ? rnd() % 3 : 0));
                px[1] = (uint8_t)(bar ? 255 : y * 4);
                px[2] = (uint8_t)(rnd() % 16 == 0 ? rnd() : 128);
                px[3] = 255;
            }
    seqs[3] = rendered(160, 120, 12);

    for (int k = 0; k < 4; k++)
        for (int p = 1; p <= 4; p++)
            for (int strips = 0; strips < 2; strips++)
                for (int c = 0; c < 3; c++) {
                    size_t bytes;
                    round_trip(&seqs[k], p, strips, codecs[c], &bytes);
                    if (p == 1 && !strips)
                        printf("%-9s %-4s %8zu bytes for %d frames of %dx%d\n", seqs[k].name,
                               pgl_codec_name(codecs[c]), bytes, seqs[k].n, seqs[k].w,
                               seqs[k].h);
                }
    /* Width 1 and rows of one pixel; a frame smaller than the rank count. */
    seq tiny = make_seq("tiny", 1, 3, 6);
    for (int f = 0; f < 6; f++)
        for (int i = 0; i < 12; i++)
            tiny.frames[f][i] = (uint8_t)(f / 2 + i);
    for (int p = 1; p <= 4; p++)
        for (int c = 0; c < 3; c++)
            round_trip(&tiny, p, 0, codecs[c], NULL);
    for (int c = 0; c < 3; c++) {
        hostile(&seqs[3], codecs[c]);
        hostile(&seqs[2], codecs[c]);
    }
    /* Varints: every length class, and overlong input refused. */
    uint32_t vals[] = {0, 1, 127, 128, 16383, 16384, 0xFFFFFFFFu};
    for (size_t i = 0; i < sizeof vals / sizeof *vals; i++) {
        uint8_t b[5];
        uint32_t v;
        size_t n = pgl_varint_put(b, vals[i]);
        CHECK(pgl_varint_get(b, n, &v) == n && v == vals[i], "varint %u", vals[i]);
        CHECK(pgl_varint_get(b, n - 1, &v) == 0, "truncated varint %u accepted", vals[i]);
    }
    uint8_t over[] = {0xFF, 0xFF, 0xFF, 0xFF, 0x1F};
    uint32_t v;
    CHECK(pgl_varint_get(over, 5, &v) == 0, "33-bit varint accepted");
    for (int k = 0; k < 4; k++)
        free_seq(&seqs[k]);
    free_seq(&tiny);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    printf("codec round trips: all byte-exact\n");
    return 0;
}
