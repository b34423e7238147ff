/* Probe: errors of state calls compiled into display lists (GL 1.1 section 5.4).
 *
 * A compiled command that would generate an error is still compiled, and its error is
 * generated when the list is executed, at every execution: a bad enum or value under
 * GL_COMPILE gives no error while compiling and its error at each glCallList (also
 * through glCallLists and from a list that calls it); under GL_COMPILE_AND_EXECUTE it
 * errs while compiling too. The good calls around a bad one still take effect, and
 * only the first error is kept until glGetError reads it. Errors that depend on the
 * state at execution are found then: stacks that overflow after some calls of a list,
 * glEnd without glBegin. A bad call of a list called between glBegin and glEnd, and a
 * good state call there, answer as the reference does. */
#include <stdio.h>

#include "probe.h"

static void bad_calls(GLuint list)
{
    static const GLdouble plane[4] = {1, 0, 0, 0};
    BAD_CALL(list, "glEnable(bad cap)", glEnable(BAD_ENUM));
    BAD_CALL(list, "glDisable(bad cap)", glDisable(BAD_ENUM));
    BAD_CALL(list, "glMatrixMode(bad)", glMatrixMode(BAD_ENUM));
    BAD_CALL(list, "glShadeModel(bad)", glShadeModel(BAD_ENUM));
    BAD_CALL(list, "glCullFace(bad)", glCullFace(BAD_ENUM));
    BAD_CALL(list, "glFrontFace(bad)", glFrontFace(GL_FRONT));
    BAD_CALL(list, "glPolygonMode(bad face)", glPolygonMode(BAD_ENUM, GL_LINE));
    BAD_CALL(list, "glPolygonMode(bad mode)", glPolygonMode(GL_FRONT, BAD_ENUM));
    BAD_CALL(list, "glDepthFunc(bad)", glDepthFunc(BAD_ENUM));
    BAD_CALL(list, "glHint(bad target)", glHint(BAD_ENUM, GL_NICEST));
    BAD_CALL(list, "glHint(bad mode)", glHint(GL_FOG_HINT, BAD_ENUM));
    BAD_CALL(list, "glPointSize(0)", glPointSize(0.0f));
    BAD_CALL(list, "glLineWidth(-1)", glLineWidth(-1.0f));
    BAD_CALL(list, "glScissor(width -1)", glScissor(0, 0, -1, 4));
    BAD_CALL(list, "glViewport(height -1)", glViewport(0, 0, 4, -1));
    BAD_CALL(list, "glFrustum(near 0)", glFrustum(-1, 1, -1, 1, 0, 10));
    BAD_CALL(list, "glOrtho(left == right)", glOrtho(1, 1, -1, 1, -1, 1));
    BAD_CALL(list, "glClipPlane(bad plane)", glClipPlane(BAD_ENUM, plane));
    BAD_CALL(list, "glClear(bad bit)", glClear(0x80000000u));
    BAD_CALL(list, "glColorMaterial(bad mode)", glColorMaterial(GL_FRONT, BAD_ENUM));
    BAD_CALL(list, "glFogi(GL_FOG_MODE, bad)", glFogi(GL_FOG_MODE, BAD_ENUM));
    BAD_CALL(list, "glFogf(GL_FOG_DENSITY, -1)", glFogf(GL_FOG_DENSITY, -1.0f));
    BAD_CALL(list, "glBegin(bad mode) glEnd()", (glBegin(BAD_ENUM), glEnd()));
    probe_error("after the bad glBegin list");
}

static void around_a_bad_call(GLuint list, GLuint caller)
{
    GLint v = 0;
    glNewList(list, GL_COMPILE);
    glDepthFunc(GL_GREATER);
    glEnable(BAD_ENUM);
    glCullFace(GL_FRONT);
    glPointSize(0.0f);
    glEnable(GL_DEPTH_TEST);
    glEndList();
    probe_error("compiling good, bad, good, bad, good");
    glGetIntegerv(GL_DEPTH_FUNC, &v);
    printf("nothing executed while compiling: %s\n", v == GL_LESS ? "yes" : "no");
    glCallList(list);
    probe_error("calling it (the first error is kept)");
    probe_error("then");
    glGetIntegerv(GL_DEPTH_FUNC, &v);
    printf("depth func set by the list: %s\n", v == GL_GREATER ? "yes" : "no");
    glGetIntegerv(GL_CULL_FACE_MODE, &v);
    printf("cull face set by the list: %s\n", v == GL_FRONT ? "yes" : "no");
    printf("depth test enabled by the list: %s\n", glIsEnabled(GL_DEPTH_TEST) ? "yes" : "no");
    glDepthFunc(GL_LESS);
    glCullFace(GL_BACK);
    glDisable(GL_DEPTH_TEST);

    /* The same list from another list, and through glCallLists. */
    glNewList(caller, GL_COMPILE);
    glCallList(list);
    glEndList();
    probe_error("compiling a list that calls it");
    glCallList(caller);
    probe_error("calling that list");
    const GLuint names[3] = {list, list, list};
    glCallLists(3, GL_UNSIGNED_INT, names);
    probe_error("glCallLists of it three times");
    probe_error("then");
    glDepthFunc(GL_LESS);
    glCullFace(GL_BACK);
    glDisable(GL_DEPTH_TEST);
}

static void compile_and_execute(GLuint list)
{
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glShadeModel(BAD_ENUM);
    probe_error("GL_COMPILE_AND_EXECUTE: glShadeModel(bad) while compiling");
    glShadeModel(GL_FLAT);
    glEndList();
    probe_error("glEndList");
    GLint v = 0;
    glGetIntegerv(GL_SHADE_MODEL, &v);
    printf("the good call executed while compiling: %s\n", v == GL_FLAT ? "yes" : "no");
    glShadeModel(GL_SMOOTH);
    glCallList(list);
    probe_error("calling it");
    glGetIntegerv(GL_SHADE_MODEL, &v);
    printf("the good call executed by the list: %s\n", v == GL_FLAT ? "yes" : "no");
    glShadeModel(GL_SMOOTH);
}

/* Errors only the state at execution decides. */
static void state_errors(GLuint list)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max);
    glNewList(list, GL_COMPILE);
    glPushMatrix();
    glEndList();
    probe_error("compiling glPushMatrix");
    for (int i = 1; i < max; i++)
        glCallList(list);
    probe_error("calling it up to the maximum depth");
    glCallList(list);
    probe_error("once more");
    for (int i = 1; i < max; i++)
        glPopMatrix();
    probe_error("popping back");

    glNewList(list, GL_COMPILE);
    glPopAttrib();
    glEndList();
    probe_error("compiling glPopAttrib");
    glCallList(list);
    probe_error("calling it on an empty stack");
    glPushAttrib(GL_CURRENT_BIT);
    glCallList(list);
    probe_error("calling it after a glPushAttrib");

    glNewList(list, GL_COMPILE);
    glEnd();
    glEndList();
    probe_error("compiling a lone glEnd");
    glCallList(list);
    probe_error("calling it outside glBegin/glEnd");
    glBegin(GL_POINTS);
    glCallList(list);
    probe_error("calling it inside glBegin/glEnd (it ends the primitive)");
    glEnd();
    probe_error("the glEnd after it");
}

static void inside_begin_end(GLuint list)
{
    glNewList(list, GL_COMPILE);
    glEnable(BAD_ENUM);
    glEndList();
    glBegin(GL_POINTS);
    glCallList(list);
    glEnd();
    probe_error("a list of glEnable(bad) called between glBegin and glEnd");
    glNewList(list, GL_COMPILE);
    glPointSize(-2.0f);
    glEndList();
    glBegin(GL_POINTS);
    glCallList(list);
    glEnd();
    probe_error("a list of glPointSize(-2) called between glBegin and glEnd");
    glNewList(list, GL_COMPILE);
    glDepthFunc(GL_GREATER);
    glEndList();
    glBegin(GL_POINTS);
    glCallList(list);
    glEnd();
    probe_error("a list of glDepthFunc(GL_GREATER) called between glBegin and glEnd");
    GLint v = 0;
    glGetIntegerv(GL_DEPTH_FUNC, &v);
    printf("depth func after it: %s\n", v == GL_GREATER ? "GL_GREATER" : v == GL_LESS ? "GL_LESS" : "other");
    glDepthFunc(GL_LESS);
}

int main(void)
{
    OSMesaContext ctx = probe_context(8, 8);
    GLuint base = glGenLists(2);
    bad_calls(base);
    around_a_bad_call(base, base + 1);
    compile_and_execute(base);
    state_errors(base);
    inside_begin_end(base);
    glDeleteLists(base, 2);
    probe_error("end");
    probe_done(ctx);
    return 0;
}
