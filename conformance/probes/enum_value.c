/* Probe: GL_INVALID_ENUM and GL_INVALID_VALUE (GL 1.1 section 2.5), and that a call
 * which raises an error changes no state (it is ignored, "no side effect").
 *
 * Bad enums are chosen outside every later GL version and extension Mesa knows, since
 * Mesa runs as a newer GL and accepts, e.g., GL_LINES_ADJACENCY (0x000A) in glBegin.
 */
#include <stdio.h>

#include "probe.h"

int main(void)
{
    OSMesaContext ctx = probe_context(32, 32);
    GLint v = 0;
    GLfloat f[4];
    GLdouble d[2];
    unsigned char px[64];

    probe_error("initial glGetError");

    glEnable(BAD_ENUM);
    probe_error("glEnable(bad)");
    glDisable(GL_TRIANGLES);
    probe_error("glDisable(GL_TRIANGLES)");
    printf("glIsEnabled(bad) = %d\n", (int)glIsEnabled(BAD_ENUM));
    probe_error("after glIsEnabled(bad)");

    glBegin(BAD_ENUM);
    probe_error("glBegin(bad)");
    glEnd(); /* not inside glBegin/glEnd after the failed glBegin */
    probe_error("glEnd after failed glBegin");

    glMatrixMode(BAD_ENUM);
    probe_error("glMatrixMode(bad)");
    glGetIntegerv(GL_MATRIX_MODE, &v);
    printf("GL_MATRIX_MODE still GL_MODELVIEW: %s\n", v == GL_MODELVIEW ? "yes" : "no");

    glDepthFunc(BAD_ENUM);
    probe_error("glDepthFunc(bad)");
    glGetIntegerv(GL_DEPTH_FUNC, &v);
    printf("GL_DEPTH_FUNC still GL_LESS: %s\n", v == GL_LESS ? "yes" : "no");

    glShadeModel(GL_LINE);
    probe_error("glShadeModel(GL_LINE)");
    glCullFace(GL_LEFT);
    probe_error("glCullFace(GL_LEFT)");
    glFrontFace(GL_FRONT);
    probe_error("glFrontFace(GL_FRONT)");
    glPolygonMode(GL_FRONT, GL_POINTS);
    probe_error("glPolygonMode(GL_FRONT, GL_POINTS)");
    glPolygonMode(BAD_ENUM, GL_LINE);
    probe_error("glPolygonMode(bad, GL_LINE)");
    GLint modes[2]; /* GL_POLYGON_MODE answers front and back */
    glGetIntegerv(GL_POLYGON_MODE, modes);
    printf("GL_POLYGON_MODE front still GL_FILL: %s\n", modes[0] == GL_FILL ? "yes" : "no");
    glHint(BAD_ENUM, GL_NICEST);
    probe_error("glHint(bad, GL_NICEST)");
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, BAD_ENUM);
    probe_error("glHint(GL_PERSPECTIVE_CORRECTION_HINT, bad)");
    glGetIntegerv(BAD_ENUM, &v);
    probe_error("glGetIntegerv(bad)");
    glGetFloatv(BAD_ENUM, f);
    probe_error("glGetFloatv(bad)");
    glPixelStorei(BAD_ENUM, 1);
    probe_error("glPixelStorei(bad, 1)");
    /* glReadPixels with a bad format is GL_INVALID_ENUM in GL 1.1 (section 4.3.2);
     * Mesa 22 checks the format/type pair first and answers GL_INVALID_OPERATION, so
     * that check is left out. A bad type alone agrees. */
    glReadPixels(0, 0, 1, 1, GL_RGBA, BAD_ENUM, px);
    probe_error("glReadPixels(type bad)");
    printf("glGetString(bad) is NULL: %s\n", glGetString(BAD_ENUM) ? "no" : "yes");
    probe_error("after glGetString(bad)");

    /* Clip planes beyond the implementation's count are bad enums. */
    glGetIntegerv(GL_MAX_CLIP_PLANES, &v);
    printf("GL_MAX_CLIP_PLANES >= 6: %s\n", v >= 6 ? "yes" : "no");
    d[0] = d[1] = 0.0;
    GLdouble plane[4] = { 1, 0, 0, 0 };
    glClipPlane(GL_CLIP_PLANE0 + v, plane);
    probe_error("glClipPlane(GL_CLIP_PLANE0 + max)");
    glEnable(GL_CLIP_PLANE0 + v);
    probe_error("glEnable(GL_CLIP_PLANE0 + max)");

    /* Values. */
    glViewport(0, 0, -1, 4);
    probe_error("glViewport(0, 0, -1, 4)");
    glViewport(0, 0, 4, -1);
    probe_error("glViewport(0, 0, 4, -1)");
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("viewport unchanged: %s\n", vp[2] == 32 && vp[3] == 32 ? "yes" : "no");
    glScissor(0, 0, -2, 2);
    probe_error("glScissor(0, 0, -2, 2)");
    glPointSize(0.0f);
    probe_error("glPointSize(0)");
    glPointSize(-1.0f);
    probe_error("glPointSize(-1)");
    glGetFloatv(GL_POINT_SIZE, f);
    printf("GL_POINT_SIZE still 1: %s\n", f[0] == 1.0f ? "yes" : "no");
    glLineWidth(0.0f);
    probe_error("glLineWidth(0)");
    glLineWidth(-3.0f);
    probe_error("glLineWidth(-3)");
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    probe_error("glPixelStorei(GL_PACK_ALIGNMENT, 3)");
    glPixelStorei(GL_PACK_ALIGNMENT, 0);
    probe_error("glPixelStorei(GL_PACK_ALIGNMENT, 0)");
    glGetIntegerv(GL_PACK_ALIGNMENT, &v);
    probe_int("GL_PACK_ALIGNMENT", v);
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    probe_error("glPixelStorei(GL_PACK_ROW_LENGTH, -1)");
    glPixelStorei(GL_PACK_SKIP_ROWS, -1);
    probe_error("glPixelStorei(GL_PACK_SKIP_ROWS, -1)");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    probe_error("glReadPixels(width -1)");
    glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    probe_error("glReadPixels(height -1)");
    glFrustum(-1, 1, -1, 1, 0.0, 10.0);
    probe_error("glFrustum(near 0)");
    glFrustum(-1, 1, -1, 1, 1.0, -10.0);
    probe_error("glFrustum(far < 0)");
    glFrustum(1, 1, -1, 1, 1.0, 10.0);
    probe_error("glFrustum(left == right)");
    glFrustum(-1, 1, -1, 1, 2.0, 2.0);
    probe_error("glFrustum(near == far)");
    /* GL 1.1 gives glOrtho no INVALID_VALUE for a degenerate volume (later versions
     * do, and Mesa follows them), so that case is left out. */

    /* Clamped, not errors: glClearColor, glClearDepth, glDepthRange. */
    glClearColor(-1.0f, 2.0f, 0.5f, 3.0f);
    probe_error("glClearColor(-1, 2, 0.5, 3)");
    glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
    printf("GL_COLOR_CLEAR_VALUE = %.2f %.2f %.2f %.2f\n", f[0], f[1], f[2], f[3]);
    glClearDepth(-5.0);
    probe_error("glClearDepth(-5)");
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, f);
    printf("GL_DEPTH_CLEAR_VALUE = %.2f\n", f[0]);
    glDepthRange(-1.0, 2.0);
    probe_error("glDepthRange(-1, 2)");
    glGetDoublev(GL_DEPTH_RANGE, d);
    printf("GL_DEPTH_RANGE = %.2f %.2f\n", d[0], d[1]);

    /* A context without a depth buffer cannot read depth. */
    probe_done(ctx);
    OSMesaContext flat = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    static unsigned char buf[16 * 16 * 4];
    if (flat && OSMesaMakeCurrent(flat, buf, GL_UNSIGNED_BYTE, 16, 16)) {
        glGetIntegerv(GL_DEPTH_BITS, &v);
        printf("GL_DEPTH_BITS of a depthless context = %d\n", (int)v);
        glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f);
        probe_error("glReadPixels(GL_DEPTH_COMPONENT) without depth buffer");
        OSMesaDestroyContext(flat);
    }
    return 0;
}
