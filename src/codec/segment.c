/* Segments: one rank's rows of one frame as row records, optionally compressed as a
 * whole by zlib or LZ4 (codec/codec.h). */
#include <lz4.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "codec/codec.h"

int pgl_codec_supported(int codec)
{
    return codec == PGL_CODEC_ID_RLE || codec == PGL_CODEC_ID_ZLIB || codec == PGL_CODEC_ID_LZ4;
}

const char *pgl_codec_name(int codec)
{
    switch (codec) {
    case PGL_CODEC_ID_RLE: return "rle";
    case PGL_CODEC_ID_ZLIB: return "zlib";
    case PGL_CODEC_ID_LZ4: return "lz4";
    default: return "?";
    }
}

/* The raw (RLE) size of a segment of r rows of width w. */
static size_t raw_bound(int32_t w, int32_t r)
{
    return (size_t)(r > 0 ? r : 0) * pgl_rle_row_bound(w);
}

size_t pgl_segment_bound(const pgl_codec_rows *rows)
{
    size_t raw = raw_bound(rows->width, rows->rows);
    /* zlib's and LZ4's own worst cases for raw bytes, plus the raw length prefix. */
    size_t z = (size_t)compressBound((uLong)raw) + 4;
    size_t l = (size_t)LZ4_compressBound(raw > (size_t)LZ4_MAX_INPUT_SIZE ? 0 : (int)raw) + 4;
    size_t b = raw;
    if (z > b)
        b = z;
    if (l > b)
        b = l;
    return b;
}

static long encode_raw(const pgl_codec_rows *rows, const uint8_t *prev, uint8_t *out)
{
    const size_t row_bytes = (size_t)rows->width * 4;
    size_t o = 0;
    for (int32_t i = 0; i < rows->rows; i++) {
        const uint8_t *row = rows->color + (size_t)i * row_bytes;
        const uint8_t *ref = prev ? prev + (size_t)i * row_bytes : NULL;
        const uint32_t y = (uint32_t)(rows->y0 + i * rows->ystep);
        /* The operations go after a worst-case header and move back when shorter:
         * their length is known only once they are written. */
        uint8_t *ops = out + o + 10;
        size_t n = pgl_rle_encode_row(row, ref, rows->width, ops);
        if (ref && n == 0)
            continue; /* unchanged: not sent */
        uint8_t head[10];
        size_t h = pgl_varint_put(head, y);
        h += pgl_varint_put(head + h, (uint32_t)n);
        memmove(out + o + h, ops, n);
        memcpy(out + o, head, h);
        o += h + n;
    }
    return (long)o;
}

static void put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

static uint32_t get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

long pgl_segment_encode(const pgl_codec_rows *rows, const uint8_t *prev, int codec,
                        uint8_t *out, size_t cap, uint8_t *scratch)
{
    if (rows->width < 0 || rows->width > PGL_CODEC_MAX_SIDE || rows->rows < 0 ||
        cap < pgl_segment_bound(rows))
        return -1;
    if (codec == PGL_CODEC_ID_RLE)
        return encode_raw(rows, prev, out);
    long raw = encode_raw(rows, prev, scratch);
    if (raw < 0 || (unsigned long)raw > UINT32_MAX)
        return -1;
    put_u32(out, (uint32_t)raw);
    if (codec == PGL_CODEC_ID_ZLIB) {
        uLongf n = (uLongf)(cap - 4);
        if (compress2(out + 4, &n, scratch, (uLong)raw, 1) != Z_OK)
            return -1;
        return (long)(n + 4);
    }
    if (codec == PGL_CODEC_ID_LZ4) {
        if (raw > LZ4_MAX_INPUT_SIZE)
            return -1;
        size_t room = cap - 4 > (size_t)INT32_MAX ? (size_t)INT32_MAX : cap - 4;
        int n = LZ4_compress_default((const char *)scratch, (char *)out + 4, (int)raw, (int)room);
        return n > 0 ? (long)n + 4 : -1;
    }
    return -1;
}

void pgl_codec_scratch_free(pgl_codec_scratch *s)
{
    free(s->buf);
    s->buf = NULL;
    s->size = 0;
}

/* Applies raw row records to the image. */
static long decode_raw(const uint8_t *in, size_t n, uint8_t *image, int32_t width,
                       int32_t height, int key)
{
    size_t i = 0;
    long rows = 0;
    const size_t row_bytes = (size_t)width * 4;
    while (i < n) {
        uint32_t y, len;
        size_t k = pgl_varint_get(in + i, n - i, &y);
        if (!k || y >= (uint32_t)height)
            return -1;
        i += k;
        k = pgl_varint_get(in + i, n - i, &len);
        if (!k)
            return -1;
        i += k;
        if (len > n - i)
            return -1;
        if (pgl_rle_decode_row(in + i, len, image + (size_t)y * row_bytes, width, !key) != 0)
            return -1;
        i += len;
        rows++;
    }
    return rows;
}

long pgl_segment_decode(const uint8_t *in, size_t n, int codec, uint8_t *image, int32_t width,
                        int32_t height, int key, pgl_codec_scratch *scratch)
{
    if (width < 0 || height < 0 || width > PGL_CODEC_MAX_SIDE || height > PGL_CODEC_MAX_SIDE)
        return -1;
    if (codec == PGL_CODEC_ID_RLE)
        return decode_raw(in, n, image, width, height, key);
    if (codec != PGL_CODEC_ID_ZLIB && codec != PGL_CODEC_ID_LZ4)
        return -1;
    if (n < 4)
        return -1;
    /* A segment never holds more than every row of the frame, so its claimed raw size
     * is checked against that before any memory is given to it. */
    const uint32_t raw = get_u32(in);
    if (raw > raw_bound(width, height))
        return -1;
    if (scratch->size < raw || !scratch->buf) {
        uint8_t *b = realloc(scratch->buf, raw ? raw : 1);
        if (!b)
            return -1;
        scratch->buf = b;
        scratch->size = raw ? raw : 1;
    }
    if (codec == PGL_CODEC_ID_ZLIB) {
        uLongf got = raw;
        if (uncompress(scratch->buf, &got, in + 4, (uLong)(n - 4)) != Z_OK || got != raw)
            return -1;
    } else {
        if (n - 4 > (size_t)INT32_MAX || raw > (uint32_t)INT32_MAX)
            return -1;
        int got = LZ4_decompress_safe((const char *)in + 4, (char *)scratch->buf, (int)(n - 4),
                                      (int)raw);
        if (got < 0 || (uint32_t)got != raw)
            return -1;
    }
    return decode_raw(scratch->buf, raw, image, width, height, key);
}
