/* The capabilities glEnable, glDisable and glIsEnabled know, and where each one's flag
 * lives in the context, so that the three entry points and glGet share one list.
 *
 * A cap PGL does not implement is unknown here (GL_INVALID_ENUM at the entry points),
 * as gl.h promises for every token whose feature does not exist yet. */
#ifndef PGL_API_ENABLE_H
#define PGL_API_ENABLE_H

#include <GL/gl.h>

#include "context/context.h"

/* A cap kept as a bit of a mask (the clip planes, the texture coordinate generators). */
typedef struct pgl_enable_bit {
    unsigned *mask;             /* NULL: the cap is not one of these */
    unsigned bit;
} pgl_enable_bit;

/* The GLboolean that holds cap, or NULL. GL_CLIP_PLANEi and GL_TEXTURE_GEN_S ... Q live
 * in bit masks rather than in GLbooleans: for them the result is NULL and *bit says
 * where; for any other cap bit->mask is set to NULL. bit may not be NULL. */
GLboolean *pgl_enable_flag(pgl_context *ctx, GLenum cap, pgl_enable_bit *bit);

/* Whether cap is known; if so, its state goes into *enabled. */
int pgl_enable_get(pgl_context *ctx, GLenum cap, GLboolean *enabled);

/* Sets cap. Returns GL_NO_ERROR, or GL_INVALID_ENUM (nothing changed, nothing recorded)
 * for an unknown cap. Marks the draw state changed when the value changes. */
GLenum pgl_enable_set(pgl_context *ctx, GLenum cap, GLboolean enabled);

#endif
