/* Scene: the depth test under all eight glDepthFunc functions, and glDepthMask.
 *
 * Eight columns, one per function (NEVER LESS EQUAL LEQUAL GREATER NOTEQUAL GEQUAL
 * ALWAYS). In each, a reference rectangle is drawn with GL_LESS at depth 0.5; then, with
 * the column's function, three bars cross it: one nearer (0.25), one at the same depth
 * 0.5 drawn from the same window coordinates (GL 1.1 Appendix A makes the two depth
 * values equal within one implementation, so EQUAL must pass), and one farther (0.75).
 * The bottom row repeats the bars with glDepthMask(GL_FALSE) and then draws a grey
 * probe at 0.4 with GL_LESS: it shows the depth buffer was not changed by the bars.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 128, H = 96, COL = 16 };

static void rect_at(float x0, float y0, float x1, float y1, float depth)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, depth);
    glVertex3f(x1, y0, depth);
    glVertex3f(x1, y1, depth);
    glVertex3f(x0, y1, depth);
    glEnd();
}

static void column(int i, GLenum func, float y, int write_depth)
{
    float x = (float)(COL * i);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glColor3f(0.2f, 0.2f, 0.8f);
    rect_at(x + 1, y + 4, x + 15, y + 40, 0.5f);

    glDepthFunc(func);
    glDepthMask(write_depth ? GL_TRUE : GL_FALSE);
    glColor3f(1.0f, 0.3f, 0.3f);
    rect_at(x + 3, y + 2, x + 6, y + 42, 0.25f);
    glColor3f(0.3f, 1.0f, 0.3f);
    rect_at(x + 1, y + 4, x + 15, y + 40, 0.5f); /* same place and depth as the reference */
    glColor3f(1.0f, 1.0f, 0.3f);
    rect_at(x + 10, y + 2, x + 13, y + 42, 0.75f);

    /* A probe drawn at 0.4 with LESS reveals what depth the bars left behind. */
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glColor3f(0.6f, 0.6f, 0.6f);
    rect_at(x + 1, y + 20, x + 15, y + 24, 0.4f);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.png\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, 0.0, -1.0); /* eye z 0..1 becomes depth 0..1 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                     GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    for (int i = 0; i < 8; i++) {
        column(i, funcs[i], 50.0f, 1);
        column(i, funcs[i], 2.0f, 0);
    }
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
