/* table1.c: collecting and printing the run's timings (see table1.h). One MPI_Reduce
 * at the end of the run (steps x 5 doubles), nothing during it. */
#include "table1.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int plume_table1_init(plume_table1 *tb, long steps)
{
    memset(tb, 0, sizeof *tb);
    tb->cap = steps > 0 ? steps : 1;
    tb->t = calloc((size_t)tb->cap * T1_COUNT, sizeof *tb->t);
    tb->population = calloc((size_t)tb->cap, sizeof *tb->population);
    return tb->t && tb->population ? 0 : -1;
}

void plume_table1_step(plume_table1 *tb, long s, const double t[T1_COUNT],
                       long long population)
{
    if (s < 0 || s >= tb->cap)
        return;
    memcpy(tb->t + s * T1_COUNT, t, T1_COUNT * sizeof *t);
    tb->population[s] = population;
    if (s + 1 > tb->steps)
        tb->steps = s + 1;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, long n)
{
    if (n <= 0)
        return 0.0;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void plume_table1_report(plume_table1 *tb, const plume_run_info *run, MPI_Comm comm)
{
    int rank;
    MPI_Comm_rank(comm, &rank);
    long n = tb->steps;
    size_t count = (size_t)n * T1_COUNT;
    double *slowest = rank == 0 ? malloc((count ? count : 1) * sizeof *slowest) : NULL;
    MPI_Reduce(tb->t, slowest, (int)count, MPI_DOUBLE, MPI_MAX, 0, comm);
    if (rank != 0)
        return;
    if (!slowest) {
        fprintf(stderr, "plume: out of memory for the report\n");
        return;
    }
    double sum[T1_COUNT] = {0};
    for (long s = 0; s < n; s++)
        for (int k = 0; k < T1_COUNT; k++)
            sum[k] += slowest[s * T1_COUNT + k];
    /* The steady state: the steps drawn with the full population; all steps if none. */
    double *col = malloc((size_t)(n ? n : 1) * sizeof *col);
    double med[T1_COUNT + 1] = {0};
    long full = 0;
    for (long s = 0; s < n; s++)
        full += tb->population[s] == run->target;
    for (int k = 0; col && k <= T1_COUNT; k++) {
        long m = 0;
        for (long s = 0; s < n; s++) {
            if (full && tb->population[s] != run->target)
                continue;
            const double *row = slowest + s * T1_COUNT;
            /* k == T1_COUNT: the graphics of the step, modelling plus rendering. */
            col[m++] = k < T1_COUNT ? row[k] : row[T1_MODEL] + row[T1_RENDER];
        }
        med[k] = median(col, m);
    }
    long long last = n ? tb->population[n - 1] : 0;
    double per = n ? 1e3 / (double)n : 0.0;
    printf("\nplume: %s, %d rank%s, %dx%d, %ld steps, %lld particles at the last step "
           "(%llu collisions, %llu particles left through the open end)\n",
           run->gl, run->ranks, run->ranks == 1 ? "" : "s", run->width, run->height, n, last,
           run->collisions, run->left_box);
    printf("Table 1 (as in Crockett 1994, section 5.1): cumulative time, slowest rank per step\n");
    printf("  %-58s %10s %12s\n", "operation", "seconds", "ms per step");
    static const char *names[] = {
        "Simulation (DSMC: inject, move, migrate, collide)",
        "Modelling (GL calls describing the particles and the box)",
        "Rendering (frame end: geometry, raster, spans, assembly)",
        "Display (frame files, final PNG, stream to pgl-view)",
    };
    for (int k = 0; k < T1_STEP; k++)
        printf("  %-58s %10.3f %12.2f\n", names[k], sum[k], sum[k] * per);
    printf("  %-58s %10.3f %12.2f\n", "Total (simulation + graphics, wall clock)", run->wall,
           run->wall * per);
    printf("Steady state (%ld steps with all %lld particles), median ms per step: "
           "simulation %.2f, modelling %.2f, rendering %.2f, display %.2f\n",
           full, run->target, 1e3 * med[T1_SIM], 1e3 * med[T1_MODEL], 1e3 * med[T1_RENDER],
           1e3 * med[T1_DISPLAY]);
    printf("plume_bench gl=%s ranks=%d width=%d height=%d particles=%lld steps=%ld "
           "full_steps=%ld sim_ms=%.3f model_ms=%.3f render_ms=%.3f graphics_ms=%.3f "
           "display_ms=%.3f step_ms=%.3f total_s=%.3f\n",
           run->gl, run->ranks, run->width, run->height, last, n, full, 1e3 * med[T1_SIM],
           1e3 * med[T1_MODEL], 1e3 * med[T1_RENDER], 1e3 * med[T1_COUNT],
           1e3 * med[T1_DISPLAY], 1e3 * med[T1_STEP], run->wall);
    fflush(stdout);
    free(col);
    free(slowest);
}

void plume_table1_free(plume_table1 *tb)
{
    free(tb->t);
    free(tb->population);
    memset(tb, 0, sizeof *tb);
}
