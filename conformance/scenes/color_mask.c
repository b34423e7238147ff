/* Scene: glColorMask on drawing (GL 1.1 section 4.2.2).
 *
 * A white-to-grey background, then sixteen squares, one per combination of the four
 * channel masks, each drawn in magenta-ish (1, 0, 0.5, 0) so every enabled channel
 * changes visibly. The alpha channel is written to the picture, so the alpha mask shows.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 64, H = 64 };

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.png\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, W, 0.0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.6f, 0.8f, 0.2f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);

    for (int m = 0; m < 16; m++) {
        glColorMask(m & 1 ? GL_TRUE : GL_FALSE, m & 2 ? GL_TRUE : GL_FALSE,
                    m & 4 ? GL_TRUE : GL_FALSE, m & 8 ? GL_TRUE : GL_FALSE);
        glColor4f(1.0f, 0.0f, 0.5f, 0.0f);
        glRecti(16 * (m % 4) + 2, 16 * (m / 4) + 2, 16 * (m % 4) + 14, 16 * (m / 4) + 14);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glFinish();

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
