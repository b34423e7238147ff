/* GLU quadric objects (GLU 1.3 chapter 6): gluNewQuadric, gluDeleteQuadric, the four
 * settings and the error callback. The shapes themselves are in quadric_sphere.c,
 * quadric_cylinder.c and quadric_disk.c.
 *
 * Errors follow Mesa's GLU: an unknown enum given to a setting is GLU_INVALID_ENUM
 * through the GLU_ERROR callback (nothing happens without one), a callback for a `which`
 * other than GLU_ERROR is ignored, and gluQuadricTexture takes any nonzero value as true.
 * A NULL quadric, which crashes Mesa's GLU, is ignored here. */
#include "glu/quadric.h"

#include <math.h>
#include <stdlib.h>

#include "pgl_visibility.h"

void pgl_quadric_error(const GLUquadric *quad, GLenum error)
{
    if (quad->on_error)
        quad->on_error(error);
}

int pgl_quadric_divisions(int requested)
{
    return requested > PGL_QUADRIC_MAX_DIVISIONS ? PGL_QUADRIC_MAX_DIVISIONS : requested;
}

float pgl_quadric_sin(float angle)
{
    return (float)sin(angle);
}

float pgl_quadric_cos(float angle)
{
    return (float)cos(angle);
}

PGL_API GLUquadric *GLAPIENTRY gluNewQuadric(void)
{
    GLUquadric *quad = malloc(sizeof *quad);

    if (!quad)
        return NULL;
    quad->draw_style = GLU_FILL;
    quad->normals = GLU_SMOOTH;
    quad->orientation = GLU_OUTSIDE;
    quad->textured = GL_FALSE;
    quad->on_error = NULL;
    return quad;
}

PGL_API void GLAPIENTRY gluDeleteQuadric(GLUquadric *quad)
{
    free(quad);
}

PGL_API void GLAPIENTRY gluQuadricCallback(GLUquadric *quad, GLenum which,
                                           _GLUfuncptr callback)
{
    if (quad && which == GLU_ERROR)
        quad->on_error = (void (GLAPIENTRY *)(GLenum))callback;
}

PGL_API void GLAPIENTRY gluQuadricDrawStyle(GLUquadric *quad, GLenum draw)
{
    if (!quad)
        return;
    switch (draw) {
    case GLU_FILL: case GLU_LINE: case GLU_SILHOUETTE: case GLU_POINT:
        quad->draw_style = draw;
        return;
    default:
        pgl_quadric_error(quad, GLU_INVALID_ENUM);
    }
}

PGL_API void GLAPIENTRY gluQuadricNormals(GLUquadric *quad, GLenum normal)
{
    if (!quad)
        return;
    switch (normal) {
    case GLU_NONE: case GLU_FLAT: case GLU_SMOOTH:
        quad->normals = normal;
        return;
    default:
        pgl_quadric_error(quad, GLU_INVALID_ENUM);
    }
}

PGL_API void GLAPIENTRY gluQuadricOrientation(GLUquadric *quad, GLenum orientation)
{
    if (!quad)
        return;
    switch (orientation) {
    case GLU_OUTSIDE: case GLU_INSIDE:
        quad->orientation = orientation;
        return;
    default:
        pgl_quadric_error(quad, GLU_INVALID_ENUM);
    }
}

PGL_API void GLAPIENTRY gluQuadricTexture(GLUquadric *quad, GLboolean texture)
{
    if (quad)
        quad->textured = texture != GL_FALSE;
}
