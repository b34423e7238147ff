/* Probe: the error rules and queries of texturing (GL 1.1 sections 3.8 and 6.1.3-6.1.4,
 * table 6.13-6.15) on arguments a hostile or careless program passes.
 *
 * glTexImage1D/2D with sizes that are not 2^n + 2 * border, negative sizes, negative
 * and too-large levels, borders other than 0 and 1, bad internal formats, formats and
 * types, GL_BITMAP with a non-index format, sizes over GL_MAX_TEXTURE_SIZE (its value
 * is not printed: PGL keeps 4096, Mesa 22 says 16384; only that it is at least 64),
 * NULL pixels (allowed: contents undefined, so only the error and the level's size
 * are printed); proxy textures; glTexSubImage and glCopyTex(Sub)Image out of range
 * and on unspecified levels; bad targets and pnames of glTexParameter, glTexEnv,
 * glTexGen and glGetTex*; glBindTexture of a name of the other target; texture calls
 * between glBegin and glEnd; every glGetTexLevelParameter, glGetTexParameter,
 * glGetTexEnv and glGetTexGen pname with its initial value; glGetTexImage of 8-bit
 * internal formats, as RGBA bytes and as luminance floats; texture objects
 * (glIsTexture, glAreTexturesResident, glPrioritizeTextures); and the glGet of the
 * enables and bindings. Component sizes are printed as "has" or "none" only: GL
 * lets an implementation keep other sizes than asked (3.8.1), not drop a component.
 *
 * Left out, because Mesa 22 answers as a later GL and not as GL 1.1, so that the two
 * outputs cannot agree: sizes that are not powers of two (Mesa accepts them, GL 2.0;
 * GL 1.1 says GL_INVALID_VALUE: glTexImage 6x8, 8x12, 7, a 10x10 with border 0, an 8x8
 * with border 1, the same on proxies and glCopyTexImage 12x16 and 15), GL_DEPTH_COMPONENT
 * and GL_STENCIL_INDEX as a texture image's format (Mesa GL_INVALID_OPERATION, GL 1.1
 * GL_INVALID_ENUM), and anything that needs the border kept (Mesa 22 drops it: a 10x10
 * level with border 1 answers width 8, border 0, and glTexSubImage at -1,-1 is refused).
 * Also left out, where Mesa 22 answers as a later GL: the internal format of an
 * unspecified level (Mesa GL_RGBA, GL 1.1 table 6.14 the initial 1) and of a proxy that
 * was refused (Mesa GL_RGBA, 3.8.1 "all of the image state" 0); glCopyTexImage's bad
 * internal formats and 1 ... 4 (Mesa GL_INVALID_ENUM, the GL 1.1 reference page
 * GL_INVALID_VALUE); glTexGeni with GL_OBJECT_PLANE (Mesa no error, GL 1.1 only
 * GL_TEXTURE_GEN_MODE for the scalar forms: GL_INVALID_ENUM); and GL_LUMINANCE read
 * back from an RGB or RGBA level (Mesa R, GL 1.1 4.3.2 R + G + B). PGL's answers to all
 * of these are held by api.differences (docs/differences.md). */
#include <stdio.h>
#include <string.h>

#include "probe.h"

static unsigned char pixels[(64 + 2) * (64 + 2) * 4];

#define TRY(what, call) \
    do {                \
        call;           \
        probe_error(what); \
    } while (0)

static void level_size(const char *what, GLenum target, GLint level)
{
    GLint w = -1, h = -1, b = -1;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_BORDER, &b);
    printf("%s: level %d is %d x %d, border %d\n", what, (int)level, (int)w, (int)h, (int)b);
    probe_error("  its queries");
}

static void teximage_errors(void)
{
    const GLenum T = GL_TEXTURE_2D;
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    printf("GL_MAX_TEXTURE_SIZE >= 64: %s\n", max >= 64 ? "yes" : "no");
    TRY("glTexImage2D 8x8", glTexImage2D(T, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    level_size("after 8x8", T, 0);
    TRY("glTexImage2D 10x10 border 1", glTexImage2D(T, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D border 2", glTexImage2D(T, 0, GL_RGBA, 12, 12, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D border -1", glTexImage2D(T, 0, GL_RGBA, 8, 8, -1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D width -8", glTexImage2D(T, 0, GL_RGBA, -8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D height -1", glTexImage2D(T, 0, GL_RGBA, 8, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D 0x0", glTexImage2D(T, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D level -1", glTexImage2D(T, -1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D level 1000", glTexImage2D(T, 1000, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D level 3 of 1x1", glTexImage2D(T, 3, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D internal format 0", glTexImage2D(T, 0, 0, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D internal format 5", glTexImage2D(T, 0, 5, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D internal format bad", glTexImage2D(T, 0, BAD_ENUM, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D internal format GL_COLOR_INDEX", glTexImage2D(T, 0, GL_COLOR_INDEX, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D format bad", glTexImage2D(T, 0, GL_RGBA, 8, 8, 0, BAD_ENUM, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D type bad", glTexImage2D(T, 0, GL_RGBA, 8, 8, 0, GL_RGBA, BAD_ENUM, pixels));
    TRY("glTexImage2D type GL_BITMAP, format GL_RGBA", glTexImage2D(T, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_BITMAP, pixels));
    TRY("glTexImage2D target bad", glTexImage2D(BAD_ENUM, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D target GL_TEXTURE_1D", glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage2D width over the maximum", glTexImage2D(T, 0, GL_RGBA, max * 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    level_size("after the refused calls", T, 0);
    TRY("glTexImage2D NULL pixels", glTexImage2D(T, 0, GL_RGB, 16, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL));
    level_size("after NULL pixels", T, 0);
    TRY("glTexImage1D 8", glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, pixels));
    level_size("1D after 8", GL_TEXTURE_1D, 0);
    TRY("glTexImage1D 10 border 1", glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 10, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage1D border 2", glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 12, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage1D level -1", glTexImage1D(GL_TEXTURE_1D, -1, GL_LUMINANCE, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage1D target GL_TEXTURE_2D", glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexImage1D type GL_BITMAP, format GL_LUMINANCE", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_LUMINANCE, GL_BITMAP, pixels));
    TRY("glTexImage1D NULL pixels", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 32, 0, GL_RGBA, GL_FLOAT, NULL));
    /* Every format/type pair glTexImage takes (table 3.5 and 3.6, not GL_BITMAP). */
    static const GLenum formats[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA,
                                     GL_LUMINANCE, GL_LUMINANCE_ALPHA};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                   GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++)
        for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
            char what[80];
            glTexImage2D(T, 0, GL_RGBA, 2, 2, 0, formats[f], types[t], pixels);
            snprintf(what, sizeof what, "glTexImage2D format 0x%04x type 0x%04x",
                     (unsigned)formats[f], (unsigned)types[t]);
            probe_error(what);
        }
}

static void proxies(void)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    TRY("proxy 2D 64x64", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    level_size("proxy 2D 64x64", GL_PROXY_TEXTURE_2D, 0);
    GLint f = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPONENTS, &f);
    printf("its internal format = 0x%04x\n", (unsigned)f);
    TRY("proxy 2D too wide", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, max * 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    level_size("proxy 2D too wide", GL_PROXY_TEXTURE_2D, 0);
    /* Its internal format: left out (see the header). */
    TRY("proxy 1D 32", glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGB, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL));
    level_size("proxy 1D 32", GL_PROXY_TEXTURE_1D, 0);
    TRY("proxy 1D too wide", glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGB, max * 2, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL));
    level_size("proxy 1D too wide", GL_PROXY_TEXTURE_1D, 0);
    /* Errors other than the size are still errors on a proxy. */
    TRY("proxy 2D bad format", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, BAD_ENUM, GL_UNSIGNED_BYTE, NULL));
    TRY("glTexParameteri(proxy)", glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
    TRY("glTexSubImage2D(proxy)", glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    /* The real texture is untouched by the proxies. */
    level_size("2D after the proxies", GL_TEXTURE_2D, 0);
}

static void subimage_errors(void)
{
    const GLenum T = GL_TEXTURE_2D;
    glTexImage2D(T, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    probe_error("glTexImage2D 8x8 for the sub-images");
    TRY("glTexSubImage2D inside", glTexSubImage2D(T, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D whole", glTexSubImage2D(T, 0, 0, 0, 8, 8, GL_RGB, GL_FLOAT, pixels));
    TRY("glTexSubImage2D past the right", glTexSubImage2D(T, 0, 6, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D past the top", glTexSubImage2D(T, 0, 0, 7, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D x -1", glTexSubImage2D(T, 0, -1, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D width -1", glTexSubImage2D(T, 0, 0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D 0x0", glTexSubImage2D(T, 0, 3, 3, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D unspecified level 2", glTexSubImage2D(T, 2, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D level -1", glTexSubImage2D(T, -1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D bad format", glTexSubImage2D(T, 0, 0, 0, 1, 1, BAD_ENUM, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage2D bad type", glTexSubImage2D(T, 0, 0, 0, 1, 1, GL_RGBA, BAD_ENUM, pixels));
    TRY("glTexSubImage2D bad target", glTexSubImage2D(BAD_ENUM, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    glTexImage2D(T, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    probe_error("glTexImage2D 10x10 border 1");
    /* With a border, offsets run from -border: not below it. */
    TRY("glTexSubImage2D at -2 with a border", glTexSubImage2D(T, 0, -2, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    TRY("glTexSubImage1D inside", glTexSubImage1D(GL_TEXTURE_1D, 0, 2, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage1D past the end", glTexSubImage1D(GL_TEXTURE_1D, 0, 6, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glTexSubImage1D unspecified level", glTexSubImage1D(GL_TEXTURE_1D, 1, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));

    glTexImage2D(T, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    TRY("glCopyTexImage2D 16x16", glCopyTexImage2D(T, 0, GL_RGB, 0, 0, 16, 16, 0));
    level_size("after glCopyTexImage2D", T, 0);
    TRY("glCopyTexImage2D border 2", glCopyTexImage2D(T, 0, GL_RGB, 0, 0, 20, 20, 2));
    TRY("glCopyTexImage2D level -1", glCopyTexImage2D(T, -1, GL_RGB, 0, 0, 16, 16, 0));
    /* Bad internal formats, 3 included: left out (see the header). */
    TRY("glCopyTexImage2D target bad", glCopyTexImage2D(BAD_ENUM, 0, GL_RGB, 0, 0, 16, 16, 0));
    TRY("glCopyTexImage2D target proxy", glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB, 0, 0, 16, 16, 0));
    TRY("glCopyTexSubImage2D inside", glCopyTexSubImage2D(T, 0, 4, 4, 0, 0, 8, 8));
    TRY("glCopyTexSubImage2D past the right", glCopyTexSubImage2D(T, 0, 12, 0, 0, 0, 8, 8));
    TRY("glCopyTexSubImage2D unspecified level", glCopyTexSubImage2D(T, 3, 0, 0, 0, 0, 1, 1));
    TRY("glCopyTexImage1D 16", glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 0, 16, 0));
    TRY("glCopyTexSubImage1D inside", glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 0, 0, 8));
    TRY("glCopyTexSubImage1D past the end", glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 12, 0, 0, 8));
}

static void parameter_errors(void)
{
    const GLenum T = GL_TEXTURE_2D;
    TRY("glTexParameteri bad target", glTexParameteri(BAD_ENUM, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
    TRY("glTexParameteri bad pname", glTexParameteri(T, BAD_ENUM, GL_NEAREST));
    TRY("glTexParameteri min filter bad", glTexParameteri(T, GL_TEXTURE_MIN_FILTER, BAD_ENUM));
    TRY("glTexParameteri mag filter mipmapped", glTexParameteri(T, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    TRY("glTexParameteri wrap bad", glTexParameteri(T, GL_TEXTURE_WRAP_S, BAD_ENUM));
    TRY("glTexParameteri wrap GL_LINEAR", glTexParameteri(T, GL_TEXTURE_WRAP_T, GL_LINEAR));
    TRY("glTexParameterf priority 2", glTexParameterf(T, GL_TEXTURE_PRIORITY, 2.0f));
    static const GLfloat colour[4] = {-1.0f, 0.5f, 2.0f, 1.0f};
    TRY("glTexParameterfv border colour out of range", glTexParameterfv(T, GL_TEXTURE_BORDER_COLOR, colour));
    TRY("glTexParameteri border colour (not a scalar)", glTexParameteri(T, GL_TEXTURE_BORDER_COLOR, 0));
    TRY("glTexEnvi bad target", glTexEnvi(BAD_ENUM, GL_TEXTURE_ENV_MODE, GL_MODULATE));
    TRY("glTexEnvi bad pname", glTexEnvi(GL_TEXTURE_ENV, BAD_ENUM, GL_MODULATE));
    TRY("glTexEnvi bad mode", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, BAD_ENUM));
    TRY("glTexEnvfv colour out of range", glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, colour));
    TRY("glTexGeni bad coord", glTexGeni(BAD_ENUM, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    TRY("glTexGeni bad pname", glTexGeni(GL_S, BAD_ENUM, GL_OBJECT_LINEAR));
    TRY("glTexGeni bad mode", glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, BAD_ENUM));
    TRY("glTexGeni R GL_SPHERE_MAP", glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    TRY("glTexGeni Q GL_SPHERE_MAP", glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    TRY("glTexGeni T GL_SPHERE_MAP", glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    /* glTexGeni of a plane: left out (see the header). */
    GLint iv[4];
    GLfloat fv[4];
    TRY("glGetTexParameteriv bad target", glGetTexParameteriv(BAD_ENUM, GL_TEXTURE_MIN_FILTER, iv));
    TRY("glGetTexParameteriv bad pname", glGetTexParameteriv(T, BAD_ENUM, iv));
    TRY("glGetTexLevelParameteriv bad target", glGetTexLevelParameteriv(BAD_ENUM, 0, GL_TEXTURE_WIDTH, iv));
    TRY("glGetTexLevelParameteriv bad pname", glGetTexLevelParameteriv(T, 0, BAD_ENUM, iv));
    TRY("glGetTexLevelParameteriv level -1", glGetTexLevelParameteriv(T, -1, GL_TEXTURE_WIDTH, iv));
    TRY("glGetTexLevelParameteriv level 1000", glGetTexLevelParameteriv(T, 1000, GL_TEXTURE_WIDTH, iv));
    TRY("glGetTexEnviv bad target", glGetTexEnviv(BAD_ENUM, GL_TEXTURE_ENV_MODE, iv));
    TRY("glGetTexEnviv bad pname", glGetTexEnviv(GL_TEXTURE_ENV, BAD_ENUM, iv));
    TRY("glGetTexGeniv bad coord", glGetTexGeniv(BAD_ENUM, GL_TEXTURE_GEN_MODE, iv));
    TRY("glGetTexGenfv bad pname", glGetTexGenfv(GL_S, BAD_ENUM, fv));
    TRY("glGetTexImage bad target", glGetTexImage(BAD_ENUM, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glGetTexImage level -1", glGetTexImage(T, -1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    TRY("glGetTexImage bad format", glGetTexImage(T, 0, BAD_ENUM, GL_UNSIGNED_BYTE, pixels));
    TRY("glGetTexImage bad type", glGetTexImage(T, 0, GL_RGBA, BAD_ENUM, pixels));
    TRY("glGetTexImage proxy", glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
}

static void begin_end_errors(void)
{
    GLint iv[4];
    GLuint name = 0;
    glBegin(GL_TRIANGLES);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glEnd();
    probe_error("glTexImage2D inside glBegin/glEnd");
#define INSIDE(what, call) \
    glBegin(GL_POINTS);    \
    call;                  \
    glEnd();               \
    probe_error(what " inside glBegin/glEnd")
    INSIDE("glTexImage1D", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    INSIDE("glTexSubImage2D", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    INSIDE("glCopyTexImage2D", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 8, 8, 0));
    INSIDE("glCopyTexSubImage2D", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1));
    INSIDE("glTexParameteri", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
    INSIDE("glTexEnvi", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL));
    INSIDE("glTexGeni", glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR));
    INSIDE("glGetTexParameteriv", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv));
    INSIDE("glGetTexLevelParameteriv", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv));
    INSIDE("glGetTexEnviv", glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv));
    INSIDE("glGetTexGeniv", glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv));
    INSIDE("glGetTexImage", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    INSIDE("glGenTextures", glGenTextures(1, &name));
    INSIDE("glBindTexture", glBindTexture(GL_TEXTURE_2D, 0));
    INSIDE("glDeleteTextures", glDeleteTextures(1, &name));
    INSIDE("glPrioritizeTextures", do { GLfloat p = 0.5f; glPrioritizeTextures(1, &name, &p); } while (0));
    glBegin(GL_POINTS);
    GLboolean is = glIsTexture(1);
    glEnd();
    printf("glIsTexture inside glBegin/glEnd = %s -> %s\n", is ? "GL_TRUE" : "GL_FALSE",
           probe_error_name(glGetError()));
    /* Texture coordinates are fine inside, of course. */
    glBegin(GL_POINTS);
    glTexCoord2f(0.5f, 0.5f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glEnd();
    probe_error("glTexCoord inside glBegin/glEnd");
}

static void print_fvs(const char *what, const GLfloat *v, int n)
{
    printf("%s =", what);
    for (int i = 0; i < n; i++)
        printf(" %.4f", (double)v[i]);
    printf("\n");
}

static void level_queries(GLenum target, GLint level, const char *what)
{
    static const struct { GLenum pname; const char *name; int size; } pnames[] = {
        {GL_TEXTURE_WIDTH, "width", 0}, {GL_TEXTURE_HEIGHT, "height", 0},
        {GL_TEXTURE_BORDER, "border", 0}, {GL_TEXTURE_COMPONENTS, "internal format", 0},
        {GL_TEXTURE_RED_SIZE, "red", 1}, {GL_TEXTURE_GREEN_SIZE, "green", 1},
        {GL_TEXTURE_BLUE_SIZE, "blue", 1}, {GL_TEXTURE_ALPHA_SIZE, "alpha", 1},
        {GL_TEXTURE_LUMINANCE_SIZE, "luminance", 1}, {GL_TEXTURE_INTENSITY_SIZE, "intensity", 1},
    };
    printf("%s:", what);
    for (size_t i = 0; i < sizeof pnames / sizeof pnames[0]; i++) {
        GLint v = -1;
        GLfloat f = -1.0f;
        glGetTexLevelParameteriv(target, level, pnames[i].pname, &v);
        glGetTexLevelParameterfv(target, level, pnames[i].pname, &f);
        if (pnames[i].size)
            printf(" %s %s", pnames[i].name, v > 0 ? "has" : "none");
        else if (pnames[i].pname == GL_TEXTURE_COMPONENTS && !strncmp(what, "unspecified", 11))
            printf(" %s (see the header)", pnames[i].name);
        else
            printf(" %s %d", pnames[i].name, (int)v);
        if ((GLfloat)v != f)
            printf(" (float %.1f)", (double)f);
    }
    printf("\n");
    probe_error("  its queries");
}

static void queries(void)
{
    GLint iv[4];
    GLfloat fv[4];
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    static const struct { GLenum pname; const char *name; int n; } params[] = {
        {GL_TEXTURE_MIN_FILTER, "min filter", 1}, {GL_TEXTURE_MAG_FILTER, "mag filter", 1},
        {GL_TEXTURE_WRAP_S, "wrap s", 1}, {GL_TEXTURE_WRAP_T, "wrap t", 1},
        {GL_TEXTURE_BORDER_COLOR, "border colour", 4}, {GL_TEXTURE_PRIORITY, "priority", 1},
    };
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < sizeof params / sizeof params[0]; i++) {
            char what[80];
            memset(fv, 0, sizeof fv);
            glGetTexParameterfv(GL_TEXTURE_2D, params[i].pname, fv);
            snprintf(what, sizeof what, "%s %s", pass ? "set" : "initial", params[i].name);
            if (params[i].n == 1 && params[i].pname != GL_TEXTURE_PRIORITY) {
                glGetTexParameteriv(GL_TEXTURE_2D, params[i].pname, iv);
                printf("%s = 0x%04x (float %.1f)\n", what, (unsigned)iv[0], (double)fv[0]);
            } else {
                print_fvs(what, fv, params[i].n);
            }
        }
        GLint res = -1;
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, &res);
        printf("%s resident answered: %s\n", pass ? "set" : "initial",
               res == GL_TRUE || res == GL_FALSE ? "a boolean" : "something else");
        probe_error("  the parameter queries");
        if (pass == 0) {
            static const GLfloat colour[4] = {-1.0f, 0.25f, 2.0f, 0.5f};
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLfloat)GL_CLAMP);
            glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, colour);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, -3.0f);
            probe_error("setting every parameter");
        }
    }
    /* The levels: none yet, then each internal format. */
    level_queries(GL_TEXTURE_2D, 0, "unspecified level 0");
    level_queries(GL_TEXTURE_2D, 5, "unspecified level 5");
    static const struct { GLint format; const char *name; } formats[] = {
        {1, "1"}, {2, "2"}, {3, "3"}, {4, "4"}, {GL_ALPHA, "ALPHA"}, {GL_LUMINANCE, "LUMINANCE"},
        {GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA"}, {GL_INTENSITY, "INTENSITY"}, {GL_RGB, "RGB"},
        {GL_RGBA, "RGBA"}, {GL_ALPHA4, "ALPHA4"}, {GL_ALPHA8, "ALPHA8"}, {GL_ALPHA12, "ALPHA12"},
        {GL_ALPHA16, "ALPHA16"}, {GL_LUMINANCE4, "LUMINANCE4"}, {GL_LUMINANCE8, "LUMINANCE8"},
        {GL_LUMINANCE12, "LUMINANCE12"}, {GL_LUMINANCE16, "LUMINANCE16"},
        {GL_LUMINANCE4_ALPHA4, "LUMINANCE4_ALPHA4"}, {GL_LUMINANCE6_ALPHA2, "LUMINANCE6_ALPHA2"},
        {GL_LUMINANCE8_ALPHA8, "LUMINANCE8_ALPHA8"}, {GL_LUMINANCE12_ALPHA4, "LUMINANCE12_ALPHA4"},
        {GL_LUMINANCE12_ALPHA12, "LUMINANCE12_ALPHA12"}, {GL_LUMINANCE16_ALPHA16, "LUMINANCE16_ALPHA16"},
        {GL_INTENSITY4, "INTENSITY4"}, {GL_INTENSITY8, "INTENSITY8"}, {GL_INTENSITY12, "INTENSITY12"},
        {GL_INTENSITY16, "INTENSITY16"}, {GL_R3_G3_B2, "R3_G3_B2"}, {GL_RGB4, "RGB4"},
        {GL_RGB5, "RGB5"}, {GL_RGB8, "RGB8"}, {GL_RGB10, "RGB10"}, {GL_RGB12, "RGB12"},
        {GL_RGB16, "RGB16"}, {GL_RGBA2, "RGBA2"}, {GL_RGBA4, "RGBA4"}, {GL_RGB5_A1, "RGB5_A1"},
        {GL_RGBA8, "RGBA8"}, {GL_RGB10_A2, "RGB10_A2"}, {GL_RGBA12, "RGBA12"}, {GL_RGBA16, "RGBA16"},
    };
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        char what[64];
        glTexImage2D(GL_TEXTURE_2D, 0, formats[i].format, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        snprintf(what, sizeof what, "internal format %s", formats[i].name);
        probe_error(what);
        level_queries(GL_TEXTURE_2D, 0, what);
    }

    /* Environment and generation: initial values, then set. */
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
    printf("initial env mode = 0x%04x\n", (unsigned)iv[0]);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    print_fvs("initial env colour", fv, 4);
    static const GLfloat envc[4] = {0.5f, -1.0f, 3.0f, 0.25f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLfloat)GL_BLEND);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    print_fvs("set env colour (clamped)", fv, 4);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, fv);
    printf("set env mode = %.1f\n", (double)fv[0]);
    probe_error("  the environment queries");
    static const GLenum coords[] = {GL_S, GL_T, GL_R, GL_Q};
    static const char *cname[] = {"S", "T", "R", "Q"};
    for (int c = 0; c < 4; c++) {
        char what[64];
        glGetTexGeniv(coords[c], GL_TEXTURE_GEN_MODE, iv);
        printf("initial gen mode %s = 0x%04x\n", cname[c], (unsigned)iv[0]);
        glGetTexGenfv(coords[c], GL_OBJECT_PLANE, fv);
        snprintf(what, sizeof what, "initial object plane %s", cname[c]);
        print_fvs(what, fv, 4);
        glGetTexGenfv(coords[c], GL_EYE_PLANE, fv);
        snprintf(what, sizeof what, "initial eye plane %s", cname[c]);
        print_fvs(what, fv, 4);
    }
    static const GLdouble plane[4] = {1.0, 2.0, 3.0, 4.0};
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(1.0f, 0.0f, 0.0f);
    glScalef(2.0f, 2.0f, 2.0f);
    glTexGendv(GL_S, GL_EYE_PLANE, plane);
    glTexGendv(GL_T, GL_OBJECT_PLANE, plane);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glPopMatrix();
    glGetTexGenfv(GL_S, GL_EYE_PLANE, fv);
    print_fvs("eye plane S given under a modelview (times its inverse)", fv, 4);
    glGetTexGenfv(GL_T, GL_OBJECT_PLANE, fv);
    print_fvs("object plane T (as given)", fv, 4);
    glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, iv);
    printf("set gen mode Q = 0x%04x\n", (unsigned)iv[0]);
    probe_error("  the generation queries");
    glDeleteTextures(1, &tex);
}

/* glGetTexImage of small images in several internal formats, read back as RGBA bytes
 * and as luminance floats (6.1.4: luminance reads back as R = L, G = B = 0... then
 * packed as glReadPixels packs). Only 8-bit internal formats: their texels are the
 * bytes given. */
static void readback(void)
{
    static const unsigned char img[2 * 2 * 4] = {
        10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160,
    };
    static const struct { GLint format; const char *name; } formats[] = {
        {GL_RGBA8, "RGBA8"}, {GL_RGB8, "RGB8"}, {GL_LUMINANCE8, "LUMINANCE8"},
        {GL_LUMINANCE8_ALPHA8, "LUMINANCE8_ALPHA8"}, {GL_INTENSITY8, "INTENSITY8"},
        {GL_ALPHA8, "ALPHA8"},
    };
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        unsigned char back[2 * 2 * 4];
        GLfloat lum[2 * 2];
        memset(back, 0xAB, sizeof back);
        glTexImage2D(GL_TEXTURE_2D, 0, formats[i].format, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        printf("glGetTexImage %s as RGBA bytes =", formats[i].name);
        for (int k = 0; k < 16; k++)
            printf(" %d", back[k]);
        printf("\n");
        /* Luminance from red, green and blue: left out (see the header). */
        if (formats[i].format == GL_RGBA8 || formats[i].format == GL_RGB8) {
            probe_error("  its read-backs");
            continue;
        }
        glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, lum);
        printf("  as luminance floats =");
        for (int k = 0; k < 4; k++)
            printf(" %.4f", (double)lum[k]);
        printf("\n");
        probe_error("  its read-backs");
    }
    /* A sub-image, then the level read back; and a 1D level. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    static const unsigned char one[4] = {1, 2, 3, 4};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
    unsigned char back[16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    printf("after glTexSubImage2D at (1, 0) =");
    for (int k = 0; k < 16; k++)
        printf(" %d", back[k]);
    printf("\n");
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, back);
    probe_error("glGetTexImage of an unspecified level");
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGB, GL_UNSIGNED_BYTE, back);
    printf("glGetTexImage 1D RGB8 as RGB bytes =");
    for (int k = 0; k < 12; k++)
        printf(" %d", back[k]);
    printf("\n");
    probe_error("  its read-back");
    glDeleteTextures(1, &tex);
}

static void objects(void)
{
    GLuint names[4];
    glGenTextures(4, names);
    probe_error("glGenTextures(4)");
    printf("names distinct and nonzero: %s\n",
           names[0] && names[1] && names[2] && names[3] && names[0] != names[1] &&
           names[1] != names[2] && names[2] != names[3] && names[0] != names[3] ? "yes" : "no");
    printf("glIsTexture(generated, never bound) = %s\n", glIsTexture(names[0]) ? "GL_TRUE" : "GL_FALSE");
    printf("glIsTexture(0) = %s\n", glIsTexture(0) ? "GL_TRUE" : "GL_FALSE");
    glBindTexture(GL_TEXTURE_2D, names[0]);
    probe_error("glBindTexture(2D, a new name)");
    printf("glIsTexture(bound) = %s\n", glIsTexture(names[0]) ? "GL_TRUE" : "GL_FALSE");
    GLint b = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    printf("GL_TEXTURE_BINDING_2D is that name: %s\n", (GLuint)b == names[0] ? "yes" : "no");
    glGetIntegerv(GL_TEXTURE_BINDING_1D, &b);
    printf("GL_TEXTURE_BINDING_1D = %d\n", (int)b);
    glBindTexture(GL_TEXTURE_1D, names[0]);
    probe_error("glBindTexture(1D, a 2D name)");
    glBindTexture(GL_TEXTURE_1D, names[1]);
    probe_error("glBindTexture(1D, a new name)");
    glBindTexture(GL_TEXTURE_2D, names[1]);
    probe_error("glBindTexture(2D, a 1D name)");
    glBindTexture(BAD_ENUM, names[2]);
    probe_error("glBindTexture(bad target)");
    glBindTexture(GL_TEXTURE_2D, 12345);
    probe_error("glBindTexture(2D, a name never generated)");
    printf("glIsTexture(it) = %s\n", glIsTexture(12345) ? "GL_TRUE" : "GL_FALSE");
    glGenTextures(-1, names);
    probe_error("glGenTextures(-1)");
    glDeleteTextures(-1, names);
    probe_error("glDeleteTextures(-1)");
    GLuint zero = 0, unused = 999999;
    glDeleteTextures(1, &zero);
    probe_error("glDeleteTextures(0)");
    glDeleteTextures(1, &unused);
    probe_error("glDeleteTextures(an unused name)");
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    GLboolean res[3] = {7, 7, 7};
    GLuint three[3] = {names[0], names[1], 12345};
    GLboolean all = glAreTexturesResident(3, three, res);
    printf("glAreTexturesResident answered: %s\n", all == GL_TRUE || all == GL_FALSE ? "a boolean" : "something else");
    probe_error("  its error");
    GLuint with_bad[2] = {names[0], 4242};
    glAreTexturesResident(2, with_bad, res);
    probe_error("glAreTexturesResident(a name that is not a texture)");
    glAreTexturesResident(-1, three, res);
    probe_error("glAreTexturesResident(-1)");
    GLuint with_zero[2] = {names[0], 0};
    glAreTexturesResident(2, with_zero, res);
    probe_error("glAreTexturesResident(0)");
    GLfloat pri[3] = {0.25f, 7.0f, -1.0f};
    glPrioritizeTextures(3, three, pri);
    probe_error("glPrioritizeTextures");
    GLfloat p = -1.0f;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &p);
    printf("priority of the first = %.2f\n", (double)p);
    glBindTexture(GL_TEXTURE_1D, names[1]);
    glGetTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_PRIORITY, &p);
    printf("priority of the second (clamped) = %.2f\n", (double)p);
    glPrioritizeTextures(-1, three, pri);
    probe_error("glPrioritizeTextures(-1)");
    glDeleteTextures(1, &names[0]);
    probe_error("glDeleteTextures(the bound 2D)");
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    printf("GL_TEXTURE_BINDING_2D after deleting it = %d\n", (int)b);
    printf("glIsTexture(deleted) = %s\n", glIsTexture(names[0]) ? "GL_TRUE" : "GL_FALSE");
    glBindTexture(GL_TEXTURE_1D, names[0]);
    probe_error("glBindTexture(1D, the deleted 2D name)");
    glDeleteTextures(4, names);
    glDeleteTextures(1, three + 2);
    glBindTexture(GL_TEXTURE_1D, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

static void enables(void)
{
    static const struct { GLenum e; const char *name; } caps[] = {
        {GL_TEXTURE_1D, "GL_TEXTURE_1D"}, {GL_TEXTURE_2D, "GL_TEXTURE_2D"},
        {GL_TEXTURE_GEN_S, "GL_TEXTURE_GEN_S"}, {GL_TEXTURE_GEN_T, "GL_TEXTURE_GEN_T"},
        {GL_TEXTURE_GEN_R, "GL_TEXTURE_GEN_R"}, {GL_TEXTURE_GEN_Q, "GL_TEXTURE_GEN_Q"},
    };
    for (size_t i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        GLint v = -1;
        glGetIntegerv(caps[i].e, &v);
        printf("initial %s = %d, glIsEnabled %d\n", caps[i].name, (int)v, (int)glIsEnabled(caps[i].e));
        glEnable(caps[i].e);
        glGetIntegerv(caps[i].e, &v);
        printf("enabled %s = %d, glIsEnabled %d\n", caps[i].name, (int)v, (int)glIsEnabled(caps[i].e));
        glDisable(caps[i].e);
    }
    GLint v[4];
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, v);
    printf("GL_TEXTURE_STACK_DEPTH = %d\n", (int)v[0]);
    glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, v);
    printf("GL_MAX_TEXTURE_STACK_DEPTH >= 2: %s\n", v[0] >= 2 ? "yes" : "no");
    GLfloat f[4];
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    print_fvs("initial GL_CURRENT_TEXTURE_COORDS", f, 4);
    glTexCoord2f(0.5f, 0.25f);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    print_fvs("after glTexCoord2f", f, 4);
    probe_error("the enables and current-state queries");
}

int main(void)
{
    OSMesaContext ctx = probe_context(32, 32);
    for (size_t i = 0; i < sizeof pixels; i++)
        pixels[i] = (unsigned char)(i * 7);
    /* The queries of initial values first, before any call changes them. */
    enables();
    queries();
    readback();
    objects();
    teximage_errors();
    proxies();
    subimage_errors();
    parameter_errors();
    begin_end_errors();
    probe_done(ctx);
    return 0;
}
