/* Probe: the antialiasing state (GL 1.1 sections 3.3-3.5, 5.6, 6.1): GL_POINT_SMOOTH,
 * GL_LINE_SMOOTH and GL_POLYGON_SMOOTH through glEnable, glDisable, glIsEnabled and
 * glGet, initially and after changes; restored by glPopAttrib with GL_ENABLE_BIT and with
 * each one's own group (GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT), and not by the
 * others; compiled into display lists; the three smoothing hints, set and queried, with
 * their errors; glEnable between glBegin and glEnd. */
#include <stdio.h>

#include "probe.h"

static const GLenum caps[] = {GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH};
static const char *const names[] = {"GL_POINT_SMOOTH", "GL_LINE_SMOOTH", "GL_POLYGON_SMOOTH"};

static void state(const char *when)
{
    printf("-- %s:", when);
    for (int i = 0; i < 3; i++) {
        GLboolean b = 2;
        GLint v = -1;
        glGetBooleanv(caps[i], &b);
        glGetIntegerv(caps[i], &v);
        printf(" %s %d/%d/%d", names[i], (int)glIsEnabled(caps[i]), (int)b, (int)v);
    }
    printf("\n");
    probe_error("the queries");
}

static void set_all(GLboolean on)
{
    for (int i = 0; i < 3; i++)
        (on ? glEnable : glDisable)(caps[i]);
}

int main(void)
{
    OSMesaContext ctx = probe_context(8, 8);
    state("initially");
    set_all(GL_TRUE);
    state("all enabled");
    glDisable(GL_LINE_SMOOTH);
    state("GL_LINE_SMOOTH disabled");

    static const GLbitfield groups[] = {GL_ENABLE_BIT, GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT,
                                        GL_COLOR_BUFFER_BIT};
    static const char *const group_names[] = {"GL_ENABLE_BIT", "GL_POINT_BIT", "GL_LINE_BIT",
                                              "GL_POLYGON_BIT", "GL_COLOR_BUFFER_BIT"};
    for (int g = 0; g < 5; g++) {
        char what[96];
        set_all(GL_TRUE);
        glPushAttrib(groups[g]);
        set_all(GL_FALSE);
        glPopAttrib();
        snprintf(what, sizeof what, "all on, pushed %s, all off, popped", group_names[g]);
        state(what);
        set_all(GL_FALSE);
        glPushAttrib(groups[g]);
        set_all(GL_TRUE);
        glPopAttrib();
        snprintf(what, sizeof what, "all off, pushed %s, all on, popped", group_names[g]);
        state(what);
    }

    set_all(GL_FALSE);
    glNewList(1, GL_COMPILE);
    glEnable(GL_POINT_SMOOTH);
    glEnable(GL_POLYGON_SMOOTH);
    glEndList();
    state("after compiling two glEnable calls");
    glCallList(1);
    state("after calling the list");

    static const GLenum hints[] = {GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                                   GL_POLYGON_SMOOTH_HINT};
    static const char *const hint_names[] = {"GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
                                             "GL_POLYGON_SMOOTH_HINT"};
    static const GLenum modes[] = {GL_NICEST, GL_FASTEST, GL_DONT_CARE};
    for (int h = 0; h < 3; h++) {
        GLint v = -1;
        glGetIntegerv(hints[h], &v);
        printf("%s initially 0x%04x\n", hint_names[h], (unsigned)v);
        for (int m = 0; m < 3; m++) {
            glHint(hints[h], modes[m]);
            glGetIntegerv(hints[h], &v);
            printf("%s set to 0x%04x: 0x%04x\n", hint_names[h], (unsigned)modes[m], (unsigned)v);
        }
        glHint(hints[h], BAD_ENUM);
        probe_error("glHint(bad mode)");
    }
    glPushAttrib(GL_HINT_BIT);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glPopAttrib();
    GLint v = -1;
    glGetIntegerv(GL_LINE_SMOOTH_HINT, &v);
    printf("GL_LINE_SMOOTH_HINT after a push and pop of GL_HINT_BIT: 0x%04x\n", (unsigned)v);

    glBegin(GL_POINTS);
    glEnable(GL_LINE_SMOOTH);
    glEnd();
    probe_error("glEnable(GL_LINE_SMOOTH) between glBegin and glEnd");
    state("after that");
    probe_done(ctx);
    return 0;
}
