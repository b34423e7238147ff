/* PGL's GLU image functions compiled under other names, so that test_glu_image_mesa can
 * call them and Mesa's libGLU side by side in one process, both on Mesa's GL. */
#define gluScaleImage pgltest_gluScaleImage
#define gluBuild1DMipmaps pgltest_gluBuild1DMipmaps
#define gluBuild2DMipmaps pgltest_gluBuild2DMipmaps
#define gluBuild1DMipmapLevels pgltest_gluBuild1DMipmapLevels
#define gluBuild2DMipmapLevels pgltest_gluBuild2DMipmapLevels
#include "glu/mipmap.c"
