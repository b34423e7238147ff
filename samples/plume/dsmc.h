/* dsmc.h: the plume's particle simulation, one rank's slab of it (no MPI, no GL).
 *
 * A direct-simulation-Monte-Carlo-style gas in a box: a jet on the x = 0 wall injects
 * particles that fly, collide and leave through the open x = PLUME_LX end. The box is
 * x in [0, PLUME_LX), y and z in [-PLUME_HALF, PLUME_HALF], cut into cubic cells of
 * edge PLUME_CELL. The ranks own slabs of whole cell columns along x (columns
 * [c0, c1) on this rank); migrate.c moves particles between neighbouring slabs.
 *
 * One step, in this order: plume_move (flight, wall reflection, outflow), migration,
 * plume_inject (on rank 0, which holds the nozzle: the population is known then, so the
 * jet can top it up exactly), then plume_collide (random pairs within each cell,
 * elastic: momentum and energy are conserved exactly up to rounding).
 * Everything random comes from the rank's own seeded generator and particles are kept
 * in a fixed order, so a run is the same run to run at a given rank count. */
#ifndef PLUME_DSMC_H
#define PLUME_DSMC_H

#include <stddef.h>
#include <stdint.h>

#define PLUME_LX 3.0      /* box length along the jet */
#define PLUME_HALF 1.0    /* half the box's width and height */
#define PLUME_CELL 0.1    /* collision cell edge */
#define PLUME_JET_SPEED 1.0
#define PLUME_DT 0.05     /* the jet's core crosses the box in 60 steps */

typedef struct plume_particle {
    double x[3], v[3];
} plume_particle;

typedef struct plume_sim {
    int ncx, ncy, ncz;      /* cells of the whole box */
    int c0, c1;             /* this rank's cell columns */
    double x0, x1;          /* its slab, [x0, x1) */
    int first, last;        /* owns the x = 0 wall / the open end */
    double collide_rate;    /* pair collision constant: DSMC's Fn * sigma / V_cell */
    uint64_t rng;

    plume_particle *p;
    size_t n, cap;

    /* Per local cell: the largest relative speed seen (the acceptance bound) and the
     * fraction of a candidate pair carried to the next step. */
    double *vr_max, *carry;
    size_t *cell_first;     /* ncells + 1 offsets into order */
    size_t *order, *cell_of, order_cap;

    unsigned long long collisions, left_box;
} plume_sim;

/* Sets up rank's slab of size ranks. target is the population of the full plume: the
 * collision constant scales as 1 / target, as DSMC's particle weight does, so the flow
 * looks alike at any particle count. Returns 0, or -1 when out of memory. */
int plume_sim_init(plume_sim *s, int rank, int size, long target, uint64_t seed);
void plume_sim_free(plume_sim *s);

/* Room for n particles; returns -1 when out of memory. */
int plume_sim_reserve(plume_sim *s, size_t n);

/* Adds count particles from the nozzle (a disc of the x = 0 wall), moving along +x
 * with a thermal spread, placed along their first step's flight. */
int plume_inject(plume_sim *s, long count);

/* Moves every particle by one time step: specular reflection on the side walls and
 * the x = 0 wall, removal past the open end (counted in left_box). */
void plume_move(plume_sim *s);

/* One collision phase over this rank's cells; returns -1 when out of memory. */
int plume_collide(plume_sim *s);

/* Sums of momentum (3) and kinetic energy (unit mass) over this rank's particles,
 * for the conservation check. */
void plume_sums(const plume_sim *s, double sums[4]);

#endif
