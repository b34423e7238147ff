/* rank_report.h: the per-rank line the benchmark programs print for samples/bench.
 *
 * The benchmark report needs figures that PGL_STATS does not give per rank: peak
 * resident memory (getrusage maxrss) next to PGL's own accounting (framebuffer share,
 * exchange cap, recorded stream), and each stage's median time over the timed frames.
 * PGL_STATS prints the largest over the ranks; here every rank prints its own line
 * (one printf, so mpirun's forwarding keeps it whole) and the driver takes what it
 * needs. Against Mesa only maxrss is printed, so the same source builds both ways.
 *
 *   rank_report_frame(&rr, f)  after the glFinish of timed frame f
 *   rank_report_print(&rr, "triangles")
 *
 * Header-only (static inline functions) because each sample is one source file built twice,
 * once per GL implementation, with nothing else to link. */
#ifndef SAMPLES_RANK_REPORT_H
#define SAMPLES_RANK_REPORT_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

/* Only PGL's gl.h defines PGL_GL_H; Mesa's build never sees pgl.h. */
#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif

enum { RR_RECORD, RR_RENDER, RR_WAIT, RR_FRAGMENT, RR_ASSEMBLY, RR_TOTAL, RR_NSTAGES };

typedef struct rank_report {
    long frames;
    double *stage_ms;   /* frames x RR_NSTAGES, per timed frame */
#ifdef PGL_H
    PGLframestats last; /* the last timed frame: counts and memory */
#endif
} rank_report;

static inline int rank_report_init(rank_report *rr, long frames)
{
    memset(rr, 0, sizeof *rr);
    rr->frames = frames;
    rr->stage_ms = calloc((size_t)(frames > 0 ? frames : 1) * RR_NSTAGES, sizeof(double));
    return rr->stage_ms ? 0 : -1;
}

static inline void rank_report_frame(rank_report *rr, long f)
{
#ifdef PGL_H
    PGLframestats s;
    pglGetFrameStats(&s);
    double *t = rr->stage_ms + f * RR_NSTAGES;
    t[RR_RECORD] = 1e3 * s.record;
    t[RR_RENDER] = 1e3 * s.render;
    t[RR_WAIT] = 1e3 * s.exchange_wait;
    t[RR_FRAGMENT] = 1e3 * s.fragment;
    t[RR_ASSEMBLY] = 1e3 * s.assembly;
    t[RR_TOTAL] = 1e3 * s.total;
    rr->last = s;
#else
    (void)rr;
    (void)f;
#endif
}

static inline int rank_report_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of stage k over the frames (a scratch copy is sorted, the record is kept). */
static inline double rank_report_median(const rank_report *rr, int k, double *scratch)
{
    for (long f = 0; f < rr->frames; f++)
        scratch[f] = rr->stage_ms[f * RR_NSTAGES + k];
    qsort(scratch, (size_t)rr->frames, sizeof *scratch, rank_report_cmp);
    long n = rr->frames;
    return n % 2 ? scratch[n / 2] : 0.5 * (scratch[n / 2 - 1] + scratch[n / 2]);
}

static inline void rank_report_print(rank_report *rr, const char *prog)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
#ifdef PGL_H
    double *scratch = malloc((size_t)rr->frames * sizeof *scratch);
    double m[RR_NSTAGES] = {0};
    for (int k = 0; scratch && k < RR_NSTAGES; k++)
        m[k] = rank_report_median(rr, k, scratch);
    free(scratch);
    const PGLframestats *s = &rr->last;
    printf("rank_report prog=%s rank=%d ranks=%d maxrss_kb=%ld framebuffer_bytes=%zu "
           "exchange_bytes=%zu stream_bytes=%zu record_ms=%.3f render_ms=%.3f wait_ms=%.3f "
           "fragment_ms=%.3f assembly_ms=%.3f total_ms=%.3f primitives=%llu spans_sent=%llu "
           "spans_local=%llu messages=%llu bytes_sent=%llu message_spans=%d\n",
           prog, pglRank(), pglSize(), ru.ru_maxrss, s->framebuffer_bytes, s->exchange_bytes,
           s->stream_bytes, m[RR_RECORD], m[RR_RENDER], m[RR_WAIT], m[RR_FRAGMENT],
           m[RR_ASSEMBLY], m[RR_TOTAL], s->primitives, s->spans_sent, s->spans_local,
           s->messages_sent, s->bytes_sent, s->message_spans);
#else
    printf("rank_report prog=%s rank=0 ranks=1 maxrss_kb=%ld\n", prog, ru.ru_maxrss);
#endif
    fflush(stdout);
    free(rr->stage_ms);
    rr->stage_ms = NULL;
}

#endif
