/* pgl_glu_gl_error (glu/gl_error.h): a GL error recorded from GLU, through the debug
 * channel like any GL error, with the GLU entry point's name. */
#include "glu/gl_error.h"

#include "context/context.h"

void pgl_glu_gl_error(const char *entry, GLenum error, const char *why)
{
    pgl_context *ctx = pgl_current_context();

    if (!ctx)
        return;
    ctx->entry = entry;
    pgl_error_why(ctx, error, why);
}
