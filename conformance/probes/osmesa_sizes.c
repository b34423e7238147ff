/* Probe: what OSMesaCreateContextExt makes of the buffer sizes it is asked for, as Mesa
 * answers: a request it cannot satisfy is not refused (NULL is for negative sizes) but
 * met with the nearest buffer it has; a depth request is rounded down to 16 or 24 bits
 * (below 16: no depth buffer), and asking for stencil bits gives Mesa its packed
 * 24-bit depth and 8-bit stencil buffer, so 24 depth bits for any depth request then.
 * The depth, stencil and accumulation bits (16 a channel, alpha included, for any
 * request above 0) are printed, for the RGBA and the RGB format.
 * OSMesaCreateContext is (24, 8, 0) and OSMesaCreateContextAttribs goes through the
 * same rule. */
#include <stdio.h>
#include <stdlib.h>

#include "probe.h"

static unsigned char buffer[4 * 4 * 4];

static void report(const char *what, OSMesaContext c)
{
    if (!c) {
        printf("%s: no context\n", what);
        return;
    }
    if (!OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, 4, 4)) {
        printf("%s: OSMesaMakeCurrent fails\n", what);
        OSMesaDestroyContext(c);
        return;
    }
    GLint depth = -1, stencil = -1, accum[4] = {-1, -1, -1, -1};
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    glGetIntegerv(GL_ACCUM_RED_BITS, &accum[0]);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, &accum[1]);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, &accum[2]);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &accum[3]);
    printf("%s: a context, GL_DEPTH_BITS = %d, GL_STENCIL_BITS = %d, GL_ACCUM_*_BITS = %d %d "
           "%d %d", what, (int)depth, (int)stencil, (int)accum[0], (int)accum[1],
           (int)accum[2], (int)accum[3]);
    probe_error("");
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c);
}

int main(void)
{
    static const int requests[][3] = {
        {0, 0, 0}, {1, 0, 0}, {8, 0, 0}, {15, 0, 0}, {16, 0, 0}, {17, 0, 0}, {23, 0, 0},
        {24, 0, 0}, {25, 0, 0}, {32, 0, 0}, {64, 0, 0},
        {0, 8, 0}, {1, 1, 0}, {16, 1, 0}, {16, 8, 0}, {16, 16, 0}, {24, 8, 0}, {64, 16, 64},
        {16, 0, 16}, {16, 0, 64}, {0, 0, 64},
        {-1, 0, 0}, {16, -1, 0}, {16, 0, -1},
    };
    for (size_t i = 0; i < sizeof requests / sizeof requests[0]; i++) {
        char what[96];
        const int *r = requests[i];
        snprintf(what, sizeof what, "OSMesaCreateContextExt(RGBA, depth %d, stencil %d, accum %d)",
                 r[0], r[1], r[2]);
        report(what, OSMesaCreateContextExt(OSMESA_RGBA, r[0], r[1], r[2], NULL));
    }
    report("OSMesaCreateContext(RGBA)", OSMesaCreateContext(OSMESA_RGBA, NULL));
    report("OSMesaCreateContextExt(RGB, depth 16, stencil 0, accum 16)",
           OSMesaCreateContextExt(OSMESA_RGB, 16, 0, 16, NULL));
    report("OSMesaCreateContextExt(BGRA, depth 0, stencil 0, accum 1)",
           OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 1, NULL));
    const int stencil16[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 16,
                             OSMESA_STENCIL_BITS, 16, OSMESA_ACCUM_BITS, 64, 0};
    report("OSMesaCreateContextAttribs(depth 16, stencil 16, accum 64)",
           OSMesaCreateContextAttribs(stencil16, NULL));
    const int depth64[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 64, 0};
    report("OSMesaCreateContextAttribs(depth 64)", OSMesaCreateContextAttribs(depth64, NULL));
    return 0;
}
