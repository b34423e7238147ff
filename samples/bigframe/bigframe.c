/* bigframe: a huge frame written in parallel, and what it costs each rank in memory.
 *
 *   mpirun -np 4 bigframe [--size N] [--out DIR] [--depth BITS]
 *
 * Renders one N x N frame (default 16384, the largest OSMesa window) of large and small
 * triangles, then writes it with pglWriteFrame as DIR/bigframe.png and DIR/bigframe.ppm
 * (each rank writes its own rows; no rank holds the image). Every rank reports its peak
 * resident memory (getrusage) against docs/architecture.md, invariant 3: its framebuffer share
 * W x ceil(H / p) x bytes per pixel (colour 4, depth 4 when there is one), plus the
 * exchange cap, plus its recorded geometry, plus the process's baseline before the first
 * context (MPI and the libraries). The program initialises MPI itself, so streams are
 * partitioned and only rank 0's buffer receives the image, as in a simulation that
 * writes frames: that buffer is the application's and is reported apart. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <mpi.h>
#include <GL/pgl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>

static double peak_mib(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_maxrss / 1024.0; /* kilobytes on Linux */
}

static double file_mib(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (double)st.st_size / (1024.0 * 1024.0) : -1.0;
}

int main(int argc, char **argv)
{
    int size = 16384, depth = 16;
    const char *dir = ".";
    for (int i = 1; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--size") == 0)
            size = atoi(argv[i + 1]);
        else if (strcmp(argv[i], "--out") == 0)
            dir = argv[i + 1];
        else if (strcmp(argv[i], "--depth") == 0)
            depth = atoi(argv[i + 1]);
    }
    MPI_Init(&argc, &argv);
    int rank, p;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &p);
    const double baseline = peak_mib();

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, 0, 0, NULL);
    /* Every rank binds a buffer, as OSMesa requires; only rank 0's is written, so the
     * others' pages are never touched and take no memory. */
    unsigned char *buf = malloc((size_t)size * size * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, size, size)) {
        fprintf(stderr, "rank %d: no context or buffer\n", rank);
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    /* Partitioned streams: each rank draws its own triangles, every rank the same
     * cooperative state. */
    double t0 = MPI_Wtime();
    glViewport(0, 0, size, size);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    unsigned seed = 12345u + 977u * (unsigned)rank;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 2000; i++) {
        float cx, cy, r;
        seed = seed * 1103515245u + 12345u;
        cx = (float)(seed >> 8) / 16777216.0f;
        seed = seed * 1103515245u + 12345u;
        cy = (float)(seed >> 8) / 16777216.0f;
        r = i < 20 ? 0.3f : 0.02f;
        glColor3f(cx, cy, 1.0f - cx);
        glVertex3f(cx - r, cy - r, cx - 0.5f);
        glColor3f(1.0f - cy, cx, cy);
        glVertex3f(cx + r, cy - r * 0.5f, cy - 0.5f);
        glColor3f(cy, 1.0f - cx, cx);
        glVertex3f(cx, cy + r, 0.0f);
    }
    glEnd();
    glFinish();
    double t_render = MPI_Wtime() - t0;
    PGLframestats st;
    pglGetFrameStats(&st);

    char png[4096], ppm[4096];
    snprintf(png, sizeof png, "%s/bigframe.png", dir);
    snprintf(ppm, sizeof ppm, "%s/bigframe.ppm", dir);
    double t1 = MPI_Wtime();
    GLboolean ok_png = pglWriteFrame(png);
    double t_png = MPI_Wtime() - t1;
    t1 = MPI_Wtime();
    GLboolean ok_ppm = pglWriteFrame(ppm);
    double t_ppm = MPI_Wtime() - t1;
    if (!ok_png || !ok_ppm) {
        if (rank == 0)
            fprintf(stderr, "bigframe: %s\n", pglLastMessage());
        MPI_Abort(MPI_COMM_WORLD, 1);
    }

    /* The invariant's figure for this rank. */
    const double mib = 1024.0 * 1024.0;
    const size_t rows = ((size_t)size + (size_t)p - 1) / (size_t)p;
    const double share = (double)size * (double)rows * (4.0 + (depth ? 4.0 : 0.0)) / mib;
    const double exchange = p > 1 ? (double)st.exchange_bytes / mib : 0.0;
    const double geometry = (double)st.stream_bytes / mib;
    const double app = rank == 0 ? (double)size * size * 4.0 / mib : 0.0;
    const double bound = baseline + share + exchange + geometry + app;
    double peak = peak_mib();
    double all[8] = {peak, baseline, share, exchange, geometry, app, bound, 0};
    double *table = rank == 0 ? malloc(sizeof all * (size_t)p) : NULL;
    MPI_Gather(all, 8, MPI_DOUBLE, table, 8, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (rank == 0) {
        printf("bigframe %dx%d on %d ranks: render+assembly %.2f s (assembly %.2f s), "
               "PNG write %.2f s (%.1f MiB), PPM write %.2f s (%.1f MiB)\n",
               size, size, p, t_render, st.assembly, t_png, file_mib(png), t_ppm, file_mib(ppm));
        printf("rank  peak RSS MiB  = baseline + share + exchange + geometry + app buffer"
               " -> bound MiB   peak - bound\n");
        for (int r = 0; r < p; r++) {
            const double *t = table + 8 * r;
            printf("%4d  %12.1f    %8.1f  %7.1f  %8.1f  %8.1f  %10.1f  %9.1f   %+8.1f\n", r,
                   t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[0] - t[6]);
        }
        printf("(peak - bound: the bounded buffers of assembly and output, a few MiB each; "
               "no whole image beyond rank 0's own buffer)\n");
        free(table);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    MPI_Finalize();
    return 0;
}
