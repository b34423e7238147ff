/* Probe: GL calls with no current context, and OSMesa's answers to bad arguments.
 *
 * GL 1.1 does not define what GL commands do without a current context; OSMesa
 * programs rely on them doing nothing (Mesa routes them to no-op entry points), so PGL
 * must neither crash nor let them reach a context made current later. The OSMesa
 * checks follow the contract in osmesa.h: a bad format gives no context, and
 * OSMesaMakeCurrent refuses a null buffer, a size below 1, or a type other than
 * GL_UNSIGNED_BYTE for these formats.
 */
#include <stdio.h>
#include <stdlib.h>

#include "probe.h"

int main(void)
{
    static unsigned char buf[32 * 32 * 4];

    printf("current context before any: %s\n", OSMesaGetCurrentContext() ? "some" : "none");
    /* Calls with nothing current: no crash, no effect on anything made later. */
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, -5, -5); /* would be an error with a context */
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    printf("glGetError with no context = %s\n", probe_error_name(glGetError()));

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    printf("OSMesaCreateContextExt(OSMESA_RGBA) gives a context: %s\n", ctx ? "yes" : "no");
    printf("created but not current: %s\n", OSMesaGetCurrentContext() ? "current" : "none");
    printf("OSMesaMakeCurrent(null buffer) = %d\n",
           (int)OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, 32, 32));
    printf("OSMesaMakeCurrent(width 0) = %d\n", (int)OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 0, 32));
    printf("OSMesaMakeCurrent(height 0) = %d\n", (int)OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 0));
    printf("OSMesaMakeCurrent(type GL_INT) = %d\n", (int)OSMesaMakeCurrent(ctx, buf, GL_INT, 32, 32));
    printf("OSMesaMakeCurrent(valid) = %d\n", (int)OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 32));
    printf("now current is that context: %s\n", OSMesaGetCurrentContext() == ctx ? "yes" : "no");

    /* Nothing from the context-less calls arrived. */
    probe_error("first glGetError in the new context");
    GLfloat c[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
    printf("clear colour still 0 0 0 0: %s\n", c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0 ? "yes" : "no");
    printf("depth test still off: %s\n", glIsEnabled(GL_DEPTH_TEST) ? "no" : "yes");
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("viewport is the buffer, 0 0 32 32: %s\n",
           vp[0] == 0 && vp[1] == 0 && vp[2] == 32 && vp[3] == 32 ? "yes" : "no");
    glBegin(GL_POINTS); /* not already inside a glBegin from before */
    glEnd();
    probe_error("glBegin/glEnd in the new context");

    GLint v = -1;
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    probe_int("OSMESA_WIDTH", v);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    probe_int("OSMESA_HEIGHT", v);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    printf("OSMESA_FORMAT is OSMESA_RGBA: %s\n", v == OSMESA_RGBA ? "yes" : "no");
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    printf("OSMESA_TYPE is GL_UNSIGNED_BYTE: %s\n", v == GL_UNSIGNED_BYTE ? "yes" : "no");
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    probe_int("OSMESA_Y_UP", v);

    GLint w = 0, h = 0, bpv = 0;
    void *depth = NULL;
    printf("OSMesaGetDepthBuffer succeeds: %s\n",
           OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth) ? "yes" : "no");
    printf("  its size 32 x 32: %s\n", w == 32 && h == 32 ? "yes" : "no");
    GLint format = 0;
    void *colour = NULL;
    printf("OSMesaGetColorBuffer succeeds: %s\n",
           OSMesaGetColorBuffer(ctx, &w, &h, &format, &colour) ? "yes" : "no");
    printf("  it is the application's buffer: %s\n", colour == (void *)buf ? "yes" : "no");

    /* Releasing: calls after it again do nothing to the context. */
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    printf("after release: %s\n", OSMesaGetCurrentContext() ? "current" : "none");
    glEnable(GL_DEPTH_TEST);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 32);
    printf("depth test still off after a context-less glEnable: %s\n",
           glIsEnabled(GL_DEPTH_TEST) ? "no" : "yes");
    probe_error("glGetError");
    OSMesaDestroyContext(ctx);

    /* A format OSMesa does not know gives no context. */
    OSMesaContext bad = OSMesaCreateContextExt(0x7777, 16, 0, 0, NULL);
    printf("OSMesaCreateContextExt(bad format) gives a context: %s\n", bad ? "yes" : "no");
    if (bad)
        OSMesaDestroyContext(bad);
    return 0;
}
