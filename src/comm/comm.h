/* PGL's view of its communicator. Only src/comm/ includes <mpi.h> (docs/architecture.md, invariant
 * 4); the rest of the library sees ranks as plain integers and messages as bytes.
 *
 * Point-to-point messages are tagged by module (PGL_TAG_*), so that a module's traffic
 * never matches another's receive. Collective calls must be made by every rank in the
 * same order, as in MPI. */
#ifndef PGL_COMM_H
#define PGL_COMM_H

#include <stddef.h>
#include <stdint.h>

/* Message tags, one range per module. */
enum {
    PGL_TAG_SPANS = 100,    /* exchange: spans and watermarks, owner-bound */
    PGL_TAG_CREDIT = 101,   /* exchange: credits returned to a source */
};

/* What PGL knows of its communicator: one per process (MPI is initialised once per
 * process, and the ranks are processes), held in pgl_process (context/process.h) and
 * touched only by src/comm/. */
typedef struct pgl_comm_state {
    int ready;                  /* a communicator is selected (pgl_comm_init) */
    int initialised_by_pgl;     /* PGL called MPI_Init_thread, and finalises MPI at exit */
    int rank, size;             /* 0 and 1 until ready */
    uint64_t handle[2];         /* the MPI_Comm, opaque outside src/comm/ */
    unsigned shared_made;       /* shared-memory segment sets made: their names' counter */
    uint64_t steps;             /* frame ends made, the ranks' check that they are in step */
    double exit_wait;           /* seconds an exiting rank waits for the others (comm/exit.c) */
    uint64_t exit_handle[2];    /* the MPI_Comm of that wait, apart from every other */
} pgl_comm_state;

/* Before pgl_comm_init: one rank, no communicator. */
#define PGL_COMM_STATE_INIT {.size = 1}

/* Initialises MPI when the application has not (PGL then finalises it at exit) and
 * selects the communicator. Safe to call more than once. Returns 0 on success. */
int pgl_comm_init(void);

/* Whether the application initialised MPI itself (MPI is up and PGL did not start it).
 * False before MPI_Init in a program that leaves MPI to PGL. */
int pgl_comm_initialised_by_application(void);

/* This process's rank and the number of ranks; 0 and 1 before pgl_comm_init. */
int pgl_comm_rank(void);
int pgl_comm_size(void);

/* Seconds on a monotonic clock. */
double pgl_comm_time(void);

/* A pending non-blocking send. */
typedef struct pgl_comm_request {
    uint64_t opaque[2];
    int active;
} pgl_comm_request;

/* Starts sending bytes to dest; the buffer must stay untouched until the request
 * completes. Returns 0 on success. */
int pgl_comm_isend(const void *buf, size_t bytes, int dest, int tag, pgl_comm_request *req);

/* 1 when the request has completed (or was never started), 0 while pending. */
int pgl_comm_test(pgl_comm_request *req);

/* Blocks until the request completes. */
void pgl_comm_wait(pgl_comm_request *req);

/* Whether a message with tag is waiting; if so its source and size. */
int pgl_comm_probe(int tag, int *source, size_t *bytes);

/* Receives the message found by pgl_comm_probe (bytes at most). Returns the number of
 * bytes received, or -1. */
long pgl_comm_recv(void *buf, size_t bytes, int source, int tag);

/* Takes the message found by pgl_comm_probe off the wire and drops it, whatever its
 * size, allocating nothing: what a rank does with a message it cannot trust. */
void pgl_comm_discard(int source, int tag);

/* Collectives over PGL's communicator. */
void pgl_comm_barrier(void);
/* recv gets every rank's bytes, rank order. */
void pgl_comm_allgather(const void *send, size_t bytes, void *recv);
/* Every rank contributes count[rank] bytes; root (or every rank when root < 0) receives
 * them concatenated in rank order at recv + displ[r]. */
void pgl_comm_gatherv(const void *send, size_t bytes, void *recv, const int *counts,
                      const int *displs, int root);
/* The first collective step of a frame end (comm/step.c): call names the entry point
 * ending the frame. Returns the maximum of value over all ranks. When some rank is in
 * another call, or has made another number of frame ends, every rank ends the job with
 * a message saying which rank is where (they could only hang or go wrong from here). */
double pgl_comm_step(const char *call, double value);
/* How long a rank that exits waits for the others before it ends the job (comm/exit.c);
 * seconds, <= 0 for the default. */
void pgl_comm_set_exit_wait(double seconds);
/* Logical OR of flag over all ranks. */
int pgl_comm_any(int flag);
/* Root's bytes to every rank. */
void pgl_comm_bcast(void *buf, size_t bytes, int root);
/* Element-wise maximum, or sum, of n doubles over all ranks, in place. */
void pgl_comm_max(double *values, int n);
void pgl_comm_sum(double *values, int n);

/* Memory shared by all ranks (comm/shared.c): every rank contributes a zero-filled
 * segment of bytes, and every rank can read and write every segment. Collective; NULL on
 * every rank when some rank is on another node or any rank could not map every segment.
 * Freeing is local to the rank (it unmaps its view). Ranks synchronise through C11
 * atomics in the segments. */
typedef struct pgl_comm_shared pgl_comm_shared;
pgl_comm_shared *pgl_comm_shared_create(size_t bytes);
/* Rank r's segment as this rank sees it. */
void *pgl_comm_shared_base(const pgl_comm_shared *shared, int rank);
void pgl_comm_shared_free(pgl_comm_shared *shared);
/* One turn of a wait on another rank through shared memory: lets another process run.
 * With more ranks than cores (mpirun --oversubscribe) the rank waited for may be
 * waiting for this core; MPI's own waits yield the same way. */
void pgl_comm_shared_idle(void);

#endif
