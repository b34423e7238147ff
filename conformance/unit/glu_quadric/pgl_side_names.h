/* Forced into PGL's GLU sources when test_glu_quadric_mesa compiles them: their entry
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
