/* A file system that fills up (issue 20): the files a run writes may not fit, and that
 * must never pass in silence. The file-size limit stands in for a full disk, which a
 * test cannot make without privileges: every rank sets RLIMIT_FSIZE to argv[2] bytes and
 * ignores SIGXFSZ, so a write past the limit fails (EFBIG) as one to a full disk fails
 * (ENOSPC): short or refused.
 *
 *   full_disk DIR LIMIT
 * Frame 1 (noise: a PNG of about 200 KB) is too large for the limit (100 KB in the test);
 * frame 2 (one colour) is small enough. pglWriteFrame must answer
 * GL_FALSE for frame 1 on every rank, with a message in pglLastMessage, and GL_TRUE for
 * frame 2 (the run goes on); PGL_OUTPUT's own writes (DIR/auto%03d.ppm, set by the test)
 * must say on stderr that a frame was not written. Exit 0 when all of that holds. */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "FAIL (rank %d): %s\n", pglRank(), what);
        failures++;
    }
}

/* A frame of noise (so that PNG cannot shrink it) or of one colour. */
static void draw(int noisy)
{
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!noisy)
        return;
    glBegin(GL_POINTS);
    unsigned s = 12345;
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            s = s * 1103515245u + 12345u;
            glColor3ub((GLubyte)(s >> 24), (GLubyte)(s >> 16), (GLubyte)(s >> 8));
            glVertex2f((float)x + 0.5f, (float)y + 0.5f);
        }
    glEnd();
}

int main(int argc, char **argv)
{
    if (argc < 3)
        return 2;
    const rlim_t limit = (rlim_t)strtoull(argv[2], NULL, 10);
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit rl = {limit, limit};
    if (setrlimit(RLIMIT_FSIZE, &rl) != 0)
        return 2;
    unsigned char *buffer = malloc(256 * 256 * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 256, 256))
        return 2;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    char path[1024];
    snprintf(path, sizeof path, "%s/big.png", argv[1]);
    draw(1);
    GLboolean ok = pglWriteFrame(path);
    check(ok == GL_FALSE, "pglWriteFrame of a frame past the limit answers GL_FALSE");
    check(strlen(pglLastMessage()) > 0, "and says why in pglLastMessage");
    if (pglRank() == 0)
        printf("the refused frame: %s\n", pglLastMessage());
    snprintf(path, sizeof path, "%s/small.png", argv[1]);
    draw(0);
    /* One colour: a PNG of a few hundred bytes, far under the limit the test sets. */
    check(pglWriteFrame(path) == GL_TRUE, "a frame that fits is written afterwards");
    OSMesaDestroyContext(ctx);
    free(buffer);
    return failures ? 1 : 0;
}
