/* Benchmark of display-list replay: a list of n state calls (state_calls.h) compiled
 * once and called r times, nothing drawn. Meant for instruction counts, which the
 * machine's load does not change:
 *   valgrind --tool=callgrind --toggle-collect=replay list_replay_bench 10000 100
 * counts only the calls of the list. Plain GL 1.1 + OSMesa: it links against any
 * libpgl (or Mesa) to compare builds. Arguments: n (default 10000), r (default 100). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "state_calls.h"

/* Not inlined, so that callgrind can collect exactly this. */
__attribute__((noinline)) void replay(GLuint list, int r)
{
    for (int i = 0; i < r; i++)
        glCallList(list);
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 10000;
    int r = argc > 2 ? atoi(argv[2]) : 100;
    if (n < 1 || r < 1) {
        fprintf(stderr, "usage: %s [calls per list] [calls of the list]\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    void *buffer = malloc(8 * 8 * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    for (int k = 0; k < n; k++)
        state_call(k);
    glEndList();
    replay(list, r);
    GLenum error = glGetError();
    glFinish();
    printf("%d state calls replayed %d times: %s\n", n, r,
           error == GL_NO_ERROR ? "no error" : "error");
    OSMesaDestroyContext(ctx);
    free(buffer);
    return error == GL_NO_ERROR ? 0 : 1;
}
