/* Robustness: hostile pixel rectangles and bitmaps (issue 16). A glDrawPixels of a
 * billion pixels (a lazily mapped, zero-filled client image: only the part that can
 * land in the 64 x 48 window may be read), zoom factors of 1e6, 1e-6, 0, -1e30, NaN and
 * infinity, raster positions far outside and not finite, a glBitmap of 2^30 x 2^30 bits
 * around the window, glCopyPixels of INT_MAX sizes and from far outside, in a display
 * list too: each gives a GL error or draws a bounded result, never a crash, and the
 * frame still ends. Exit status 0 when every call returned and the checks held. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int failures;

static void expect(GLenum want, const char *what)
{
    GLenum e = glGetError();
    if (e != want) {
        fprintf(stderr, "%s: error 0x%04x, wanted 0x%04x\n", what, e, want);
        failures++;
    }
}

int main(void)
{
    enum { W = 64, H = 48 };
    static unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    /* A billion luminance bytes, zero pages until touched. */
    const size_t big = 1000000000u;
    unsigned char *huge = calloc(big, 1);
    if (huge) {
        glRasterPos2i(0, 0);
        glDrawPixels(40000, 25000, GL_LUMINANCE, GL_UNSIGNED_BYTE, huge);
        expect(GL_NO_ERROR, "a billion-pixel glDrawPixels");
        glRasterPos2i(-20, -30);
        glDrawPixels(40000, 25000, GL_LUMINANCE, GL_UNSIGNED_BYTE, huge);
        expect(GL_NO_ERROR, "the same, its corner outside");
        glPixelZoom(1e-6f, 1e-6f);
        glDrawPixels(40000, 25000, GL_LUMINANCE, GL_UNSIGNED_BYTE, huge);
        expect(GL_NO_ERROR, "the same, zoomed down");
        glPixelZoom(1.0f, 1.0f);
        glBitmap(30000, 30000, 0.0f, 0.0f, 0.0f, 0.0f, huge);
        expect(GL_NO_ERROR, "a 30000 x 30000 bitmap");
        glNewList(1, GL_COMPILE);
        glDrawPixels(1000, 1000, GL_RGBA, GL_FLOAT, huge);
        glEndList();
        glCallList(1);
        expect(GL_NO_ERROR, "a compiled 1000 x 1000 float image");
        glDeleteLists(1, 1);
        free(huge);
    }
    static unsigned char small[16 * 16 * 4];
    const float zooms[][2] = {{1e6f, 1e6f}, {0.0f, 1.0f}, {-1e30f, 1.0f},
                              {NAN, 1.0f}, {INFINITY, -INFINITY}, {-1.0f, -1.0f}};
    for (size_t k = 0; k < sizeof zooms / sizeof zooms[0]; k++) {
        glPixelZoom(zooms[k][0], zooms[k][1]);
        glRasterPos2i(10, 10);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, small);
        glCopyPixels(0, 0, 16, 16, GL_COLOR);
        expect(GL_NO_ERROR, "a hostile zoom");
    }
    glPixelZoom(1.0f, 1.0f);
    glRasterPos4f(NAN, 1.0f, 0.0f, 1.0f);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, small);
    glBitmap(16, 16, 0.0f, 0.0f, 1.0f, 1.0f, small);
    expect(GL_NO_ERROR, "a NaN raster position");
    glRasterPos2i(10, 10);
    glBitmap(16, 16, 1e30f, -1e30f, INFINITY, NAN, small);
    glBitmap(16, 16, 0.0f, 0.0f, 0.0f, 0.0f, small);
    expect(GL_NO_ERROR, "hostile bitmap origins and moves");
    glDrawPixels(INT_MAX, INT_MAX, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    expect(GL_NO_ERROR, "INT_MAX sizes and a NULL image");
    glDrawPixels(INT_MIN, 1, GL_RGBA, GL_UNSIGNED_BYTE, small);
    expect(GL_INVALID_VALUE, "an INT_MIN width");
    glRasterPos2i(0, 0);
    glCopyPixels(INT_MIN / 2, INT_MIN / 2, INT_MAX, INT_MAX, GL_COLOR);
    glCopyPixels(INT_MAX - 5, 0, INT_MAX, 10, GL_DEPTH);
    glCopyPixels(-100, -100, 300, 300, GL_STENCIL);
    expect(GL_NO_ERROR, "glCopyPixels from far outside");
    glFinish();
    expect(GL_NO_ERROR, "the frame's end");
    OSMesaDestroyContext(ctx);
    if (failures)
        return 1;
    printf("hostile pixels: all calls returned\n");
    return 0;
}
