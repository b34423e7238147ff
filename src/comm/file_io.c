/* MPI-IO behind comm/file_io.h. Each rank writes its own part of a file at offsets it
 * knows (MPI_File_write_at_all, so the MPI library may aggregate the small pieces); no
 * rank stages another rank's data. Errors on files return codes (MPI's default for
 * files), and each outcome is agreed with an allreduce. */
#include "comm/file_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "comm/comm_mpi.h"

struct pgl_file {
    MPI_File fh;
};

/* Agrees on a failure and puts a reason into message: this rank's when it failed,
 * rank 0's or the lowest failing rank's otherwise. Returns whether any rank failed. */
static int agree(int rc, const char *what, char *message, size_t message_bytes)
{
    int failed_rank = rc == MPI_SUCCESS ? pgl_comm_size() : pgl_comm_rank(), first = 0;
    MPI_Allreduce(&failed_rank, &first, 1, MPI_INT, MPI_MIN, pgl_comm_handle());
    if (first == pgl_comm_size())
        return 0;
    if (message && message_bytes > 0) {
        char text[MPI_MAX_ERROR_STRING] = "";
        int len = 0;
        if (rc != MPI_SUCCESS)
            MPI_Error_string(rc, text, &len);
        /* The failing rank's text reaches every rank, so rank 0 can print it. */
        MPI_Bcast(text, (int)sizeof text, MPI_CHAR, first, pgl_comm_handle());
        text[sizeof text - 1] = '\0';
        snprintf(message, message_bytes, "%s (rank %d): %s", what, first, text);
    }
    return 1;
}

pgl_file *pgl_file_open(const char *path, char *message, size_t message_bytes)
{
    pgl_file *f = malloc(sizeof *f);
    int rc = f ? MPI_SUCCESS : MPI_ERR_NO_MEM;
    if (agree(rc, "out of memory", message, message_bytes)) {
        free(f);
        return NULL;
    }
    rc = MPI_File_open(pgl_comm_handle(), path, MPI_MODE_WRONLY | MPI_MODE_CREATE,
                       MPI_INFO_NULL, &f->fh);
    if (agree(rc, "cannot open", message, message_bytes)) {
        if (rc == MPI_SUCCESS)
            MPI_File_close(&f->fh);
        free(f);
        return NULL;
    }
    /* An existing longer file must not keep a tail past what this write ends at. */
    rc = MPI_File_set_size(f->fh, 0);
    if (agree(rc, "cannot truncate", message, message_bytes)) {
        MPI_File_close(&f->fh);
        free(f);
        return NULL;
    }
    return f;
}

int pgl_file_write_at_all(pgl_file *f, uint64_t offset, const void *buf, size_t bytes,
                          char *message, size_t message_bytes)
{
    int rc = MPI_SUCCESS;
    if (bytes > (size_t)0x7FFFFFFF || offset > (uint64_t)INT64_MAX) {
        rc = MPI_ERR_COUNT;
        /* Still take part in the collective, with nothing, so that no rank hangs. */
        bytes = 0;
        offset = 0;
    }
    MPI_Status st;
    int wrc = MPI_File_write_at_all(f->fh, (MPI_Offset)offset, buf, (int)bytes, MPI_BYTE, &st);
    if (rc == MPI_SUCCESS)
        rc = wrc;
    if (rc == MPI_SUCCESS && bytes > 0) {
        int count = 0;
        MPI_Get_count(&st, MPI_BYTE, &count);
        if ((size_t)count != bytes)
            rc = MPI_ERR_IO; /* a short write: the disk is full */
    }
    return agree(rc, "cannot write", message, message_bytes) ? -1 : 0;
}

int pgl_file_close(pgl_file *f)
{
    if (!f)
        return -1;
    int rc = MPI_File_close(&f->fh);
    free(f);
    return agree(rc, "cannot close", NULL, 0) ? -1 : 0;
}

void pgl_comm_alltoallv(const void *send, const int *send_counts, const int *send_displs,
                        void *recv, const int *recv_counts, const int *recv_displs)
{
    if (pgl_comm_size() == 1) {
        if (send_counts[0] > 0)
            memmove((char *)recv + recv_displs[0], (const char *)send + send_displs[0],
                    (size_t)send_counts[0]);
        return;
    }
    MPI_Alltoallv(send, send_counts, send_displs, MPI_BYTE, recv, recv_counts, recv_displs,
                  MPI_BYTE, pgl_comm_handle());
}
