/* The process structure (context/process.h): made here, once, and nowhere else. */
#include "context/process.h"

#include "fragment/fragment.h"

/* Statically initialised, so that it exists before anything can ask for it (a setter
 * may be called before the first context, an exit handler after the last). */
static pgl_process process = {
    .comm = PGL_COMM_STATE_INIT,
    .stream = PGL_STREAM_SERVER_INIT,
    .frag_wide = -1,
};

pgl_process *pgl_process_get(void)
{
    /* The processor's features are known only at run time. */
    if (process.frag_wide < 0)
        process.frag_wide = pgl_frag_wide_supported();
    return &process;
}
