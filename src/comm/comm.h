/* PGL's view of its communicator. Only src/comm/ includes <mpi.h> (DESIGN.md invariant
 * 4); the rest of the library sees ranks as plain integers. */
#ifndef PGL_COMM_H
#define PGL_COMM_H

/* Initialises MPI when the application has not (PGL then finalises it at exit) and
 * selects the communicator. Safe to call more than once. Returns 0 on success. */
int pgl_comm_init(void);

/* This process's rank and the number of ranks; 0 and 1 before pgl_comm_init. */
int pgl_comm_rank(void);
int pgl_comm_size(void);

#endif
