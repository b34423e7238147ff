/* Memory shared by the ranks of one node (comm.h, pgl_comm_shared_*).
 *
 * Each rank makes a POSIX shared-memory object of its own, and every rank maps every
 * other's. POSIX objects rather than an MPI shared window because a window is freed
 * collectively: the exchange that uses this memory may be destroyed on some ranks only
 * (a context rebound at a new size on one rank), and a collective free there would hang.
 * An object is unlinked as soon as every rank has mapped it, so nothing is left behind in
 * /dev/shm even when a process dies; the mappings go with munmap, locally.
 *
 * Everything here is all-or-nothing and agreed: when any rank is on another node, or any
 * step fails on any rank, every rank gets NULL and the caller uses messages. */
#define _POSIX_C_SOURCE 200809L /* shm_open, ftruncate */

#include <fcntl.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "comm/comm.h"
#include "context/process.h"
#include "comm/comm_mpi.h"

struct pgl_comm_shared {
    int p;
    size_t bytes;
    void **base; /* per rank, its segment as mapped here */
};

/* Whether every rank of PGL's communicator is on this node. Collective. */
static int all_on_this_node(void)
{
    MPI_Comm node;
    if (MPI_Comm_split_type(pgl_comm_handle(), MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL,
                            &node) != MPI_SUCCESS)
        return 0;
    int n = 0;
    MPI_Comm_size(node, &n);
    MPI_Comm_free(&node);
    /* Every rank answers the same: either all share one node or some do not. */
    return !pgl_comm_any(n != pgl_comm_size());
}

static void segment_name(char *out, size_t cap, const char *prefix, int rank)
{
    snprintf(out, cap, "%s.%d", prefix, rank);
}

/* Maps bytes of an open shared-memory object and closes the descriptor (the mapping
 * stays); NULL when it cannot be mapped. */
static void *map_and_close(int fd, size_t bytes)
{
    void *m = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    close(fd);
    return m == MAP_FAILED ? NULL : m;
}

static void unmap_all(pgl_comm_shared *h)
{
    for (int r = 0; h->base && r < h->p; r++)
        if (h->base[r])
            munmap(h->base[r], h->bytes);
    free(h->base);
    free(h);
}

pgl_comm_shared *pgl_comm_shared_create(size_t bytes)
{
    const int p = pgl_comm_size(), rank = pgl_comm_rank();
    if (p < 2 || bytes == 0 || !all_on_this_node())
        return NULL;
    /* A name unique to this job and this call: rank 0's pid and the process's count. */
    char prefix[64];
    snprintf(prefix, sizeof prefix, "/pgl-%ld-%u", (long)getpid(),
             pgl_process_get()->comm.shared_made++);
    pgl_comm_bcast(prefix, sizeof prefix, 0);
    prefix[sizeof prefix - 1] = '\0';

    pgl_comm_shared *h = calloc(1, sizeof *h);
    int ok = h != NULL;
    if (ok) {
        h->p = p;
        h->bytes = bytes;
        h->base = calloc((size_t)p, sizeof *h->base);
        ok = h->base != NULL;
    }
    char name[96];
    segment_name(name, sizeof name, prefix, rank);
    int made = 0;
    if (ok) {
        int fd = shm_open(name, O_CREAT | O_EXCL | O_RDWR, 0600);
        made = fd >= 0;
        if (fd >= 0 && ftruncate(fd, (off_t)bytes) == 0)
            h->base[rank] = map_and_close(fd, bytes);
        else if (fd >= 0)
            close(fd);
        ok = h->base[rank] != NULL;
    }
    /* Every segment exists before anyone opens another's. */
    int failed = pgl_comm_any(!ok);
    for (int r = 0; !failed && r < p; r++) {
        if (r == rank)
            continue;
        char other[96];
        segment_name(other, sizeof other, prefix, r);
        int fd = shm_open(other, O_RDWR, 0600);
        struct stat st;
        if (fd >= 0 && fstat(fd, &st) == 0 && (size_t)st.st_size == bytes)
            h->base[r] = map_and_close(fd, bytes);
        else if (fd >= 0)
            close(fd);
        if (!h->base[r]) {
            ok = 0;
            break;
        }
    }
    if (!failed)
        failed = pgl_comm_any(!ok);
    /* Mapped everywhere (or given up on): the names are no longer needed. */
    if (made)
        shm_unlink(name);
    if (failed) {
        if (h)
            unmap_all(h);
        return NULL;
    }
    return h;
}

void *pgl_comm_shared_base(const pgl_comm_shared *h, int rank)
{
    return h && rank >= 0 && rank < h->p ? h->base[rank] : NULL;
}

void pgl_comm_shared_free(pgl_comm_shared *h)
{
    if (h)
        unmap_all(h);
}

void pgl_comm_shared_idle(void)
{
    sched_yield();
}
