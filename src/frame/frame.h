/* The frame: from the recorded command stream to pixels in the application's buffer.
 *
 * At the frame's end every command is replayed through geometry, rasterization and
 * fragments (docs/architecture.md, stages 3-6), then the image is assembled into the application's
 * buffer (stage 7). This is the only layer that knows how rows are divided among ranks. */
#ifndef PGL_FRAME_H
#define PGL_FRAME_H

#include "context/context.h"

/* (Re)allocates this rank's rows of a width x height framebuffer. Keeps the contents
 * when the size is unchanged. Returns 0 on success. */
int pgl_frame_bind(pgl_context *ctx, int width, int height);

/* Before ctx binds another buffer, or none: ends the frame recorded for the buffer it
 * is bound to, so that what was drawn for the old buffer goes into it. Collective with
 * several ranks, like glFinish: with partitioned streams a rank that recorded nothing
 * must still take part when another rank did. */
void pgl_frame_finish_before_rebind(pgl_context *ctx);

/* Frees the framebuffer share. */
void pgl_frame_release(pgl_context *ctx);

/* Ends the frame and returns the whole depth buffer in OSMesa's layout (2 bytes per
 * value for 16 bits, 4 otherwise, row 0 at the bottom), or NULL. */
void *pgl_frame_export_depth(pgl_context *ctx);

/* Sets the text pglLastMessage returns (a diagnostic given with a failure). */
void pgl_frame_set_message(pgl_context *ctx, const char *text);

#endif
