/* PGL's own API, beside GL 1.1 and OSMesa.
 *
 * Nothing here is needed to run an unchanged GL program: without a call to this API, PGL
 * initialises MPI itself when the program has not, renders with every rank of
 * MPI_COMM_WORLD, and finalises MPI at exit if it initialised it. */
#ifndef PGL_H
#define PGL_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PGL_VERSION_MAJOR 0
#define PGL_VERSION_MINOR 1
#define PGL_VERSION_PATCH 0

/* This process's rank and the number of ranks rendering together. Both are valid after
 * the first OSMesaCreateContext (which initialises MPI when needed); before it they
 * report rank 0 of 1. */
GLAPI int GLAPIENTRY pglRank(void);
GLAPI int GLAPIENTRY pglSize(void);

/* No-copy vertex arrays. By GL's rule glDrawArrays and glDrawElements capture the
 * array contents at the call, so PGL copies the elements drawn into the frame's
 * command stream. pglArraysStable(GL_TRUE) is the application's promise that the arrays
 * (and glDrawElements' indices) drawn from stay unchanged and allocated until the frame
 * ends (glFinish, glFlush, glReadPixels): the stream then keeps references to them and
 * copies nothing. Default GL_FALSE; applies to the current context, to draw calls made
 * after it. Display lists are not affected (they always own their vertices). */
GLAPI void GLAPIENTRY pglArraysStable(GLboolean stable);

#ifdef __cplusplus
}
#endif

#endif
