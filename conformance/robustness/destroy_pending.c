/* OSMesaDestroyContext with a frame drawn and not ended (issue 13): on every rank at
 * once, then on each rank at its own time (rank 0 draws more first). The frame is
 * dropped, and said so on stderr (destroy_pending.cmake checks the lines); no rank waits
 * for another, since destroying is not collective. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <stdio.h>
#include <stdlib.h>

static void draw(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 1);
    glEnd();
}

int main(void)
{
    unsigned char *buffer = malloc(32 * 32 * 4);
    OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!buffer || !a || !OSMesaMakeCurrent(a, buffer, GL_UNSIGNED_BYTE, 32, 32))
        return 2;
    draw();
    OSMesaDestroyContext(a); /* every rank */
    OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!b || !OSMesaMakeCurrent(b, buffer, GL_UNSIGNED_BYTE, 32, 32))
        return 2;
    draw();
    if (pglRank() == 0)
        draw(); /* rank 0 goes on drawing while rank 1 destroys */
    OSMesaDestroyContext(b);
    printf("rank %d done\n", pglRank());
    free(buffer);
    return 0;
}
