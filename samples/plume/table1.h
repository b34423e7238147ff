/* table1.h: the run's timings, printed like Crockett 1994's table 1 (Crockett, section 5.1).
 *
 * The paper's table gives cumulative seconds for modelling (the graphics calls that
 * describe the scene), rendering, display (the image to the workstation and to an
 * animation file) and the total of simulation plus graphics. Here each rank records per
 * step: the simulation (inject, move, migrate, collide), the modelling (its GL calls up
 * to the frame end), the rendering and the display (display.h splits the frame end).
 * The report takes, per step, the slowest rank's figure of each, sums them over the
 * steps (cumulative, as Crockett 1994) and gives their medians over the steps whose
 * population was full (the steady state the benchmark compares). */
#ifndef PLUME_TABLE1_H
#define PLUME_TABLE1_H

#include <mpi.h>

enum { T1_SIM, T1_MODEL, T1_RENDER, T1_DISPLAY, T1_STEP, T1_COUNT };

typedef struct plume_table1 {
    long steps, cap;
    double *t;          /* steps x T1_COUNT seconds, this rank's */
    long long *population; /* per step, the same on every rank */
} plume_table1;

int plume_table1_init(plume_table1 *tb, long steps);

/* Records step s (0-based): seconds per entry of the enum; T1_STEP is the step's wall
 * time on this rank. */
void plume_table1_step(plume_table1 *tb, long s, const double t[T1_COUNT],
                       long long population);

typedef struct plume_run_info {
    const char *gl;     /* "PGL" or "Mesa" */
    int ranks, width, height;
    long long target;   /* particles of the full plume */
    unsigned long long collisions, left_box; /* summed over ranks */
    double wall;        /* the whole loop, slowest rank */
} plume_run_info;

/* Collective: reduces over comm and prints on rank 0 the table, and one line
 * "plume_bench ..." of medians for samples/plume/bench.sh. */
void plume_table1_report(plume_table1 *tb, const plume_run_info *run, MPI_Comm comm);

void plume_table1_free(plume_table1 *tb);

#endif
