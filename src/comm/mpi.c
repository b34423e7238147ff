/* MPI start-up and shut-down on the application's behalf.
 *
 * A program written for OSMesa never calls MPI; run under mpirun (or alone, as a
 * singleton) it still gets a communicator: PGL calls MPI_Init_thread at the first context
 * and MPI_Finalize at exit. A program that initialises MPI itself keeps that job. */
#include "comm/comm.h"

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

#include "pgl_visibility.h"
#include <GL/pgl.h>

static int initialised_by_pgl;
static int comm_ready;
static MPI_Comm pgl_comm = MPI_COMM_NULL;
static int comm_rank, comm_size = 1;

static void finalize_at_exit(void)
{
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) {
        if (pgl_comm != MPI_COMM_NULL)
            MPI_Comm_free(&pgl_comm);
        MPI_Finalize();
    }
}

int pgl_comm_init(void)
{
    if (comm_ready)
        return 0;
    int initialized = 0, finalized = 0;
    MPI_Initialized(&initialized);
    MPI_Finalized(&finalized);
    if (finalized)
        return -1;
    if (!initialized) {
        int provided;
        if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
            return -1;
        initialised_by_pgl = 1;
        atexit(finalize_at_exit);
    }
    /* A private duplicate keeps PGL's messages apart from the application's. */
    if (MPI_Comm_dup(MPI_COMM_WORLD, &pgl_comm) != MPI_SUCCESS)
        return -1;
    MPI_Comm_rank(pgl_comm, &comm_rank);
    MPI_Comm_size(pgl_comm, &comm_size);
    comm_ready = 1;
    return 0;
}

int pgl_comm_rank(void)
{
    return comm_rank;
}

int pgl_comm_size(void)
{
    return comm_size;
}

PGL_API int pglRank(void)
{
    return comm_rank;
}

PGL_API int pglSize(void)
{
    return comm_size;
}
