/* A program written for Mesa's OSMesa, unchanged: draws a shaded triangle and writes it
 * as a binary PPM to argv[1]. The install test builds it against the installed PGL. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    enum { W = 32, H = 24 };
    unsigned char *pixels = malloc(W * H * 4);
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    if (!pixels || !ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(0, W, 0, H);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2, 2);
    glColor3f(0, 1, 0); glVertex2f(30, 4);
    glColor3f(0, 0, 1); glVertex2f(12, 22);
    glEnd();
    glFinish();
    FILE *f = fopen(argc > 1 ? argv[1] : "app.ppm", "wb");
    if (!f)
        return 1;
    fprintf(f, "P6 %d %d 255\n", W, H);
    for (int y = H - 1; y >= 0; y--)
        for (int x = 0; x < W; x++)
            fwrite(pixels + (y * W + x) * 4, 1, 3, f);
    fclose(f);
    OSMesaDestroyContext(ctx);
    free(pixels);
    return glGetError() == GL_NO_ERROR ? 0 : 1;
}
