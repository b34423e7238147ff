/* Frame ends out of step (issue 20): run under mpirun on two ranks, the program breaks
 * the rule that every rank makes the same frame-ending calls in the same order
 * (argv[1]):
 *   read    rank 0 reads the pixels (glReadPixels) where rank 1 calls glFinish, as a
 *           program does that thinks only rank 0 need read;
 *   extra   rank 0 makes one glFinish more than rank 1 before both exit.
 * Either would hang: rank 0's read waits for rows that rank 1 never sends, and the extra
 * glFinish waits for a rank that has exited. The job must end, failing, with a message
 * that says which rank is where (crash_ends.cmake checks it). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    const char *how = argc > 1 ? argv[1] : "read";
    unsigned char *buffer = malloc(32 * 32 * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 32, 32))
        return 2;
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    glClear(GL_COLOR_BUFFER_BIT);
    if (!strcmp(how, "read") && pglRank() == 0) {
        unsigned char pixel[4];
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    } else {
        glFinish();
    }
    if (!strcmp(how, "extra") && pglRank() == 0)
        glFinish();
    printf("rank %d went on\n", pglRank());
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
