/* A rank that exits while the others go on (comm.h, pgl_comm_set_exit_wait).
 *
 * A program that never calls MPI gets MPI_Init from PGL and MPI_Finalize at exit. If one
 * rank calls exit() in the middle of its frame loop, its MPI_Finalize would wait for the
 * others and they, in their next frame end, for it: the job would hang with no word, and
 * mpirun cannot tell, since no process has died. So at exit the rank first waits, a
 * bounded time, for every rank to reach exit too, on a communicator of its own (a
 * barrier on PGL's would match another rank's frame-end collective). When they all come,
 * MPI is finalised as usual; when some do not, the rank says so and ends the job. The
 * wait is PGL_TIMEOUT's, or DEFAULT_WAIT seconds: long enough for ranks that finish
 * their last frame together to reach exit at different times, short enough that a
 * broken job ends soon. */
#define _POSIX_C_SOURCE 200809L /* nanosleep */
#include "comm/comm.h"
#include "comm/comm_mpi.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "context/process.h"

enum { DEFAULT_WAIT = 10 };

_Static_assert(sizeof(MPI_Comm) <= sizeof(((pgl_comm_state *)0)->exit_handle),
               "MPI_Comm must fit the opaque handle");

void pgl_comm_set_exit_wait(double seconds)
{
    pgl_process_get()->comm.exit_wait = seconds;
}

int pgl_comm_exit_prepare(pgl_comm_state *c)
{
    MPI_Comm comm;
    if (MPI_Comm_dup(MPI_COMM_WORLD, &comm) != MPI_SUCCESS)
        return -1;
    memcpy(c->exit_handle, &comm, sizeof comm);
    return 0;
}

void pgl_comm_exit_wait(pgl_comm_state *c)
{
    MPI_Comm comm;
    memcpy(&comm, c->exit_handle, sizeof comm);
    int size = 1;
    if (comm == MPI_COMM_NULL || MPI_Comm_size(comm, &size) != MPI_SUCCESS || size == 1)
        return;
    const double wait = c->exit_wait > 0 ? c->exit_wait : DEFAULT_WAIT;
    MPI_Request req;
    if (MPI_Ibarrier(comm, &req) != MPI_SUCCESS)
        return;
    const double t0 = pgl_comm_time();
    for (;;) {
        int done = 0;
        MPI_Test(&req, &done, MPI_STATUS_IGNORE);
        if (done)
            break;
        if (pgl_comm_time() - t0 > wait) {
            int rank = 0;
            MPI_Comm_rank(MPI_COMM_WORLD, &rank);
            fprintf(stderr,
                    "pgl: rank %d of %d exited, but the other ranks did not reach their exit "
                    "within %.0f s: some rank is still running or waits in a frame end for "
                    "rank %d, and would wait for ever. Ending the job (PGL_TIMEOUT sets the "
                    "wait).\n",
                    rank, size, wait, rank);
            fflush(stderr);
            MPI_Abort(MPI_COMM_WORLD, 1);
            return;
        }
        const struct timespec ms = {0, 1000000};
        nanosleep(&ms, NULL);
    }
    MPI_Comm_free(&comm);
    memcpy(c->exit_handle, &comm, sizeof comm);
}
