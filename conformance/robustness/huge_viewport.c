/* The largest window (16384 x 16384) and viewports beyond it: GL_MAX_VIEWPORT_DIMS is
 * honoured, a huge viewport is clamped, and drawing into the big window works. Also a
 * 1-pixel viewport. Memory stays that of the framebuffer (about 1 GiB here). An argument
 * gives a smaller big window. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

int main(int argc, char **argv)
{
    GLint dims[2];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char small[4 * 4 * 4];
    check(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 4, 4), "bind small");
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    check(dims[0] == 16384 && dims[1] == 16384, "max viewport dims");
    glViewport(0, 0, 1 << 30, 1 << 30);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    check(vp[2] == 16384 && vp[3] == 16384, "viewport clamped to the maximum");
    glViewport(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex2f(-1, -1); glVertex2f(3, -1); glVertex2f(-1, 3);
    glEnd();
    glFinish();
    check(small[0] == 255 && small[4] == 0, "1-pixel viewport draws one pixel");
    check(!OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 16385, 4), "too wide refused");

    /* The largest window by default; a smaller one on request (sanitized builds, where a
     * gigabyte of shadowed memory takes minutes to clear). */
    const int n = argc > 1 ? atoi(argv[1]) : 16384;
    unsigned char *big = malloc((size_t)n * n * 4);
    check(big != NULL, "allocate 1 GiB");
    if (big && OSMesaMakeCurrent(ctx, big, GL_UNSIGNED_BYTE, n, n)) {
        glViewport(0, 0, n, n);
        glClearColor(0, 0, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0, 0);
        glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(-1, 1);
        glEnd();
        glFinish();
        check(big[0] == 255 && big[2] == 0, "bottom-left is red");
        size_t top_right = ((size_t)(n - 1) * n + (n - 1)) * 4;
        check(big[top_right] == 0 && big[top_right + 2] == 255, "top-right is the clear colour");
    }
    free(big);
    OSMesaDestroyContext(ctx);
    printf("%d failures\n", failures);
    return failures != 0;
}
