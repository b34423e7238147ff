/* Helpers shared by the error-semantics probes.
 *
 * A probe is a plain GL 1.1 + OSMesa program that makes calls with known outcomes and
 * prints one line per check: the call, then the error it raised or the value a query
 * answered. It is built against Mesa and against PGL and the two outputs must be the
 * same text. Lines therefore never carry implementation-dependent numbers (stack
 * depths, version strings); a check prints what GL 1.1 fixes, e.g. "overflow at the
 * maximum depth", not the depth. Compiled into each probe with that side's headers.
 */
#ifndef PROBE_H
#define PROBE_H

#include <GL/gl.h>
#include <GL/osmesa.h>

/* An enum no GL token has: what the probes pass where a call must refuse its enum. */
#define BAD_ENUM 0x7777

/* Name of a GL error code, or "0x...." for anything else. */
const char *probe_error_name(GLenum error);

/* Prints "<what> -> <error name>" for the error glGetError returns now. */
void probe_error(const char *what);

/* Prints "<what> = <value>". */
void probe_int(const char *what, GLint value);

/* Creates an RGBA context with a 16-bit depth buffer on a w x h buffer of its own and
 * makes it current; exits the program if that fails. */
OSMesaContext probe_context(int w, int h);

/* Releases what probe_context made. */
void probe_done(OSMesaContext ctx);

/* One bad call compiled alone into list (a display list name): no error while
 * compiling, its error at each of two calls of the list, printed under what (a string
 * literal). */
#define BAD_CALL(list, what, call)                                    \
    do {                                                              \
        glNewList((list), GL_COMPILE);                                \
        call;                                                         \
        glEndList();                                                  \
        probe_error("compiling " what);                               \
        glCallList(list);                                             \
        probe_error("calling the list of " what);                     \
        glCallList(list);                                             \
        probe_error("calling it again");                              \
    } while (0)

#endif
