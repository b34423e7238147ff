/* The capabilities glEnable, glDisable and glIsEnabled know, and where each one's flag
 * lives in the context, so that the three entry points and glGet share one list.
 *
 * A cap PGL does not implement is unknown here (GL_INVALID_ENUM at the entry points),
 * as gl.h promises for every token whose feature does not exist yet. */
#ifndef PGL_API_ENABLE_H
#define PGL_API_ENABLE_H

#include <GL/gl.h>

#include "context/context.h"

/* The GLboolean that holds cap, or NULL. Clip planes live in a bit mask rather than in
 * a GLboolean: for GL_CLIP_PLANEi the result is NULL and *clip_bit is set to 1 << i;
 * for any other cap *clip_bit is set to 0. clip_bit may not be NULL. */
GLboolean *pgl_enable_flag(pgl_context *ctx, GLenum cap, unsigned *clip_bit);

/* Whether cap is known; if so, its state goes into *enabled. */
int pgl_enable_get(pgl_context *ctx, GLenum cap, GLboolean *enabled);

/* Sets cap. Returns GL_NO_ERROR, or GL_INVALID_ENUM (nothing changed, nothing recorded)
 * for an unknown cap. Marks the draw state changed when the value changes. */
GLenum pgl_enable_set(pgl_context *ctx, GLenum cap, GLboolean enabled);

#endif
