/* The debug channel (context/debug.h). Runs only when something went wrong, so it
 * formats freely; it never allocates, so that an out-of-memory error can be told too. */
#include "context/debug.h"

#include <GL/pgl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "context/context.h"

void pgl_debug_init(pgl_debug *debug)
{
    memset(debug, 0, sizeof *debug);
    const char *env = getenv("PGL_DEBUG");
    debug->print = env && *env && strcmp(env, "0") != 0;
}

const char *pgl_error_name(GLenum error)
{
    switch (error) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "an unknown error";
    }
}

/* Section 2.5's table: what each error means when nothing more precise is said. */
static const char *general_meaning(GLenum error)
{
    switch (error) {
    case GL_INVALID_ENUM: return "an enumerated argument is out of range (2.5)";
    case GL_INVALID_VALUE: return "a numeric argument is out of range (2.5)";
    case GL_INVALID_OPERATION: return "the command is not allowed in the current state (2.5)";
    case GL_STACK_OVERFLOW: return "the command would overflow a stack (2.5)";
    case GL_STACK_UNDERFLOW: return "the command would underflow a stack (2.5)";
    case GL_OUT_OF_MEMORY: return "there is not enough memory left to execute the command (2.5)";
    default: return "";
    }
}

void pgl_debug_message(pgl_context *ctx, GLenum error, const char *text)
{
    pgl_debug *d = &ctx->debug;
    if (d->message != text)
        snprintf(d->message, sizeof d->message, "%s", text);
    if (d->print)
        fprintf(stderr, "PGL debug, rank %d: %s\n", pgl_comm_rank(), d->message);
    if (d->callback && !d->in_callback) {
        d->in_callback = 1;
        d->callback(error, d->message, d->user);
        d->in_callback = 0;
    }
}

void pgl_error_why(pgl_context *ctx, GLenum error, const char *why)
{
    if (ctx->error == GL_NO_ERROR)
        ctx->error = error;
    char text[sizeof ctx->debug.message];
    snprintf(text, sizeof text, "%s: %s: %s", ctx->entry ? ctx->entry : "PGL",
             pgl_error_name(error), why ? why : general_meaning(error));
    pgl_debug_message(ctx, error, text);
}

PGL_API void pglDebugCallback(PGLdebugproc callback, void *user)
{
    pgl_context *ctx = pgl_current_context();
    if (!ctx)
        return;
    ctx->debug.callback = callback;
    ctx->debug.user = user;
}
