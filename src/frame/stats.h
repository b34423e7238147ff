/* The run's statistics (frame/stats.c): what PGL_STATS sums over the run's frames for
 * the summary printed at exit. */
#ifndef PGL_FRAME_STATS_H
#define PGL_FRAME_STATS_H

/* How many times and counts a frame has (frame/stats.c names them). */
#define PGL_STATS_TIMES 10
#define PGL_STATS_COUNTS 5

/* The run's sums: times the slowest rank's, counts over the ranks. */
typedef struct pgl_run_stats {
    double times[PGL_STATS_TIMES], counts[PGL_STATS_COUNTS];
    unsigned long frames, stream_frames; /* frames summed; those ended while streaming */
    int summary_registered;              /* the summary is printed at exit */
} pgl_run_stats;

#endif
