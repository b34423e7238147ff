/* PGL's GLU compiled under other names, so that test_mesa_ref can call it and the
 * system GLU side by side in one process, both on top of Mesa's GL. */
#define gluOrtho2D pgltest_gluOrtho2D
#define gluPerspective pgltest_gluPerspective
#define gluLookAt pgltest_gluLookAt
#define gluProject pgltest_gluProject
#define gluUnProject pgltest_gluUnProject
#define gluErrorString pgltest_gluErrorString
/* GLU's queries, picking and gluUnProject4 (issue 16). */
#define gluPickMatrix pgltest_gluPickMatrix
#define gluUnProject4 pgltest_gluUnProject4
#define gluGetString pgltest_gluGetString
#define gluCheckExtension pgltest_gluCheckExtension
#include "glu/glu.c"
#include "glu/registry.c"
