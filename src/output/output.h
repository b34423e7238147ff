/* Frames to files: PGL_OUTPUT (every frame) and pglWriteFrame (GL/pgl.h). */
#ifndef PGL_OUTPUT_OUTPUT_H
#define PGL_OUTPUT_OUTPUT_H

#include "context/context.h"
#include "output/pattern.h"

/* The pattern in force and the number of the next frame written. One per process
 * (held in pgl_process, context/process.h): PGL_OUTPUT names one sequence of files for
 * the run, numbered in the order frames are written whichever context drew them, so
 * that two contexts never write the same name. */
typedef struct pgl_output_state {
    pgl_pattern pattern;
    int loaded;                 /* PGL_OUTPUT was read, or pglOutputPattern overrode it */
    int active;                 /* a pattern is in force */
    int failure_reported;       /* a frame that could not be written was reported */
    long next_frame;
} pgl_output_state;

/* Called by every rank at the end of each frame, after assembly: with a PGL_OUTPUT
 * pattern in force, a frame that drew anything on any rank (drew: this rank recorded
 * commands) is written under the next frame number. Collective when a pattern is set. */
void pgl_output_frame_end(pgl_context *ctx, pgl_output_state *out, int drew);

#endif
