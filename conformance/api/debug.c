/* The debug channel: every GL error in words, through pglLastMessage, the callback and
 * (PGL_DEBUG=1, checked by the api.debug_print test on this program's output) stderr.
 *
 * Each case makes one error and checks that the report names the entry point, the
 * error, the argument and the section of the rule; that glGetError still gives the
 * first error while pglLastMessage gives the last; that an error compiled into a list is
 * told with its reason when the list runs; and that an error the callback itself causes
 * is recorded but not reported again. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s (message: \"%s\")\n", what, pglLastMessage());
        failures++;
    }
}

static struct {
    int calls;
    GLenum error;
    char message[1024];
    int make_error; /* the callback itself calls GL wrongly */
} seen;

static void GLAPIENTRY on_report(GLenum error, const char *message, void *user)
{
    check(user == &seen, "the callback gets its user pointer");
    seen.calls++;
    seen.error = error;
    snprintf(seen.message, sizeof seen.message, "%s", message);
    if (seen.make_error)
        glShadeModel(0); /* GL_INVALID_ENUM, not reported again */
}

static int has(const char *text, const char *part)
{
    return strstr(text, part) != NULL;
}

int main(void)
{
    enum { W = 4, H = 4 };
    unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL: no context\n");
        return 1;
    }
    check(strcmp(pglLastMessage(), "") == 0, "no message before any error");
    pglDebugCallback(on_report, &seen);

    /* A check's error: entry, error, argument, rule. */
    glMatrixMode(0x1234);
    const char *m = pglLastMessage();
    check(has(m, "glMatrixMode") && has(m, "GL_INVALID_ENUM") && has(m, "mode") &&
              has(m, "2.10.2"),
          "glMatrixMode's bad mode is told with entry, error, argument and section");
    check(seen.calls == 1 && seen.error == GL_INVALID_ENUM && strcmp(seen.message, m) == 0,
          "the callback receives the same report once");

    /* The first error stays for glGetError; the message is the last one. */
    glLineWidth(-1.0f);
    check(has(pglLastMessage(), "glLineWidth") && has(pglLastMessage(), "GL_INVALID_VALUE"),
          "the second error is the message");
    check(glGetError() == GL_INVALID_ENUM, "glGetError gives the first error");
    check(glGetError() == GL_NO_ERROR, "and then none");

    /* A state-dependent error of an apply function. */
    for (int i = 0; i < 40; i++)
        glPushMatrix();
    check(has(pglLastMessage(), "glPushMatrix") && has(pglLastMessage(), "GL_STACK_OVERFLOW"),
          "a full stack is told");
    for (int i = 0; i < 40; i++)
        glPopMatrix();
    check(has(pglLastMessage(), "glPopMatrix") && has(pglLastMessage(), "GL_STACK_UNDERFLOW"),
          "an empty stack is told");
    glGetError();

    /* Between glBegin and glEnd. */
    glBegin(GL_POINTS);
    glViewport(0, 0, 1, 1);
    glEnd();
    check(has(pglLastMessage(), "glViewport") && has(pglLastMessage(), "between glBegin and glEnd"),
          "a command inside glBegin/glEnd is told");
    check(glGetError() == GL_INVALID_OPERATION, "as GL_INVALID_OPERATION");

    /* An error compiled into a list is generated, with its reason, when the list runs. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glShadeModel(GL_TRIANGLES);
    glEndList();
    check(glGetError() == GL_NO_ERROR, "compiling the bad call is no error yet");
    int before = seen.calls;
    glCallList(list);
    check(has(pglLastMessage(), "glCallList") && has(pglLastMessage(), "GL_FLAT or GL_SMOOTH"),
          "the list's error names glCallList and the compiled call's reason");
    check(seen.calls == before + 1, "reported once");
    check(glGetError() == GL_INVALID_ENUM, "as GL_INVALID_ENUM");

    /* Errors without a specific reason still have words: section 2.5's meaning. */
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buffer);
    check(has(pglLastMessage(), "glReadPixels") && has(pglLastMessage(), "negative"),
          "glReadPixels' negative size is told");
    glGetError();

    /* An error inside the callback is recorded but not reported again. */
    seen.make_error = 1;
    before = seen.calls;
    glCullFace(0);
    seen.make_error = 0;
    check(seen.calls == before + 1, "the callback's own error is not reported to it");
    check(glGetError() == GL_INVALID_ENUM, "the first error stays the glCullFace one");
    check(glGetError() == GL_NO_ERROR, "the callback's error came after it");

    /* NULL removes the callback; the message still changes. */
    pglDebugCallback(NULL, NULL);
    before = seen.calls;
    glFrontFace(0);
    check(seen.calls == before, "no callback after NULL");
    check(has(pglLastMessage(), "glFrontFace"), "the message still tells");
    glGetError();

    /* A stub, as any other error. */
    void *self = dlopen(NULL, RTLD_NOW);
    void (*stub)(void *) = self ? (void (*)(void *))dlsym(self, "gluBeginCurve") : NULL;
    if (stub)
        stub(NULL);
    if (self)
        dlclose(self);
    check(has(pglLastMessage(), "gluBeginCurve: GL_INVALID_OPERATION: not implemented"),
          "a stub is told as GL_INVALID_OPERATION");
    glGetError();

    /* The last report, for api.debug_print: with PGL_DEBUG=1 it reaches stderr. */
    glMatrixMode(0x4321);
    glGetError();

    OSMesaDestroyContext(ctx);
    if (failures) {
        printf("%d failure(s)\n", failures);
        return 1;
    }
    printf("debug channel: all checks passed\n");
    return 0;
}
