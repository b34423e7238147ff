/* Appending pixel rectangles to the command stream (see pixel_rect.h). */
#include "record/pixel_rect.h"

#include "comm/comm.h"
#include "context/context.h"
#include "context/process.h"
#include "frame/config.h"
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

int pgl_record_collective_drawer(pgl_context *ctx)
{
    pgl_share share;
    pgl_share_current(&share, pgl_config_of(ctx->process));
    return share.size > 1 || pgl_comm_rank() == 0;
}
