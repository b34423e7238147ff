/* Frames to files (see output.h and GL/pgl.h): the PGL_OUTPUT pattern, pglOutputPattern
 * and pglWriteFrame. Writing is output/write.c's; names are output/pattern.c's.
 *
 * Frames are numbered from 0 in the order they are written, so a run gives an unbroken
 * sequence whatever frame ends that drew nothing (a glReadPixels right after glFinish
 * ends an empty frame, which is not written again). A pattern that PGL refuses is
 * reported once, by rank 0, and no frames are written. A frame that cannot be written
 * (a missing directory: PGL creates none, a full disk) is reported by rank 0, the first
 * time only, and rendering goes on. */
#include "output/output.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>
#include <GL/pgl.h>

#include "comm/comm.h"
#include "context/process.h"
#include "frame/frame.h"
#include "output/pattern.h"
#include "output/write.h"
#include "pgl_visibility.h"

static void load_pattern(pgl_output_state *out)
{
    if (out->loaded)
        return;
    out->loaded = 1;
    const char *env = getenv("PGL_OUTPUT");
    if (!env || !*env)
        return;
    char why[256];
    if (pgl_pattern_parse(env, &out->pattern, why, sizeof why) != 0) {
        if (pgl_comm_rank() == 0)
            fprintf(stderr, "pgl: ignoring PGL_OUTPUT=%.1100s: %s; no frames are written\n",
                    env, why);
        return;
    }
    out->active = 1;
}

static int has_alpha(const pgl_context *ctx)
{
    return !(ctx->format == OSMESA_RGB || ctx->format == OSMESA_BGR);
}

void pgl_output_frame_end(pgl_context *ctx, pgl_output_state *out, int drew)
{
    load_pattern(out);
    if (!out->active || !pgl_comm_any(drew))
        return;
    char name[PGL_OUTPUT_MAX_NAME + 64], message[PGL_OUTPUT_MAX_NAME + 1024];
    if (pgl_pattern_format(&out->pattern, out->next_frame++, name, sizeof name) != 0) {
        snprintf(message, sizeof message, "the name is too long");
    } else if (pgl_write_image(&ctx->band, has_alpha(ctx), name, out->pattern.format, message,
                               sizeof message) == 0) {
        return;
    }
    if (!out->failure_reported && pgl_comm_rank() == 0)
        fprintf(stderr, "pgl: PGL_OUTPUT: frame %ld not written to %s: %s (further failures "
                        "are not reported)\n", out->next_frame - 1, name, message);
    out->failure_reported = 1;
}

/* The entry points: the numbering is the process's (context/process.h). */

PGL_API GLboolean pglOutputPattern(const char *text)
{
    pgl_output_state *out = &pgl_process_get()->output;
    out->loaded = 1; /* the call overrides the environment */
    if (!text || !*text) {
        out->active = 0;
        return GL_TRUE;
    }
    pgl_pattern parsed;
    char why[256];
    if (pgl_pattern_parse(text, &parsed, why, sizeof why) != 0) {
        pgl_context *ctx = pgl_current_context();
        if (ctx) {
            char message[PGL_OUTPUT_MAX_NAME + 1024];
            snprintf(message, sizeof message, "pglOutputPattern: %s", why);
            pgl_frame_set_message(ctx, message);
        }
        return GL_FALSE;
    }
    out->pattern = parsed;
    out->active = 1;
    out->next_frame = 0;
    out->failure_reported = 0;
    return GL_TRUE;
}

PGL_API GLboolean pglWriteFrame(const char *path)
{
    PGL_GET_CONTEXT_OR(ctx, GL_FALSE);
    if (ctx->begin_mode != PGL_NO_PRIMITIVE) {
        pgl_error_why(ctx, GL_INVALID_OPERATION, PGL_WHY_INSIDE_BEGIN_END);
        return GL_FALSE;
    }
    /* Writing observes pixels, so the frame ends first, as at glFinish. */
    pgl_frame_finish(ctx);
    /* Rank 0's path is the file's name: every rank must open the same file. */
    char name[PGL_OUTPUT_MAX_NAME + 1] = "";
    int32_t len = -1;
    if (pgl_comm_rank() == 0 && path) {
        size_t n = strlen(path);
        len = n > PGL_OUTPUT_MAX_NAME ? -2 : (int32_t)n;
        if (len >= 0)
            memcpy(name, path, (size_t)len + 1);
    }
    pgl_comm_bcast(&len, sizeof len, 0);
    if (len > 0)
        pgl_comm_bcast(name, (size_t)len + 1, 0);
    /* Room for the longest name and the longest reason. */
    char message[PGL_OUTPUT_MAX_NAME + 1024];
    enum pgl_image_format format = len > 0 ? pgl_format_of_name(name) : PGL_FORMAT_NONE;
    if (len == -1 || len == 0)
        snprintf(message, sizeof message, "pglWriteFrame: no file name");
    else if (len == -2)
        snprintf(message, sizeof message, "pglWriteFrame: the name is longer than 1024 bytes");
    else if (format == PGL_FORMAT_NONE)
        snprintf(message, sizeof message, "pglWriteFrame: %s does not end in .png or .ppm",
                 name);
    else if (!ctx->buffer || !ctx->band.color)
        snprintf(message, sizeof message, "pglWriteFrame: no buffer is bound");
    else {
        char why[600];
        if (pgl_write_image(&ctx->band, has_alpha(ctx), name, format, why, sizeof why) == 0)
            return GL_TRUE;
        snprintf(message, sizeof message, "pglWriteFrame: %s: %s", name, why);
    }
    pgl_frame_set_message(ctx, message);
    return GL_FALSE;
}
