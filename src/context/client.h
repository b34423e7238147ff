/* Client state (GL 1.1 section 2.8 and table 6.6) and the two attribute stacks.
 *
 * Vertex arrays live on the client side: glPushClientAttrib saves them with the pixel
 * store, glPushAttrib never does. The server stack keeps whole pgl_gl_state snapshots
 * (state.h groups fields by attribute group, so a pop copies back the groups of the
 * mask); the depth is Mesa's, 16, which GL 1.1 gives as the minimum. */
#ifndef PGL_CONTEXT_CLIENT_H
#define PGL_CONTEXT_CLIENT_H

#include <GL/gl.h>

#include "context/state.h"
#include "texture/texture.h"
#include "record/vsource.h"

#define PGL_MAX_ATTRIB_DEPTH 16
#define PGL_MAX_CLIENT_ATTRIB_DEPTH 16

/* The arrays, indexed by PGL_VATTR_*; user_stride is the stride as given (0: tightly
 * packed), arrays[i].stride the distance actually used. */
typedef struct pgl_array_state {
    pgl_varray arrays[PGL_VATTR_COUNT];
    GLsizei user_stride[PGL_VATTR_COUNT];
    int index_enabled;          /* GL_INDEX_ARRAY: kept and answered, read by nothing */
    /* glIndexPointer (api/color_index.c): kept and answered, read by nothing. */
    GLenum index_type;
    GLsizei index_stride;
    const GLvoid *index_ptr;
} pgl_array_state;

typedef struct pgl_attrib_level {
    GLbitfield mask;
    pgl_gl_state saved;
    /* GL_TEXTURE_BIT: the parameters of the 1D and 2D textures bound at the push, which
     * the pop gives back to those objects (GL 1.1 table 6.13). */
    pgl_tex_params texture_params[2];
} pgl_attrib_level;

typedef struct pgl_client_level {
    GLbitfield mask;
    pgl_pixel_store pack, unpack;
    pgl_array_state arrays;
} pgl_client_level;

/* The initial vertex-array state of table 6.6. */
void pgl_array_state_init(pgl_array_state *a);

#endif
