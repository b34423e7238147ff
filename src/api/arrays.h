/* Vertex-array client state shared with the query entry points (glIsEnabled). */
#ifndef PGL_API_ARRAYS_H
#define PGL_API_ARRAYS_H

#include <GL/gl.h>

#include "context/context.h"

/* The enabled flag of the client array cap names (GL_VERTEX_ARRAY ...), or NULL. */
int *pgl_client_state_flag(pgl_context *ctx, GLenum cap);

#endif
