/* A crash ends the process and the job (issue 20): run under mpirun on two ranks, the
 * program crashes on rank 1 after a frame, as a careless program does (argv[1]):
 *   double   OSMesaDestroyContext twice: glibc's abort on a double free, inside malloc
 *   segv     a write through a NULL pointer
 *   abort    abort()
 *   exit     exit(0) in the middle of the frame loop: a normal end of one rank only
 * Rank 0 then waits in the next frame end for ever. The job must end, with a failing
 * status, within the driver's limit (crash_ends.cmake): Open MPI's own signal handlers,
 * which PGL's MPI_Init would otherwise leave installed, deadlock on the double free;
 * after exit(), MPI_Finalize on rank 1 waits for rank 0, which waits for rank 1. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    const char *how = argc > 1 ? argv[1] : "double";
    unsigned char *buffer = malloc(32 * 32 * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 32, 32))
        return 2;
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    if (pglRank() == 1) {
        if (!strcmp(how, "segv")) {
            volatile int *volatile nowhere = NULL;
            *nowhere = 1;
        } else if (!strcmp(how, "abort")) {
            abort();
        } else if (!strcmp(how, "exit")) {
            exit(0);
        } else {
            OSMesaDestroyContext(ctx);
            OSMesaDestroyContext(ctx);
        }
        printf("rank 1 survived its crash\n");
        return 3;
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish(); /* collective: rank 1 never comes */
    printf("rank 0 finished a frame rank 1 never joined\n");
    return 4;
}
