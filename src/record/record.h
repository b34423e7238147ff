/* Recording: turning GL calls into commands of the context's stream. */
#ifndef PGL_RECORD_H
#define PGL_RECORD_H

#include "context/context.h"
#include "record/share.h"

/* Appends a PGL_CMD_STATE when draw state changed since the last one. Returns 0, or -1
 * when out of memory (GL_OUT_OF_MEMORY recorded, the command is dropped). */
int pgl_record_draw_state(pgl_context *ctx);

/* Called at every change of draw state (pgl_draw_state_changed): once the frame has a
 * state command (its first primitive or clear), appends a PGL_CMD_STATE at once when the
 * cooperative part of the state (viewport, depth range, depth, colour mask and fog
 * state: what frame/segments.c compares between ranks) differs from the last one's.
 * Otherwise state is captured only when a primitive or clear needs it, and with
 * partitioned streams a rank that draws nothing after a change would not show the change
 * its peers show: the ranks would seem to disagree. */
void pgl_record_cooperative(pgl_context *ctx);

/* Appends the primitive of the glBegin/glEnd just ended: begin_count vertices, of which
 * the context stored the begin_kept of this rank's batches (context.h, begin_cut; all
 * of them unless replicated streams on several ranks cut a primitive of independent
 * units: points, lines, triangles, quads). The stream copies what this rank draws. */
void pgl_record_begin_end(pgl_context *ctx, GLenum mode);

/* Gives cmd (mode and count set, not yet appended) its batches: the frame's next ones,
 * cut with the share in force. */
void pgl_record_number_batches(pgl_context *ctx, pgl_cmd_primitive *cmd,
                               const pgl_share *share);

/* Appends a primitive without copying: vertices (which must stay valid until the
 * frame ends, e.g. a display list's) or, when src is not NULL, a copy of *src (which
 * may point at memory that must stay valid likewise). */
void pgl_record_primitive_ref(pgl_context *ctx, GLenum mode, const pgl_rvertex *vertices,
                              size_t count, const pgl_vsource *src);

/* Appends a glClear. */
void pgl_record_clear(pgl_context *ctx, GLbitfield mask);
/* glAccum, checked (fragment/accum.h): a frame-level event like a clear. */
void pgl_record_accum(pgl_context *ctx, GLenum op, float value);

#endif
