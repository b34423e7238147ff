/* Frame statistics printed with PGL_STATS (Crockett 1994's table 1 per frame and for the
 * run): times are the largest over the ranks (the frame takes as long as its slowest
 * rank), counts the sum. Printing is rank 0's; the reductions are collective, and every
 * rank takes part since the setting is the same everywhere. While the image stream is
 * open the line also has its share of the frame end (coding, gathering the segments,
 * socket work) and rank 0's counts of frames sent and dropped and bytes written. */
#include <stdio.h>
#include <stdlib.h>

#include <GL/pgl.h>

#include "comm/comm.h"
#include "context/process.h"
#include "frame/frame_data.h"
#include "frame/stats.h"
#include "stream/stream.h"

enum { T_RECORD, T_RENDER, T_WAIT, T_FRAGMENT, T_ASSEMBLY, T_TOTAL,
       T_STREAM, T_ENCODE, T_GATHER, T_SEND, NTIMES };
enum { C_SPANS, C_LOCAL, C_MESSAGES, C_BYTES, C_PRIMS, NCOUNTS };
_Static_assert(NTIMES == PGL_STATS_TIMES && NCOUNTS == PGL_STATS_COUNTS,
               "frame/stats.h sizes the run's sums");

/* Rank 0's stream counts, when the stream is open; 0 otherwise. */
static int stream_open(const pgl_stream_server *stream, PGLstreamstats *s)
{
    pgl_stream_stats(stream, s);
    return pgl_stream_port(stream) > 0;
}

/* At exit, on rank 0: the run's sums are the process's, and an exit handler has no
 * caller to hand them over. */
static void print_summary(void)
{
    const pgl_process *process = pgl_process_get();
    const pgl_run_stats *run = &process->stats;
    if (run->frames == 0)
        return;
    double n = (double)run->frames;
    fprintf(stderr,
            "pgl run: %lu frames on %d ranks, per frame (ms, slowest rank): record %.2f  "
            "render %.2f  exchange wait %.2f  fragment %.2f  assembly %.2f  total %.2f;  "
            "per frame: %.0f primitives, %.0f spans sent, %.0f local, %.0f messages, %.0f bytes\n",
            run->frames, pgl_comm_size(), 1e3 * run->times[T_RECORD] / n,
            1e3 * run->times[T_RENDER] / n, 1e3 * run->times[T_WAIT] / n,
            1e3 * run->times[T_FRAGMENT] / n, 1e3 * run->times[T_ASSEMBLY] / n,
            1e3 * run->times[T_TOTAL] / n, run->counts[C_PRIMS] / n, run->counts[C_SPANS] / n,
            run->counts[C_LOCAL] / n, run->counts[C_MESSAGES] / n, run->counts[C_BYTES] / n);
    PGLstreamstats s;
    pgl_stream_stats(&process->stream, &s);
    if (run->stream_frames == 0)
        return;
    double m = (double)run->stream_frames;
    fprintf(stderr,
            "pgl run stream: %lu frame ends streaming, per frame end (ms, slowest rank): "
            "stream %.2f  encode %.2f  gather %.2f  send %.2f;  frames sent %lu (key %lu), "
            "dropped %lu, %llu bytes (%.0f per frame sent), connections %lu, rejected %lu\n",
            run->stream_frames, 1e3 * run->times[T_STREAM] / m, 1e3 * run->times[T_ENCODE] / m,
            1e3 * run->times[T_GATHER] / m, 1e3 * run->times[T_SEND] / m, s.frames_sent,
            s.key_frames, s.frames_dropped, s.bytes_sent,
            s.frames_sent ? (double)s.bytes_sent / (double)s.frames_sent : 0.0,
            s.connections, s.rejected);
}

void pgl_stats_frame_end(pgl_run_stats *run, const pgl_stream_server *stream,
                         const pgl_frame_data *fd)
{
    const PGLframestats *s = &fd->stats;
    PGLstreamstats ss;
    const int streaming = stream_open(stream, &ss);
    double t[NTIMES] = {s->record, s->render, s->exchange_wait, s->fragment, s->assembly,
                        s->total, ss.frame_seconds, ss.encode_seconds, ss.gather_seconds,
                        ss.send_seconds};
    double c[NCOUNTS] = {(double)s->spans_sent, (double)s->spans_local,
                         (double)s->messages_sent, (double)s->bytes_sent,
                         (double)s->primitives};
    pgl_comm_max(t, NTIMES);
    pgl_comm_sum(c, NCOUNTS);
    /* Texel memory: each rank keeps one copy of the textures it uses; the largest. */
    double textures = (double)s->texture_bytes;
    pgl_comm_max(&textures, 1);
    for (int i = 0; i < NTIMES; i++)
        run->times[i] += t[i];
    for (int i = 0; i < NCOUNTS; i++)
        run->counts[i] += c[i];
    run->frames++;
    run->stream_frames += streaming != 0;
    if (pgl_comm_rank() != 0)
        return;
    if (!run->summary_registered) {
        run->summary_registered = 1;
        atexit(print_summary);
    }
    fprintf(stderr,
            "pgl frame %lu (ms): record %.2f  render %.2f  exchange wait %.2f  fragment %.2f  "
            "assembly %.2f  total %.2f;  %.0f primitives, %.0f spans sent, %.0f local, "
            "%.0f messages, %.0f bytes; message length %d spans; textures %.0f bytes a rank "
            "(largest)\n",
            s->frame, 1e3 * t[T_RECORD], 1e3 * t[T_RENDER], 1e3 * t[T_WAIT],
            1e3 * t[T_FRAGMENT], 1e3 * t[T_ASSEMBLY], 1e3 * t[T_TOTAL], c[C_PRIMS],
            c[C_SPANS], c[C_LOCAL], c[C_MESSAGES], c[C_BYTES], s->message_spans, textures);
    if (streaming)
        fprintf(stderr,
                "pgl frame %lu stream (ms): stream %.2f  encode %.2f  gather %.2f  send %.2f;  "
                "frames sent %lu, dropped %lu, %llu bytes, this frame %s, %lu viewers\n",
                s->frame, 1e3 * t[T_STREAM], 1e3 * t[T_ENCODE], 1e3 * t[T_GATHER],
                1e3 * t[T_SEND], ss.frames_sent, ss.frames_dropped, ss.bytes_sent,
                ss.frame_seconds > 0 && ss.encode_seconds > 0 ? "sent" : "not sent",
                ss.viewers);
}
