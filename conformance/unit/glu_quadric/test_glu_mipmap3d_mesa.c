/* PGL's gluBuild3DMipmaps and gluBuild3DMipmapLevels against Mesa's libGLU on a GL with
 * no 3D textures, which is what PGL is.
 *
 * This test is that GL: it defines the entry points the static libGLU's image code calls
 * (glGetString says "1.1"; glTexImage3D and the GL_PROXY_TEXTURE_3D queries are refused,
 * as a GL without 3D textures refuses their targets, leaving every answer alone), and
 * the PGL function the 3D builders record a GL error with (pgl_glu_gl_error). For
 * every case both libraries get the same arguments; their return codes must be equal,
 * and where Mesa's GLU handed levels to glTexImage3D (all refused), PGL's must have
 * recorded exactly one GL_INVALID_ENUM, and none where it did not.
 *
 * Only GL 1.1 formats and types are given (and values that are none): Mesa's GLU also
 * takes GL 1.2's, which PGL's builders refuse as they do in 1D and 2D. A NULL image,
 * which crashes Mesa's GLU, is checked on PGL's side alone (GLU_INVALID_VALUE); so is
 * no legal range of levels near INT_MAX, which Mesa's GLU walks one by one (2^31 levels
 * of 1x1x1 take minutes). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "check.h"

GLint pgltest_gluBuild3DMipmaps(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLenum,
                                const void *);
GLint pgltest_gluBuild3DMipmapLevels(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum,
                                     GLenum, GLint, GLint, GLint, const void *);

/* ---- a GL 1.1 without 3D textures ---- */

static int refused_3d;    /* glTexImage3D calls, each refused */

const GLubyte *glGetString(GLenum name)
{
    return (const GLubyte *)(name == GL_VERSION ? "1.1" : "");
}

void glGetIntegerv(GLenum pname, GLint *value)
{
    *value = pname == GL_UNPACK_ALIGNMENT || pname == GL_PACK_ALIGNMENT ? 4
             : pname == GL_MAX_TEXTURE_SIZE                         ? 1024
                                                                    : 0;
}

void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *value)
{
    (void)level;
    (void)pname;
    if (target != GL_PROXY_TEXTURE_1D && target != GL_PROXY_TEXTURE_2D)
        return;             /* refused: the answer is left as it was */
    *value = 1;
}

void glPixelStorei(GLenum pname, GLint value) { (void)pname; (void)value; }

void glTexImage1D(GLenum t, GLint l, GLint i, GLsizei w, GLint b, GLenum f, GLenum y,
                  const void *p)
{
    (void)t, (void)l, (void)i, (void)w, (void)b, (void)f, (void)y, (void)p;
}

void glTexImage2D(GLenum t, GLint l, GLint i, GLsizei w, GLsizei h, GLint b, GLenum f,
                  GLenum y, const void *p)
{
    (void)t, (void)l, (void)i, (void)w, (void)h, (void)b, (void)f, (void)y, (void)p;
}

void glTexImage3D(GLenum t, GLint l, GLint i, GLsizei w, GLsizei h, GLsizei d, GLint b,
                  GLenum f, GLenum y, const void *p)
{
    (void)t, (void)l, (void)i, (void)w, (void)h, (void)d, (void)b, (void)f, (void)y, (void)p;
    refused_3d++;
}

/* ---- PGL's GLU's way of recording a GL error (glu/gl_error.h) ---- */

static int errors_recorded;
static GLenum last_error;

void pgl_glu_gl_error(const char *entry, GLenum error, const char *why);

void pgl_glu_gl_error(const char *entry, GLenum error, const char *why)
{
    (void)entry;
    (void)why;
    errors_recorded++;
    last_error = error;
}

/* ---- the cases ---- */

static unsigned char image[64 * 64 * 8 * 4 * 4];

static void compare(bool levels, GLenum target, GLsizei w, GLsizei h, GLsizei d,
                    GLenum format, GLenum type, GLint level, GLint base, GLint max)
{
    refused_3d = 0;
    const GLint mesa = levels ? gluBuild3DMipmapLevels(target, GL_RGBA, w, h, d, format, type,
                                                       level, base, max, image)
                              : gluBuild3DMipmaps(target, GL_RGBA, w, h, d, format, type, image);
    const int mesa_levels = refused_3d;
    errors_recorded = 0;
    last_error = GL_NO_ERROR;
    const GLint pgl = levels ? pgltest_gluBuild3DMipmapLevels(target, GL_RGBA, w, h, d, format,
                                                              type, level, base, max, image)
                             : pgltest_gluBuild3DMipmaps(target, GL_RGBA, w, h, d, format,
                                                         type, image);
    CHECK(mesa == pgl, "%s %dx%dx%d format 0x%x type 0x%x levels %d %d %d: %d, Mesa's GLU %d",
          levels ? "gluBuild3DMipmapLevels" : "gluBuild3DMipmaps", w, h, d, format, type, level,
          base, max, pgl, mesa);
    const bool handed = mesa_levels > 0;
    CHECK(handed ? errors_recorded == 1 && last_error == GL_INVALID_ENUM : errors_recorded == 0,
          "%dx%dx%d format 0x%x type 0x%x: Mesa's GLU handed %d levels, PGL recorded %d "
          "errors (0x%x)", w, h, d, format, type, mesa_levels, errors_recorded, last_error);
}

int main(void)
{
    static const GLenum formats[] = { GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT,
                                      GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA,
                                      GL_LUMINANCE, GL_LUMINANCE_ALPHA, 0, 12345 };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                    GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_BITMAP, 0, 12345 };
    static const GLsizei sizes[][3] = { { 8, 4, 2 }, { 1, 1, 1 }, { 6, 5, 3 }, { 1, 1, 16 },
                                        { 0, 4, 2 }, { 4, -1, 2 }, { 4, 4, 0 }, { 16, 2, 6 } };
    static const GLint level_sets[][3] = { { 0, 0, 3 }, { 0, 1, 3 }, { 0, 2, 1 }, { 0, 0, 9 },
                                           { -1, 0, 3 }, { 1, 1, 4 }, { 0, 0, 0 },
                                           { 2, 0, 3 }, { 0, 0, 0x7fffffff }, { 0x7fffffff, 0, 3 } };
    int cases = 0;
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++)
        for (size_t t = 0; t < sizeof types / sizeof types[0]; t++)
            for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
                const GLsizei *z = sizes[s];
                compare(false, GL_TEXTURE_3D, z[0], z[1], z[2], formats[f], types[t], 0, 0, 0);
                cases++;
                for (size_t l = 0; l < sizeof level_sets / sizeof level_sets[0]; l++) {
                    const GLint *v = level_sets[l];
                    compare(true, GL_TEXTURE_3D, z[0], z[1], z[2], formats[f], types[t], v[0],
                            v[1], v[2]);
                    cases++;
                }
            }
    /* Whatever the target (GL 1.1 knows none of the 3D ones, nor a 2D one here). */
    compare(false, GL_TEXTURE_2D, 8, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 0);
    compare(true, GL_PROXY_TEXTURE_3D, 8, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 3);

    errors_recorded = 0;
    CHECK(pgltest_gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 2, 2, 2, GL_RGBA,
                                    GL_UNSIGNED_BYTE, NULL) == GLU_INVALID_VALUE &&
              pgltest_gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 2, 2, 2, GL_RGBA,
                                             GL_UNSIGNED_BYTE, 0, 0, 1, NULL) == GLU_INVALID_VALUE &&
              errors_recorded == 0,
          "a NULL image: GLU_INVALID_VALUE, no GL error");
    printf("%d 3D builder cases compared\n", cases + 2);
    return check_result("glu_quadric.test_glu_mipmap3d_mesa");
}
