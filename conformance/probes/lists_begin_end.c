/* Probe: display lists holding commands that are not allowed between glBegin and glEnd
 * (GL 1.1 sections 2.6.3 and 5.4), called there.
 *
 * glRect, glDrawArrays, glDrawElements, a whole compiled glBegin/glEnd, glClear and
 * state calls, each alone in a list called between
 * glBegin and glEnd, give GL_INVALID_OPERATION and draw nothing, as the same call made
 * there directly; the triangle open around the call is still drawn, and the calls of
 * the list that are allowed there (glColor) take effect. Pixels are read where the
 * list's square would be and inside the open triangle. */
#include <stdio.h>

#include "probe.h"

enum { W = 32, H = 32 };

static const GLfloat square_xy[8] = {16.25f, 16.25f, 30.25f, 16.25f, 30.25f, 30.25f,
                                     16.25f, 30.25f};
static const GLubyte order[4] = {0, 1, 2, 3};

/* Whether the pixel at (x, y) is not the clear colour (black). */
static int lit(int x, int y)
{
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return p[0] || p[1] || p[2];
}

static void body(int which)
{
    switch (which) {
    case 0: glRectf(16.25f, 16.25f, 30.25f, 30.25f); break;
    case 1: glDrawArrays(GL_QUADS, 0, 4); break;
    case 2: glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, order); break;
    case 3:
        glBegin(GL_QUADS);
        for (int k = 0; k < 4; k++)
            glVertex2fv(square_xy + 2 * k);
        glEnd();
        break;
    case 4: glClear(GL_COLOR_BUFFER_BIT); break;
    default: glTranslatef(100.0f, 0.0f, 0.0f); break;
    }
}

static const char *const names[] = {
    "glRectf", "glDrawArrays", "glDrawElements", "glBegin/glVertex x4/glEnd",
    "glClear", "glTranslatef",
};

int main(void)
{
    OSMesaContext ctx = probe_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glVertexPointer(2, GL_FLOAT, 0, square_xy);
    glEnableClientState(GL_VERTEX_ARRAY);
    GLuint list = glGenLists(1);
    for (int which = 0; which < 6; which++) {
        char what[160];
        glNewList(list, GL_COMPILE);
        glColor3f(1.0f, 1.0f, 0.0f);
        body(which);
        glColor3f(0.0f, 1.0f, 1.0f);
        glEndList();
        snprintf(what, sizeof what, "compiling a list of %s", names[which]);
        probe_error(what);

        /* Outside glBegin/glEnd the list draws (glClear excepted: it clears). */
        glClear(GL_COLOR_BUFFER_BIT);
        glLoadIdentity();
        glCallList(list);
        snprintf(what, sizeof what, "calling it outside glBegin/glEnd");
        probe_error(what);
        printf("  its square drawn: %s\n", lit(23, 23) ? "yes" : "no");

        glClear(GL_COLOR_BUFFER_BIT);
        glLoadIdentity();
        glColor3f(1.0f, 1.0f, 1.0f);
        glBegin(GL_TRIANGLES);
        glVertex2f(1.0f, 1.0f);
        glVertex2f(14.0f, 1.0f);
        glCallList(list);
        glVertex2f(1.0f, 14.0f);
        glEnd();
        snprintf(what, sizeof what, "calling it between glBegin and glEnd");
        probe_error(what);
        probe_error("  then");
        printf("  its square drawn: %s\n", lit(23, 23) ? "yes" : "no");
        printf("  the open triangle drawn: %s\n", lit(4, 4) ? "yes" : "no");
        GLfloat c[4] = {0, 0, 0, 0};
        glGetFloatv(GL_CURRENT_COLOR, c);
        printf("  current colour: %.1f %.1f %.1f\n", c[0], c[1], c[2]);
        GLfloat m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        printf("  modelview translated: %s\n", m[12] != 0.0f ? "yes" : "no");
    }
    glDeleteLists(list, 1);
    probe_error("end");
    probe_done(ctx);
    return 0;
}
