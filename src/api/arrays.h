/* Vertex-array client state shared with the query entry points (glIsEnabled). */
#ifndef PGL_API_ARRAYS_H
#define PGL_API_ARRAYS_H

#include <GL/gl.h>

#include "context/context.h"

/* The array a client array cap names (GL_VERTEX_ARRAY ...): its PGL_VATTR_*, or
 * PGL_VATTR_COUNT for GL_INDEX_ARRAY; -1 for any other cap. */
int pgl_client_array_of(GLenum cap);
/* The enabled flag of the client array cap names (GL_VERTEX_ARRAY ...), or NULL. */
int *pgl_client_state_flag(pgl_context *ctx, GLenum cap);

#endif
