/* A NULL pointer for every pointer argument of the implemented entry points (issue
 * 20), PGL alone: Mesa crashes on most of them (docs/differences.md; the ones Mesa
 * survives are compared in probe.arrays_errors). Each call is made directly, compiled
 * into a list that is then called, and, for the vertex attributes, between glBegin and
 * glEnd. The pass condition: no crash, no sanitizer report, no GL error, and state
 * the calls would have set left as it was. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>

static int failures;

static void expect_no_error(const char *what)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        printf("FAIL: %s: error 0x%04x\n", what, (unsigned)e);
        failures++;
    }
}

/* Calls that set state or send attributes: each also compiled. */
#define SETTERS                                                                          \
    X(glColor3bv(NULL)) X(glColor3sv(NULL)) X(glColor3iv(NULL)) X(glColor3fv(NULL))     \
    X(glColor3dv(NULL)) X(glColor3ubv(NULL)) X(glColor3usv(NULL)) X(glColor3uiv(NULL))  \
    X(glColor4bv(NULL)) X(glColor4sv(NULL)) X(glColor4iv(NULL)) X(glColor4fv(NULL))     \
    X(glColor4dv(NULL)) X(glColor4ubv(NULL)) X(glColor4usv(NULL)) X(glColor4uiv(NULL))  \
    X(glNormal3bv(NULL)) X(glNormal3sv(NULL)) X(glNormal3iv(NULL)) X(glNormal3fv(NULL)) \
    X(glNormal3dv(NULL))                                                                 \
    X(glTexCoord1sv(NULL)) X(glTexCoord1iv(NULL)) X(glTexCoord1fv(NULL)) X(glTexCoord1dv(NULL)) \
    X(glTexCoord2sv(NULL)) X(glTexCoord2iv(NULL)) X(glTexCoord2fv(NULL)) X(glTexCoord2dv(NULL)) \
    X(glTexCoord3sv(NULL)) X(glTexCoord3iv(NULL)) X(glTexCoord3fv(NULL)) X(glTexCoord3dv(NULL)) \
    X(glTexCoord4sv(NULL)) X(glTexCoord4iv(NULL)) X(glTexCoord4fv(NULL)) X(glTexCoord4dv(NULL)) \
    X(glEdgeFlagv(NULL))                                                                 \
    X(glVertex2sv(NULL)) X(glVertex2iv(NULL)) X(glVertex2fv(NULL)) X(glVertex2dv(NULL)) \
    X(glVertex3sv(NULL)) X(glVertex3iv(NULL)) X(glVertex3fv(NULL)) X(glVertex3dv(NULL)) \
    X(glVertex4sv(NULL)) X(glVertex4iv(NULL)) X(glVertex4fv(NULL)) X(glVertex4dv(NULL))

/* Calls not allowed between glBegin and glEnd, or not compiled: directly and compiled. */
#define STATE                                                                            \
    X(glRectsv(NULL, NULL)) X(glRectiv(NULL, NULL)) X(glRectfv(NULL, NULL))             \
    X(glRectdv(NULL, NULL))                                                              \
    X(glLightfv(GL_LIGHT0, GL_POSITION, NULL)) X(glLightiv(GL_LIGHT0, GL_AMBIENT, NULL)) \
    X(glMaterialfv(GL_FRONT, GL_AMBIENT, NULL)) X(glMaterialiv(GL_FRONT, GL_SHININESS, NULL)) \
    X(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, NULL)) X(glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, NULL)) \
    X(glFogfv(GL_FOG_COLOR, NULL)) X(glFogiv(GL_FOG_MODE, NULL))                        \
    X(glClipPlane(GL_CLIP_PLANE0, NULL))                                                 \
    X(glLoadMatrixf(NULL)) X(glLoadMatrixd(NULL)) X(glMultMatrixf(NULL)) X(glMultMatrixd(NULL)) \
    X(glCallLists(3, GL_UNSIGNED_INT, NULL))                                             \
    X(glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, NULL))

/* Queries and other calls that are not compiled. */
#define QUERIES                                                                          \
    X(glGetBooleanv(GL_VIEWPORT, NULL)) X(glGetIntegerv(GL_VIEWPORT, NULL))             \
    X(glGetFloatv(GL_VIEWPORT, NULL)) X(glGetDoublev(GL_VIEWPORT, NULL))                \
    X(glGetLightfv(GL_LIGHT0, GL_POSITION, NULL)) X(glGetLightiv(GL_LIGHT0, GL_DIFFUSE, NULL)) \
    X(glGetMaterialfv(GL_FRONT, GL_AMBIENT, NULL)) X(glGetMaterialiv(GL_BACK, GL_SHININESS, NULL)) \
    X(glGetClipPlane(GL_CLIP_PLANE0, NULL)) X(glGetPointerv(GL_VERTEX_ARRAY_POINTER, NULL)) \
    X(glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL))                        \
    X(OSMesaGetIntegerv(OSMESA_WIDTH, NULL))                                             \
    X(glVertexPointer(3, GL_FLOAT, 0, NULL)) X(glInterleavedArrays(GL_C3F_V3F, 0, NULL))

int main(void)
{
    static unsigned char image[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, image, GL_UNSIGNED_BYTE, 16, 16)) {
        printf("FAIL: context\n");
        return 1;
    }
    GLuint list = glGenLists(1);
#define X(call) call; expect_no_error(#call);
    SETTERS STATE QUERIES
#undef X
#define X(call) call; /* glGetError is not allowed between glBegin and glEnd */
    glBegin(GL_TRIANGLES);
    SETTERS
    glEnd();
    expect_no_error("the attribute calls between glBegin and glEnd");
#undef X
#define X(call)                                                                          \
    glNewList(list, GL_COMPILE_AND_EXECUTE);                                             \
    call;                                                                                \
    glEndList();                                                                         \
    glCallList(list);                                                                    \
    expect_no_error("compiled: " #call);
    SETTERS STATE
#undef X
    /* The state a NULL call would have set is as it was. */
    GLfloat m[16], color[4];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    glGetFloatv(GL_CURRENT_COLOR, color);
    if (m[0] != 1.0f || m[5] != 1.0f || m[12] != 0.0f || color[0] != 1.0f || color[3] != 1.0f) {
        printf("FAIL: a NULL call changed the matrix or the current colour\n");
        failures++;
    }
    /* gluProject and gluUnProject fail with a NULL argument. */
    static const GLdouble id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLint view[4] = {0, 0, 16, 16};
    GLdouble x, y, z;
    if (gluProject(0, 0, 0, id, id, view, NULL, NULL, NULL) != GL_FALSE ||
        gluProject(0, 0, 0, NULL, NULL, NULL, &x, &y, &z) != GL_FALSE ||
        gluUnProject(8, 8, 0.5, id, id, view, NULL, &y, &z) != GL_FALSE ||
        gluUnProject(8, 8, 0.5, id, NULL, view, &x, &y, &z) != GL_FALSE) {
        printf("FAIL: gluProject or gluUnProject with a NULL argument did not return GL_FALSE\n");
        failures++;
    }
    /* Selection into a NULL buffer (taken, as by Mesa, which would then write through
     * it): hits are counted and nothing is written; a NULL feedback buffer of size 0. */
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, NULL);
    glSelectBuffer(8, NULL);
    glRenderMode(GL_SELECT);
    glPushName(1);
    glRecti(-1, -1, 1, 1);
    glPushName(2);
    glRecti(-1, -1, 1, 1);
    if (glRenderMode(GL_RENDER) != -1) {
        printf("FAIL: two hits of 4 and 5 values in a NULL buffer of 8 do not overflow\n");
        failures++;
    }
    glFeedbackBuffer(0, GL_4D_COLOR_TEXTURE, NULL);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(1);
    glRecti(-1, -1, 1, 1);
    if (glRenderMode(GL_RENDER) != -1) {
        printf("FAIL: feedback into a NULL buffer of size 0 does not overflow\n");
        failures++;
    }
    expect_no_error("selection and feedback into NULL buffers");
    glFinish();
    expect_no_error("glFinish");
    glDeleteLists(list, 1);
    OSMesaDestroyContext(ctx);
    if (failures) {
        printf("%d failures\n", failures);
        return 1;
    }
    printf("null_pointers: all checks passed\n");
    return 0;
}
