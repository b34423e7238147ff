/* PNG pieces for a parallel writer (see png_encode.h), over zlib. */
#include "output/png_encode.h"

#include <stdlib.h>
#include <string.h>
#include <zlib.h>

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

size_t pgl_png_frame_chunk(uint8_t *chunk, const char type[4], size_t data_bytes)
{
    put32(chunk, (uint32_t)data_bytes);
    memcpy(chunk + 4, type, 4);
    /* The CRC covers the type and the data, not the length. */
    uLong crc = crc32(0L, chunk + 4, (uInt)(4 + data_bytes));
    put32(chunk + 8 + data_bytes, (uint32_t)crc);
    return data_bytes + PGL_PNG_CHUNK_OVERHEAD;
}

void pgl_png_head(uint8_t out[PGL_PNG_HEAD_BYTES], uint32_t width, uint32_t height,
                  int has_alpha)
{
    static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    memcpy(out, signature, 8);
    uint8_t *ihdr = out + 8;
    put32(ihdr + 8, width);
    put32(ihdr + 12, height);
    ihdr[16] = 8;                    /* bits per channel */
    ihdr[17] = has_alpha ? 6 : 2;    /* colour type: RGBA or RGB */
    ihdr[18] = 0;                    /* deflate */
    ihdr[19] = 0;                    /* adaptive filtering */
    ihdr[20] = 0;                    /* no interlace */
    pgl_png_frame_chunk(ihdr, "IHDR", 13);
}

void pgl_png_zlib_header(uint8_t out[PGL_PNG_ZLIB_HEADER_BYTES])
{
    /* Deflate with a 32 KiB window; the check bits make the pair a multiple of 31. */
    out[0] = 0x78;
    out[1] = 0x9C;
}

void pgl_png_tail(uint8_t out[PGL_PNG_TAIL_BYTES], uint32_t adler)
{
    uint8_t *data = out + 8;
    /* A final stored block of no bytes: BFINAL = 1, BTYPE = 00, then LEN = 0 and
     * NLEN = ~0, byte-aligned. */
    data[0] = 0x01;
    data[1] = 0x00;
    data[2] = 0x00;
    data[3] = 0xFF;
    data[4] = 0xFF;
    put32(data + 5, adler);
    size_t n = pgl_png_frame_chunk(out, "IDAT", 9);
    pgl_png_frame_chunk(out + n, "IEND", 0);
}

uint32_t pgl_png_adler_combine(uint32_t adler1, uint32_t adler2, uint64_t len2)
{
    /* A run's length is bounded by the write's round (a few MiB), far inside z_off_t. */
    return (uint32_t)adler32_combine(adler1, adler2, (z_off_t)len2);
}

struct pgl_png_encoder {
    uint32_t width;
    int channels;
    size_t max_rows, row_bytes;   /* row_bytes: width * channels */
    uint8_t *prev, *cur;          /* the unfiltered row above and this row */
    uint8_t *trial[5];            /* filter byte + filtered row, per filter type */
    z_stream z;
    int z_ready;
};

pgl_png_encoder *pgl_png_encoder_create(uint32_t width, int channels, size_t max_rows,
                                        int level)
{
    pgl_png_encoder *e = calloc(1, sizeof *e);
    if (!e)
        return NULL;
    e->width = width;
    e->channels = channels;
    e->max_rows = max_rows;
    e->row_bytes = (size_t)width * (size_t)channels;
    e->prev = malloc(e->row_bytes);
    e->cur = malloc(e->row_bytes);
    int ok = e->prev && e->cur;
    for (int f = 0; f < 5; f++) {
        e->trial[f] = malloc(e->row_bytes + 1);
        ok = ok && e->trial[f];
    }
    /* Raw deflate (negative window bits): the zlib wrapper is written around the runs.
     * Z_FILTERED suits filtered image rows, as libpng's default does. */
    if (ok && deflateInit2(&e->z, level, Z_DEFLATED, -15, 8, Z_FILTERED) == Z_OK)
        e->z_ready = 1;
    if (!e->z_ready) {
        pgl_png_encoder_destroy(e);
        return NULL;
    }
    return e;
}

void pgl_png_encoder_destroy(pgl_png_encoder *e)
{
    if (!e)
        return;
    if (e->z_ready)
        deflateEnd(&e->z);
    free(e->prev);
    free(e->cur);
    for (int f = 0; f < 5; f++)
        free(e->trial[f]);
    free(e);
}

size_t pgl_png_encoder_bound(const pgl_png_encoder *e)
{
    uLong raw = (uLong)(e->max_rows * (e->row_bytes + 1));
    /* deflateBound covers a finished stream; the sync flush adds an empty stored block
     * (at most 5 bytes with the bits pending before it). */
    return (size_t)deflateBound((z_streamp)&e->z, raw) + 16;
}

static uint8_t paeth(int a, int b, int c)
{
    int p = a + b - c;
    int pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
    if (pa <= pb && pa <= pc)
        return (uint8_t)a;
    return (uint8_t)(pb <= pc ? b : c);
}

/* The sum of the filtered bytes taken as signed, in magnitude: the heuristic's cost. */
static unsigned long cost(const uint8_t *v, size_t n)
{
    unsigned long sum = 0;
    for (size_t i = 0; i < n; i++)
        sum += v[i] < 128 ? v[i] : 256u - v[i];
    return sum;
}

/* Filters e->cur (e->prev above it when have_prev) with each allowed type into the
 * trials; returns the type whose bytes, taken as signed, sum smallest in magnitude. One
 * loop per type: this runs over every byte of the image five times. */
static int filter_row(pgl_png_encoder *e, int have_prev)
{
    const size_t n = e->row_bytes, bpp = (size_t)e->channels;
    const uint8_t *x = e->cur, *up = e->prev;
    uint8_t *none = e->trial[0] + 1, *sub = e->trial[1] + 1, *upf = e->trial[2] + 1,
            *avg = e->trial[3] + 1, *pae = e->trial[4] + 1;
    for (int f = 0; f < 5; f++)
        e->trial[f][0] = (uint8_t)f;
    memcpy(none, x, n);
    for (size_t i = 0; i < bpp && i < n; i++)
        sub[i] = x[i];
    for (size_t i = bpp; i < n; i++)
        sub[i] = (uint8_t)(x[i] - x[i - bpp]);
    int best = 0;
    unsigned long best_sum = cost(none, n), c;
    if ((c = cost(sub, n)) < best_sum) {
        best_sum = c;
        best = 1;
    }
    if (!have_prev)
        return best;
    for (size_t i = 0; i < n; i++)
        upf[i] = (uint8_t)(x[i] - up[i]);
    for (size_t i = 0; i < bpp && i < n; i++) {
        avg[i] = (uint8_t)(x[i] - (up[i] >> 1));
        pae[i] = (uint8_t)(x[i] - up[i]); /* Paeth with a = c = 0 predicts b */
    }
    for (size_t i = bpp; i < n; i++) {
        avg[i] = (uint8_t)(x[i] - ((x[i - bpp] + up[i]) >> 1));
        pae[i] = (uint8_t)(x[i] - paeth(x[i - bpp], up[i], up[i - bpp]));
    }
    const uint8_t *rest[3] = {upf, avg, pae};
    for (int f = 0; f < 3; f++)
        if ((c = cost(rest[f], n)) < best_sum) {
            best_sum = c;
            best = 2 + f;
        }
    return best;
}

size_t pgl_png_encode_run(pgl_png_encoder *e, const uint8_t *const *rows, size_t n,
                          uint8_t *out, uint32_t *adler, uint64_t *length)
{
    if (n == 0 || n > e->max_rows || deflateReset(&e->z) != Z_OK)
        return 0;
    const size_t bound = pgl_png_encoder_bound(e);
    uLong a = adler32(0L, Z_NULL, 0);
    e->z.next_out = out;
    e->z.avail_out = (uInt)bound;
    for (size_t r = 0; r < n; r++) {
        const uint8_t *src = rows[r];
        if (e->channels == 4) {
            memcpy(e->cur, src, e->row_bytes);
        } else {
            for (uint32_t x = 0; x < e->width; x++) {
                e->cur[3 * x] = src[4 * x];
                e->cur[3 * x + 1] = src[4 * x + 1];
                e->cur[3 * x + 2] = src[4 * x + 2];
            }
        }
        int f = filter_row(e, r > 0);
        a = adler32(a, e->trial[f], (uInt)(e->row_bytes + 1));
        e->z.next_in = e->trial[f];
        e->z.avail_in = (uInt)(e->row_bytes + 1);
        int flush = r + 1 == n ? Z_SYNC_FLUSH : Z_NO_FLUSH;
        /* Enough room was given for the whole run, so one call takes all the input. */
        if (deflate(&e->z, flush) == Z_STREAM_ERROR || e->z.avail_in != 0 ||
            (flush == Z_SYNC_FLUSH && e->z.avail_out == 0))
            return 0;
        uint8_t *t = e->prev;
        e->prev = e->cur;
        e->cur = t;
    }
    *adler = (uint32_t)a;
    *length = (uint64_t)n * (uint64_t)(e->row_bytes + 1);
    return bound - e->z.avail_out;
}
