/* Recording primitives whose vertices the stream does not copy (see record.h): display
 * list vertices, and vertex sources (record/vsource.h). */
#include "record/record.h"

#include "context/process.h"

#include <string.h>

void pgl_record_primitive_ref(pgl_context *ctx, GLenum mode, const pgl_rvertex *vertices,
                              size_t count, const pgl_vsource *src)
{
    if (count == 0 || count > UINT32_MAX)
        return;
    pgl_select_mark mark;
    if (pgl_select_active(&ctx->select))
        pgl_select_mark_stream(ctx, &mark);
    if (pgl_record_draw_state(ctx) != 0)
        return;
    pgl_cmd_primitive *cmd = pgl_stream_alloc(&ctx->stream, sizeof *cmd);
    pgl_vsource *copy = cmd && src ? pgl_stream_alloc(&ctx->stream, sizeof *copy) : NULL;
    if (!cmd || (src && !copy)) {
        ctx->stream.out_of_memory = 1;
        pgl_error_why(ctx, GL_OUT_OF_MEMORY, "no memory to record the primitive into the frame");
        return;
    }
    if (src)
        memcpy(copy, src, sizeof *copy);
    cmd->mode = mode;
    cmd->count = (uint32_t)count;
    cmd->vertices = vertices;
    cmd->source = copy;
    /* Shared vertices or the application's arrays: nothing to leave out, only the
     * batches to number (record/share.h), as for a copied primitive. */
    pgl_share share;
    pgl_share_current(&share, pgl_config_of(ctx->process));
    pgl_record_number_batches(ctx, cmd, &share);
    cmd->mine_only = 0;
    pgl_stream_append(&ctx->stream, &cmd->hdr, PGL_CMD_PRIMITIVE);
    if (pgl_select_active(&ctx->select))
        pgl_select_take_primitive(ctx, &mark);
}
