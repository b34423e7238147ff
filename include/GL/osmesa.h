/* The OSMesa offscreen-context API, as PGL provides it.
 *
 * A program written for Mesa's OSMesa builds against PGL unchanged: it creates a context,
 * binds a buffer it owns with OSMesaMakeCurrent, draws with GL, and finds the image in
 * its buffer after glFinish. Under mpirun every rank makes the same calls; the image is
 * assembled into the buffer of the root rank (and of every rank with replicated
 * streams, see GL/pgl.h). */
#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Pixel formats of the application's buffer (OSMesaCreateContext[Ext] format). */
#define OSMESA_RGBA GL_RGBA
#define OSMESA_BGRA 0x1
#define OSMESA_ARGB 0x2
#define OSMESA_RGB GL_RGB
#define OSMESA_BGR 0x4

/* OSMesaPixelStore parameters. */
#define OSMESA_ROW_LENGTH 0x10
#define OSMESA_Y_UP 0x11

/* OSMesaCreateContextAttribs attributes and profiles. */
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_COMPAT_PROFILE 0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

/* OSMesaGetIntegerv parameters. */
#define OSMESA_WIDTH 0x20
#define OSMESA_HEIGHT 0x21
#define OSMESA_FORMAT 0x22
#define OSMESA_TYPE 0x23
#define OSMESA_MAX_WIDTH 0x24
#define OSMESA_MAX_HEIGHT 0x25

typedef struct osmesa_context *OSMesaContext;

/* An entry point as OSMesaGetProcAddress returns it: cast it to the entry point's type. */
typedef void (*OSMESAproc)(void);

/* A context drawing into buffers of the given format, with a 16-bit... see README:
 * OSMesaCreateContext gives the depth, stencil and accumulation sizes Mesa gives. */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist);
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                      GLint stencilBits, GLint accumBits,
                                                      OSMesaContext sharelist);
/* attribList: pairs of an attribute and its value, ended by 0: OSMESA_FORMAT (default
 * OSMESA_RGBA), OSMESA_DEPTH_BITS, OSMESA_STENCIL_BITS, OSMESA_ACCUM_BITS (default 0),
 * OSMESA_PROFILE (OSMESA_COMPAT_PROFILE; PGL has no core profile),
 * OSMESA_CONTEXT_MAJOR_VERSION and _MINOR_VERSION (at most 1.1). NULL for anything
 * PGL cannot give. */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList,
                                                          OSMesaContext sharelist);
GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx);
/* No effect: the GL_UNSIGNED_BYTE buffers PGL binds always hold clamped colours. */
GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable);
/* Mesa's gallium post-process filters (pp_noblue, pp_celshade, ...): PGL has none, so
 * every name is ignored, as Mesa ignores one it does not know (docs/differences.md). */
GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                                        unsigned enable_value);
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                                             GLsizei width, GLsizei height);
GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void);
GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value);
GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value);
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *bytesPerValue, void **buffer);
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *format, void **buffer);
/* The GL or OSMesa entry point of that name (glVertex3f, OSMesaMakeCurrent...), or NULL
 * when PGL has none. An entry point of GL 1.1 that PGL does not implement yet is found
 * too: calling it records GL_INVALID_OPERATION and pglLastMessage() names it. */
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName);

#ifdef __cplusplus
}
#endif

#endif
