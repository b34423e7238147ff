/* Frames to files: PGL_OUTPUT (every frame) and pglWriteFrame (GL/pgl.h). */
#ifndef PGL_OUTPUT_OUTPUT_H
#define PGL_OUTPUT_OUTPUT_H

#include "context/context.h"

/* Called by every rank at the end of each frame, after assembly: with a PGL_OUTPUT
 * pattern in force, a frame that drew anything on any rank (drew: this rank recorded
 * commands) is written under the next frame number. Collective when a pattern is set. */
void pgl_output_frame_end(pgl_context *ctx, int drew);

#endif
