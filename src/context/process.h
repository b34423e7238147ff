/* What PGL holds once per process rather than per context: one structure, one owner
 * (context/process.c), so that what is process-wide is all in one place and says why.
 *
 * Contexts come and go; these outlive them. The API edge fetches the structure
 * (pgl_process_get): the GL/pgl.h setters and queries, and the frame layer's entry
 * points through the context's link to it (ctx->process). Code under the edge is handed
 * what it needs: the settings, the output numbering, the stream, the run's statistics
 * and the fragment loops' width go down as parameters. The current context stays
 * thread-local (context/context.c), GL's own model. */
#ifndef PGL_CONTEXT_PROCESS_H
#define PGL_CONTEXT_PROCESS_H

#include "comm/comm.h"
#include "exchange/fault.h"
#include "frame/config.h"
#include "frame/stats.h"
#include "output/output.h"
#include "stream/server.h"

typedef struct pgl_process {
    /* MPI is initialised once per process and a rank is a process: the communicator,
     * this rank and the number of ranks (src/comm/ only). */
    pgl_comm_state comm;
    /* The environment is read once (frame/config.c), and the GL/pgl.h setters change the
     * settings for every context alike: every rank must agree on them, whatever context
     * it draws with. */
    pgl_config config;
    int config_loaded;
    /* PGL_OUTPUT names one sequence of files for the run (output/output.h). */
    pgl_output_state output;
    /* PGL_LISTEN names one address for the program; viewers watch the program
     * (stream/server.h). */
    pgl_stream_server stream;
    /* PGL_STATS's summary at exit is the run's, over every context (frame/stats.h). */
    pgl_run_stats stats;
    /* Whether the fragment stage takes its eight-wide loops: a property of the processor,
     * asked once (fragment/fragment.h). */
    int frag_wide;
    /* PGL_TEST_FAIL_ALLOC, the tests' failing allocator, read once (exchange/fault.h). */
    pgl_fault_state faults;
} pgl_process;

/* The process's structure. For the API edge only; everything below it is handed what it
 * needs. */
pgl_process *pgl_process_get(void);

#endif
