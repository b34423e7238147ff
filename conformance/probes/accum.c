/* Probe: the accumulation buffer (GL 1.1 section 4.2.4): its state, errors and values.
 *
 * State and errors: GL_ACCUM_*_BITS, GL_ACCUM_CLEAR_VALUE (clamped to [-1, 1]; as
 * integers only for values whose mapping Mesa and section 6.1.2 agree on, -1 being in
 * docs/differences.md), glAccum's GL_INVALID_ENUM, glAccum and glClearAccum between
 * glBegin and glEnd, both compiled into display lists (errors at execution),
 * glPushAttrib(GL_ACCUM_BUFFER_BIT), and a context without the buffer (glAccum
 * GL_INVALID_OPERATION, its bad enum still GL_INVALID_ENUM, glClear of it no error).
 *
 * Values: the colour buffer is 256 columns, column i holding red i, green 255 - i, blue
 * 7i and alpha 13i (mod 256), made by scissored clears; sequences of LOAD, ACCUM, MULT,
 * ADD and RETURN with positive and negative values, sums past 1 (which wrap in Mesa's
 * 16 bits), RETURN's clamping, accumulation clears, the scissor box, the colour mask,
 * draw buffer GL_NONE and read buffer GL_NONE, a list holding glAccum, and operations
 * split over frame ends, each read back and printed whole: Mesa's bytes are the
 * reference for PGL's, so its arithmetic is matched value by value. Also at 3 ranks,
 * where every rank applies the operations to its rows and reads back the whole. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "probe.h"

enum { W = 256, H = 6 };

static unsigned char buffer[W * H * 4];

static void query(const char *name, GLenum pname, int as_int)
{
    GLfloat f[4] = {0, 0, 0, 0};
    GLboolean b[4] = {0, 0, 0, 0};
    glGetFloatv(pname, f);
    glGetBooleanv(pname, b);
    printf("%s = %g %g %g %g (boolean %d %d %d %d)", name, (double)f[0], (double)f[1],
           (double)f[2], (double)f[3], b[0], b[1], b[2], b[3]);
    if (as_int) {
        GLint i[4] = {0, 0, 0, 0};
        glGetIntegerv(pname, i);
        printf(" (integer %d %d %d %d)", (int)i[0], (int)i[1], (int)i[2], (int)i[3]);
    }
    printf("\n");
}

static void bits(void)
{
    GLint v[4] = {-1, -1, -1, -1};
    glGetIntegerv(GL_ACCUM_RED_BITS, &v[0]);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, &v[1]);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, &v[2]);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &v[3]);
    printf("GL_ACCUM_*_BITS = %d %d %d %d\n", (int)v[0], (int)v[1], (int)v[2], (int)v[3]);
}

/* The column pattern, shifted by shift columns (a moving picture for blur sequences). */
static void pattern(int shift)
{
    glEnable(GL_SCISSOR_TEST);
    for (int x = 0; x < W; x++) {
        const int i = (x + shift) & 255;
        glScissor(x, 0, 1, H);
        glClearColor((float)i / 255.0f, (float)(255 - i) / 255.0f, (float)((7 * i) & 255) / 255.0f,
                     (float)((13 * i) & 255) / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
}

static void clear_color(float v)
{
    glClearColor(v, v, v, v);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* Every channel of row y, one line a channel. */
static void dump_row(const GLubyte *p, int y)
{
    static const char names[] = "RGBA";
    for (int ch = 0; ch < 4; ch++) {
        printf("  row %d %c:", y, names[ch]);
        for (int x = 0; x < W; x++)
            printf(" %d", p[(y * W + x) * 4 + ch]);
        printf("\n");
    }
}

/* The colour buffer: row 0 whole, and a digest of every row so that rows of other
 * ranks are seen too (each value weighted by its place). */
static void dump(const char *what)
{
    static GLubyte p[W * H * 4];
    memset(p, 0xEE, sizeof p);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, p);
    probe_error(what);
    dump_row(p, 0);
    for (int y = 0; y < H; y++) {
        unsigned long sum = 0;
        for (int i = 0; i < W * 4; i++)
            sum = (sum * 31u + p[y * W * 4 + i]) % 1000000007u;
        printf("  row %d digest %lu\n", y, sum);
    }
}

/* What RETURN gives for the accumulation buffer as it is now, at two scales. */
static void returned(const char *what, float scale)
{
    char line[160];
    clear_color(0.0f);
    glAccum(GL_RETURN, scale);
    snprintf(line, sizeof line, "%s, RETURN %g", what, (double)scale);
    dump(line);
}

static void errors(void)
{
    printf("-- errors and state\n");
    bits();
    query("GL_ACCUM_CLEAR_VALUE initially", GL_ACCUM_CLEAR_VALUE, 1);
    glClearAccum(0.25f, -0.5f, 1.0f, 0.0f);
    query("GL_ACCUM_CLEAR_VALUE after (0.25, -0.5, 1, 0)", GL_ACCUM_CLEAR_VALUE, 1);
    glClearAccum(2.0f, -3.0f, 0.5f, -1.0f);
    query("GL_ACCUM_CLEAR_VALUE after (2, -3, 0.5, -1), clamped", GL_ACCUM_CLEAR_VALUE, 0);
    glAccum(BAD_ENUM, 1.0f);
    probe_error("glAccum(bad op)");
    glAccum(GL_RETURN + 10, 1.0f);
    probe_error("glAccum(GL_RETURN + 10)");
    /* glGetError is itself an error between glBegin and glEnd: asked after glEnd. */
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0f);
    glEnd();
    probe_error("glAccum between glBegin and glEnd");
    glBegin(GL_POINTS);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glEnd();
    probe_error("glClearAccum between glBegin and glEnd");
    query("GL_ACCUM_CLEAR_VALUE unchanged by the call inside", GL_ACCUM_CLEAR_VALUE, 0);
    BAD_CALL(1, "glAccum(bad op)", glAccum(BAD_ENUM, 0.5f));
    glNewList(2, GL_COMPILE);
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glEndList();
    query("GL_ACCUM_CLEAR_VALUE after compiling glClearAccum", GL_ACCUM_CLEAR_VALUE, 0);
    glCallList(2);
    query("GL_ACCUM_CLEAR_VALUE after calling it", GL_ACCUM_CLEAR_VALUE, 1);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(-0.25f, 0.0f, 0.0f, 1.0f);
    glPopAttrib();
    query("GL_ACCUM_CLEAR_VALUE after a push and pop of GL_ACCUM_BUFFER_BIT",
          GL_ACCUM_CLEAR_VALUE, 1);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearAccum(-0.25f, 0.0f, 0.0f, 1.0f);
    glPopAttrib();
    query("GL_ACCUM_CLEAR_VALUE after a push and pop of GL_COLOR_BUFFER_BIT only",
          GL_ACCUM_CLEAR_VALUE, 1);
    probe_error("the state calls");
}

static void values(void)
{
    printf("-- values\n");
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    returned("the cleared buffer", 1.0f);

    pattern(0);
    dump("the pattern");
    static const float loads[] = {1.0f, 0.5f, 0.3f, -1.0f, 2.0f, 0.01f, -0.7f};
    for (size_t k = 0; k < sizeof loads / sizeof loads[0]; k++) {
        char what[64];
        pattern(0);
        glAccum(GL_LOAD, loads[k]);
        snprintf(what, sizeof what, "LOAD %g", (double)loads[k]);
        returned(what, 1.0f);
        returned(what, -1.0f);
        returned(what, 3.0f);
    }
    pattern(0);
    glAccum(GL_LOAD, 0.01f);
    returned("LOAD 0.01 (the low bits)", 100.0f);

    pattern(0);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_ACCUM, 1.0f);
    returned("LOAD 1, ACCUM 1 (past 1)", 1.0f);
    returned("LOAD 1, ACCUM 1 (past 1)", -1.0f);
    pattern(0);
    glAccum(GL_LOAD, 0.3f);
    pattern(77);
    glAccum(GL_ACCUM, -0.7f);
    returned("LOAD 0.3, ACCUM -0.7 of another picture", -1.0f);
    returned("LOAD 0.3, ACCUM -0.7 of another picture", 1.0f);
    pattern(0);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_MULT, 0.37f);
    returned("LOAD 1, MULT 0.37", 2.5f);
    glAccum(GL_MULT, -2.0f);
    returned("then MULT -2", -1.0f);
    glAccum(GL_MULT, 3.5f);
    returned("then MULT 3.5 (past -1)", -1.0f);
    pattern(0);
    glAccum(GL_LOAD, 0.25f);
    glAccum(GL_ADD, -0.1f);
    returned("LOAD 0.25, ADD -0.1", -3.0f);
    returned("LOAD 0.25, ADD -0.1", 3.0f);
    glAccum(GL_ADD, 0.9f);
    returned("then ADD 0.9 (past 1 in places)", 1.0f);
    glAccum(GL_ADD, 3.0f);
    returned("then ADD 3", 1.0f);
    glAccum(GL_MULT, 1e12f);
    returned("then MULT 1e12", 1.0f);

    /* Motion blur: five pictures moving, each weighted 0.2. */
    for (int k = 0; k < 5; k++) {
        pattern(9 * k);
        glAccum(k == 0 ? GL_LOAD : GL_ACCUM, 0.2f);
    }
    returned("five pictures at 0.2", 1.0f);

    /* Accumulation clears, RETURN at 1 and -1. */
    static const float clears[] = {0.0f, 0.5f, 1.0f, -0.5f, -1.0f, 0.25f, 0.3f,
                                   1.0f / 255.0f, 0.7f, -0.001f};
    for (size_t k = 0; k < sizeof clears / sizeof clears[0]; k++) {
        char what[64];
        glClearAccum(clears[k], -clears[k], clears[k] * 0.5f, 1.0f - clears[k]);
        glClear(GL_ACCUM_BUFFER_BIT);
        snprintf(what, sizeof what, "glClearAccum(%g, ...)", (double)clears[k]);
        returned(what, 1.0f);
        returned(what, -1.0f);
    }

    /* The scissor box bounds every operation and the clear. */
    pattern(0);
    glAccum(GL_LOAD, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 1, 100, 3);
    glAccum(GL_MULT, 0.5f);
    glScissor(50, 0, 120, 5);
    glAccum(GL_ADD, -0.25f);
    glScissor(200, 2, 40, 4);
    glClearAccum(-0.5f, 0.5f, 0.25f, 0.75f);
    glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glScissor(0, 0, 128, 3);
    pattern(30);
    glAccum(GL_ACCUM, 0.5f);
    glScissor(5, 1, 240, 4);
    clear_color(0.0f);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
    dump("scissored MULT, ADD, clear, ACCUM and RETURN");
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 256, 6);
    glDisable(GL_SCISSOR_TEST);
    returned("the same buffer unscissored", -1.0f);

    /* RETURN through the colour mask, to draw buffer GL_NONE; LOAD from read buffer
     * GL_NONE. */
    pattern(0);
    glAccum(GL_LOAD, 1.0f);
    clear_color(1.0f);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glAccum(GL_RETURN, 0.5f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    dump("RETURN 0.5 through the mask (1, 0, 1, 0)");
    clear_color(0.5f);
    glDrawBuffer(GL_NONE);
    glAccum(GL_RETURN, 1.0f);
    glDrawBuffer(GL_FRONT);
    dump("RETURN to draw buffer GL_NONE");
    glReadBuffer(GL_NONE);
    pattern(100);
    glAccum(GL_LOAD, 1.0f);
    glReadBuffer(GL_FRONT);
    returned("LOAD from read buffer GL_NONE", 1.0f);

    /* A list holding glAccum, called twice; operations split over frame ends. */
    glNewList(3, GL_COMPILE);
    glAccum(GL_ACCUM, 0.25f);
    glEndList();
    pattern(0);
    glAccum(GL_LOAD, 0.25f);
    glCallList(3);
    glCallList(3);
    returned("LOAD 0.25 and a list of ACCUM 0.25 called twice", 1.0f);
    pattern(0);
    glAccum(GL_LOAD, 0.5f);
    glFinish();
    pattern(40);
    glFinish();
    glAccum(GL_ACCUM, 0.5f);
    glFlush();
    clear_color(0.0f);
    glFinish();
    glAccum(GL_RETURN, 1.0f);
    glFinish();
    dump("LOAD and ACCUM 0.5 and RETURN, each in a frame of its own");
    probe_error("the value sequences");
}

static void without_buffer(void)
{
    printf("-- a context without an accumulation buffer\n");
    OSMesaContext ctx = probe_context(4, 4);
    bits();
    glAccum(GL_LOAD, 1.0f);
    probe_error("glAccum(GL_LOAD)");
    glAccum(GL_RETURN, 1.0f);
    probe_error("glAccum(GL_RETURN)");
    glAccum(BAD_ENUM, 1.0f);
    probe_error("glAccum(bad op)");
    glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    probe_error("glClear(GL_ACCUM_BUFFER_BIT)");
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    probe_error("glClearAccum");
    query("GL_ACCUM_CLEAR_VALUE", GL_ACCUM_CLEAR_VALUE, 1);
    glNewList(1, GL_COMPILE);
    glAccum(GL_LOAD, 1.0f);
    glEndList();
    probe_error("compiling glAccum");
    glCallList(1);
    probe_error("calling it");
    glFinish();
    probe_done(ctx);
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 16, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    errors();
    values();
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    without_buffer();
    return 0;
}
