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

#ifdef __cplusplus
}
#endif

#endif
