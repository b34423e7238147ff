/* codec_bench: the stream's codecs against zlib (level 1) and LZ4 on recorded frames
 * (pgl-view --record), one run's frames, one thread.
 *
 *   codec_bench FRAMES.rec [--markdown]
 *
 * For each method: the compression ratio (raw RGBA bytes / coded bytes) over the whole
 * sequence, and encode and decode speeds in MB/s of raw image (10^6 bytes). Methods:
 *   rle       Crockett 1994's RLE + frame difference per row (PGL's default, key frame first)
 *   rle+zlib  the same rows, the segment then compressed by zlib level 1 (PGL option)
 *   rle+lz4   the same rows, then LZ4 (PGL option)
 *   zlib-1    each frame on its own through zlib level 1
 *   lz4       each frame on its own through LZ4
 * Every decode is checked byte for byte against the recording. */
#define _POSIX_C_SOURCE 200809L
#include <lz4.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <zlib.h>

#include "codec/codec.h"
#include "stream/protocol.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

typedef struct rec {
    int w, h, n;
    uint8_t **f;
} rec;

static rec load(const char *path)
{
    rec r = {0};
    FILE *in = fopen(path, "rb");
    if (!in) {
        perror(path);
        exit(1);
    }
    uint8_t head[12];
    while (fread(head, 1, 12, in) == 12 && !memcmp(head, "PGLR", 4)) {
        int w = (int)pgl_get_u32(head + 4), h = (int)pgl_get_u32(head + 8);
        if (r.n && (w != r.w || h != r.h))
            break; /* one size per measurement */
        if (w <= 0 || h <= 0 || w > PGL_CODEC_MAX_SIDE || h > PGL_CODEC_MAX_SIDE)
            break;
        r.w = w;
        r.h = h;
        uint8_t *px = malloc((size_t)w * h * 4);
        if (!px || fread(px, 4, (size_t)w * h, in) != (size_t)w * h) {
            free(px);
            break;
        }
        r.f = realloc(r.f, (size_t)(r.n + 1) * sizeof *r.f);
        r.f[r.n++] = px;
    }
    fclose(in);
    if (!r.n) {
        fprintf(stderr, "%s: no frames\n", path);
        exit(1);
    }
    return r;
}

enum { M_RLE, M_RLE_ZLIB, M_RLE_LZ4, M_ZLIB, M_LZ4, M_COUNT };
static const char *names[M_COUNT] = {"rle (paper, default)", "rle+zlib", "rle+lz4", "zlib-1",
                                     "lz4"};

/* One pass over the sequence; returns coded bytes, adds times. */
static size_t run(const rec *r, int m, double *enc, double *dec, uint8_t *out, size_t cap,
                  uint8_t *scratch, uint8_t *view)
{
    const size_t bytes = (size_t)r->w * r->h * 4;
    size_t total = 0;
    pgl_codec_scratch sc = {0};
    for (int i = 0; i < r->n; i++) {
        double t0 = now();
        long n;
        if (m <= M_RLE_LZ4) {
            int codec = m == M_RLE ? PGL_CODEC_ID_RLE : m == M_RLE_ZLIB ? PGL_CODEC_ID_ZLIB
                                                                         : PGL_CODEC_ID_LZ4;
            pgl_codec_rows rows = {r->w, r->h, 0, 1, r->h, r->f[i]};
            n = pgl_segment_encode(&rows, i ? r->f[i - 1] : NULL, codec, out, cap, scratch);
            double t1 = now();
            long got = pgl_segment_decode(out, (size_t)n, codec, view, r->w, r->h, i == 0, &sc);
            *dec += now() - t1;
            if (got < 0) {
                fprintf(stderr, "%s: decode failed\n", names[m]);
                exit(1);
            }
            *enc += t1 - t0;
        } else if (m == M_ZLIB) {
            uLongf zn = (uLongf)cap;
            compress2(out, &zn, r->f[i], (uLong)bytes, 1);
            n = (long)zn;
            double t1 = now();
            uLongf got = (uLongf)bytes;
            if (uncompress(view, &got, out, zn) != Z_OK || got != bytes)
                exit(1);
            *dec += now() - t1;
            *enc += t1 - t0;
        } else {
            n = LZ4_compress_default((const char *)r->f[i], (char *)out, (int)bytes, (int)cap);
            double t1 = now();
            if (LZ4_decompress_safe((const char *)out, (char *)view, (int)n, (int)bytes) !=
                (int)bytes)
                exit(1);
            *dec += now() - t1;
            *enc += t1 - t0;
        }
        if (memcmp(view, r->f[i], bytes) != 0) {
            fprintf(stderr, "%s: frame %d differs after decoding\n", names[m], i);
            exit(1);
        }
        total += (size_t)n;
    }
    pgl_codec_scratch_free(&sc);
    return total;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: codec_bench FRAMES.rec [--markdown]\n");
        return 2;
    }
    const int md = argc > 2 && !strcmp(argv[2], "--markdown");
    rec r = load(argv[1]);
    const size_t bytes = (size_t)r.w * r.h * 4;
    pgl_codec_rows rows = {r.w, r.h, 0, 1, r.h, r.f[0]};
    size_t cap = pgl_segment_bound(&rows);
    size_t zc = (size_t)compressBound((uLong)bytes), lc = (size_t)LZ4_compressBound((int)bytes);
    if (zc > cap)
        cap = zc;
    if (lc > cap)
        cap = lc;
    uint8_t *out = malloc(cap), *scratch = malloc(cap), *view = calloc(bytes, 1);
    if (md) {
        printf("| method | bytes/frame | ratio | encode MB/s | decode MB/s |\n");
        printf("|---|---:|---:|---:|---:|\n");
    }
    for (int m = 0; m < M_COUNT; m++) {
        double enc = 0, dec = 0;
        size_t coded = 0;
        int passes = 0;
        /* One pass untimed, so that first touches of the buffers are not counted; then
         * enough passes for a steady figure: at least 3, and at least half a second. */
        run(&r, m, &enc, &dec, out, cap, scratch, view);
        enc = dec = 0;
        do {
            coded = run(&r, m, &enc, &dec, out, cap, scratch, view);
            passes++;
        } while (passes < 3 || enc + dec < 0.5);
        double raw = (double)bytes * r.n * passes / 1e6;
        if (md)
            printf("| %s | %.0f | %.1f | %.0f | %.0f |\n", names[m], (double)coded / r.n,
                   (double)bytes * r.n / (double)coded, raw / enc, raw / dec);
        else
            printf("%-22s bytes/frame=%.0f ratio=%.2f encode_MBps=%.0f decode_MBps=%.0f\n",
                   names[m], (double)coded / r.n, (double)bytes * r.n / (double)coded,
                   raw / enc, raw / dec);
    }
    printf("%d frames of %dx%d (%zu bytes raw each)\n", r.n, r.w, r.h, bytes);
    return 0;
}
