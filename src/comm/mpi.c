/* MPI start-up and shut-down on the application's behalf.
 *
 * A program written for OSMesa never calls MPI; run under mpirun (or alone, as a
 * singleton) it still gets a communicator: PGL calls MPI_Init_thread at the first context
 * and MPI_Finalize at exit. A program that initialises MPI itself keeps that job. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "comm/comm.h"
#include "comm/comm_mpi.h"

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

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

MPI_Comm pgl_comm_handle(void)
{
    return pgl_comm;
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

int pgl_comm_initialised_by_application(void)
{
    int initialized = 0;
    MPI_Initialized(&initialized);
    return initialized && !initialised_by_pgl;
}

double pgl_comm_time(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

_Static_assert(sizeof(MPI_Request) <= sizeof(((pgl_comm_request *)0)->opaque),
               "MPI_Request must fit the opaque request");

int pgl_comm_isend(const void *buf, size_t bytes, int dest, int tag, pgl_comm_request *req)
{
    MPI_Request r;
    if (bytes > (size_t)INT32_MAX)
        return -1;
    if (MPI_Isend(buf, (int)bytes, MPI_BYTE, dest, tag, pgl_comm, &r) != MPI_SUCCESS)
        return -1;
    memcpy(req->opaque, &r, sizeof r);
    req->active = 1;
    return 0;
}

int pgl_comm_test(pgl_comm_request *req)
{
    if (!req->active)
        return 1;
    MPI_Request r;
    memcpy(&r, req->opaque, sizeof r);
    int done = 0;
    MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    memcpy(req->opaque, &r, sizeof r);
    if (done)
        req->active = 0;
    return done;
}

void pgl_comm_wait(pgl_comm_request *req)
{
    if (!req->active)
        return;
    MPI_Request r;
    memcpy(&r, req->opaque, sizeof r);
    MPI_Wait(&r, MPI_STATUS_IGNORE);
    req->active = 0;
}

int pgl_comm_probe(int tag, int *source, size_t *bytes)
{
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, tag, pgl_comm, &flag, &st);
    if (!flag)
        return 0;
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    *source = st.MPI_SOURCE;
    *bytes = (size_t)count;
    return 1;
}

long pgl_comm_recv(void *buf, size_t bytes, int source, int tag)
{
    MPI_Status st;
    if (bytes > (size_t)INT32_MAX)
        return -1;
    if (MPI_Recv(buf, (int)bytes, MPI_BYTE, source, tag, pgl_comm, &st) != MPI_SUCCESS)
        return -1;
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    return count;
}

void pgl_comm_barrier(void)
{
    if (comm_size > 1)
        MPI_Barrier(pgl_comm);
}

void pgl_comm_allgather(const void *send, size_t bytes, void *recv)
{
    if (comm_size == 1) {
        memmove(recv, send, bytes);
        return;
    }
    MPI_Allgather(send, (int)bytes, MPI_BYTE, recv, (int)bytes, MPI_BYTE, pgl_comm);
}

void pgl_comm_gatherv(const void *send, size_t bytes, void *recv, const int *counts,
                      const int *displs, int root)
{
    if (comm_size == 1) {
        if (recv)
            memmove((char *)recv + displs[0], send, bytes);
        return;
    }
    if (root < 0)
        MPI_Allgatherv(send, (int)bytes, MPI_BYTE, recv, counts, displs, MPI_BYTE, pgl_comm);
    else
        MPI_Gatherv(send, (int)bytes, MPI_BYTE, recv, counts, displs, MPI_BYTE, root, pgl_comm);
}

int pgl_comm_any(int flag)
{
    if (comm_size == 1)
        return flag != 0;
    int in = flag != 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, pgl_comm);
    return out;
}

void pgl_comm_bcast(void *buf, size_t bytes, int root)
{
    if (comm_size > 1)
        MPI_Bcast(buf, (int)bytes, MPI_BYTE, root, pgl_comm);
}

void pgl_comm_max(double *values, int n)
{
    if (comm_size > 1)
        MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX, pgl_comm);
}

void pgl_comm_sum(double *values, int n)
{
    if (comm_size > 1)
        MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, pgl_comm);
}

PGL_API int pglSetCommunicator(MPI_Comm comm)
{
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (comm_ready || !initialized || comm == MPI_COMM_NULL)
        return -1;
    if (MPI_Comm_dup(comm, &pgl_comm) != MPI_SUCCESS)
        return -1;
    MPI_Comm_rank(pgl_comm, &comm_rank);
    MPI_Comm_size(pgl_comm, &comm_size);
    comm_ready = 1;
    return 0;
}
