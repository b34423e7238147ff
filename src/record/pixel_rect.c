/* Appending pixel rectangles to the command stream (see pixel_rect.h). */
#include "record/pixel_rect.h"

#include "context/context.h"
#include "record/record.h"

int pgl_record_pixels(pgl_context *ctx, pgl_cmd_pixels *cmd)
{
    if (pgl_record_draw_state(ctx) != 0)
        return -1;
    /* One batch of the frame's numbering, whatever the stream mode: the replay of
     * replicated streams draws it on the rank whose batch it is. */
    cmd->batch = ctx->stream.next_batch++;
    pgl_stream_append(&ctx->stream, &cmd->hdr, PGL_CMD_PIXELS);
    return 0;
}
