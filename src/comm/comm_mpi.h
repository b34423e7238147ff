/* PGL's communicator as an MPI handle, for the other files of src/comm/ only (the rest of
 * the library never sees <mpi.h>, docs/architecture.md, invariant 4). */
#ifndef PGL_COMM_MPI_H
#define PGL_COMM_MPI_H

#include <mpi.h>

/* The communicator PGL renders with (MPI_COMM_NULL before pgl_comm_init). */
MPI_Comm pgl_comm_handle(void);

/* At PGL's own MPI_Init: the communicator of the wait at exit (comm/exit.c). Returns 0
 * or -1. */
struct pgl_comm_state;
int pgl_comm_exit_prepare(struct pgl_comm_state *c);
/* At exit, before MPI_Finalize: waits for every rank to exit too, or ends the job. */
void pgl_comm_exit_wait(struct pgl_comm_state *c);

#endif
