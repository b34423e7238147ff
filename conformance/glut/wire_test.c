/* The viewer's resize event on the wire (src/stream/protocol.c): a resize of whole
 * pixels from 1 to 16384 with action 0 passes; anything else is refused with a reason,
 * as the rest of the untrusted stream is. (The message reader's fuzzer,
 * conformance/fuzz, reaches the same parser.) */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "stream/protocol.h"

static int failures;

static int parses(int type, int action, float x, float y)
{
    pgl_msg_event in = {type, action, 0, 0, x, y}, out;
    uint8_t wire[PGL_PROTO_EVENT_BYTES];
    char err[128] = "";
    pgl_msg_put_event(wire, &in);
    const int ok = pgl_msg_parse_event(wire, sizeof wire, &out, err, sizeof err) == 0;
    if (ok && (out.type != type || out.x != x || out.y != y)) {
        fprintf(stderr, "FAIL: the event came out changed\n");
        failures++;
    }
    if (!ok && !err[0]) {
        fprintf(stderr, "FAIL: a refusal without a reason\n");
        failures++;
    }
    return ok;
}

#define EXPECT(cond)                                                 \
    do {                                                             \
        if (!(cond)) {                                               \
            fprintf(stderr, "FAIL line %d: %s\n", __LINE__, #cond);  \
            failures++;                                              \
        }                                                            \
    } while (0)

int main(void)
{
    EXPECT(parses(PGL_WIRE_RESIZE, 0, 640.0f, 480.0f));
    EXPECT(parses(PGL_WIRE_RESIZE, 0, 1.0f, 16384.0f));
    EXPECT(!parses(PGL_WIRE_RESIZE, 0, 0.0f, 480.0f));
    EXPECT(!parses(PGL_WIRE_RESIZE, 0, 640.0f, -3.0f));
    EXPECT(!parses(PGL_WIRE_RESIZE, 0, 16385.0f, 480.0f));
    EXPECT(!parses(PGL_WIRE_RESIZE, 0, 640.5f, 480.0f));
    EXPECT(!parses(PGL_WIRE_RESIZE, 1, 640.0f, 480.0f));
    EXPECT(!parses(PGL_WIRE_RESIZE, 0, NAN, 480.0f));
    EXPECT(!parses(PGL_WIRE_RESIZE + 1, 0, 640.0f, 480.0f));
    /* The older events still pass. */
    EXPECT(parses(PGL_WIRE_KEY, 1, 0.0f, 0.0f));
    EXPECT(parses(PGL_WIRE_SCROLL, 0, 0.5f, -1.0f));
    if (failures)
        return 1;
    printf("resize on the wire: all checks passed\n");
    return 0;
}
