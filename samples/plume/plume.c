/* plume: Crockett 1994's DSMC demonstration in small (Crockett, section 5.1, figure 9 and
 * table 1). A jet fires gas into a box; the gas flies, collides and leaves through the
 * far end; every timestep each MPI rank draws the particles of its own slab of the box
 * as points coloured by speed, and PGL puts the frame together.
 *
 *   mpirun -np 2 plume [--particles N] [--size W H] [--steps S] [--fill F] [--seed S]
 *                      [--frames PATTERN] [--png FILE] [--listen ADDR] [--codec C]
 *                      [--check] [--quiet]
 *   defaults: 176712 particles (Crockett 1994's), 800x640, 100 steps, fill 40, seed 1
 *
 * --particles is the population of the full plume: the jet injects N / F particles a
 * step until N are in the box, then as many as leave it, so the count grows from 0 and
 * then holds at N, as in Crockett 1994's run. --frames writes every step's frame (a
 * pglOutputPattern such as frames/plume%04d.png), --png the last one; --listen streams
 * to pgl-view (drags turn the box, the wheel zooms, Q ends the run). --check verifies
 * every step that collisions conserve momentum and energy and that migration loses no
 * particle (exit status 3 if not). At the end rank 0 prints Crockett 1994's table 1.
 *
 * An SPMD program: it calls MPI_Init itself, so PGL renders partitioned streams (each
 * rank's own particles; the cooperative state alike on every rank). The same source
 * builds against Mesa's OSMesa (plume_mesa, one rank, --png only) for the benchmark.
 * Each rank's generator is seeded from --seed and its rank, so a run gives the same
 * images every time at a given rank count. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mpi.h>
#include <GL/gl.h>
#include <GL/osmesa.h>

#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif

#include "display.h"
#include "draw.h"
#include "dsmc.h"
#include "migrate.h"
#include "table1.h"

typedef struct options {
    long long particles;
    int width, height;
    long steps, fill;
    unsigned long long seed;
    const char *png;
    plume_display_options display;
    int check, quiet;
} options;

static int parse_long(const char *s, long long lo, long long hi, long long *out)
{
    char *end;
    long long v = strtoll(s, &end, 10);
    if (end == s || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

/* Returns 0, or 2 (the exit status) after saying what was wrong on rank 0. */
static int parse(int argc, char **argv, options *o, int rank)
{
    memset(o, 0, sizeof *o);
    o->particles = 176712;
    o->width = 800;
    o->height = 640;
    o->steps = 100;
    o->fill = 40;
    o->seed = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        long long v, v2;
        int more = i + 1 < argc;
        if (!strcmp(a, "--particles") && more && !parse_long(argv[i + 1], 0, 100000000, &v)) {
            o->particles = v;
            i++;
        } else if (!strcmp(a, "--size") && i + 2 < argc &&
                   !parse_long(argv[i + 1], 1, 16384, &v) &&
                   !parse_long(argv[i + 2], 1, 16384, &v2)) {
            o->width = (int)v;
            o->height = (int)v2;
            i += 2;
        } else if (!strcmp(a, "--steps") && more && !parse_long(argv[i + 1], 1, 10000000, &v)) {
            o->steps = (long)v;
            i++;
        } else if (!strcmp(a, "--fill") && more && !parse_long(argv[i + 1], 1, 10000000, &v)) {
            o->fill = (long)v;
            i++;
        } else if (!strcmp(a, "--seed") && more &&
                   !parse_long(argv[i + 1], 0, 1LL << 62, &v)) {
            o->seed = (unsigned long long)v;
            i++;
        } else if (!strcmp(a, "--frames") && more) {
            o->display.frames = argv[++i];
        } else if (!strcmp(a, "--png") && more) {
            o->png = argv[++i];
        } else if (!strcmp(a, "--listen") && more) {
            o->display.listen = argv[++i];
        } else if (!strcmp(a, "--codec") && more) {
            o->display.codec = argv[++i];
        } else if (!strcmp(a, "--check")) {
            o->check = 1;
        } else if (!strcmp(a, "--quiet")) {
            o->quiet = 1;
        } else {
            if (rank == 0)
                fprintf(stderr, "plume: bad argument %s (see the header of plume.c:\n"
                        "  --particles N --size W H --steps S --fill F --seed S --frames "
                        "PATTERN --png FILE --listen ADDR --codec rle|zlib|lz4 --check "
                        "--quiet)\n", a);
            return 2;
        }
    }
    return 0;
}

/* The conservation check of one step (--check): collisions keep each rank's momentum
 * and energy, migration keeps the population. Returns 1 when something broke. */
static int conserved(const double before[4], const double after[4])
{
    double scale = fabs(before[3]) + 1.0;
    for (int k = 0; k < 4; k++)
        if (fabs(after[k] - before[k]) > 1e-9 * scale)
            return 0;
    return 1;
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm comm = MPI_COMM_WORLD;
    int rank, size;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    options o;
    int rc = parse(argc, argv, &o, rank);
    if (rc) {
        MPI_Finalize();
        return rc;
    }
#ifndef PGL_H
    if (size != 1) {
        if (rank == 0)
            fprintf(stderr, "plume: the Mesa build draws on one rank only (run -np 1)\n");
        MPI_Finalize();
        return 2;
    }
#else
    pglStreams(PGL_PARTITIONED); /* the default for a program that calls MPI_Init; said */
#endif

    unsigned char *buf = malloc((size_t)o.width * (size_t)o.height * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int ok = buf && ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, o.width, o.height);
    plume_sim sim;
    plume_table1 tb;
    plume_arrays arrays = {0};
    ok = ok && plume_sim_init(&sim, rank, size, (long)o.particles, o.seed) == 0;
    ok = ok && plume_table1_init(&tb, o.steps) == 0;
    int all_ok;
    MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, comm);
    if (!all_ok) {
        if (rank == 0)
            fprintf(stderr, "plume: no context or no memory for %dx%d\n", o.width, o.height);
        MPI_Abort(comm, 1);
    }
#ifdef PGL_H
    /* The vertex arrays stay untouched until the frame has ended (draw.c refills them
     * only at the next step), so PGL may keep references instead of copies. */
    pglArraysStable(GL_TRUE);
#endif
    if (plume_display_setup(&o.display, rank) != 0) {
        OSMesaDestroyContext(ctx);
        MPI_Finalize();
        return 2;
    }

    plume_view view;
    plume_view_reset(&view);
    long long population = 0, rate = (o.particles + o.fill - 1) / o.fill;
    int quit = 0, broken = 0, png_failed = 0, png_written = 0;
    long s = 0;
    double t_start = MPI_Wtime();
    for (; s < o.steps && !quit && !broken; s++) {
        double t[T1_COUNT], t0 = MPI_Wtime(), sums[2][4];
        unsigned long long gone = sim.left_box;
        plume_move(&sim);
        population = plume_migrate(&sim, comm);
        /* Rank 0 holds the nozzle; every rank knows the population, and so how many the
         * jet adds: its rate until the plume is full, then what left. */
        long long inject = o.particles - population < rate ? o.particles - population : rate;
        if (rank == 0 && plume_inject(&sim, (long)inject) != 0) {
            fprintf(stderr, "plume: out of memory for %lld particles\n", o.particles);
            MPI_Abort(comm, 1);
        }
        population += inject;
        if (o.check)
            plume_sums(&sim, sums[0]);
        if (plume_collide(&sim) != 0) {
            fprintf(stderr, "plume: rank %d out of memory for its cells\n", rank);
            MPI_Abort(comm, 1);
        }
        if (o.check) {
            /* population = the last one + injected - left, summed over the ranks */
            plume_sums(&sim, sums[1]);
            long long d[2] = {(long long)(sim.left_box - gone), conserved(sums[0], sums[1])};
            long long g[2];
            MPI_Allreduce(d, g, 2, MPI_LONG_LONG, MPI_SUM, comm);
            static long long expected;
            expected += inject - g[0];
            if (g[1] != size || expected != population) {
                if (rank == 0)
                    fprintf(stderr, "plume: check failed at step %ld: %lld of %d ranks "
                            "conserved momentum and energy; population %lld, expected %lld\n",
                            s, g[1], size, population, expected);
                broken = 1;
            }
        }
        double t1 = MPI_Wtime();
        if (plume_draw(&sim, &arrays, &view, rank, o.width, o.height) != 0) {
            fprintf(stderr, "plume: rank %d out of memory for its vertex arrays\n", rank);
            MPI_Abort(comm, 1);
        }
        double t2 = MPI_Wtime();
        /* Events delivered at the last frame end: a Q makes this step the last one, and
         * it still writes the final picture. */
        plume_poll_events(&view, &quit);
        const char *png = s + 1 == o.steps || quit ? o.png : NULL;
        png_failed |= plume_frame_end(png, buf, o.width, o.height, &t[T1_RENDER],
                                      &t[T1_DISPLAY]) != 0;
        png_written |= png != NULL;
        t[T1_SIM] = t1 - t0;
        t[T1_MODEL] = t2 - t1;
        t[T1_STEP] = MPI_Wtime() - t0;
        plume_table1_step(&tb, s, t, population);
        if (!o.quiet && rank == 0 && (s % 10 == 9 || s + 1 == o.steps))
            printf("plume: step %ld, %lld particles\n", s + 1, population), fflush(stdout);
    }
    double wall = MPI_Wtime() - t_start, slowest_wall = 0;
    MPI_Reduce(&wall, &slowest_wall, 1, MPI_DOUBLE, MPI_MAX, 0, comm);
    unsigned long long mine[2] = {sim.collisions, sim.left_box}, all[2] = {0, 0};
    MPI_Reduce(mine, all, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, comm);
    plume_run_info run = {plume_gl_name(), size, o.width, o.height, o.particles,
                          all[0], all[1], slowest_wall};
    plume_table1_report(&tb, &run, comm);
    /* The slabs' shares: the jet enters rank 0's slab, so the split is uneven until
     * the plume has filled the box. */
    long long mine_n = (long long)sim.n;
    long long *per_rank = rank == 0 ? malloc(sizeof(long long) * (size_t)size) : NULL;
    MPI_Gather(&mine_n, 1, MPI_LONG_LONG, per_rank, 1, MPI_LONG_LONG, 0, comm);
    if (rank == 0 && per_rank) {
        printf("plume: particles per rank at the last step:");
        for (int r = 0; r < size; r++)
            printf(" %lld", per_rank[r]);
        printf("\n");
    }
    free(per_rank);
    if (rank == 0 && png_written && !png_failed)
        printf("plume: wrote %s\n", o.png);

    plume_table1_free(&tb);
    plume_arrays_free(&arrays);
    plume_migrate_free();
    plume_sim_free(&sim);
    OSMesaDestroyContext(ctx);
    free(buf);
    MPI_Finalize();
    if (broken)
        return 3;
    return png_failed ? 1 : 0;
}
