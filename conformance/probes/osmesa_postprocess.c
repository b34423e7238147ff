/* Probe: OSMesaPostprocess where Mesa 22 refuses, with PGL answering alike: a filter name
 * it does not know (or the empty one), any name once the context has been made current,
 * and an enable value of 0 (off). Each case prints what a clear and a triangle left in
 * the application's buffer and in glReadPixels, and the GL error: the picture must be
 * the unfiltered one. The filters Mesa does run (pp_noblue ...) are in
 * docs/differences.md: PGL has none. */
#include <stdio.h>
#include <string.h>

#include "probe.h"

enum { W = 8, H = 8 };

/* filter NULL: no call at all (a NULL name crashes Mesa). */
static void run(const char *what, const char *filter, unsigned value, int after_current)
{
    static unsigned char buffer[W * H * 4];
    memset(buffer, 0, sizeof buffer);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) {
        printf("%s: no context\n", what);
        return;
    }
    if (filter && !after_current)
        OSMesaPostprocess(ctx, filter, value);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        printf("%s: OSMesaMakeCurrent fails\n", what);
        OSMesaDestroyContext(ctx);
        return;
    }
    if (filter && after_current)
        OSMesaPostprocess(ctx, filter, value);
    glClearColor(0.2f, 0.6f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.5f, 0.25f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
    glFinish();
    GLubyte read[4] = { 0, 0, 0, 0 };
    glReadPixels(W - 1, H - 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    const unsigned char *low = buffer, *high = buffer + ((H - 1) * W + W - 1) * 4;
    printf("%s: buffer (0,0) %d %d %d %d, (7,7) %d %d %d %d, glReadPixels (7,7) %d %d %d %d",
           what, low[0], low[1], low[2], low[3], high[0], high[1], high[2], high[3], read[0],
           read[1], read[2], read[3]);
    probe_error("");
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}

int main(void)
{
    run("no OSMesaPostprocess", NULL, 0, 1);
    run("unknown filter pp_bogus", "pp_bogus", 1, 0);
    run("empty filter name", "", 1, 0);
    run("a name with a known prefix, pp_noblue2", "pp_noblue2", 1, 0);
    run("pp_noblue after OSMesaMakeCurrent", "pp_noblue", 1, 1);
    run("pp_nored after OSMesaMakeCurrent", "pp_nored", 3, 1);
    run("pp_noblue off (0)", "pp_noblue", 0, 0);
    run("pp_celshade off (0)", "pp_celshade", 0, 0);
    return 0;
}
