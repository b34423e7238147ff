/* PGL's communicator as an MPI handle, for the other files of src/comm/ only (the rest of
 * the library never sees <mpi.h>, docs/architecture.md, invariant 4). */
#ifndef PGL_COMM_MPI_H
#define PGL_COMM_MPI_H

#include <mpi.h>

/* The communicator PGL renders with (MPI_COMM_NULL before pgl_comm_init). */
MPI_Comm pgl_comm_handle(void);

#endif
