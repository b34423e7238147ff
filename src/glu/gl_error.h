/* How PGL's GLU records a GL error of its own: where Mesa's GLU would hand the GL a
 * call that PGL's GL 1.1 does not have (glTexImage3D), PGL's GLU records the error such
 * a GL gives, named after the GLU entry point, on the current context. */
#ifndef PGL_GLU_GL_ERROR_H
#define PGL_GLU_GL_ERROR_H

#include <GL/gl.h>

/* Records `error` on the current context (nothing without one), told as coming from
 * `entry` for the reason `why`. */
void pgl_glu_gl_error(const char *entry, GLenum error, const char *why);

#endif
