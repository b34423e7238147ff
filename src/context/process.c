/* The process structure (context/process.h): made here, once, and nowhere else. */
#include "context/process.h"

/* Statically initialised, so that it exists before anything can ask for it (a setter
 * may be called before the first context, an exit handler after the last). */
static pgl_process process = {
    .comm = PGL_COMM_STATE_INIT,
    .stream = PGL_STREAM_SERVER_INIT,
};

pgl_process *pgl_process_get(void)
{
    return &process;
}
