/* libFuzzer harness of the codec (codec/codec.h): hostile segments must be refused or
 * decoded without a memory error, and any image must survive a round trip byte-exact.
 * Input: codec, key flag, width, height, then the bytes (a segment to decode, and the
 * pixels of an image to code). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "codec/codec.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 4)
        return 0;
    const int codec = 1 + data[0] % 3, key = data[1] & 1;
    const int32_t w = 1 + data[2] % 64, h = 1 + data[3] % 64;
    data += 4;
    size -= 4;
    const size_t bytes = (size_t)w * (size_t)h * 4;
    uint8_t *image = malloc(bytes), *prev = malloc(bytes), *view = malloc(bytes);
    memset(image, 0x5A, bytes);
    pgl_codec_scratch scratch = {0};
    (void)pgl_segment_decode(data, size, codec, image, w, h, key, &scratch);

    /* Round trip: the input as pixels of two frames, the second coded against the first. */
    for (size_t i = 0; i < bytes; i++) {
        prev[i] = size ? data[i % size] : 0;
        image[i] = size ? data[(i * 7 + 3) % size] : 0;
    }
    pgl_codec_rows rows = {w, h, 0, 1, h, image};
    size_t bound = pgl_segment_bound(&rows);
    uint8_t *out = malloc(bound), *scr = malloc(bound);
    memcpy(view, prev, bytes);
    long n = pgl_segment_encode(&rows, key ? NULL : prev, codec, out, bound, scr);
    if (n < 0)
        abort();
    if (key)
        memset(view, 0, bytes);
    if (pgl_segment_decode(out, (size_t)n, codec, view, w, h, key, &scratch) < 0 ||
        memcmp(view, image, bytes) != 0)
        abort();
    free(out);
    free(scr);
    free(image);
    free(prev);
    free(view);
    pgl_codec_scratch_free(&scratch);
    return 0;
}
