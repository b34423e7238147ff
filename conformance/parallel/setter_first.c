/* setter_first: a serial program (it never calls MPI) that calls a GL/pgl.h setter
 * before OSMesaCreateContext, run under mpirun on several ranks.
 *
 * The setter loads PGL's settings before PGL has started MPI. The stream mode must
 * still be the one for a program that leaves MPI to PGL: replicated, so every rank's
 * buffer receives the image (with partitioned streams only rank 0's would, and every
 * rank but 0 would draw its rectangle alone, uncompared). Each rank checks its own
 * buffer and says what it found; the test fails on any rank's non-zero exit. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 32, H = 24 };

int main(void)
{
    pglMessageSpans(16);
    static GLubyte pixels[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "setter_first: no context\n");
        return 2;
    }
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glColor3f(1, 0, 0);
    glRectf(4, 4, 28, 20);
    glFinish();

    int failures = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int inside = x >= 4 && x < 28 && y >= 4 && y < 20;
            const GLubyte *p = pixels + (y * W + x) * 4;
            GLubyte want = inside ? 255 : 0;
            failures += p[0] != want || p[1] != 0 || p[2] != 0 || p[3] != 255;
        }
    printf("setter_first rank %d of %d: %d wrong pixels\n", pglRank(), pglSize(), failures);
    OSMesaDestroyContext(ctx);
    return failures ? 1 : 0;
}
