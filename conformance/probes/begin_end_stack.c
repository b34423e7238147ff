/* Probe: calls between glBegin and glEnd, matrix stack overflow and underflow, and
 * glGetError keeping only the first error (GL 1.1 sections 2.5, 2.6.3, 2.10.2).
 *
 * Between glBegin and glEnd only vertex, colour, normal, texture coordinate, edge flag
 * (and a few more) commands are allowed; anything else is GL_INVALID_OPERATION and is
 * ignored, and the primitive under way is not disturbed. glGetError itself is among the
 * forbidden calls: it then returns 0 and records GL_INVALID_OPERATION.
 */
#include <stdio.h>

#include "probe.h"

/* Pushes until the stack of the current matrix mode overflows; reports whether that
 * happened exactly at the queried maximum depth and left the top matrix intact. */
static void overflow(const char *stack, GLenum depth_query, GLenum max_query, GLenum matrix_query)
{
    GLint max = 0, depth = 0;
    GLfloat top[16], after[16];
    glGetIntegerv(max_query, &max);
    glGetIntegerv(depth_query, &depth);
    printf("%s: initial depth = %d\n", stack, (int)depth);
    for (int i = 1; i < max; i++) {
        glTranslatef(1.0f, 0.0f, 0.0f); /* each level different */
        glPushMatrix();
    }
    glGetIntegerv(depth_query, &depth);
    printf("%s: pushed to the maximum: %s\n", stack, depth == max ? "yes" : "no");
    probe_error("  pushes up to the maximum");
    glGetFloatv(matrix_query, top);
    glPushMatrix();
    probe_error("  one push more");
    glGetFloatv(matrix_query, after);
    glGetIntegerv(depth_query, &depth);
    int same = 1;
    for (int i = 0; i < 16; i++)
        same &= top[i] == after[i];
    printf("%s: depth still the maximum: %s, top unchanged: %s\n", stack,
           depth == max ? "yes" : "no", same ? "yes" : "no");
    for (int i = 1; i < max; i++)
        glPopMatrix();
    probe_error("  pops back to depth 1");
    glPopMatrix();
    probe_error("  one pop more");
    glGetIntegerv(depth_query, &depth);
    printf("%s: depth after underflow = %d\n", stack, (int)depth);
}

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    GLint v;

    /* First error only: later errors are dropped until glGetError reads the first. */
    glEnable(0x7777);
    glViewport(0, 0, -1, -1);
    glPopMatrix();
    probe_error("INVALID_ENUM, then INVALID_VALUE, then STACK_UNDERFLOW: first read");
    probe_error("second read");

    /* Allowed inside glBegin/glEnd: no error. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glEdgeFlag(GL_FALSE);
    glNormal3f(0, 0, 1);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glEnd();
    probe_error("colour, edge flag, normal, texcoord, vertex inside glBegin/glEnd");

    /* Forbidden inside: each one INVALID_OPERATION, checked after glEnd one at a time. */
    static const char *const names[] = { "glViewport", "glMatrixMode", "glLoadIdentity",
                                         "glPushMatrix", "glEnable", "glShadeModel",
                                         "glClear", "glFinish", "glGetIntegerv",
                                         "glIsEnabled", "glBegin (nested)", "glPixelStorei",
                                         "glReadPixels", "glPointSize", "glDepthFunc" };
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++) {
        unsigned char px[4];
        glBegin(GL_POINTS);
        switch (i) {
        case 0: glViewport(0, 0, 8, 8); break;
        case 1: glMatrixMode(GL_PROJECTION); break;
        case 2: glLoadIdentity(); break;
        case 3: glPushMatrix(); break;
        case 4: glEnable(GL_DEPTH_TEST); break;
        case 5: glShadeModel(GL_FLAT); break;
        case 6: glClear(GL_COLOR_BUFFER_BIT); break;
        case 7: glFinish(); break;
        case 8: glGetIntegerv(GL_MATRIX_MODE, &v); break;
        case 9: (void)glIsEnabled(GL_DEPTH_TEST); break;
        case 10: glBegin(GL_LINES); break;
        case 11: glPixelStorei(GL_PACK_ALIGNMENT, 1); break;
        case 12: glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); break;
        case 13: glPointSize(2.0f); break;
        case 14: glDepthFunc(GL_ALWAYS); break;
        }
        glVertex2f(0, 0);
        glEnd();
        char what[64];
        snprintf(what, sizeof what, "%s inside glBegin/glEnd", names[i]);
        probe_error(what);
    }
    /* The forbidden calls had no effect. */
    glGetIntegerv(GL_MATRIX_MODE, &v);
    printf("matrix mode still GL_MODELVIEW: %s\n", v == GL_MODELVIEW ? "yes" : "no");
    printf("depth test still off: %s\n", glIsEnabled(GL_DEPTH_TEST) ? "no" : "yes");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &v);
    probe_int("modelview stack depth", v);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("viewport still 16 x 16: %s\n", vp[2] == 16 && vp[3] == 16 ? "yes" : "no");

    /* glGetError inside glBegin/glEnd returns 0 and itself records INVALID_OPERATION. */
    glBegin(GL_POINTS);
    GLenum inside = glGetError();
    glEnd();
    printf("glGetError inside glBegin/glEnd returned %s\n", probe_error_name(inside));
    probe_error("after it");

    glEnd();
    probe_error("glEnd without glBegin");

    /* Stacks. */
    glMatrixMode(GL_MODELVIEW);
    overflow("modelview", GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH,
             GL_MODELVIEW_MATRIX);
    glMatrixMode(GL_PROJECTION);
    overflow("projection", GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
             GL_PROJECTION_MATRIX);
    glMatrixMode(GL_TEXTURE);
    overflow("texture", GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH,
             GL_TEXTURE_MATRIX);
    glMatrixMode(GL_MODELVIEW);

    GLint mv = 0, pr = 0;
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &mv);
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &pr);
    printf("GL_MAX_MODELVIEW_STACK_DEPTH >= 32: %s\n", mv >= 32 ? "yes" : "no");
    printf("GL_MAX_PROJECTION_STACK_DEPTH >= 2: %s\n", pr >= 2 ? "yes" : "no");
    probe_error("final");
    probe_done(ctx);
    return 0;
}
