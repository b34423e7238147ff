/* Probe: the colour operations' entry points and queries (GL 1.1 sections 4.1.3, 4.1.6,
 * 4.1.7, 4.2.1, 4.3.2) and the colour-index calls of an RGBA context, as Mesa answers
 * them: glAlphaFunc, glBlendFunc, glLogicOp, glDrawBuffer, glReadBuffer, glIndex*,
 * glIndexMask, glClearIndex, glIndexPointer; their errors (bad enums, inside
 * glBegin/glEnd, compiled into lists: no error at compile, the error at each call),
 * initial values, glGet in every type, glIsEnabled, and glPushAttrib's groups
 * (GL_COLOR_BUFFER_BIT, GL_ENABLE_BIT, GL_CURRENT_BIT, GL_PIXEL_MODE_BIT).
 *
 * Not probed here, where PGL follows the specification and Mesa 22 does not
 * (docs/differences.md, conformance/api/differences.c): the blend factors Mesa accepts
 * beyond GL 1.1's tables (GL_SRC_COLOR as a source factor...), the array state Mesa
 * sets on a glIndexPointer with a negative stride, and glClearIndex replayed from a
 * display list. */
#include <stdio.h>

#include "probe.h"

static void geti(const char *what, GLenum pname)
{
    GLint v[4] = {-7, -7, -7, -7};
    glGetIntegerv(pname, v);
    printf("%s: int 0x%x", what, (unsigned)v[0]);
    probe_error("");
}

static void getall(const char *what, GLenum pname)
{
    GLint i = -7;
    GLfloat f = -7.0f;
    GLdouble d = -7.0;
    GLboolean b = 7;
    glGetIntegerv(pname, &i);
    glGetFloatv(pname, &f);
    glGetDoublev(pname, &d);
    glGetBooleanv(pname, &b);
    printf("%s: int 0x%x float %.6g double %.6g bool %d", what, (unsigned)i, f, d, b);
    probe_error("");
}

static void enabled(const char *what, GLenum cap)
{
    GLboolean b = 7;
    glGetBooleanv(cap, &b);
    printf("%s: glIsEnabled %d glGetBooleanv %d", what, glIsEnabled(cap), b);
    probe_error("");
}

static const GLenum buffers[] = {
    GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_LEFT, GL_FRONT_RIGHT,
    GL_BACK_LEFT, GL_BACK_RIGHT, GL_NONE, GL_AUX0, GL_AUX1, GL_AUX2, GL_AUX3, GL_AUX3 + 1,
    GL_RGBA, BAD_ENUM,
};

int main(void)
{
    OSMesaContext ctx = probe_context(8, 8);
    char what[160];

    /* Initial values (tables 6.15, 6.19, 6.5). */
    getall("GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
    getall("GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF);
    getall("GL_BLEND_SRC", GL_BLEND_SRC);
    getall("GL_BLEND_DST", GL_BLEND_DST);
    getall("GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE);
    getall("GL_DRAW_BUFFER", GL_DRAW_BUFFER);
    getall("GL_READ_BUFFER", GL_READ_BUFFER);
    getall("GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    getall("GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK);
    getall("GL_INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE);
    getall("GL_INDEX_MODE", GL_INDEX_MODE);
    getall("GL_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE);
    getall("GL_INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE);
    enabled("GL_ALPHA_TEST", GL_ALPHA_TEST);
    enabled("GL_BLEND", GL_BLEND);
    enabled("GL_LOGIC_OP", GL_LOGIC_OP);
    enabled("GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP);

    /* glAlphaFunc: every comparison, a bad one, the reference clamped. */
    for (GLenum f = GL_NEVER; f <= GL_ALWAYS; f++) {
        glAlphaFunc(f, 0.25f);
        snprintf(what, sizeof what, "glAlphaFunc(0x%x, 0.25)", (unsigned)f);
        probe_error(what);
        geti("  GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
    }
    glAlphaFunc(GL_NEVER - 1, 0.5f);
    probe_error("glAlphaFunc(GL_NEVER - 1)");
    glAlphaFunc(GL_ALWAYS + 1, 0.5f);
    probe_error("glAlphaFunc(GL_ALWAYS + 1)");
    getall("  GL_ALPHA_TEST_REF unchanged", GL_ALPHA_TEST_REF);
    glAlphaFunc(GL_GREATER, 1.5f);
    getall("glAlphaFunc(ref 1.5): GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF);
    glAlphaFunc(GL_GREATER, -0.5f);
    getall("glAlphaFunc(ref -0.5): GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF);
    glAlphaFunc(GL_GREATER, 0.3f);
    getall("glAlphaFunc(ref 0.3): GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF);

    /* glBlendFunc: every pair of GL 1.1's tables, and bad enums. */
    static const GLenum src[] = {GL_ZERO, GL_ONE, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
                                 GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                 GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE};
    static const GLenum dst[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
                                 GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                 GL_ONE_MINUS_DST_ALPHA};
    for (int i = 0; i < 9; i++)
        for (int j = 0; j < 8; j++) {
            glBlendFunc(src[i], dst[j]);
            GLint s = 0, d = 0;
            glGetIntegerv(GL_BLEND_SRC, &s);
            glGetIntegerv(GL_BLEND_DST, &d);
            printf("glBlendFunc(0x%x, 0x%x): reads 0x%x 0x%x", (unsigned)src[i],
                   (unsigned)dst[j], (unsigned)s, (unsigned)d);
            probe_error("");
        }
    glBlendFunc(BAD_ENUM, GL_ONE);
    probe_error("glBlendFunc(bad, GL_ONE)");
    glBlendFunc(GL_ONE, BAD_ENUM);
    probe_error("glBlendFunc(GL_ONE, bad)");
    glBlendFunc(GL_SRC_ALPHA, GL_RGBA);
    probe_error("glBlendFunc(GL_SRC_ALPHA, GL_RGBA)");
    geti("  GL_BLEND_SRC unchanged", GL_BLEND_SRC);
    geti("  GL_BLEND_DST unchanged", GL_BLEND_DST);

    /* glLogicOp: all sixteen, the tokens around them. */
    for (GLenum op = GL_CLEAR; op <= GL_SET; op++) {
        glLogicOp(op);
        snprintf(what, sizeof what, "glLogicOp(0x%x)", (unsigned)op);
        probe_error(what);
        geti("  GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE);
    }
    glLogicOp(GL_CLEAR - 1);
    probe_error("glLogicOp(GL_CLEAR - 1)");
    glLogicOp(GL_SET + 1);
    probe_error("glLogicOp(GL_SET + 1)");
    glLogicOp(GL_ZERO);
    probe_error("glLogicOp(GL_ZERO)");
    geti("  GL_LOGIC_OP_MODE unchanged", GL_LOGIC_OP_MODE);

    /* The enables: GL_LOGIC_OP is GL_INDEX_LOGIC_OP, apart from GL_COLOR_LOGIC_OP. */
    glEnable(GL_LOGIC_OP);
    probe_error("glEnable(GL_LOGIC_OP)");
    enabled("  GL_LOGIC_OP", GL_LOGIC_OP);
    enabled("  GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP);
    glDisable(GL_LOGIC_OP);
    glEnable(GL_COLOR_LOGIC_OP);
    probe_error("glEnable(GL_COLOR_LOGIC_OP)");
    enabled("  GL_LOGIC_OP", GL_LOGIC_OP);
    enabled("  GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_BLEND);
    enabled("glEnable(GL_ALPHA_TEST): GL_ALPHA_TEST", GL_ALPHA_TEST);
    enabled("glEnable(GL_BLEND): GL_BLEND", GL_BLEND);

    /* glDrawBuffer and glReadBuffer over every buffer name. */
    for (size_t i = 0; i < sizeof buffers / sizeof buffers[0]; i++) {
        glDrawBuffer(buffers[i]);
        snprintf(what, sizeof what, "glDrawBuffer(0x%x)", (unsigned)buffers[i]);
        probe_error(what);
        geti("  GL_DRAW_BUFFER", GL_DRAW_BUFFER);
        glReadBuffer(buffers[i]);
        snprintf(what, sizeof what, "glReadBuffer(0x%x)", (unsigned)buffers[i]);
        probe_error(what);
        geti("  GL_READ_BUFFER", GL_READ_BUFFER);
    }
    GLubyte px[16];
    GLuint depth = 0;
    glReadBuffer(GL_NONE);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    probe_error("glReadPixels(GL_RGBA) with read buffer GL_NONE");
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &depth);
    probe_error("glReadPixels(GL_DEPTH_COMPONENT) with read buffer GL_NONE");
    glReadBuffer(GL_FRONT);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    probe_error("glReadPixels(GL_RGBA) with read buffer GL_FRONT");
    glDrawBuffer(GL_FRONT);

    /* The colour-index calls. */
    glIndexf(3.75f);
    getall("glIndexf(3.75): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    glIndexd(-2.5);
    getall("glIndexd(-2.5): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    glIndexi(-5);
    getall("glIndexi(-5): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    glIndexs(-300);
    getall("glIndexs(-300): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    glIndexub(200);
    getall("glIndexub(200): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    {
        const GLfloat fv = 7.5f;
        const GLdouble dv = 8.25;
        const GLint iv = 9;
        const GLshort sv = 10;
        const GLubyte ubv = 11;
        glIndexfv(&fv);
        getall("glIndexfv(7.5): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
        glIndexdv(&dv);
        getall("glIndexdv(8.25): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
        glIndexiv(&iv);
        getall("glIndexiv(9): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
        glIndexsv(&sv);
        getall("glIndexsv(10): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
        glIndexubv(&ubv);
        getall("glIndexubv(11): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    }
    glBegin(GL_POINTS);
    glIndexf(4.0f);
    glEnd();
    probe_error("glIndexf inside glBegin/glEnd");
    getall("  GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    glIndexMask(0x1234u);
    getall("glIndexMask(0x1234): GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK);
    glClearIndex(2.5f);
    getall("glClearIndex(2.5): GL_INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE);
    glClearIndex(6.0f);
    getall("glClearIndex(6): GL_INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE);
    static const GLenum index_types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                         GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, BAD_ENUM};
    for (size_t i = 0; i < sizeof index_types / sizeof index_types[0]; i++) {
        glIndexPointer(index_types[i], 12, (const GLvoid *)(size_t)(16 * (i + 1)));
        snprintf(what, sizeof what, "glIndexPointer(0x%x, 12)", (unsigned)index_types[i]);
        probe_error(what);
        geti("  GL_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE);
    }
    geti("  GL_INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE);
    {
        GLvoid *p = NULL;
        glGetPointerv(GL_INDEX_ARRAY_POINTER, &p);
        printf("GL_INDEX_ARRAY_POINTER: %lu", (unsigned long)(size_t)p);
        probe_error("");
    }
    /* The error only: Mesa 22 also sets the array state (docs/differences.md). */
    glIndexPointer(GL_INT, -1, NULL);
    probe_error("glIndexPointer(GL_INT, -1)");
    glIndexPointer(GL_DOUBLE, 12, NULL);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glIndexPointer(GL_SHORT, 4, NULL);
    glPopClientAttrib();
    geti("glPopClientAttrib: GL_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE);

    /* Inside glBegin/glEnd. */
    glBegin(GL_POINTS);
    glAlphaFunc(GL_LESS, 0.5f);
    glEnd();
    probe_error("glAlphaFunc inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnd();
    probe_error("glBlendFunc inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glLogicOp(GL_XOR);
    glEnd();
    probe_error("glLogicOp inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glDrawBuffer(GL_FRONT);
    glEnd();
    probe_error("glDrawBuffer inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glReadBuffer(GL_FRONT);
    glEnd();
    probe_error("glReadBuffer inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glIndexMask(1);
    glEnd();
    probe_error("glIndexMask inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glClearIndex(1.0f);
    glEnd();
    probe_error("glClearIndex inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glIndexPointer(GL_FLOAT, 0, NULL);
    glEnd();
    probe_error("glIndexPointer inside glBegin/glEnd");
    geti("  GL_BLEND_SRC", GL_BLEND_SRC);
    geti("  GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE);

    /* Display lists: good calls take effect when the list runs, bad ones raise their
     * error there. */
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glBlendFunc(GL_ONE, GL_ZERO);
    glLogicOp(GL_COPY);
    glNewList(1, GL_COMPILE);
    glAlphaFunc(GL_LEQUAL, 0.75f);
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE_MINUS_DST_ALPHA);
    glLogicOp(GL_NAND);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_BACK);
    glIndexf(12.0f);
    glIndexMask(0xf0u);
    glEnable(GL_COLOR_LOGIC_OP);
    glEndList();
    probe_error("compiling the good calls");
    geti("  GL_ALPHA_TEST_FUNC before the call", GL_ALPHA_TEST_FUNC);
    geti("  GL_DRAW_BUFFER before the call", GL_DRAW_BUFFER);
    glCallList(1);
    probe_error("calling them");
    getall("  GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
    getall("  GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF);
    geti("  GL_BLEND_SRC", GL_BLEND_SRC);
    geti("  GL_BLEND_DST", GL_BLEND_DST);
    geti("  GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE);
    geti("  GL_DRAW_BUFFER", GL_DRAW_BUFFER);
    geti("  GL_READ_BUFFER", GL_READ_BUFFER);
    getall("  GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    geti("  GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK);
    enabled("  GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP);
    /* glClearIndex compiled: Mesa 22 replays its float's bits as the integer
     * (docs/differences.md); the error rule alone here. */
    glBegin(GL_POINTS);
    glCallList(1);
    glEnd();
    probe_error("calling the list between glBegin and glEnd");
    BAD_CALL(2, "glAlphaFunc(bad)", glAlphaFunc(BAD_ENUM, 0.5f));
    BAD_CALL(3, "glBlendFunc(bad)", glBlendFunc(GL_ONE, BAD_ENUM));
    BAD_CALL(4, "glLogicOp(bad)", glLogicOp(BAD_ENUM));
    BAD_CALL(5, "glDrawBuffer(GL_AUX0)", glDrawBuffer(GL_AUX0));
    BAD_CALL(6, "glDrawBuffer(bad)", glDrawBuffer(BAD_ENUM));
    BAD_CALL(7, "glReadBuffer(GL_RIGHT)", glReadBuffer(GL_RIGHT));
    BAD_CALL(8, "glReadBuffer(bad)", glReadBuffer(BAD_ENUM));
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);

    /* The attribute groups. */
    glAlphaFunc(GL_GREATER, 0.5f);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glLogicOp(GL_XOR);
    glIndexMask(0xffu);
    glClearIndex(4.0f);
    glIndexf(5.0f);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glAlphaFunc(GL_LESS, 0.25f);
    glBlendFunc(GL_ZERO, GL_ONE);
    glLogicOp(GL_OR);
    glDrawBuffer(GL_NONE);
    glIndexMask(1u);
    glClearIndex(9.0f);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_LOGIC_OP);
    glPopAttrib();
    probe_error("glPopAttrib(GL_COLOR_BUFFER_BIT)");
    geti("  GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
    getall("  GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF);
    geti("  GL_BLEND_SRC", GL_BLEND_SRC);
    geti("  GL_BLEND_DST", GL_BLEND_DST);
    geti("  GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE);
    geti("  GL_DRAW_BUFFER", GL_DRAW_BUFFER);
    geti("  GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK);
    getall("  GL_INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE);
    enabled("  GL_ALPHA_TEST", GL_ALPHA_TEST);
    enabled("  GL_BLEND", GL_BLEND);
    enabled("  GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP);
    enabled("  GL_LOGIC_OP", GL_LOGIC_OP);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_LOGIC_OP);
    glAlphaFunc(GL_EQUAL, 1.0f);
    glPopAttrib();
    probe_error("glPopAttrib(GL_ENABLE_BIT)");
    enabled("  GL_ALPHA_TEST", GL_ALPHA_TEST);
    enabled("  GL_BLEND", GL_BLEND);
    enabled("  GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP);
    enabled("  GL_LOGIC_OP", GL_LOGIC_OP);
    geti("  GL_ALPHA_TEST_FUNC (not in the group)", GL_ALPHA_TEST_FUNC);
    glPushAttrib(GL_CURRENT_BIT);
    glIndexf(6.0f);
    glPopAttrib();
    getall("glPopAttrib(GL_CURRENT_BIT): GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glReadBuffer(GL_NONE);
    glPopAttrib();
    geti("glPopAttrib(GL_PIXEL_MODE_BIT): GL_READ_BUFFER", GL_READ_BUFFER);
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glBlendFunc(GL_ONE, GL_ONE);
    glPopAttrib();
    geti("glPopAttrib(GL_DEPTH_BUFFER_BIT): GL_BLEND_SRC", GL_BLEND_SRC);
    probe_done(ctx);
    return 0;
}
