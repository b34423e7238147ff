/* The GLU quadric object (GLU 1.3 chapter 6) shared by quadric.c, which makes it and
 * holds its settings, and the three shape files, which draw from it.
 *
 * The shapes reproduce what Mesa's GLU (the SGI sample implementation) sends to the GL,
 * call for call, so that images of molecules and glyphs match: every position, normal
 * and texture coordinate is computed in single precision from angles rounded to float,
 * as that library does, and handed over with glVertex3f, glNormal3f and glTexCoord2f. */
#ifndef PGL_GLU_QUADRIC_H
#define PGL_GLU_QUADRIC_H

#include <GL/glu.h>

/* The library caps slices, stacks and loops at this many (the SGI GLU's cache size minus
 * one); a larger request draws this many, without an error. */
#define PGL_QUADRIC_MAX_DIVISIONS 239

struct GLUquadric {
    GLenum draw_style;      /* GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT */
    GLenum normals;         /* GLU_NONE, GLU_FLAT or GLU_SMOOTH */
    GLenum orientation;     /* GLU_OUTSIDE or GLU_INSIDE */
    GLboolean textured;
    void (GLAPIENTRY *on_error)(GLenum error);
};

/* Hands `error` (a GLU error enum) to the quadric's GLU_ERROR callback, if it has one. */
void pgl_quadric_error(const GLUquadric *quad, GLenum error);

/* Slices, stacks or loops as the shapes draw them (capped). */
int pgl_quadric_divisions(int requested);

/* sin and cos of an angle that was rounded to float, computed in double, rounded again. */
float pgl_quadric_sin(float angle);
float pgl_quadric_cos(float angle);

#endif
