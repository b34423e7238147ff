/* The paper's codec for one row: run-length encoding combined with frame-to-frame
 * differencing (codec/codec.h has the format). Pixels are compared as 32-bit words. */
#include <string.h>

#include "codec/codec.h"

enum { OP_SKIP = 0, OP_RUN = 1, OP_LIT = 2 };

static inline uint32_t load_px(const uint8_t *p)
{
    uint32_t v;
    memcpy(&v, p, 4);
    return v;
}

size_t pgl_varint_put(uint8_t *out, uint32_t v)
{
    size_t n = 0;
    while (v >= 0x80) {
        out[n++] = (uint8_t)(v | 0x80);
        v >>= 7;
    }
    out[n++] = (uint8_t)v;
    return n;
}

size_t pgl_varint_get(const uint8_t *in, size_t n, uint32_t *v)
{
    uint32_t r = 0;
    for (size_t i = 0; i < n && i < 5; i++) {
        uint32_t b = in[i];
        /* The fifth byte may only hold the top 4 bits of a 32-bit value. */
        if (i == 4 && b > 0x0F)
            return 0;
        r |= (b & 0x7F) << (7 * i);
        if (!(b & 0x80)) {
            *v = r;
            return i + 1;
        }
    }
    return 0;
}

size_t pgl_rle_row_bound(int32_t width)
{
    /* Every operation of n pixels costs at most 5 n bytes (codec.h), plus the record's
     * two varints. */
    return (size_t)(width > 0 ? width : 0) * 5 + 10;
}

static inline size_t put_op(uint8_t *out, int type, uint32_t n)
{
    if (n <= 63) {
        out[0] = (uint8_t)(type << 6 | (int)(n - 1));
        return 1;
    }
    out[0] = (uint8_t)(type << 6 | 63);
    return 1 + pgl_varint_put(out + 1, n - 64);
}

/* Length of the run of pixels equal to row[x] from x on. */
static inline int32_t run_length(const uint8_t *row, int32_t x, int32_t width)
{
    const uint32_t v = load_px(row + (size_t)x * 4);
    int32_t e = x + 1;
    while (e < width && load_px(row + (size_t)e * 4) == v)
        e++;
    return e - x;
}

/* Length of the stretch from x on where row equals prev; compared 8 bytes at a time
 * because unchanged stretches are the common case in an animation. */
static inline int32_t same_length(const uint8_t *row, const uint8_t *prev, int32_t x,
                                  int32_t width)
{
    int32_t e = x;
    while (e + 2 <= width) {
        uint64_t a, b;
        memcpy(&a, row + (size_t)e * 4, 8);
        memcpy(&b, prev + (size_t)e * 4, 8);
        if (a != b)
            break;
        e += 2;
    }
    if (e < width && load_px(row + (size_t)e * 4) == load_px(prev + (size_t)e * 4))
        e++;
    return e - x;
}

size_t pgl_rle_encode_row(const uint8_t *row, const uint8_t *prev, int32_t width, uint8_t *out)
{
    size_t o = 0;
    int32_t x = 0;
    if (prev) {
        /* The unchanged start of the row, scanned once: it is the first skip. */
        x = same_length(row, prev, 0, width);
        if (x == width)
            return 0;
        if (x > 0)
            o += put_op(out, OP_SKIP, (uint32_t)x);
    }
    while (x < width) {
        if (prev) {
            int32_t s = same_length(row, prev, x, width);
            if (s > 0) {
                o += put_op(out + o, OP_SKIP, (uint32_t)s);
                x += s;
                continue;
            }
        }
        int32_t r = run_length(row, x, width);
        if (r >= 2) {
            o += put_op(out + o, OP_RUN, (uint32_t)r);
            memcpy(out + o, row + (size_t)x * 4, 4);
            o += 4;
            x += r;
            continue;
        }
        /* A literal stretch ends where a skip or a run of two could start: both cost
         * less than carrying the pixels. */
        int32_t start = x++;
        while (x < width) {
            uint32_t v = load_px(row + (size_t)x * 4);
            if (prev && v == load_px(prev + (size_t)x * 4))
                break;
            if (x + 1 < width && v == load_px(row + (size_t)(x + 1) * 4))
                break;
            x++;
        }
        uint32_t n = (uint32_t)(x - start);
        o += put_op(out + o, OP_LIT, n);
        memcpy(out + o, row + (size_t)start * 4, (size_t)n * 4);
        o += (size_t)n * 4;
    }
    return o;
}

int pgl_rle_decode_row(const uint8_t *in, size_t n, uint8_t *row, int32_t width, int delta)
{
    size_t i = 0;
    uint32_t x = 0;
    const uint32_t w = width > 0 ? (uint32_t)width : 0;
    while (i < n) {
        const int type = in[i] >> 6;
        uint32_t count = (uint32_t)(in[i] & 63) + 1;
        i++;
        if (count == 64) {
            uint32_t extra;
            size_t k = pgl_varint_get(in + i, n - i, &extra);
            if (!k || extra > w)
                return -1;
            i += k;
            count = 64 + extra;
        }
        if (count > w - x)
            return -1;
        switch (type) {
        case OP_SKIP:
            if (!delta)
                return -1;
            break;
        case OP_RUN: {
            if (n - i < 4)
                return -1;
            uint8_t *d = row + (size_t)x * 4;
            memcpy(d, in + i, 4);
            /* Doubling copies: each memcpy repeats what is already there. */
            size_t have = 4, want = (size_t)count * 4;
            while (have < want) {
                size_t c = have < want - have ? have : want - have;
                memcpy(d + have, d, c);
                have += c;
            }
            i += 4;
            break;
        }
        case OP_LIT:
            if ((n - i) / 4 < count)
                return -1;
            memcpy(row + (size_t)x * 4, in + i, (size_t)count * 4);
            i += (size_t)count * 4;
            break;
        default:
            return -1;
        }
        x += count;
    }
    return x == w ? 0 : -1;
}
