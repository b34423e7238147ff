/* The debug channel: every GL error, and every diagnostic of PGL's own, in words.
 *
 * An error is reported with the entry point that met it, the error and the rule it
 * breaks: "glMatrixMode: GL_INVALID_ENUM: mode is not GL_MODELVIEW, GL_PROJECTION or
 * GL_TEXTURE (2.10.2)" (sections are the OpenGL 1.1 specification's). The text becomes
 * pglLastMessage(); with PGL_DEBUG=1 in the environment it is also printed to stderr
 * with the rank, and a callback set with pglDebugCallback receives it. Nothing of this
 * costs anything until an error happens but one store per call: the entry point's name
 * (PGL_GET_CONTEXT). */
#ifndef PGL_CONTEXT_DEBUG_H
#define PGL_CONTEXT_DEBUG_H

#include <GL/gl.h>

#include "pgl_visibility.h"

typedef void (*pgl_debug_fn)(GLenum error, const char *message, void *user);

typedef struct pgl_debug {
    char message[1024];     /* what pglLastMessage returns */
    int print;              /* PGL_DEBUG=1: every report goes to stderr too */
    pgl_debug_fn callback;  /* pglDebugCallback's, or NULL */
    void *user;
    int in_callback;        /* a GL error inside the callback is recorded, not re-reported */
} pgl_debug;

struct osmesa_context;

/* Reads PGL_DEBUG for a new context. */
void pgl_debug_init(pgl_debug *debug);
/* Records error unless an earlier one is still unread (GL 1.1 section 2.5), and reports
 * it; why names the argument and the rule it breaks, or is NULL for the error's general
 * meaning from section 2.5. */
void pgl_error_why(struct osmesa_context *ctx, GLenum error, const char *why);
/* Reports a diagnostic of PGL's own (a disagreement between ranks, a file not written),
 * with the GL error that goes with it or GL_NO_ERROR; records no error itself. */
void pgl_debug_message(struct osmesa_context *ctx, GLenum error, const char *text);
/* The reason of the most common error of all. */
#define PGL_WHY_INSIDE_BEGIN_END \
    "the command is not allowed between glBegin and glEnd (2.6.3)"

/* GL_INVALID_ENUM ... as text; "an unknown error" for anything else. */
const char *pgl_error_name(GLenum error);

#endif
