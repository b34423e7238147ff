/* The image stream's codecs (docs/architecture.md, stage 7; Crockett 1994, section 5): pure functions
 * of rows of RGBA8 pixels, no MPI, no sockets, so that the rendering side, the viewer,
 * the tests and the fuzzers all share them.
 *
 * The paper's codec is run-length encoding combined with frame-to-frame differencing,
 * per scanline: a row is coded against the same row of the previous frame (pixels that
 * did not change cost almost nothing, and a row that did not change is not sent at all),
 * or, in a key frame, on its own. Every row is coded independently, so each rank codes
 * its own rows with no communication and keeps only its own rows of the previous frame.
 *
 * A segment is what one rank sends for one frame: a sequence of row records
 *     varint y, varint n, n bytes of operations
 * for rows in any order. Operations cover the row's pixels left to right, exactly width
 * of them; each starts with a tag byte, type in bits 7-6 and count in bits 5-0
 * (count c < 63 means c + 1 pixels, c = 63 means 64 + a varint):
 *     0 SKIP n      n pixels as in the previous frame (never in a key frame)
 *     1 RUN n, px   n copies of the 4-byte pixel px
 *     2 LIT n, px*n n pixels as they are
 * Varints are unsigned LEB128, at most 5 bytes. Optionally the whole segment is then
 * compressed by zlib (level 1) or LZ4 and prefixed by its raw length (u32, little-endian);
 * README "Image stream" has the measurements behind these choices.
 *
 * Decoders treat their input as hostile: anything malformed makes them return -1 and
 * never read or write outside the buffers they were given. */
#ifndef PGL_CODEC_H
#define PGL_CODEC_H

#include <stddef.h>
#include <stdint.h>

/* Codec identifiers as they travel in the stream's frame header. */
enum {
    PGL_CODEC_ID_RLE = 1,   /* Crockett 1994's RLE + frame difference */
    PGL_CODEC_ID_ZLIB = 2,  /* the RLE segment, then zlib level 1 */
    PGL_CODEC_ID_LZ4 = 3,   /* the RLE segment, then LZ4 */
};

/* Largest frame the codecs accept, each way (bounds every allocation a decoder makes). */
#ifndef PGL_CODEC_MAX_SIDE /* the fuzzers build with a smaller one, to stay fast */
#define PGL_CODEC_MAX_SIDE 16384
#endif

/* Whether a codec id is known and was built in. */
int pgl_codec_supported(int codec);
/* Its name ("rle", "zlib", "lz4"), or "?". */
const char *pgl_codec_name(int codec);

/* Bytes one encoded row of width pixels can take, record header included. */
size_t pgl_rle_row_bound(int32_t width);

/* Encodes one row of width RGBA8 pixels; against prev (the same row of the previous
 * frame) when prev is not NULL. Writes at most pgl_rle_row_bound(width) - 10 bytes.
 * Returns the bytes written, 0 when prev is given and the row is unchanged. */
size_t pgl_rle_encode_row(const uint8_t *row, const uint8_t *prev, int32_t width, uint8_t *out);

/* Decodes n bytes of one row's operations into row (width pixels), which holds the
 * previous frame's row when delta is set. Returns 0, or -1 when the operations are
 * malformed or do not cover exactly width pixels (row is then partly written). */
int pgl_rle_decode_row(const uint8_t *in, size_t n, uint8_t *row, int32_t width, int delta);

/* The rows of one rank: rows y0, y0 + ystep, ... of a width x height frame, local row i
 * at color + i * width * 4 (fragment/fragment.h's band, without depth). */
typedef struct pgl_codec_rows {
    int32_t width, height, y0, ystep, rows;
    const uint8_t *color;
} pgl_codec_rows;

/* Bytes a segment of these rows can take, for any codec. */
size_t pgl_segment_bound(const pgl_codec_rows *rows);

/* Encodes a segment. prev holds the same rows of the previous frame (same layout as
 * rows->color), or is NULL for a key frame. scratch must hold pgl_segment_bound bytes
 * when codec is not RLE (the RLE segment before compression). Returns the segment's
 * size in out (at most cap, which pgl_segment_bound makes sufficient), or -1. */
long pgl_segment_encode(const pgl_codec_rows *rows, const uint8_t *prev, int codec,
                        uint8_t *out, size_t cap, uint8_t *scratch);

/* A decoder's reusable memory (the raw segment after zlib or LZ4). */
typedef struct pgl_codec_scratch {
    uint8_t *buf;
    size_t size;
} pgl_codec_scratch;
void pgl_codec_scratch_free(pgl_codec_scratch *s);

/* Decodes one segment into a whole width x height RGBA8 image (row y at
 * image + y * width * 4), which holds the previous frame unless key is set. Returns the
 * number of rows decoded, or -1 when the segment is malformed. */
long pgl_segment_decode(const uint8_t *in, size_t n, int codec, uint8_t *image, int32_t width,
                        int32_t height, int key, pgl_codec_scratch *scratch);

/* Varints, shared with the stream protocol. put writes at most 5 bytes and returns the
 * count; get returns the bytes read, or 0 when the input ends or the value is over 32
 * bits. */
size_t pgl_varint_put(uint8_t *out, uint32_t v);
size_t pgl_varint_get(const uint8_t *in, size_t n, uint32_t *v);

#endif
