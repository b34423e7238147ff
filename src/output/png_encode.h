/* PNG encoding in independent pieces, so that ranks can compress their rows in parallel
 * (after Crockett 1994, section 4.8: each processor writes its own segment of the image).
 *
 * A PNG file is a signature, an IHDR chunk, IDAT chunks whose data concatenated form one
 * zlib stream of the filtered rows (top row first), and IEND. A zlib stream is a 2-byte
 * header, deflate blocks, and the Adler-32 of the uncompressed bytes. Deflate lets blocks
 * come from separate compressors as long as each run ends on a byte boundary with no
 * final block: a run here is one compressor's rows, raw deflate ended with a sync flush
 * (an empty stored block), and it is an IDAT chunk of its own, so each chunk's CRC is
 * computed where the chunk is made. The writer of the first run puts the zlib header in
 * front of it; the end of the stream is a final empty stored block and the Adler-32,
 * combined from every run's (zlib's adler32_combine), in a last IDAT chunk.
 *
 * Rows are filtered (PNG filter types 0-4) with the usual heuristic, the smallest sum of
 * absolute byte values; the first row of a run has no row above within the run, so it
 * uses None or Sub, which need none. Pure functions of their inputs: no MPI, no GL. */
#ifndef PGL_OUTPUT_PNG_ENCODE_H
#define PGL_OUTPUT_PNG_ENCODE_H

#include <stddef.h>
#include <stdint.h>

/* Signature and IHDR; the zlib header; IDAT framing (length, type; CRC); the stream's
 * end (final stored block and Adler-32) in its IDAT chunk, then IEND. */
#define PGL_PNG_HEAD_BYTES 33
#define PGL_PNG_ZLIB_HEADER_BYTES 2
#define PGL_PNG_CHUNK_OVERHEAD 12
#define PGL_PNG_TAIL_BYTES (PGL_PNG_CHUNK_OVERHEAD + 9 + PGL_PNG_CHUNK_OVERHEAD)

void pgl_png_head(uint8_t out[PGL_PNG_HEAD_BYTES], uint32_t width, uint32_t height,
                  int has_alpha);
void pgl_png_zlib_header(uint8_t out[PGL_PNG_ZLIB_HEADER_BYTES]);
void pgl_png_tail(uint8_t out[PGL_PNG_TAIL_BYTES], uint32_t adler);

/* Frames a chunk in place: chunk + 8 holds data_bytes of data; writes the length and
 * type before it and the CRC after it. Returns the chunk's whole size. */
size_t pgl_png_frame_chunk(uint8_t *chunk, const char type[4], size_t data_bytes);

/* Adler-32 of a concatenation, from the parts' (len2: bytes of the second part). */
uint32_t pgl_png_adler_combine(uint32_t adler1, uint32_t adler2, uint64_t len2);
/* The Adler-32 of nothing, where a combination starts. */
#define PGL_PNG_ADLER_INIT 1u

typedef struct pgl_png_encoder pgl_png_encoder;

/* An encoder for runs of at most max_rows rows of width pixels, written with channels
 * (3: RGB, 4: RGBA) from RGBA8 input; level is zlib's (0-9). NULL when memory is short. */
pgl_png_encoder *pgl_png_encoder_create(uint32_t width, int channels, size_t max_rows,
                                        int level);
void pgl_png_encoder_destroy(pgl_png_encoder *e);

/* Bytes a run of max_rows rows can take at most, compressed. */
size_t pgl_png_encoder_bound(const pgl_png_encoder *e);

/* Compresses one run: rows[i] is the RGBA8 input of the run's row i (top first), n <=
 * max_rows. Writes at most pgl_png_encoder_bound bytes of deflate data at out; returns
 * their count, or 0 on failure (a run of n > 0 rows is never empty). The run's Adler-32
 * and uncompressed length (n rows of 1 + width * channels bytes) go to *adler, *length. */
size_t pgl_png_encode_run(pgl_png_encoder *e, const uint8_t *const *rows, size_t n,
                          uint8_t *out, uint32_t *adler, uint64_t *length);

#endif
