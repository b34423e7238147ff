/* Frame statistics printed with PGL_STATS (the paper's table 1 per frame and for the
 * run): times are the largest over the ranks (the frame takes as long as its slowest
 * rank), counts the sum. Printing is rank 0's; the reductions are collective, and every
 * rank takes part since the setting is the same everywhere. */
#include <stdio.h>
#include <stdlib.h>

#include "comm/comm.h"
#include "frame/config.h"
#include "frame/frame_data.h"

enum { T_RECORD, T_RENDER, T_WAIT, T_FRAGMENT, T_ASSEMBLY, T_TOTAL, NTIMES };
enum { C_SPANS, C_LOCAL, C_MESSAGES, C_BYTES, C_PRIMS, NCOUNTS };

static double run_times[NTIMES], run_counts[NCOUNTS];
static unsigned long run_frames;
static int summary_registered;

static void print_summary(void)
{
    if (run_frames == 0)
        return;
    double n = (double)run_frames;
    fprintf(stderr,
            "pgl run: %lu frames on %d ranks, per frame (ms, slowest rank): record %.2f  "
            "render %.2f  exchange wait %.2f  fragment %.2f  assembly %.2f  total %.2f;  "
            "per frame: %.0f primitives, %.0f spans sent, %.0f local, %.0f messages, %.0f bytes\n",
            run_frames, pgl_comm_size(), 1e3 * run_times[T_RECORD] / n,
            1e3 * run_times[T_RENDER] / n, 1e3 * run_times[T_WAIT] / n,
            1e3 * run_times[T_FRAGMENT] / n, 1e3 * run_times[T_ASSEMBLY] / n,
            1e3 * run_times[T_TOTAL] / n, run_counts[C_PRIMS] / n, run_counts[C_SPANS] / n,
            run_counts[C_LOCAL] / n, run_counts[C_MESSAGES] / n, run_counts[C_BYTES] / n);
}

void pgl_stats_frame_end(pgl_frame_data *fd)
{
    if (!pgl_config_get()->stats)
        return;
    const PGLframestats *s = &fd->stats;
    double t[NTIMES] = {s->record, s->render, s->exchange_wait, s->fragment, s->assembly,
                        s->total};
    double c[NCOUNTS] = {(double)s->spans_sent, (double)s->spans_local,
                         (double)s->messages_sent, (double)s->bytes_sent,
                         (double)s->primitives};
    pgl_comm_max(t, NTIMES);
    pgl_comm_sum(c, NCOUNTS);
    for (int i = 0; i < NTIMES; i++)
        run_times[i] += t[i];
    for (int i = 0; i < NCOUNTS; i++)
        run_counts[i] += c[i];
    run_frames++;
    if (pgl_comm_rank() != 0)
        return;
    if (!summary_registered) {
        summary_registered = 1;
        atexit(print_summary);
    }
    fprintf(stderr,
            "pgl frame %lu (ms): record %.2f  render %.2f  exchange wait %.2f  fragment %.2f  "
            "assembly %.2f  total %.2f;  %.0f primitives, %.0f spans sent, %.0f local, "
            "%.0f messages, %.0f bytes; message length %d spans\n",
            s->frame, 1e3 * t[T_RECORD], 1e3 * t[T_RENDER], 1e3 * t[T_WAIT],
            1e3 * t[T_FRAGMENT], 1e3 * t[T_ASSEMBLY], 1e3 * t[T_TOTAL], c[C_PRIMS],
            c[C_SPANS], c[C_LOCAL], c[C_MESSAGES], c[C_BYTES], s->message_spans);
}
