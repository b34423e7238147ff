/* GLU 1.3's 3D mipmap builders, gluBuild3DMipmaps and gluBuild3DMipmapLevels, on a GL
 * with no 3D textures.
 *
 * PGL is GL 1.1, which has no glTexImage3D and no GL_TEXTURE_3D. Mesa's GLU checks its
 * arguments and then hands each level to glTexImage3D (after probing GL_PROXY_TEXTURE_3D
 * for the size that fits); on a GL that refuses the 3D targets it therefore returns 0,
 * every level refused with GL_INVALID_ENUM (glu_quadric.test_glu_mipmap3d_mesa runs
 * Mesa's GLU on such a GL). PGL gives that answer: the argument checks and their GLU
 * errors as Mesa's GLU has them, then 0 and one GL_INVALID_ENUM (the error the GL keeps
 * of all those refusals), nothing specified. Mesa 22's own GL 4.5 builds the texture
 * instead (docs/differences.md).
 *
 * The format and type checks are the 2D builder's (mipmap.c): PGL's GLU knows the GL
 * 1.1 formats and types only. A NULL image is GLU_INVALID_VALUE, as in the 2D builder;
 * the image is never read. */
#include <GL/glu.h>

#include "glu/gl_error.h"
#include "glu/mipmap.h"
#include "pgl_visibility.h"

static GLint check_args(GLsizei width, GLsizei height, GLsizei depth, GLenum format,
                        GLenum type)
{
    if (pgl_glu_format_components(format) == 0 || !pgl_glu_legal_type(type) ||
        format == GL_STENCIL_INDEX)
        return GLU_INVALID_ENUM;
    if (width < 1 || height < 1 || depth < 1)
        return GLU_INVALID_VALUE;
    if (type == GL_BITMAP)      /* no 3D bitmaps */
        return GLU_INVALID_ENUM;
    return 0;
}

/* What the GL says to the levels: it has no 3D textures. */
static GLint refuse_levels(const char *entry)
{
    pgl_glu_gl_error(entry, GL_INVALID_ENUM,
                     "GL 1.1 has no 3D textures: the levels would go to glTexImage3D, "
                     "which it does not have");
    return 0;
}

PGL_API GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internalFormat,
                                                GLsizei width, GLsizei height, GLsizei depth,
                                                GLenum format, GLenum type, GLint level,
                                                GLint base, GLint max, const void *data)
{
    (void)target;
    (void)internalFormat;
    const GLint rc = check_args(width, height, depth, format, type);
    if (rc != 0)
        return rc;
    /* Levels as the 1D and 2D builders count them: a side that is not a power of two
     * counts -1, so that a box of such sides has no legal levels. */
    long long levels = pgl_glu_log2_exact((unsigned)width);
    const int lh = pgl_glu_log2_exact((unsigned)height), ld = pgl_glu_log2_exact((unsigned)depth);
    if (lh > levels)
        levels = lh;
    if (ld > levels)
        levels = ld;
    levels += level;        /* in 64 bits: `level` may be anything */
    if (base < 0 || base < level || max < base || levels < max || !data)
        return GLU_INVALID_VALUE;
    return refuse_levels("gluBuild3DMipmapLevels");
}

PGL_API GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                           GLsizei height, GLsizei depth, GLenum format,
                                           GLenum type, const void *data)
{
    (void)target;
    (void)internalFormat;
    const GLint rc = check_args(width, height, depth, format, type);
    if (rc != 0)
        return rc;
    if (!data)
        return GLU_INVALID_VALUE;
    return refuse_levels("gluBuild3DMipmaps");
}
