/* Hostile input to the accumulation buffer and to antialiasing (issue 15): glAccum with
 * NaN, infinite and huge values under a scissor box far larger than the window;
 * smooth points, lines and triangles with sizes and widths of 1e30, NaN and infinite
 * coordinates and huge triangles, scissored and not. Each must give no error beyond
 * GL's and no sanitizer report; the image is not checked. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 64, H = 48 };

static void primitives(void)
{
    const float bad[] = {0.0f, NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 3.5f};
    const int n = (int)(sizeof bad / sizeof bad[0]);
    glBegin(GL_POINTS);
    for (int i = 0; i < n; i++)
        glVertex2f(bad[i], bad[(i + 3) % n]);
    glEnd();
    glBegin(GL_LINES);
    for (int i = 0; i < n; i++) {
        glVertex2f(bad[i], bad[(i + 1) % n]);
        glVertex2f(bad[(i + 2) % n], bad[(i + 5) % n]);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        glVertex2f(bad[i], -1.0f);
        glVertex2f(bad[(i + 4) % n], bad[(i + 1) % n]);
        glVertex2f(0.0f, bad[(i + 2) % n]);
    }
    glVertex2f(-1e30f, -1.0f);
    glVertex2f(1e30f, -1.0f);
    glVertex2f(0.0f, 1e30f);
    glEnd();
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 16, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glEnable(GL_POINT_SMOOTH);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_POLYGON_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const float sizes[] = {1e30f, 0.001f, 300.0f, 2.5f};
    for (int s = 0; s < 4; s++) {
        glPointSize(sizes[s]);
        glLineWidth(sizes[s]);
        primitives();
        glEnable(GL_SCISSOR_TEST);
        glScissor(5, 7, 11, 13);
        primitives();
        glDisable(GL_SCISSOR_TEST);
    }
    const float values[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 0.5f};
    const GLenum ops[] = {GL_LOAD, GL_ACCUM, GL_MULT, GL_ADD, GL_RETURN};
    glEnable(GL_SCISSOR_TEST);
    glScissor(-2000000000, -2000000000, 2147483647, 2147483647);
    for (int v = 0; v < 6; v++)
        for (int o = 0; o < 5; o++)
            glAccum(ops[o], values[v]);
    glClearAccum(NAN, INFINITY, -INFINITY, 1e30f);
    glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    glScissor(W - 1, H - 1, 2147483647, 2147483647);
    glAccum(GL_RETURN, 2.0f);
    glFinish();
    GLenum error = glGetError();
    OSMesaDestroyContext(ctx);
    free(buffer);
    if (error != GL_NO_ERROR) {
        printf("unexpected GL error 0x%04x\n", error);
        return 1;
    }
    printf("hostile accumulation and antialiasing: no error, no crash\n");
    return 0;
}
