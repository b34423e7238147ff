/* migrate.h: particles that left a rank's slab go to the neighbouring slabs (MPI).
 *
 * Collective over comm (every rank calls it once a step, after plume_move). A particle
 * goes one slab per round towards its owner; rounds repeat until no rank holds a
 * particle outside its slab, so a fast particle, or one crossing empty slabs, still
 * arrives. Received particles are appended, from the left neighbour first, so the
 * order (and with it the run) does not depend on message timing.
 *
 * Returns the particles in the whole box. Out of memory, or a neighbour's count that
 * makes no sense, ends the job with a message (MPI_Abort): the ranks cannot go on in
 * step without the particles. */
#ifndef PLUME_MIGRATE_H
#define PLUME_MIGRATE_H

#include <mpi.h>

#include "dsmc.h"

long long plume_migrate(plume_sim *s, MPI_Comm comm);

/* Gives back the scratch groups (at the end of the run). */
void plume_migrate_free(void);

#endif
