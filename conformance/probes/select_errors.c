/* Probe: the state and error rules of selection and feedback (GL 1.1 sections 5.2, 5.3):
 * initial values and what glGet and glGetPointerv answer; glSelectBuffer and
 * glFeedbackBuffer's errors and their order; each command between glBegin and glEnd;
 * the name calls outside GL_SELECT and glPassThrough outside GL_FEEDBACK (ignored, no
 * error); the name stack's limits; glRenderMode's answers when a mode is left; which
 * calls a display list compiles (the names and glPassThrough) and which run at once
 * (glRenderMode, glSelectBuffer, glFeedbackBuffer); that neither mode draws or clears.
 *
 * Left out, where PGL follows the specification and Mesa does not (docs/differences.md,
 * api.differences): glRenderMode(GL_SELECT) before any glSelectBuffer and with a
 * size-0 buffer, glRenderMode(GL_FEEDBACK) likewise, and the state a refused
 * glFeedbackBuffer leaves. */
#include <stdio.h>

#include "probe.h"

static void print_state(const char *when)
{
    GLint mode, depth, ssize, fsize, ftype;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &ssize);
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &fsize);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &ftype);
    printf("%s: mode 0x%04x, name depth %d, selection size %d, feedback size %d type 0x%04x\n",
           when, mode, depth, ssize, fsize, ftype);
    probe_error("  queries");
}

/* call alone between glBegin and glEnd, the error after glEnd, and the state. */
#define IN_BEGIN(what, call)                 \
    do {                                     \
        glBegin(GL_POINTS);                  \
        call;                                \
        glEnd();                             \
        probe_error("between glBegin and glEnd: " what); \
    } while (0)

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    GLuint sb[64];
    GLfloat fb[64];
    void *p = sb;
    print_state("initial");
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    printf("initial selection buffer pointer is NULL: %d\n", p == NULL);
    p = sb;
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    printf("initial feedback buffer pointer is NULL: %d\n", p == NULL);
    probe_error("pointer queries");
    GLboolean b = GL_TRUE;
    GLfloat f = -1;
    glGetBooleanv(GL_NAME_STACK_DEPTH, &b);
    glGetFloatv(GL_RENDER_MODE, &f);
    printf("glGetBooleanv(GL_NAME_STACK_DEPTH) %d, glGetFloatv(GL_RENDER_MODE) %g\n", b, (double)f);

    glRenderMode(BAD_ENUM);
    probe_error("glRenderMode(bad)");
    printf("glRenderMode(GL_RENDER) in GL_RENDER: %d\n", glRenderMode(GL_RENDER));
    probe_error("glRenderMode(GL_RENDER)");

    glSelectBuffer(-1, sb);
    probe_error("glSelectBuffer(-1)");
    glSelectBuffer(64, sb);
    probe_error("glSelectBuffer(64)");
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    printf("selection pointer is the buffer: %d\n", p == (void *)sb);
    glFeedbackBuffer(-1, GL_2D, fb);
    probe_error("glFeedbackBuffer(-1, GL_2D)");
    glFeedbackBuffer(-1, BAD_ENUM, fb);
    probe_error("glFeedbackBuffer(-1, bad)");
    glFeedbackBuffer(8, BAD_ENUM, fb);
    probe_error("glFeedbackBuffer(8, bad)");
    glFeedbackBuffer(8, GL_3D_COLOR, NULL);
    probe_error("glFeedbackBuffer(8, GL_3D_COLOR, NULL)");
    glFeedbackBuffer(8, BAD_ENUM, NULL);
    probe_error("glFeedbackBuffer(8, bad, NULL)");
    glFeedbackBuffer(0, GL_3D, NULL);
    probe_error("glFeedbackBuffer(0, GL_3D, NULL)");
    glFeedbackBuffer(64, GL_3D_COLOR, fb);
    probe_error("glFeedbackBuffer(64, GL_3D_COLOR)");
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    printf("feedback pointer is the buffer: %d\n", p == (void *)fb);
    print_state("buffers given");

    /* Outside their modes. */
    glPushName(1);
    probe_error("glPushName in GL_RENDER");
    glLoadName(2);
    probe_error("glLoadName in GL_RENDER");
    glPopName();
    glPopName();
    probe_error("glPopName twice in GL_RENDER");
    glInitNames();
    probe_error("glInitNames in GL_RENDER");
    glPassThrough(1);
    probe_error("glPassThrough in GL_RENDER");
    print_state("after them");

    IN_BEGIN("glRenderMode(GL_SELECT)", glRenderMode(GL_SELECT));
    IN_BEGIN("glSelectBuffer", glSelectBuffer(4, sb));
    IN_BEGIN("glFeedbackBuffer", glFeedbackBuffer(4, GL_2D, fb));
    print_state("after them");

    printf("glRenderMode(GL_SELECT): %d\n", glRenderMode(GL_SELECT));
    probe_error("  error");
    print_state("in GL_SELECT");
    glSelectBuffer(32, sb);
    probe_error("glSelectBuffer in GL_SELECT");
    glSelectBuffer(-1, sb);
    probe_error("glSelectBuffer(-1) in GL_SELECT");
    glFeedbackBuffer(32, GL_2D, fb);
    probe_error("glFeedbackBuffer in GL_SELECT");
    glPassThrough(2);
    probe_error("glPassThrough in GL_SELECT");
    IN_BEGIN("glInitNames", glInitNames());
    IN_BEGIN("glPushName", glPushName(1));
    glPushName(9);
    IN_BEGIN("glLoadName", glLoadName(1));
    IN_BEGIN("glPopName", glPopName());
    IN_BEGIN("glRenderMode(GL_RENDER)", glRenderMode(GL_RENDER));
    print_state("after them");
    glPopName();
    glPopName();
    probe_error("glPopName on an empty stack");
    glLoadName(3);
    probe_error("glLoadName on an empty stack");
    for (int i = 0; i < 64; i++)
        glPushName((GLuint)i);
    probe_error("64 glPushName");
    glPushName(64);
    probe_error("a 65th glPushName");
    print_state("full");
    glLoadName(7);
    probe_error("glLoadName on a full stack");
    glInitNames();
    print_state("after glInitNames");
    glPushName(5);
    printf("glRenderMode(GL_FEEDBACK) from GL_SELECT: %d\n", glRenderMode(GL_FEEDBACK));
    probe_error("  error");
    print_state("in GL_FEEDBACK");
    glFeedbackBuffer(32, GL_2D, fb);
    probe_error("glFeedbackBuffer in GL_FEEDBACK");
    glFeedbackBuffer(-1, BAD_ENUM, fb);
    probe_error("glFeedbackBuffer(-1, bad) in GL_FEEDBACK");
    glSelectBuffer(16, sb);
    probe_error("glSelectBuffer in GL_FEEDBACK");
    glPushName(1);
    probe_error("glPushName in GL_FEEDBACK");
    IN_BEGIN("glPassThrough", glPassThrough(3));
    glPassThrough(4);
    GLint n = glRenderMode(GL_RENDER);
    printf("glRenderMode(GL_RENDER) from GL_FEEDBACK: %d (%g %g)\n", n, (double)fb[0],
           (double)fb[1]);
    print_state("back in GL_RENDER");

    /* Display lists: the names and glPassThrough are compiled, checked at execution;
     * glRenderMode, glSelectBuffer and glFeedbackBuffer run at once. */
    GLuint list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glPushName(11);
    glLoadName(12);
    glPassThrough(13);
    glPopName();
    glPopName();
    glInitNames();
    glLoadName(14);
    glEndList();
    probe_error("compiling the name calls");
    glCallList(list);
    probe_error("calling them in GL_RENDER");
    glRenderMode(GL_SELECT);
    glCallList(list);
    probe_error("calling them in GL_SELECT");
    print_state("after the list");
    glRenderMode(GL_RENDER);
    glRenderMode(GL_FEEDBACK);
    glCallList(list);
    probe_error("calling them in GL_FEEDBACK");
    n = glRenderMode(GL_RENDER);
    printf("  values %d: %g %g\n", n, (double)fb[0], (double)fb[1]);
    glNewList(list + 1, GL_COMPILE);
    printf("glRenderMode(GL_SELECT) while compiling: %d\n", glRenderMode(GL_SELECT));
    glSelectBuffer(8, sb);
    probe_error("  glSelectBuffer while compiling in GL_SELECT");
    glRenderMode(GL_RENDER);
    glSelectBuffer(8, sb);
    glFeedbackBuffer(9, GL_3D, fb);
    glEndList();
    probe_error("  and the buffers");
    print_state("after compiling");
    glCallList(list + 1);
    print_state("after calling that list");
    glNewList(list + 1, GL_COMPILE);
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    glEndList();
    probe_error("compiling glPushName between glBegin and glEnd");
    glRenderMode(GL_SELECT);
    glCallList(list + 1);
    probe_error("calling it in GL_SELECT");
    glRenderMode(GL_RENDER);
    glDeleteLists(list, 2);

    /* glPushAttrib saves none of it. */
    glRenderMode(GL_SELECT);
    glPushName(3);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushName(4);
    glPopAttrib();
    print_state("after glPopAttrib");
    glRenderMode(GL_RENDER);

    /* Neither mode touches the framebuffer: a clear and a rectangle drawn in each are
     * not in the image. */
    for (int k = 0; k < 2; k++) {
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glRenderMode(k ? GL_FEEDBACK : GL_SELECT);
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(1, 1, 1);
        glRectf(-1, -1, 1, 1);
        glRenderMode(GL_RENDER);
        GLubyte px[4] = {9, 9, 9, 9};
        glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        printf("framebuffer after a %s pass: %u %u %u %u\n", k ? "feedback" : "selection",
               px[0], px[1], px[2], px[3]);
    }
    probe_error("end");
    probe_done(ctx);
    return 0;
}
