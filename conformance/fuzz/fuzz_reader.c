/* libFuzzer harness of the stream's message reader and parsers (stream/protocol.h), as
 * both sides use them: the bytes arrive in pieces of varying size, whole messages are
 * parsed, frames applied to a viewer's picture, events checked. Any memory error or
 * leak is a finding; malformed input only ends the connection. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "stream/protocol.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pgl_msg_reader r;
    pgl_msg_reader_init(&r, 1u << 20, 1u << PGL_MSG_HELLO | 1u << PGL_MSG_FRAME |
                                          1u << PGL_MSG_EVENT | 1u << PGL_MSG_BYE);
    pgl_view_image img;
    memset(&img, 0, sizeof img);
    size_t off = 0, piece = 1;
    char err[160];
    while (off < size) {
        /* Pieces of 1 to 64 bytes, as a socket may hand them out. */
        size_t n = size - off < piece ? size - off : piece;
        piece = 1 + (piece * 13 + data[off]) % 64;
        size_t done = 0;
        while (done < n) {
            size_t used = 0;
            int rc = pgl_msg_reader_feed(&r, data + off + done, n - done, &used);
            done += used;
            if (rc < 0)
                goto end;
            if (rc == 0)
                break;
            if (r.type == PGL_MSG_FRAME) {
                if (pgl_view_apply_frame(&img, r.payload, r.length, err, sizeof err) != 0)
                    goto end;
            } else if (r.type == PGL_MSG_EVENT) {
                pgl_msg_event ev;
                if (pgl_msg_parse_event(r.payload, r.length, &ev, err, sizeof err) != 0)
                    goto end;
            }
        }
        off += n;
    }
end:
    pgl_msg_reader_free(&r);
    pgl_view_image_free(&img);
    return 0;
}
