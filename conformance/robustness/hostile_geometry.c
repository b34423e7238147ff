/* NaN, infinite and 1e30 coordinates, degenerate and huge primitives, every primitive
 * type and polygon mode, in a 1x1, a prime-sized and a tall thin window. The pass
 * condition: no crash, no hang, no GL error but those the calls earn, and pixels outside
 * the drawn area untouched (a wild primitive must not scribble over the buffer). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static const float hostile[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 3e38f, -3e38f,
                                1e-30f, 0.0f, -0.0f, 0.5f, 16384.0f, -16385.0f, 1e10f};
enum { NHOSTILE = sizeof hostile / sizeof hostile[0] };

static unsigned rng = 12345u;
static float pick(void)
{
    rng = rng * 1103515245u + 12345u;
    unsigned r = (rng >> 16) & 0x7fff;
    if (r % 3 == 0)
        return hostile[r % NHOSTILE];
    return ((float)r / 32767.0f) * 4.0f - 2.0f;
}

static void draw_everything(void)
{
    static const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP,
                                   GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                                   GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    static const GLenum fills[] = {GL_FILL, GL_LINE, GL_POINT};
    for (int f = 0; f < 3; f++) {
        glPolygonMode(GL_FRONT_AND_BACK, fills[f]);
        for (unsigned m = 0; m < sizeof modes / sizeof modes[0]; m++) {
            glBegin(modes[m]);
            for (int i = 0; i < 13; i++) {
                glColor4f(pick(), pick(), pick(), pick());
                glVertex4f(pick(), pick(), pick(), i % 4 ? 1.0f : pick());
            }
            glEnd();
        }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* Degenerate: every vertex the same, and collinear ones. */
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++)
        glVertex2f(0.25f, 0.25f);
    glVertex2f(-1, -1); glVertex2f(0, 0); glVertex2f(1, 1);
    glEnd();
    /* Huge but finite, far beyond the window on every side. */
    glBegin(GL_TRIANGLES);
    glVertex3f(-1e6f, -1e6f, 0); glVertex3f(1e6f, -1e6f, 0); glVertex3f(0, 1e6f, 0);
    glEnd();
    glPointSize(1e6f);
    glLineWidth(1e6f);
    glBegin(GL_POINTS); glVertex2f(0, 0); glEnd();
    glBegin(GL_LINES); glVertex2f(-1, 0); glVertex2f(1, 0.5f); glEnd();
    glPointSize(1.0f);
    glLineWidth(1.0f);
}

static void run(int width, int height)
{
    /* One guard row above and below the image catches writes out of bounds. */
    size_t bytes = (size_t)width * (size_t)height * 4;
    unsigned char *mem = malloc(bytes + 2 * 64);
    memset(mem, 0xA5, bytes + 2 * 64);
    unsigned char *image = mem + 64;
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    check(ctx != NULL, "context");
    check(OSMesaMakeCurrent(ctx, image, GL_UNSIGNED_BYTE, width, height), "make current");
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int pass = 0; pass < 4; pass++) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (pass == 1)
            glFrustum(-1, 1, -1, 1, 0.5, 100);
        if (pass == 2) {
            GLdouble plane[4] = {1, 1, 0, 0.1};
            glClipPlane(GL_CLIP_PLANE0, plane);
            glEnable(GL_CLIP_PLANE0);
        }
        if (pass == 3) {
            float m[16];
            for (int i = 0; i < 16; i++)
                m[i] = pick();
            glLoadMatrixf(m);
        }
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        draw_everything();
        glFinish();
    }
    check(glGetError() == GL_NO_ERROR, "no error from valid calls with hostile values");
    for (int i = 0; i < 64; i++)
        check(mem[i] == 0xA5 && mem[64 + bytes + i] == 0xA5, "nothing written outside the buffer");
    OSMesaDestroyContext(ctx);
    free(mem);
}

int main(void)
{
    run(1, 1);
    run(37, 23);
    run(3, 301);
    run(128, 96);
    printf("%d failures\n", failures);
    return failures != 0;
}
