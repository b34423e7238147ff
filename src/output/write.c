/* The parallel image write (see write.h).
 *
 * The file holds rows top first: file row j is window row H - 1 - j. It is written in
 * rounds. In round c every rank is given K consecutive file rows, rank r rows
 * [(c p + r) K, (c p + r + 1) K), so that a round covers K p rows and each rank encodes a
 * contiguous run of the file, whatever the row ownership. An all-to-all brings each rank
 * its run: a source's rows inside any range of window rows are consecutive rows of its
 * band, hence one contiguous piece of its memory, sent as it lies (no send buffer). Each
 * rank then encodes its run and writes it at its offset with MPI-IO:
 *   PPM: the offset is computed (header, then 3 W bytes a row);
 *   PNG: the run is compressed on its own into one IDAT chunk (png_encode.h); the
 *     round's chunk sizes and Adler-32s are all-gathered (a few bytes a rank), which
 *     gives every rank its offset, and the stream's Adler-32 is combined as rounds pass.
 * Memory per rank: its band, which exists anyway, plus a receive buffer of K rows
 * (K W 4 <= PGL_WRITE_ROUND bytes, at least one row), K row pointers, the encoded run
 * (PNG: K compressed rows at most; PPM: 3 K W bytes), one PNG encoder (seven rows and
 * zlib's ~270 KiB) and O(p) counts. Nothing depends on the image's height or on p beyond
 * the counts. */
#include "output/write.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "comm/file_io.h"
#include "output/png_encode.h"

/* Target bytes of RGBA8 rows one rank receives per round; PGL_OUTPUT_ROUND_BYTES
 * overrides it (the tests make rounds of a few rows with it). */
#define PGL_WRITE_ROUND ((size_t)4 << 20)

static size_t round_bytes(void)
{
    const char *v = getenv("PGL_OUTPUT_ROUND_BYTES");
    char *end;
    long n = v && *v ? strtol(v, &end, 10) : 0;
    return n > 0 && *end == '\0' ? (size_t)n : PGL_WRITE_ROUND;
}
/* zlib's level. Measured on a 4096^2 rendered frame, one rank: level 1 1.6 s, 7.5 MiB;
 * level 3 2.4 s, 6.5 MiB; level 6 (zlib's and libpng's default) 5.6 s, 4.9 MiB. Huge
 * frames are where this write matters, and 3 costs a third more bytes than 6 for less
 * than half the time. */
#define PGL_PNG_LEVEL 3

/* Every rank's rows: y0, ystep, rows. */
typedef struct band_rows {
    int32_t y0, ystep, rows, width, height;
} band_rows;

/* Band rows [*lo, *hi) of b that lie in window rows [ya, yb). */
static void local_range(const band_rows *b, int32_t ya, int32_t yb, int32_t *lo, int32_t *hi)
{
    int32_t a = ya <= b->y0 ? 0 : (ya - b->y0 + b->ystep - 1) / b->ystep;
    int32_t c = yb <= b->y0 ? 0 : (yb - b->y0 + b->ystep - 1) / b->ystep;
    *lo = a < b->rows ? a : b->rows;
    *hi = c < b->rows ? c : b->rows;
    if (*hi < *lo)
        *hi = *lo;
}

/* The round's all-gathered record of one rank's PNG run. */
typedef struct run_record {
    uint64_t chunk_bytes, length;
    uint32_t adler, failed;
} run_record;

typedef struct writer {
    const pgl_band *band;
    int p, rank, has_alpha;
    enum pgl_image_format format;
    int32_t width, height;
    size_t k;                   /* file rows per rank per round */
    band_rows *all;             /* every rank's rows */
    int *counts;                /* send counts, send displs, recv counts, recv displs */
    uint8_t *recv;
    const uint8_t **row;        /* this rank's run, file order */
    uint8_t *out;
    size_t out_bytes;
    pgl_png_encoder *png;
    run_record *records;
    pgl_file *file;
    char *message;
    size_t message_bytes;
} writer;

/* File rows [*a, *b) of rank r in round c. */
static void run_of(const writer *w, size_t c, int r, int64_t *a, int64_t *b)
{
    int64_t first = ((int64_t)c * w->p + r) * (int64_t)w->k;
    int64_t last = first + (int64_t)w->k;
    *a = first < w->height ? first : w->height;
    *b = last < w->height ? last : w->height;
}

/* Brings this rank its run of round c; returns its row count. */
static size_t exchange_round(writer *w, size_t c)
{
    const size_t row_bytes = (size_t)w->width * 4;
    int *scount = w->counts, *sdispl = w->counts + w->p, *rcount = w->counts + 2 * w->p,
        *rdispl = w->counts + 3 * w->p;
    const band_rows *me = &w->all[w->rank];
    /* What this rank sends: the part of its band in each destination's window range. */
    int32_t min_lo = me->rows;
    for (int r = 0; r < w->p; r++) {
        int64_t a, b;
        int32_t lo, hi;
        run_of(w, c, r, &a, &b);
        local_range(me, (int32_t)(w->height - b), (int32_t)(w->height - a), &lo, &hi);
        if (hi > lo && lo < min_lo)
            min_lo = lo;
    }
    for (int r = 0; r < w->p; r++) {
        int64_t a, b;
        int32_t lo, hi;
        run_of(w, c, r, &a, &b);
        local_range(me, (int32_t)(w->height - b), (int32_t)(w->height - a), &lo, &hi);
        scount[r] = (int)((size_t)(hi - lo) * row_bytes);
        sdispl[r] = hi > lo ? (int)((size_t)(lo - min_lo) * row_bytes) : 0;
    }
    /* What it receives: from each source, the source's rows in its own range. */
    int64_t a, b;
    run_of(w, c, w->rank, &a, &b);
    size_t total = 0;
    for (int s = 0; s < w->p; s++) {
        int32_t lo, hi;
        local_range(&w->all[s], (int32_t)(w->height - b), (int32_t)(w->height - a), &lo, &hi);
        rcount[s] = (int)((size_t)(hi - lo) * row_bytes);
        rdispl[s] = (int)total;
        total += (size_t)rcount[s];
        for (int32_t i = lo; i < hi; i++) {
            int64_t y = (int64_t)w->all[s].y0 + (int64_t)i * w->all[s].ystep;
            int64_t j = (int64_t)w->height - 1 - y;
            w->row[j - a] = w->recv + (size_t)rdispl[s] + (size_t)(i - lo) * row_bytes;
        }
    }
    const uint8_t *base = w->band->color + (size_t)(min_lo < me->rows ? min_lo : 0) * row_bytes;
    pgl_comm_alltoallv(base, scount, sdispl, w->recv, rcount, rdispl);
    return (size_t)(b - a);
}

static int write_ppm(writer *w, size_t rounds)
{
    char head[64];
    int head_len = snprintf(head, sizeof head, "P6\n%d %d\n255\n", (int)w->width,
                            (int)w->height);
    if (pgl_file_write_at_all(w->file, 0, head, w->rank == 0 ? (size_t)head_len : 0,
                              w->message, w->message_bytes) != 0)
        return -1;
    const size_t out_row = (size_t)w->width * 3;
    for (size_t c = 0; c < rounds; c++) {
        size_t n = exchange_round(w, c);
        for (size_t i = 0; i < n; i++) {
            const uint8_t *src = w->row[i];
            uint8_t *dst = w->out + i * out_row;
            for (int32_t x = 0; x < w->width; x++) {
                dst[3 * x] = src[4 * x];
                dst[3 * x + 1] = src[4 * x + 1];
                dst[3 * x + 2] = src[4 * x + 2];
            }
        }
        int64_t a, b;
        run_of(w, c, w->rank, &a, &b);
        if (pgl_file_write_at_all(w->file, (uint64_t)head_len + (uint64_t)a * out_row, w->out,
                                  n * out_row, w->message, w->message_bytes) != 0)
            return -1;
    }
    return 0;
}

static int write_png(writer *w, size_t rounds)
{
    uint8_t head[PGL_PNG_HEAD_BYTES];
    pgl_png_head(head, (uint32_t)w->width, (uint32_t)w->height, w->has_alpha);
    if (pgl_file_write_at_all(w->file, 0, head, w->rank == 0 ? sizeof head : 0, w->message,
                              w->message_bytes) != 0)
        return -1;
    uint64_t position = sizeof head;
    uint32_t adler = PGL_PNG_ADLER_INIT;
    for (size_t c = 0; c < rounds; c++) {
        size_t n = exchange_round(w, c);
        run_record mine = {0, 0, 0, 0};
        if (n > 0) {
            /* The file's first run carries the zlib header in front of its blocks. */
            size_t prefix = c == 0 && w->rank == 0 ? PGL_PNG_ZLIB_HEADER_BYTES : 0;
            if (prefix)
                pgl_png_zlib_header(w->out + 8);
            size_t z = pgl_png_encode_run(w->png, w->row, n, w->out + 8 + prefix, &mine.adler,
                                          &mine.length);
            if (z == 0)
                mine.failed = 1;
            else
                mine.chunk_bytes = pgl_png_frame_chunk(w->out, "IDAT", prefix + z);
        }
        pgl_comm_allgather(&mine, sizeof mine, w->records);
        uint64_t offset = position;
        int failed = 0;
        for (int r = 0; r < w->p; r++) {
            const run_record *rec = &w->records[r];
            failed |= rec->failed != 0;
            if (r < w->rank)
                offset += rec->chunk_bytes;
            position += rec->chunk_bytes;
            if (rec->length > 0)
                adler = pgl_png_adler_combine(adler, rec->adler, rec->length);
        }
        if (failed) {
            snprintf(w->message, w->message_bytes, "compression failed");
            return -1;
        }
        if (pgl_file_write_at_all(w->file, offset, w->out, (size_t)mine.chunk_bytes,
                                  w->message, w->message_bytes) != 0)
            return -1;
    }
    uint8_t tail[PGL_PNG_TAIL_BYTES];
    pgl_png_tail(tail, adler);
    return pgl_file_write_at_all(w->file, position, tail, w->rank == 0 ? sizeof tail : 0,
                                 w->message, w->message_bytes);
}

static void writer_free(writer *w)
{
    free(w->all);
    free(w->counts);
    free(w->recv);
    free(w->row);
    free(w->out);
    free(w->records);
    pgl_png_encoder_destroy(w->png);
}

int pgl_write_image(const pgl_band *band, int has_alpha, const char *path,
                    enum pgl_image_format format, char *message, size_t message_bytes)
{
    writer w = {
        .band = band,
        .p = pgl_comm_size(),
        .rank = pgl_comm_rank(),
        .has_alpha = has_alpha && format == PGL_FORMAT_PNG,
        .format = format,
        .width = band->width,
        .height = band->height,
        .message = message,
        .message_bytes = message_bytes,
    };
    const size_t row_bytes = (size_t)w.width * 4;
    w.k = row_bytes ? round_bytes() / row_bytes : 1;
    if (w.k < 1)
        w.k = 1;
    if (w.k > (size_t)w.height)
        w.k = (size_t)(w.height > 0 ? w.height : 1);
    const int channels = w.has_alpha ? 4 : 3;
    w.all = malloc((size_t)w.p * sizeof *w.all);
    w.counts = malloc((size_t)w.p * 4 * sizeof *w.counts);
    w.recv = malloc(w.k * row_bytes + 1);
    w.row = malloc(w.k * sizeof *w.row);
    w.records = malloc((size_t)w.p * sizeof *w.records);
    if (format == PGL_FORMAT_PNG) {
        w.png = pgl_png_encoder_create((uint32_t)w.width, channels, w.k, PGL_PNG_LEVEL);
        w.out_bytes = w.png ? PGL_PNG_CHUNK_OVERHEAD + PGL_PNG_ZLIB_HEADER_BYTES +
                                  pgl_png_encoder_bound(w.png)
                            : 0;
    } else {
        w.out_bytes = w.k * (size_t)w.width * 3;
    }
    w.out = w.out_bytes ? malloc(w.out_bytes) : NULL;
    int ok = w.all && w.counts && w.recv && w.row && w.records && w.out &&
             w.width > 0 && w.height > 0 && band->color &&
             (format == PGL_FORMAT_PNG || format == PGL_FORMAT_PPM);
    if (pgl_comm_any(!ok)) {
        snprintf(message, message_bytes, "out of memory or no framebuffer");
        writer_free(&w);
        return -1;
    }
    band_rows mine = {band->y0, band->ystep, band->rows, band->width, band->height};
    pgl_comm_allgather(&mine, sizeof mine, w.all);
    /* The rounds below assume one framebuffer size: ranks bound to buffers of different
     * sizes (a program error in partitioned streams) are refused, not half-written. */
    int64_t covered = 0;
    int same = 1;
    for (int r = 0; r < w.p; r++) {
        covered += w.all[r].rows;
        same = same && w.all[r].width == w.width && w.all[r].height == w.height;
    }
    if (!same || covered != w.height) {
        snprintf(message, message_bytes, "the ranks' framebuffers differ in size");
        writer_free(&w);
        return -1;
    }

    w.file = pgl_file_open(path, message, message_bytes);
    if (!w.file) {
        writer_free(&w);
        return -1;
    }
    const size_t per_round = w.k * (size_t)w.p;
    const size_t rounds = ((size_t)w.height + per_round - 1) / per_round;
    int rc = format == PGL_FORMAT_PNG ? write_png(&w, rounds) : write_ppm(&w, rounds);
    if (pgl_file_close(w.file) != 0 && rc == 0) {
        snprintf(message, message_bytes, "cannot close the file");
        rc = -1;
    }
    writer_free(&w);
    return rc;
}
