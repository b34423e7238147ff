/* Forced into PGL's GLU sources when this folder's tests compile them: their entry
 * points get other names, so that the test can call them and Mesa's libGLU side by side
 * in one process, both drawing into the test's recording GL. */
#define gluNewQuadric pgltest_gluNewQuadric
#define gluDeleteQuadric pgltest_gluDeleteQuadric
#define gluQuadricCallback pgltest_gluQuadricCallback
#define gluQuadricDrawStyle pgltest_gluQuadricDrawStyle
#define gluQuadricNormals pgltest_gluQuadricNormals
#define gluQuadricOrientation pgltest_gluQuadricOrientation
#define gluQuadricTexture pgltest_gluQuadricTexture
#define gluSphere pgltest_gluSphere
#define gluCylinder pgltest_gluCylinder
#define gluDisk pgltest_gluDisk
#define gluPartialDisk pgltest_gluPartialDisk
/* The image functions (mipmap.c, mipmap3d.c), for test_glu_mipmap3d_mesa. */
#define gluScaleImage pgltest_gluScaleImage
#define gluBuild1DMipmaps pgltest_gluBuild1DMipmaps
#define gluBuild2DMipmaps pgltest_gluBuild2DMipmaps
#define gluBuild1DMipmapLevels pgltest_gluBuild1DMipmapLevels
#define gluBuild2DMipmapLevels pgltest_gluBuild2DMipmapLevels
#define gluBuild3DMipmaps pgltest_gluBuild3DMipmaps
#define gluBuild3DMipmapLevels pgltest_gluBuild3DMipmapLevels
