/* PGL's GLU compiled under other names, so that test_mesa_ref can call it and the
 * system GLU side by side in one process, both on top of Mesa's GL. */
#define gluOrtho2D pgltest_gluOrtho2D
#define gluPerspective pgltest_gluPerspective
#define gluLookAt pgltest_gluLookAt
#define gluProject pgltest_gluProject
#define gluUnProject pgltest_gluUnProject
#define gluErrorString pgltest_gluErrorString
#include "glu/glu.c"
