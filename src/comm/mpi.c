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

#include "comm/crash.h"
#include "context/process.h"
#include "pgl_visibility.h"
#include <GL/pgl.h>

/* The process's communicator state (context/process.h). The functions below are the
 * process's view of MPI: the files that call them (the exchange, the frame stage) do not
 * hand a communicator down yet, so this file is where the state is looked up. */
static pgl_comm_state *state(void)
{
    return &pgl_process_get()->comm;
}

_Static_assert(sizeof(MPI_Comm) <= sizeof(((pgl_comm_state *)0)->handle),
               "MPI_Comm must fit the opaque handle");

static MPI_Comm handle_of(const pgl_comm_state *c)
{
    MPI_Comm comm = MPI_COMM_NULL;
    if (c->ready)
        memcpy(&comm, c->handle, sizeof comm);
    return comm;
}

/* PGL's communicator: a duplicate of comm, to keep PGL's messages apart from the
 * application's. Returns 0 or -1. */
static int select_comm(pgl_comm_state *c, MPI_Comm comm)
{
    MPI_Comm dup;
    if (MPI_Comm_dup(comm, &dup) != MPI_SUCCESS)
        return -1;
    memcpy(c->handle, &dup, sizeof dup);
    MPI_Comm_rank(dup, &c->rank);
    MPI_Comm_size(dup, &c->size);
    c->ready = 1;
    return 0;
}

/* An exit handler has no caller to hand it the process's state. */
static void finalize_at_exit(void)
{
    pgl_comm_state *c = state();
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) {
        pgl_comm_exit_wait(c);
        MPI_Comm comm = handle_of(c);
        if (comm != MPI_COMM_NULL) {
            MPI_Comm_free(&comm);
            memcpy(c->handle, &comm, sizeof comm);
        }
        MPI_Finalize();
    }
}

int pgl_comm_init(void)
{
    pgl_comm_state *c = state();
    if (c->ready)
        return 0;
    int initialized = 0, finalized = 0;
    MPI_Initialized(&initialized);
    MPI_Finalized(&finalized);
    if (finalized)
        return -1;
    if (!initialized) {
        int provided;
        pgl_crash_save();
        if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
            return -1;
        /* A crash must end the process, and with it the job (comm/crash.h). */
        pgl_crash_restore();
        c->initialised_by_pgl = 1;
        if (pgl_comm_exit_prepare(c) != 0)
            return -1;
        atexit(finalize_at_exit);
    }
    return select_comm(c, MPI_COMM_WORLD);
}

MPI_Comm pgl_comm_handle(void)
{
    return handle_of(state());
}

int pgl_comm_rank(void)
{
    return state()->rank;
}

int pgl_comm_size(void)
{
    return state()->size;
}

PGL_API int pglRank(void)
{
    return pgl_process_get()->comm.rank;
}

PGL_API int pglSize(void)
{
    return pgl_process_get()->comm.size;
}

int pgl_comm_initialised_by_application(void)
{
    int initialized = 0;
    MPI_Initialized(&initialized);
    return initialized && !state()->initialised_by_pgl;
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
    const pgl_comm_state *c = state();
    MPI_Request r;
    if (bytes > (size_t)INT32_MAX)
        return -1;
    if (MPI_Isend(buf, (int)bytes, MPI_BYTE, dest, tag, handle_of(c), &r) != MPI_SUCCESS)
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
    const pgl_comm_state *c = state();
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, tag, handle_of(c), &flag, &st);
    if (!flag)
        return 0;
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    *source = st.MPI_SOURCE;
    *bytes = (size_t)count;
    return 1;
}

void pgl_comm_discard(int source, int tag)
{
    /* Into a few bytes, whatever the message's size: MPI reports the truncation, which
     * must not be fatal here, and the message is consumed all the same. */
    MPI_Comm comm = handle_of(state());
    MPI_Errhandler fatal;
    MPI_Comm_get_errhandler(comm, &fatal);
    MPI_Comm_set_errhandler(comm, MPI_ERRORS_RETURN);
    unsigned char tiny[16];
    MPI_Recv(tiny, (int)sizeof tiny, MPI_BYTE, source, tag, comm, MPI_STATUS_IGNORE);
    MPI_Comm_set_errhandler(comm, fatal);
    MPI_Errhandler_free(&fatal);
}

long pgl_comm_recv(void *buf, size_t bytes, int source, int tag)
{
    const pgl_comm_state *c = state();
    MPI_Status st;
    if (bytes > (size_t)INT32_MAX)
        return -1;
    if (MPI_Recv(buf, (int)bytes, MPI_BYTE, source, tag, handle_of(c), &st) != MPI_SUCCESS)
        return -1;
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    return count;
}

void pgl_comm_barrier(void)
{
    const pgl_comm_state *c = state();
    if (c->size > 1)
        MPI_Barrier(handle_of(c));
}

void pgl_comm_allgather(const void *send, size_t bytes, void *recv)
{
    const pgl_comm_state *c = state();
    if (c->size == 1) {
        memmove(recv, send, bytes);
        return;
    }
    MPI_Allgather(send, (int)bytes, MPI_BYTE, recv, (int)bytes, MPI_BYTE, handle_of(c));
}

void pgl_comm_gatherv(const void *send, size_t bytes, void *recv, const int *counts,
                      const int *displs, int root)
{
    const pgl_comm_state *c = state();
    if (c->size == 1) {
        if (recv)
            memmove((char *)recv + displs[0], send, bytes);
        return;
    }
    if (root < 0)
        MPI_Allgatherv(send, (int)bytes, MPI_BYTE, recv, counts, displs, MPI_BYTE,
                       handle_of(c));
    else
        MPI_Gatherv(send, (int)bytes, MPI_BYTE, recv, counts, displs, MPI_BYTE, root,
                    handle_of(c));
}

int pgl_comm_any(int flag)
{
    const pgl_comm_state *c = state();
    if (c->size == 1)
        return flag != 0;
    int in = flag != 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, handle_of(c));
    return out;
}

void pgl_comm_bcast(void *buf, size_t bytes, int root)
{
    const pgl_comm_state *c = state();
    if (c->size > 1)
        MPI_Bcast(buf, (int)bytes, MPI_BYTE, root, handle_of(c));
}

void pgl_comm_max(double *values, int n)
{
    const pgl_comm_state *c = state();
    if (c->size > 1)
        MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX, handle_of(c));
}

void pgl_comm_sum(double *values, int n)
{
    const pgl_comm_state *c = state();
    if (c->size > 1)
        MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, handle_of(c));
}

PGL_API int pglSetCommunicator(MPI_Comm comm)
{
    pgl_comm_state *c = &pgl_process_get()->comm;
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (c->ready || !initialized || comm == MPI_COMM_NULL)
        return -1;
    return select_comm(c, comm);
}
