/* PGL's tessellator compiled under other names, so that test_tess_mesa can run it and
 * Mesa's libGLU tessellator side by side in one process on the same inputs. The
 * tessellator calls no GL, so no context is needed; the system's GL/glu.h is the one
 * included, which also checks that PGL's code builds against Mesa's declarations. */
#define gluNewTess pgltest_gluNewTess
#define gluDeleteTess pgltest_gluDeleteTess
#define gluTessBeginPolygon pgltest_gluTessBeginPolygon
#define gluTessBeginContour pgltest_gluTessBeginContour
#define gluTessVertex pgltest_gluTessVertex
#define gluTessEndContour pgltest_gluTessEndContour
#define gluTessEndPolygon pgltest_gluTessEndPolygon
#define gluTessCallback pgltest_gluTessCallback
#define gluTessProperty pgltest_gluTessProperty
#define gluGetTessProperty pgltest_gluGetTessProperty
#define gluTessNormal pgltest_gluTessNormal
#define gluBeginPolygon pgltest_gluBeginPolygon
#define gluNextContour pgltest_gluNextContour
#define gluEndPolygon pgltest_gluEndPolygon
#include "glu/tess.c"
#include "glu/tess_arrange.c"
#include "glu/tess_cross.c"
#include "glu/tess_sweep.c"
#include "glu/tess_emit.c"
