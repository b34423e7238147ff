/* Probe: the stencil buffer's state, errors and values (GL 1.1 sections 4.1.4, 4.2.2,
 * 4.2.3, 4.3.2, 6.1): every query of the stencil state at its initial value and after
 * changes (glGetIntegerv, glGetFloatv, glGetBooleanv), the errors of glStencilFunc and
 * glStencilOp and of all four calls between glBegin and glEnd, their compilation into
 * display lists, glPushAttrib with GL_STENCIL_BUFFER_BIT and GL_ENABLE_BIT, and
 * glReadPixels(GL_STENCIL_INDEX) of a buffer made by clears (scissored, masked) and by
 * drawing with each operation, in every type with several pack settings. The values
 * read are printed, so Mesa's stencil buffer is the reference for PGL's. */
#include <stdio.h>
#include <string.h>

#include "probe.h"

enum { W = 16, H = 8 };

static void query(const char *name, GLenum pname)
{
    GLint i = 0;
    GLfloat f = 0.0f;
    GLboolean b = GL_FALSE;
    glGetIntegerv(pname, &i);
    glGetFloatv(pname, &f);
    glGetBooleanv(pname, &b);
    printf("%s = %d (float %g, boolean %d)\n", name, (int)i, (double)f, (int)b);
}

static void state(const char *when)
{
    printf("-- state %s\n", when);
    printf("glIsEnabled(GL_STENCIL_TEST) = %d\n", (int)glIsEnabled(GL_STENCIL_TEST));
    query("GL_STENCIL_FUNC", GL_STENCIL_FUNC);
    query("GL_STENCIL_REF", GL_STENCIL_REF);
    query("GL_STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK);
    query("GL_STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK);
    query("GL_STENCIL_FAIL", GL_STENCIL_FAIL);
    query("GL_STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL);
    query("GL_STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS);
    query("GL_STENCIL_CLEAR_VALUE", GL_STENCIL_CLEAR_VALUE);
    query("GL_STENCIL_TEST", GL_STENCIL_TEST);
    probe_error("the queries");
}

static void rect(int x0, int y0, int x1, int y1)
{
    glRecti(x0, y0, x1, y1);
}

/* The whole buffer as GL_UNSIGNED_BYTE, a row a line, top row first. */
static void dump(const char *what)
{
    GLubyte s[W * H];
    memset(s, 0xEE, sizeof s);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    probe_error(what);
    for (int y = H - 1; y >= 0; y--) {
        for (int x = 0; x < W; x++)
            printf(" %02x", s[y * W + x]);
        printf("\n");
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

/* A region in type with the current pack settings, printed as bytes. */
static void read_bytes(const char *what, int x, int y, int w, int h, GLenum type, size_t n)
{
    unsigned char out[512];
    memset(out, 0xCD, sizeof out);
    glReadPixels(x, y, w, h, GL_STENCIL_INDEX, type, out);
    probe_error(what);
    for (size_t i = 0; i < n && i < sizeof out; i++)
        printf("%s%02x", i % 32 == 0 ? (i ? "\n " : " ") : " ", out[i]);
    printf("\n");
}

static void errors(void)
{
    printf("-- errors\n");
    glStencilFunc(BAD_ENUM, 1, 1);
    probe_error("glStencilFunc(bad func)");
    glStencilFunc(GL_NEVER - 1, 1, 1);
    probe_error("glStencilFunc(GL_NEVER - 1)");
    glStencilFunc(GL_ALWAYS + 1, 1, 1);
    probe_error("glStencilFunc(GL_ALWAYS + 1)");
    glStencilOp(BAD_ENUM, GL_KEEP, GL_KEEP);
    probe_error("glStencilOp(bad, KEEP, KEEP)");
    glStencilOp(GL_KEEP, BAD_ENUM, GL_KEEP);
    probe_error("glStencilOp(KEEP, bad, KEEP)");
    glStencilOp(GL_KEEP, GL_KEEP, BAD_ENUM);
    probe_error("glStencilOp(KEEP, KEEP, bad)");
    glStencilOp(GL_KEEP, GL_KEEP, GL_NEVER);
    probe_error("glStencilOp(KEEP, KEEP, GL_NEVER)");
    glBegin(GL_POINTS);
    glStencilFunc(GL_LESS, 1, 1);
    glEnd();
    probe_error("glStencilFunc between glBegin and glEnd");
    glBegin(GL_POINTS);
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
    glEnd();
    probe_error("glStencilOp between glBegin and glEnd");
    glBegin(GL_POINTS);
    glStencilMask(3);
    glEnd();
    probe_error("glStencilMask between glBegin and glEnd");
    glBegin(GL_POINTS);
    glClearStencil(3);
    glEnd();
    probe_error("glClearStencil between glBegin and glEnd");
    glBegin(GL_POINTS);
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, NULL);
    glEnd();
    probe_error("glReadPixels(GL_STENCIL_INDEX) between glBegin and glEnd");
    GLubyte one = 0;
    glReadPixels(0, 0, -1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &one);
    probe_error("glReadPixels(GL_STENCIL_INDEX, width -1)");
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, BAD_ENUM, &one);
    probe_error("glReadPixels(GL_STENCIL_INDEX, bad type)");
    state("after the errors (unchanged)");
}

static void values(void)
{
    printf("-- set values\n");
    glStencilFunc(GL_GEQUAL, 300, 0x1FFu);
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
    glStencilMask(0xFFFFFF0Fu);
    glClearStencil(0x1234);
    glEnable(GL_STENCIL_TEST);
    state("after setting (ref 300, masks 0x1ff and 0xffffff0f, clear 0x1234)");
    glStencilFunc(GL_LESS, -5, 0x80000000u);
    query("GL_STENCIL_REF after ref -5", GL_STENCIL_REF);
    query("GL_STENCIL_VALUE_MASK after 0x80000000", GL_STENCIL_VALUE_MASK);
    for (GLenum op = GL_KEEP; op != 0; op = 0) {
        static const GLenum ops[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT};
        for (int k = 0; k < 6; k++) {
            glStencilOp(ops[k], ops[(k + 1) % 6], ops[(k + 2) % 6]);
            GLint f = 0, zf = 0, zp = 0;
            glGetIntegerv(GL_STENCIL_FAIL, &f);
            glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &zf);
            glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &zp);
            printf("glStencilOp(%#x, %#x, %#x) -> %#x %#x %#x\n", ops[k], ops[(k + 1) % 6],
                   ops[(k + 2) % 6], (unsigned)f, (unsigned)zf, (unsigned)zp);
        }
    }
    probe_error("every operation in every slot");
    for (GLenum f = GL_NEVER; f <= GL_ALWAYS; f++) {
        glStencilFunc(f, 7, 0xF0);
        GLint v = 0;
        glGetIntegerv(GL_STENCIL_FUNC, &v);
        printf("glStencilFunc(%#x) -> %#x\n", f, (unsigned)v);
    }
    probe_error("every function");
}

static void lists_and_attrib(void)
{
    printf("-- display lists\n");
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, ~0u);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(~0u);
    glClearStencil(0);
    GLuint list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glStencilFunc(GL_NOTEQUAL, 9, 0x3C);
    glStencilOp(GL_REPLACE, GL_INVERT, GL_DECR);
    glStencilMask(0x77);
    glClearStencil(42);
    glEnable(GL_STENCIL_TEST);
    glEndList();
    probe_error("compiling the stencil calls");
    state("after GL_COMPILE (unchanged)");
    glCallList(list);
    state("after calling the list");
    BAD_CALL(list + 1, "glStencilFunc(bad)", glStencilFunc(BAD_ENUM, 0, 0));
    BAD_CALL(list + 1, "glStencilOp(bad zpass)", glStencilOp(GL_KEEP, GL_KEEP, BAD_ENUM));
    glDeleteLists(list, 2);

    printf("-- attribute stacks\n");
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_GREATER, 200, 0x0F);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    glStencilMask(0x01);
    glClearStencil(5);
    glDisable(GL_STENCIL_TEST);
    glPopAttrib();
    state("after glPopAttrib(GL_STENCIL_BUFFER_BIT) (the list's values)");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_LEQUAL, 1, 1);
    glPopAttrib();
    state("after glPopAttrib(GL_ENABLE_BIT) (the test back on, the function kept)");
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glStencilMask(0x12);
    glPopAttrib();
    query("GL_STENCIL_WRITEMASK after popping other groups", GL_STENCIL_WRITEMASK);
    probe_error("the stacks");
}

/* A buffer to read: clears, then drawing with each operation on each outcome. */
static void draw(void)
{
    printf("-- the buffer\n");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_STENCIL_TEST);
    glStencilMask(~0u);
    glClearStencil(0x15A); /* the low 8 bits, 0x5a */
    glClear(GL_STENCIL_BUFFER_BIT);
    dump("after glClear(0x15a)");
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 1, 5, 3);
    glStencilMask(0xF0);
    glClearStencil(0xC3);
    glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(~0u);
    dump("after a scissored clear of 0xc3 through mask 0xf0");

    glEnable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    static const GLenum ops[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT};
    /* Row y = 4 + k / 2 ... : columns 0..5 take operation k on a stencil failure
     * (GL_NEVER), columns 6..10 on a depth failure (z 0.8 behind 0.5), 11..15 on a pass. */
    for (int k = 0; k < 6; k++) {
        const int y = 4 + (k % 4);
        glStencilFunc(GL_NEVER, 0x33, 0xFF);
        glStencilOp(ops[k], GL_KEEP, GL_KEEP);
        glRecti(k, y, k + 1, y + 1);
        glStencilFunc(GL_ALWAYS, 0x33, 0xFF);
        glStencilOp(GL_KEEP, ops[k], GL_KEEP);
        glPushMatrix();
        glTranslatef(0.0f, 0.0f, -0.6f); /* window z 0.8 */
        glRecti(6 + k % 5, y, 7 + k % 5, y + 1);
        glPopMatrix();
        glStencilOp(GL_KEEP, GL_KEEP, ops[k]);
        glPushMatrix();
        glTranslatef(0.0f, 0.0f, 0.6f); /* window z 0.2, in front of 0.5 */
        glRecti(11 + k % 5, y - 4, 12 + k % 5, y - 3);
        glPopMatrix();
    }
    /* INCR saturates at 255 and DECR at 0; the write mask 0x0f keeps the high bits. */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glDisable(GL_DEPTH_TEST);
    glStencilMask(~0u);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 0xFE, 0xFF);
    rect(0, 0, 2, 1);
    glStencilFunc(GL_ALWAYS, 0x01, 0xFF);
    rect(2, 0, 4, 1);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    for (int i = 0; i < 3; i++)
        rect(0, 0, 2, 1);
    glStencilOp(GL_DECR, GL_DECR, GL_DECR);
    for (int i = 0; i < 3; i++)
        rect(2, 0, 4, 1);
    glStencilMask(0x0F);
    glStencilOp(GL_INVERT, GL_INVERT, GL_INVERT);
    rect(4, 0, 6, 1);
    glStencilMask(~0u);
    /* The comparison through the value mask: pass where (0x0a & 0x0f) < (s & 0x0f). */
    glStencilFunc(GL_LESS, 0x0A, 0x0F);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    rect(0, 7, 16, 8);
    glDisable(GL_STENCIL_TEST);
    dump("after drawing with every operation");
}

static void read_types(void)
{
    printf("-- glReadPixels(GL_STENCIL_INDEX) types and packing\n");
    static const struct { GLenum type; const char *name; int size; } types[] = {
        {GL_UNSIGNED_BYTE, "GL_UNSIGNED_BYTE", 1}, {GL_BYTE, "GL_BYTE", 1},
        {GL_UNSIGNED_SHORT, "GL_UNSIGNED_SHORT", 2}, {GL_SHORT, "GL_SHORT", 2},
        {GL_UNSIGNED_INT, "GL_UNSIGNED_INT", 4}, {GL_INT, "GL_INT", 4},
        {GL_FLOAT, "GL_FLOAT", 4},
    };
    for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
        char what[96];
        snprintf(what, sizeof what, "a 5x2 region at (1, 3) as %s", types[t].name);
        read_bytes(what, 1, 3, 5, 2, types[t].type, (size_t)(5 * 2 * types[t].size + 8));
        glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
        snprintf(what, sizeof what, "the same with GL_PACK_SWAP_BYTES");
        read_bytes(what, 1, 3, 5, 2, types[t].type, (size_t)(5 * 2 * types[t].size + 8));
        glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    read_bytes("3x3 at (13, 5), partly outside, GL_UNSIGNED_BYTE, alignment 8, row 7, skips 1",
               13, 5, 3, 3, GL_UNSIGNED_BYTE, 40);
    read_bytes("the same as GL_SHORT", 13, 5, 3, 3, GL_SHORT, 80);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    read_bytes("(-2, -1) 4x3, partly outside, GL_UNSIGNED_BYTE", -2, -1, 4, 3, GL_UNSIGNED_BYTE,
               16);
    /* GL_BITMAP is GL 1.1's too, but Mesa 22 cannot read stencil as it (it reports an
     * unsupported format and goes on writing): api.differences holds PGL's. */
}

int main(void)
{
    static unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        printf("no context\n");
        return 1;
    }
    query("GL_STENCIL_BITS", GL_STENCIL_BITS);
    state("initial");
    errors();
    values();
    lists_and_attrib();
    draw();
    read_types();
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);

    /* Without a stencil buffer: reading it is GL_INVALID_OPERATION, clearing it and the
     * state calls are not errors, and the test passes every fragment (4.1.4). */
    printf("-- a context without stencil\n");
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        printf("no context\n");
        return 1;
    }
    query("GL_STENCIL_BITS", GL_STENCIL_BITS);
    GLubyte s = 0;
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    probe_error("glReadPixels(GL_STENCIL_INDEX)");
    glClearStencil(3);
    glClear(GL_STENCIL_BUFFER_BIT);
    probe_error("glClear(GL_STENCIL_BUFFER_BIT)");
    glStencilFunc(GL_NEVER, 300, 1);
    query("GL_STENCIL_REF after 300 (clamped to no bits)", GL_STENCIL_REF);
    glEnable(GL_STENCIL_TEST);
    probe_error("glEnable(GL_STENCIL_TEST)");
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glRecti(0, 0, 4, 4);
    GLubyte px[4] = {0, 0, 0, 0};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("a rect under GL_NEVER without a stencil buffer: %d %d %d %d\n", px[0], px[1], px[2],
           px[3]);
    probe_error("drawing");
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}
