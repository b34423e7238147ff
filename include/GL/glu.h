/* PGL's GLU: the subset of the OpenGL Utility Library 1.3 that PGL implements.
 *
 * Only the functions implemented are declared (no NURBS yet), so a program needing more
 * fails at compile time rather than at run time; a prebuilt binary finds the rest as
 * stubs that record GL_INVALID_OPERATION. Semantics and numerics follow the SGI GLU that
 * Mesa ships. */
#ifndef __glu_h__
#define __glu_h__

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif

/* The GLU object types, opaque. Declared whole so that a program's own declarations
 * that name them compile; the functions that make and use them are not all here yet. */
typedef struct GLUnurbs GLUnurbs;
typedef struct GLUquadric GLUquadric;
typedef struct GLUtesselator GLUtesselator;
typedef GLUnurbs GLUnurbsObj;
typedef GLUquadric GLUquadricObj;
typedef GLUtesselator GLUtesselatorObj;
typedef GLUtesselator GLUtriangulatorObj;
typedef void (GLAPIENTRY *_GLUfuncptr)(void);

/* gluGetString names (declared for source compatibility of token use) */
#define GLU_VERSION                      100800
#define GLU_EXTENSIONS                   100801

/* Errors */
#define GLU_INVALID_ENUM                 100900
#define GLU_INVALID_VALUE                100901
#define GLU_OUT_OF_MEMORY                100902
#define GLU_INCOMPATIBLE_GL_VERSION      100903
#define GLU_INVALID_OPERATION            100904

GLAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom,
                                 GLdouble top);
GLAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear,
                                     GLdouble zFar);
GLAPI void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ,
                                GLdouble centerX, GLdouble centerY, GLdouble centerZ,
                                GLdouble upX, GLdouble upY, GLdouble upZ);
GLAPI GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ,
                                  const GLdouble *model, const GLdouble *proj,
                                  const GLint *view, GLdouble *winX, GLdouble *winY,
                                  GLdouble *winZ);
GLAPI GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ,
                                    const GLdouble *model, const GLdouble *proj,
                                    const GLint *view, GLdouble *objX, GLdouble *objY,
                                    GLdouble *objZ);
/* Mipmaps and image scaling (GLU 1.3 section 3). */
GLAPI GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data);
GLAPI GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, const void *data);
GLAPI GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data);
GLAPI GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *data);
/* The 3D builders: PGL has no 3D textures (GL 1.1), so after GLU's argument checks they
 * return 0 and the GL records GL_INVALID_ENUM, as a GL without them does. */
GLAPI GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data);
GLAPI GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void *data);
GLAPI GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void *dataIn, GLsizei wOut, GLsizei hOut, GLenum typeOut, GLvoid *dataOut);

GLAPI const GLubyte *GLAPIENTRY gluErrorString(GLenum error);

/* Queries, picking and gluUnProject4 (GLU 1.3 sections 2 and 4). */
#define GLU_VERSION_1_1                  1
#define GLU_VERSION_1_2                  1
#define GLU_VERSION_1_3                  1
GLAPI const GLubyte *GLAPIENTRY gluGetString(GLenum name);
GLAPI GLboolean GLAPIENTRY gluCheckExtension(const GLubyte *extName, const GLubyte *extString);
GLAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint *viewport);
GLAPI GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW, const GLdouble *model, const GLdouble *proj, const GLint *view, GLdouble nearVal, GLdouble farVal, GLdouble *objX, GLdouble *objY, GLdouble *objZ, GLdouble *objW);

/* Quadrics (GLU 1.3 chapter 6). */
#define GLU_ERROR                        100103
#define GLU_SMOOTH                       100000
#define GLU_FLAT                         100001
#define GLU_NONE                         100002
#define GLU_POINT                        100010
#define GLU_LINE                         100011
#define GLU_FILL                         100012
#define GLU_SILHOUETTE                   100013
#define GLU_OUTSIDE                      100020
#define GLU_INSIDE                       100021
GLAPI GLUquadric *GLAPIENTRY gluNewQuadric(void);
GLAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric *quad);
GLAPI void GLAPIENTRY gluQuadricCallback(GLUquadric *quad, GLenum which, _GLUfuncptr CallBackFunc);
GLAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric *quad, GLenum draw);
GLAPI void GLAPIENTRY gluQuadricNormals(GLUquadric *quad, GLenum normal);
GLAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric *quad, GLenum orientation);
GLAPI void GLAPIENTRY gluQuadricTexture(GLUquadric *quad, GLboolean texture);
GLAPI void GLAPIENTRY gluSphere(GLUquadric *quad, GLdouble radius, GLint slices, GLint stacks);
GLAPI void GLAPIENTRY gluCylinder(GLUquadric *quad, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks);
GLAPI void GLAPIENTRY gluDisk(GLUquadric *quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops);
GLAPI void GLAPIENTRY gluPartialDisk(GLUquadric *quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start, GLdouble sweep);

/* The tessellator (GLU 1.3 chapter 5) and its GLU 1.0 forms. */
#define GLU_TESS_BEGIN                   100100
#define GLU_BEGIN                        100100
#define GLU_TESS_VERTEX                  100101
#define GLU_VERTEX                       100101
#define GLU_TESS_END                     100102
#define GLU_END                          100102
#define GLU_TESS_ERROR                   100103
/* GLU_ERROR, 100103, is the quadrics' above. */
#define GLU_TESS_EDGE_FLAG               100104
#define GLU_EDGE_FLAG                    100104
#define GLU_TESS_COMBINE                 100105
#define GLU_TESS_BEGIN_DATA              100106
#define GLU_TESS_VERTEX_DATA             100107
#define GLU_TESS_END_DATA                100108
#define GLU_TESS_ERROR_DATA              100109
#define GLU_TESS_EDGE_FLAG_DATA          100110
#define GLU_TESS_COMBINE_DATA            100111
#define GLU_CW                           100120
#define GLU_CCW                          100121
#define GLU_INTERIOR                     100122
#define GLU_EXTERIOR                     100123
#define GLU_UNKNOWN                      100124
#define GLU_TESS_WINDING_RULE            100140
#define GLU_TESS_BOUNDARY_ONLY           100141
#define GLU_TESS_TOLERANCE               100142
#define GLU_TESS_ERROR1                  100151
#define GLU_TESS_ERROR2                  100152
#define GLU_TESS_ERROR3                  100153
#define GLU_TESS_ERROR4                  100154
#define GLU_TESS_ERROR5                  100155
#define GLU_TESS_ERROR6                  100156
#define GLU_TESS_ERROR7                  100157
#define GLU_TESS_ERROR8                  100158
#define GLU_TESS_MISSING_BEGIN_POLYGON   100151
#define GLU_TESS_MISSING_BEGIN_CONTOUR   100152
#define GLU_TESS_MISSING_END_POLYGON     100153
#define GLU_TESS_MISSING_END_CONTOUR     100154
#define GLU_TESS_COORD_TOO_LARGE         100155
#define GLU_TESS_NEED_COMBINE_CALLBACK   100156
#define GLU_TESS_WINDING_ODD             100130
#define GLU_TESS_WINDING_NONZERO         100131
#define GLU_TESS_WINDING_POSITIVE        100132
#define GLU_TESS_WINDING_NEGATIVE        100133
#define GLU_TESS_WINDING_ABS_GEQ_TWO     100134
#define GLU_TESS_MAX_COORD               1.0e150

GLAPI GLUtesselator *GLAPIENTRY gluNewTess(void);
GLAPI void GLAPIENTRY gluDeleteTess(GLUtesselator *tess);
GLAPI void GLAPIENTRY gluTessBeginPolygon(GLUtesselator *tess, GLvoid *data);
GLAPI void GLAPIENTRY gluTessBeginContour(GLUtesselator *tess);
GLAPI void GLAPIENTRY gluTessVertex(GLUtesselator *tess, GLdouble *location, GLvoid *data);
GLAPI void GLAPIENTRY gluTessEndContour(GLUtesselator *tess);
GLAPI void GLAPIENTRY gluTessEndPolygon(GLUtesselator *tess);
GLAPI void GLAPIENTRY gluTessCallback(GLUtesselator *tess, GLenum which, _GLUfuncptr CallBackFunc);
GLAPI void GLAPIENTRY gluTessProperty(GLUtesselator *tess, GLenum which, GLdouble data);
GLAPI void GLAPIENTRY gluGetTessProperty(GLUtesselator *tess, GLenum which, GLdouble *data);
GLAPI void GLAPIENTRY gluTessNormal(GLUtesselator *tess, GLdouble valueX, GLdouble valueY, GLdouble valueZ);
GLAPI void GLAPIENTRY gluBeginPolygon(GLUtesselator *tess);
GLAPI void GLAPIENTRY gluNextContour(GLUtesselator *tess, GLenum type);
GLAPI void GLAPIENTRY gluEndPolygon(GLUtesselator *tess);

#ifdef __cplusplus
}
#endif

#endif
