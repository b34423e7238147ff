/* Parallel file output and the all-to-all it needs, over PGL's communicator (MPI-IO).
 *
 * Every call here is collective: every rank makes it, in the same order. Failures are
 * agreed: a call that fails on any rank fails on every rank, so the ranks never go
 * different ways through the collectives that follow. */
#ifndef PGL_COMM_FILE_IO_H
#define PGL_COMM_FILE_IO_H

#include <stddef.h>
#include <stdint.h>

typedef struct pgl_file pgl_file;

/* Opens path (every rank passes the same) for writing, creating it or truncating it to
 * zero bytes. NULL on every rank when it fails on any; message then gets rank 0's reason
 * (or the first failing rank's). */
pgl_file *pgl_file_open(const char *path, char *message, size_t message_bytes);

/* Every rank writes its bytes at its offset (possibly zero bytes); bytes < 2^31. Returns 0
 * when every rank's write succeeded, -1 on every rank otherwise. */
int pgl_file_write_at_all(pgl_file *f, uint64_t offset, const void *buf, size_t bytes,
                          char *message, size_t message_bytes);

/* Closes the file. Returns 0 when it closed on every rank. */
int pgl_file_close(pgl_file *f);

/* All-to-all of bytes: rank r sends send_counts[d] bytes from send + send_displs[d] to
 * every rank d and receives recv_counts[s] bytes from every rank s at recv +
 * recv_displs[s]. Counts and displacements below 2^31. */
void pgl_comm_alltoallv(const void *send, const int *send_counts, const int *send_displs,
                        void *recv, const int *recv_counts, const int *recv_displs);

#endif
