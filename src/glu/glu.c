/* GLU 1.3 viewing functions and error strings, built on the GL entry points like any
 * GLU library (so they work in display lists and on whichever matrix mode is current).
 *
 * Numerics follow the SGI GLU that Mesa ships, which the images are compared against:
 * gluPerspective builds its matrix in double and hands it to glMultMatrixd; gluLookAt
 * works in float (vectors, cross products, normalization) and uses glMultMatrixf, then
 * glTranslated; gluProject/gluUnProject compute in double throughout. Matrices are
 * column-major, element (row r, column c) at [c * 4 + r].
 *
 * gluProject, gluUnProject and gluUnProject4 are pure: they take the matrices as
 * arguments and need no context. */
#include <GL/glu.h>

#include <math.h>
#include <stddef.h>

#include "pgl_visibility.h"

PGL_API void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom,
                                   GLdouble top)
{
    glOrtho(left, right, bottom, top, -1.0, 1.0);
}

PGL_API void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear,
                                       GLdouble zFar)
{
    const double half = fovy / 2 * 3.14159265358979323846 / 180;
    const double dz = zFar - zNear;
    const double s = sin(half);

    /* Degenerate arguments leave the matrix alone; GLU defines no error here. */
    if (dz == 0 || s == 0 || aspect == 0)
        return;
    const double cot = cos(half) / s;
    GLdouble m[16] = { 0 };
    m[0] = cot / aspect;
    m[5] = cot;
    m[10] = -(zFar + zNear) / dz;
    m[11] = -1;
    m[14] = -2 * zNear * zFar / dz;
    glMultMatrixd(m);
}

/* Leaves a zero vector as it is. */
static void normalize3f(float v[3])
{
    const float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);

    if (len == 0.0f)
        return;
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
}

/* r = a x b; r must not alias a or b. */
static void cross3f(float r[3], const float a[3], const float b[3])
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

PGL_API void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ,
                                  GLdouble centerX, GLdouble centerY, GLdouble centerZ,
                                  GLdouble upX, GLdouble upY, GLdouble upZ)
{
    /* The differences are taken in double, then rounded to float once. */
    float f[3] = { (float)(centerX - eyeX), (float)(centerY - eyeY), (float)(centerZ - eyeZ) };
    const float up_in[3] = { (float)upX, (float)upY, (float)upZ };
    float s[3], u[3];

    normalize3f(f);
    cross3f(s, f, up_in);
    normalize3f(s);
    cross3f(u, s, f);       /* unit length already, up to rounding, as in GLU */

    /* Rows of the rotation are s, u, -f. */
    GLfloat m[16] = {
        s[0], u[0], -f[0], 0.0f,
        s[1], u[1], -f[1], 0.0f,
        s[2], u[2], -f[2], 0.0f,
        0.0f, 0.0f, 0.0f,  1.0f,
    };
    glMultMatrixf(m);
    glTranslated(-eyeX, -eyeY, -eyeZ);
}

/* out = m in, 4x4 column-major times column vector, summed in index order. */
static void mul_vec4d(double out[4], const double m[16], const double in[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = in[0] * m[r] + in[1] * m[4 + r] + in[2] * m[8 + r] + in[3] * m[12 + r];
}

PGL_API GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ,
                                    const GLdouble *model, const GLdouble *proj,
                                    const GLint *view, GLdouble *winX, GLdouble *winY,
                                    GLdouble *winZ)
{
    /* A NULL argument cannot be read or written: failure, where Mesa's GLU crashes. */
    if (!model || !proj || !view || !winX || !winY || !winZ)
        return GL_FALSE;
    const double obj[4] = { objX, objY, objZ, 1.0 };
    double eye[4], clip[4];

    mul_vec4d(eye, model, obj);
    mul_vec4d(clip, proj, eye);
    if (clip[3] == 0.0)
        return GL_FALSE;
    const double x = clip[0] / clip[3], y = clip[1] / clip[3], z = clip[2] / clip[3];
    *winX = (x * 0.5 + 0.5) * view[2] + view[0];
    *winY = (y * 0.5 + 0.5) * view[3] + view[1];
    *winZ = z * 0.5 + 0.5;
    return GL_TRUE;
}

/* out = m^-1 by cofactors (adjugate over determinant). Returns 0 when det == 0. */
static int invert4d(double out[16], const double m[16])
{
    /* 2x2 minors of the left two columns (rows i, j) and of the right two. */
    const double a01 = m[0] * m[5] - m[1] * m[4], a02 = m[0] * m[6] - m[2] * m[4];
    const double a03 = m[0] * m[7] - m[3] * m[4], a12 = m[1] * m[6] - m[2] * m[5];
    const double a13 = m[1] * m[7] - m[3] * m[5], a23 = m[2] * m[7] - m[3] * m[6];
    const double b01 = m[8] * m[13] - m[9] * m[12], b02 = m[8] * m[14] - m[10] * m[12];
    const double b03 = m[8] * m[15] - m[11] * m[12], b12 = m[9] * m[14] - m[10] * m[13];
    const double b13 = m[9] * m[15] - m[11] * m[13], b23 = m[10] * m[15] - m[11] * m[14];
    const double det = a01 * b23 - a02 * b13 + a03 * b12 + a12 * b03 - a13 * b02 + a23 * b01;

    if (det == 0.0)
        return 0;
    const double k = 1.0 / det;
    double r[16];
    r[0] = (m[5] * b23 - m[6] * b13 + m[7] * b12) * k;
    r[1] = (-m[1] * b23 + m[2] * b13 - m[3] * b12) * k;
    r[2] = (m[13] * a23 - m[14] * a13 + m[15] * a12) * k;
    r[3] = (-m[9] * a23 + m[10] * a13 - m[11] * a12) * k;
    r[4] = (-m[4] * b23 + m[6] * b03 - m[7] * b02) * k;
    r[5] = (m[0] * b23 - m[2] * b03 + m[3] * b02) * k;
    r[6] = (-m[12] * a23 + m[14] * a03 - m[15] * a02) * k;
    r[7] = (m[8] * a23 - m[10] * a03 + m[11] * a02) * k;
    r[8] = (m[4] * b13 - m[5] * b03 + m[7] * b01) * k;
    r[9] = (-m[0] * b13 + m[1] * b03 - m[3] * b01) * k;
    r[10] = (m[12] * a13 - m[13] * a03 + m[15] * a01) * k;
    r[11] = (-m[8] * a13 + m[9] * a03 - m[11] * a01) * k;
    r[12] = (-m[4] * b12 + m[5] * b02 - m[6] * b01) * k;
    r[13] = (m[0] * b12 - m[1] * b02 + m[2] * b01) * k;
    r[14] = (-m[12] * a12 + m[13] * a02 - m[14] * a01) * k;
    r[15] = (m[8] * a12 - m[9] * a02 + m[10] * a01) * k;
    for (int i = 0; i < 16; i++)
        out[i] = r[i];
    return 1;
}

/* inv = (proj * model)^-1. Returns 0 when the product is singular. */
static int invert_product(double inv[16], const double model[16], const double proj[16])
{
    double pm[16];

    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            pm[c * 4 + r] = model[c * 4 + 0] * proj[0 * 4 + r] + model[c * 4 + 1] * proj[1 * 4 + r] +
                            model[c * 4 + 2] * proj[2 * 4 + r] + model[c * 4 + 3] * proj[3 * 4 + r];
    return invert4d(inv, pm);
}

PGL_API GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ,
                                      const GLdouble *model, const GLdouble *proj,
                                      const GLint *view, GLdouble *objX, GLdouble *objY,
                                      GLdouble *objZ)
{
    if (!model || !proj || !view || !objX || !objY || !objZ) /* as in gluProject */
        return GL_FALSE;
    double inv[16];

    if (!invert_product(inv, model, proj))
        return GL_FALSE;

    const double ndc[4] = {
        (winX - view[0]) / view[2] * 2 - 1,
        (winY - view[1]) / view[3] * 2 - 1,
        winZ * 2 - 1,
        1.0,
    };
    double obj[4];
    mul_vec4d(obj, inv, ndc);
    if (obj[3] == 0.0)
        return GL_FALSE;
    *objX = obj[0] / obj[3];
    *objY = obj[1] / obj[3];
    *objZ = obj[2] / obj[3];
    return GL_TRUE;
}

/* GLU 1.3's gluUnProject4: window coordinates and a clip w back to object coordinates,
 * the depth range given instead of assumed [0, 1]. The homogeneous result is returned
 * as it is, not divided by its w; a w of 0 fails and leaves the outputs alone. A depth
 * range of no width gives NaN, as in Mesa's GLU. */
PGL_API GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ,
                                       GLdouble clipW, const GLdouble *model,
                                       const GLdouble *proj, const GLint *view,
                                       GLdouble nearVal, GLdouble farVal, GLdouble *objX,
                                       GLdouble *objY, GLdouble *objZ, GLdouble *objW)
{
    if (!model || !proj || !view || !objX || !objY || !objZ || !objW) /* as gluProject */
        return GL_FALSE;
    double inv[16];

    if (!invert_product(inv, model, proj))
        return GL_FALSE;
    const double ndc[4] = {
        (winX - view[0]) / view[2] * 2 - 1,
        (winY - view[1]) / view[3] * 2 - 1,
        (winZ - nearVal) / (farVal - nearVal) * 2 - 1,
        clipW,
    };
    double obj[4];
    mul_vec4d(obj, inv, ndc);
    if (obj[3] == 0.0)
        return GL_FALSE;
    *objX = obj[0];
    *objY = obj[1];
    *objZ = obj[2];
    *objW = obj[3];
    return GL_TRUE;
}

/* gluPickMatrix: the projection that maps a delX x delY window region centred on (x, y)
 * onto the whole viewport, multiplied onto the current matrix as a translation and a
 * scale in float, as Mesa's GLU does. A region of no size (or a negative one) leaves the
 * matrix alone; so does a NULL viewport, which crashes Mesa's GLU. */
PGL_API void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY,
                                      GLint *viewport)
{
    if (!viewport || delX <= 0 || delY <= 0)
        return;
    glTranslatef((float)((viewport[2] - 2 * (x - viewport[0])) / delX),
                 (float)((viewport[3] - 2 * (y - viewport[1])) / delY), 0.0f);
    glScalef((float)(viewport[2] / delX), (float)(viewport[3] / delY), 1.0f);
}

PGL_API const GLubyte *GLAPIENTRY gluErrorString(GLenum error)
{
    const char *s;

    /* The same wording as the SGI GLU, which programs may print or compare. */
    switch (error) {
    case GL_NO_ERROR: s = "no error"; break;
    case GL_INVALID_ENUM: s = "invalid enumerant"; break;
    case GL_INVALID_VALUE: s = "invalid value"; break;
    case GL_INVALID_OPERATION: s = "invalid operation"; break;
    case GL_STACK_OVERFLOW: s = "stack overflow"; break;
    case GL_STACK_UNDERFLOW: s = "stack underflow"; break;
    case GL_OUT_OF_MEMORY: s = "out of memory"; break;
    case 0x8031: s = "table too large"; break;     /* GL_TABLE_TOO_LARGE (imaging) */
    case 0x0506: s = "invalid framebuffer operation"; break;
    case GLU_INVALID_ENUM: s = "invalid enumerant"; break;
    case GLU_INVALID_VALUE: s = "invalid value"; break;
    case GLU_OUT_OF_MEMORY: s = "out of memory"; break;
    case GLU_INCOMPATIBLE_GL_VERSION: s = "incompatible gl version"; break;
    case GLU_INVALID_OPERATION: s = "invalid operation"; break;
    /* The tessellator's (src/glu/tess.c) */
    case 100151: s = "gluTessBeginPolygon() must precede a gluTessEndPolygon()"; break;
    case 100152: s = "gluTessBeginContour() must precede a gluTessEndContour()"; break;
    case 100153: s = "gluTessEndPolygon() must follow a gluTessBeginPolygon()"; break;
    case 100154: s = "gluTessEndContour() must follow a gluTessBeginContour()"; break;
    case 100155: s = "a coordinate is too large"; break;
    case 100156: s = "need combine callback"; break;
    default: s = NULL; break;
    }
    return (const GLubyte *)s;
}
