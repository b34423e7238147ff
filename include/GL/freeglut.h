/* freeglut's header name: programs that use freeglut's additions include this one.
 * PGL's GL/glut.h declares the whole API (freeglut's additions included), so this only
 * brings it in. */
#ifndef __FREEGLUT_H__
#define __FREEGLUT_H__

#include <GL/glut.h>

#endif
