/* install.dropin's header check: with the install prefix's include directory first on
 * the path, <GL/gl.h> must still be the system's (Mesa's); with pkg-config's flags for
 * pgl (-DWANT_PGL) it must be PGL's. Only PGL's gl.h defines PGL_GL_H. */
#include <GL/gl.h>

#if defined(WANT_PGL) && !defined(PGL_GL_H)
#error "pkg-config --cflags pgl did not give PGL's GL/gl.h"
#endif
#if !defined(WANT_PGL) && defined(PGL_GL_H)
#error "PGL's GL/gl.h shadows the system's for a program that did not ask for PGL"
#endif

int main(void)
{
    return 0;
}
