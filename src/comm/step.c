/* Whether the ranks are in step at a frame end (comm.h, pgl_comm_step).
 *
 * Frame ends are collective: every rank makes the same ones in the same order
 * (docs/parallel.md). A program that breaks this (only rank 0 reads the pixels, one rank
 * makes one glFinish more) would leave the ranks in different collective sequences, and
 * MPI gives no error for that: a wrong answer or a hang. So the first collective step of
 * every frame end carries which call it is and how many frame ends this process has made,
 * and a rank that differs ends the job at once with a message saying who is where. The
 * cost is five doubles more in an allreduce PGL makes anyway. */
#include "comm/comm.h"
#include "comm/comm_mpi.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "context/process.h"

enum { NAME_BYTES = 40 };

/* A call's identity, exactly representable in a double. glFlush and glFinish end a frame
 * by the same collective steps, so a program that mixes them between ranks is in step. */
static double call_id(const char *call)
{
    if (!call)
        call = "";
    if (strcmp(call, "glFlush") == 0)
        call = "glFinish";
    uint32_t h = 2166136261u; /* FNV-1a */
    for (const unsigned char *s = (const unsigned char *)call; *s; s++)
        h = (h ^ *s) * 16777619u;
    return (double)h;
}

typedef struct step_record {
    double count;
    char name[NAME_BYTES];
} step_record;

/* Every rank learns every rank's call and count; rank 0 says which differ from its own.
 * Then the job ends: the ranks are in different collective sequences from here on. */
static void out_of_step(pgl_comm_state *c, const char *call)
{
    step_record mine = {(double)c->steps, ""};
    snprintf(mine.name, sizeof mine.name, "%s", call ? call : "?");
    step_record *all = calloc((size_t)c->size, sizeof *all);
    if (all) {
        MPI_Allgather(&mine, (int)sizeof mine, MPI_BYTE, all, (int)sizeof mine, MPI_BYTE,
                      pgl_comm_handle());
        if (c->rank == 0) {
            fprintf(stderr, "pgl: the ranks are out of step at a frame end: rank 0 is in %s "
                            "(its frame end %.0f)", all[0].name, all[0].count);
            int told = 0;
            for (int r = 1; r < c->size && told < 8; r++) {
                if (all[r].count == all[0].count && call_id(all[r].name) == call_id(all[0].name))
                    continue;
                fprintf(stderr, ", rank %d in %s (its frame end %.0f)", r, all[r].name,
                        all[r].count);
                told++;
            }
            fprintf(stderr, ". Every rank must make the same frame-ending calls (glFinish, "
                            "glReadPixels, ...) in the same order; ending the job.\n");
        }
        free(all);
    } else {
        fprintf(stderr, "pgl: rank %d: the ranks are out of step at a frame end (this rank "
                        "is in %s, its frame end %llu); ending the job.\n",
                c->rank, call ? call : "?", (unsigned long long)c->steps);
    }
    fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 1);
    abort(); /* MPI_Abort does not return; should it, the rank must not go on */
}

double pgl_comm_step(const char *call, double value)
{
    pgl_comm_state *c = &pgl_process_get()->comm;
    c->steps++;
    if (c->size == 1)
        return value;
    const double count = (double)c->steps, id = call_id(call);
    double v[5] = {value, count, -count, id, -id};
    MPI_Allreduce(MPI_IN_PLACE, v, 5, MPI_DOUBLE, MPI_MAX, pgl_comm_handle());
    if (v[1] != -v[2] || v[3] != -v[4])
        out_of_step(c, call);
    return v[0];
}
