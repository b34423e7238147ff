/* Helpers of the error probes; see probe.h. */
#include "probe.h"

#include <stdio.h>
#include <stdlib.h>

static void *probe_buffer;

const char *probe_error_name(GLenum error)
{
    static char other[16];
    switch (error) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default:
        snprintf(other, sizeof other, "0x%04x", (unsigned)error);
        return other;
    }
}

void probe_error(const char *what)
{
    printf("%s -> %s\n", what, probe_error_name(glGetError()));
}

void probe_int(const char *what, GLint value)
{
    printf("%s = %d\n", what, (int)value);
}

OSMesaContext probe_context(int w, int h)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    probe_buffer = malloc((size_t)w * h * 4);
    if (!ctx || !probe_buffer || !OSMesaMakeCurrent(ctx, probe_buffer, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        exit(1);
    }
    return ctx;
}

void probe_done(OSMesaContext ctx)
{
    OSMesaDestroyContext(ctx);
    free(probe_buffer);
    probe_buffer = NULL;
}
