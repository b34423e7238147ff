/* GL calls with no current context do nothing and do not crash; OSMesa calls with bad
 * arguments fail the way OSMesa documents (NULL or GL_FALSE). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static void every_gl_call(void)
{
    GLint iv[16];
    GLfloat fv[16];
    GLdouble dv[16];
    GLboolean bv[16];
    unsigned char px[64];
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glNormal3f(0, 0, 1);
    glTexCoord2f(0, 0);
    glEdgeFlag(GL_FALSE);
    glVertex3f(0, 0, 0);
    glEnd();
    glRectf(0, 0, 1, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glPushMatrix();
    glPopMatrix();
    glRotatef(10, 0, 0, 1);
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    glFrustum(-1, 1, -1, 1, 1, 10);
    glOrtho(-1, 1, -1, 1, -1, 1);
    gluPerspective(45, 1, 1, 10);
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    glViewport(0, 0, 10, 10);
    glDepthRange(0, 1);
    dv[0] = dv[1] = dv[2] = dv[3] = 1;
    glClipPlane(GL_CLIP_PLANE0, dv);
    glGetClipPlane(GL_CLIP_PLANE0, dv);
    glShadeModel(GL_FLAT);
    glPointSize(2);
    glLineWidth(2);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glPolygonMode(GL_FRONT, GL_LINE);
    glScissor(0, 0, 1, 1);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glColorMask(1, 1, 1, 1);
    glClearColor(1, 1, 1, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_TEST);
    check(glIsEnabled(GL_DEPTH_TEST) == GL_FALSE, "glIsEnabled without context");
    glGetIntegerv(GL_VIEWPORT, iv);
    glGetFloatv(GL_MODELVIEW_MATRIX, fv);
    glGetDoublev(GL_DEPTH_RANGE, dv);
    glGetBooleanv(GL_DEPTH_WRITEMASK, bv);
    check(glGetError() == GL_NO_ERROR, "glGetError without context");
    check(glGetString(GL_VERSION) == NULL, "glGetString without context");
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glFlush();
    glFinish();
}

int main(void)
{
    every_gl_call();

    unsigned char buf[16 * 16 * 4];
    check(OSMesaCreateContext(0x1234, NULL) == NULL, "bad format");
    check(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, NULL) == NULL, "negative depth bits");
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    check(ctx != NULL, "good context");
    check(!OSMesaMakeCurrent(ctx, buf, GL_FLOAT, 16, 16), "GL_FLOAT buffer refused");
    check(!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 0, 16), "zero width refused");
    check(!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, -1), "negative height refused");
    check(!OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, 16, 16), "NULL buffer refused");
    check(!OSMesaMakeCurrent(NULL, buf, GL_UNSIGNED_BYTE, 16, 16), "NULL context refused");
    check(OSMesaGetCurrentContext() == NULL, "nothing current after failures");
    GLint w = -1, h = -1, bpv = -1;
    void *p = buf;
    check(!OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p) && p == NULL, "no depth before binding");
    check(!OSMesaGetColorBuffer(NULL, &w, &h, &bpv, &p), "color buffer of NULL");
    OSMesaPixelStore(OSMESA_Y_UP, 0); /* no context: ignored */
    GLint v = 7;
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    check(v == 7, "OSMesaGetIntegerv without context leaves the value");
    check(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16), "bind");
    OSMesaDestroyContext(ctx);
    check(OSMesaGetCurrentContext() == NULL, "destroyed context is not current");
    every_gl_call(); /* after destruction: again nothing */
    OSMesaDestroyContext(NULL);
    printf("%d failures\n", failures);
    return failures != 0;
}
