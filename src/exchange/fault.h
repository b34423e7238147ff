/* Fault injection for tests only, in the spirit of Lua's ltests.c: a failing allocator
 * at a few named sites of the frame end, so that the tests can reach the paths PGL takes
 * when memory is short, under real mpirun.
 *
 * PGL_TEST_FAIL_ALLOC=<site>:<frame>[:<rank>][,<site>:<frame>[:<rank>]...] makes every
 * allocation at <site> fail during the <frame>-th frame end of the current context (as
 * pglGetFrameStats counts it, from 1), on <rank> only or, without a rank, on every rank.
 * It is read once, at the first frame end, and is not part of PGL's interface: programs
 * must not set it. Sites:
 *   settings      the buffer comparing the ranks' settings (frame/frame.c, for
 *                 frame/config_agree.c): made once and kept, so the fault makes it
 *                 missing for that frame end, as if it could not be made
 *   segments      the buffer checking the ranks' cooperative state (frame/frame.c, for
 *                 frame/segments.c), the same way
 *   segment_list  growing this frame's list of segments (frame/segments.c)
 *   shm_release   making again the private queues and message buffers when the
 *                 shared-memory exchange is set up anew (exchange/shared.c)
 *   shm_stage     the staging buffers of the shared-memory exchange (exchange/shared.c)
 *   shm_create    the shared segments themselves: fails on every rank whatever the rank
 *                 given, since the segments are made collectively and fail on every rank
 *                 alike (comm/comm.h)
 *   junk_credit   not an allocation: the rank sends the next rank a 1 KiB credit message,
 *                 as a hostile or broken peer might, at the frame's start (the message
 *                 transport's direct exchange, exchange/exchange.c)
 *   junk_spans    the same with a 1 KiB spans message of no valid header
 *
 * It lives in src/exchange/, the lowest layer with a site, so that frame/ can use it too.
 * Unarmed, each site costs one predictable branch; none is on a per-span path. */
#ifndef PGL_FAULT_H
#define PGL_FAULT_H

#include <stdint.h>

typedef enum pgl_fault_site {
    PGL_FAULT_SETTINGS,
    PGL_FAULT_SEGMENTS,
    PGL_FAULT_SEGMENT_LIST,
    PGL_FAULT_SHM_RELEASE,
    PGL_FAULT_SHM_STAGE,
    PGL_FAULT_SHM_CREATE,
    PGL_FAULT_JUNK_CREDIT,
    PGL_FAULT_JUNK_SPANS,
    PGL_FAULT_SITES
} pgl_fault_site;

enum { PGL_MAX_FAULTS = 8 };

typedef struct pgl_fault {
    pgl_fault_site site;
    uint64_t frame;
    int rank; /* -1: every rank */
} pgl_fault;

/* What the variable asked for, and the frame end under way (a part of the process
 * structure, context/process.h). */
typedef struct pgl_fault_state {
    int read, armed, count;
    uint64_t frame;
    pgl_fault faults[PGL_MAX_FAULTS];
} pgl_fault_state;

/* A frame end begins: frame is its number (pglGetFrameStats's). Reads the variable the
 * first time. */
void pgl_fault_frame(uint64_t frame);

/* Whether an allocation at site must fail now. */
int pgl_fault_hit(pgl_fault_site site);

#endif
