/* Display-list replay checks nothing again (api/state_ops.h, record/list_ops.c).
 *
 * Through the test hook ctx->lists.checks, the count of argument checks run: compiling
 * a list of state calls runs one check per checked call, and calling the list any
 * number of times runs none, under GL_COMPILE and GL_COMPILE_AND_EXECUTE (whose
 * execution while compiling reuses the compile's check), nested and through
 * glCallLists; a compiled bad call raises its error at each call, still unchecked. And
 * what replay applies is what the calls applied: the GL state after a list equals, byte
 * for byte, the state of a second context that made the same calls immediately. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "context/context.h"
#include "state_calls.h"

#define CALLS (STATE_CALL_KINDS * 20)

static int failures;

static void expect(int ok, const char *what)
{
    printf("%s: %s\n", ok ? "ok" : "FAILED", what);
    if (!ok)
        failures++;
}

static OSMesaContext make_context(void **buffer)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    *buffer = malloc(16 * 16 * 4);
    if (!ctx || !*buffer || !OSMesaMakeCurrent(ctx, *buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        exit(1);
    }
    return ctx;
}

static uint64_t checks(void)
{
    return pgl_current_context()->lists.checks;
}

/* The state of the context, as replay and immediate calls must leave it alike. */
static int same_state(const pgl_context *a, const pgl_context *b)
{
    return memcmp(&a->gl, &b->gl, sizeof a->gl) == 0 &&
           a->modelview.depth == b->modelview.depth &&
           memcmp(pgl_stack_top((pgl_matrix_stack *)&a->modelview),
                  pgl_stack_top((pgl_matrix_stack *)&b->modelview), 16 * sizeof(float)) == 0;
}

int main(void)
{
    void *buf_a, *buf_b;
    OSMesaContext immediate = make_context(&buf_b);
    OSMesaContext listed = make_context(&buf_a);

    /* Compiling checks each checked call once. */
    GLuint list = glGenLists(3);
    uint64_t before = checks();
    glNewList(list, GL_COMPILE);
    for (int k = 0; k < CALLS; k++)
        state_call(k);
    glEndList();
    uint64_t compiled = checks() - before;
    expect(compiled > 0 && compiled <= CALLS, "compiling ran at most one check per call");

    /* The same calls immediately, in the other context, check as many. */
    OSMesaMakeCurrent(immediate, buf_b, GL_UNSIGNED_BYTE, 16, 16);
    before = checks();
    for (int k = 0; k < CALLS; k++)
        state_call(k);
    expect(checks() - before == compiled, "the immediate calls ran as many checks");
    pgl_context *b = pgl_current_context();

    /* Replay: no check at all, and the same state. */
    OSMesaMakeCurrent(listed, buf_a, GL_UNSIGNED_BYTE, 16, 16);
    pgl_context *a = pgl_current_context();
    expect(!same_state(a, b), "before the call the states differ");
    before = checks();
    glCallList(list);
    expect(checks() == before, "calling the list ran no check");
    expect(glGetError() == GL_NO_ERROR, "and no error");
    expect(same_state(a, b), "the list left the state the immediate calls left");
    for (int i = 0; i < 100; i++)
        glCallList(list);
    expect(checks() == before, "100 more calls of the list ran no check");

    /* Nested, and through glCallLists. */
    glNewList(list + 1, GL_COMPILE);
    glCallList(list);
    glCallList(list);
    glEndList();
    before = checks();
    glCallList(list + 1);
    const GLubyte names[2] = {0, 1};
    glListBase(list);
    glCallLists(2, GL_UNSIGNED_BYTE, names);
    glListBase(0);
    expect(checks() == before, "nested lists and glCallLists ran no check");

    /* GL_COMPILE_AND_EXECUTE: one check per call, shared by compiling and executing. */
    before = checks();
    glNewList(list + 2, GL_COMPILE_AND_EXECUTE);
    glDepthFunc(GL_GEQUAL);
    glCullFace(GL_FRONT_AND_BACK);
    glEndList();
    expect(checks() - before == 2, "GL_COMPILE_AND_EXECUTE checked each call once");
    expect(a->gl.depth.func == GL_GEQUAL, "and executed them");
    glDepthFunc(GL_LESS);
    before = checks();
    glCallList(list + 2);
    expect(checks() == before && a->gl.depth.func == GL_GEQUAL, "its replay checked nothing");

    /* A bad call: checked once when compiled, its error at every call. */
    before = checks();
    glNewList(list + 2, GL_COMPILE);
    glEnable(0x7777);
    glEndList();
    expect(checks() - before == 1 && glGetError() == GL_NO_ERROR,
           "glEnable(bad) compiled: one check, no error yet");
    before = checks();
    int errors = 0;
    for (int i = 0; i < 10; i++) {
        glCallList(list + 2);
        errors += glGetError() == GL_INVALID_ENUM;
    }
    expect(errors == 10, "GL_INVALID_ENUM at each of 10 calls");
    expect(checks() == before, "with no check run");

    glDeleteLists(list, 3);
    OSMesaDestroyContext(listed);
    OSMesaDestroyContext(immediate);
    free(buf_a);
    free(buf_b);
    printf("%d failed\n", failures);
    return failures ? 1 : 0;
}
