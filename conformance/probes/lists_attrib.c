/* Probe: error rules and queries of display lists, attribute stacks and vertex arrays
 * (GL 1.1 sections 5.4, 6.1.12, 2.8).
 *
 * Lists: glEndList without glNewList, glNewList inside glNewList, name 0, a bad mode;
 * the calls executed at once while compiling (glGenLists, glIsList, glGet*, glGetError,
 * client state) and a compiled call whose error is generated when the list runs;
 * glGenLists and glDeleteLists with negative ranges, glCallLists with a negative count
 * or a bad type; a list calling itself stops at the nesting limit.
 * Stacks: overflow at the maximum depth, underflow when empty, for both stacks.
 * Arrays: bad sizes, types and strides, bad client states, draw calls with a negative
 * count, a bad mode or index type, a bad interleaved format, glGetPointerv, and the
 * initial state of table 6.6. */
#include <stdio.h>

#include "probe.h"

static void attrib_stacks(void)
{
    GLint max = 0, depth = -1;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
    printf("GL_MAX_ATTRIB_STACK_DEPTH >= 16: %s\n", max >= 16 ? "yes" : "no");
    glPopAttrib();
    probe_error("glPopAttrib on an empty stack");
    for (int i = 0; i < max; i++)
        glPushAttrib(GL_ALL_ATTRIB_BITS);
    probe_error("glPushAttrib up to the maximum");
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    printf("GL_ATTRIB_STACK_DEPTH at the maximum: %s\n", depth == max ? "yes" : "no");
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    probe_error("one glPushAttrib more");
    for (int i = 0; i < max; i++)
        glPopAttrib();
    probe_error("glPopAttrib back to empty");
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    probe_int("GL_ATTRIB_STACK_DEPTH", depth);

    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
    printf("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH >= 16: %s\n", max >= 16 ? "yes" : "no");
    glPopClientAttrib();
    probe_error("glPopClientAttrib on an empty stack");
    for (int i = 0; i < max; i++)
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    probe_error("glPushClientAttrib past the maximum");
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    printf("GL_CLIENT_ATTRIB_STACK_DEPTH at the maximum: %s\n", depth == max ? "yes" : "no");
    for (int i = 0; i < max; i++)
        glPopClientAttrib();
    probe_error("glPopClientAttrib back to empty");

    /* What a pop restores, read back. */
    glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_TRANSFORM_BIT);
    glDepthFunc(GL_GREATER);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glEnable(GL_CLIP_PLANE2);
    glPointSize(5.0f);
    glPopAttrib();
    GLint v;
    glGetIntegerv(GL_DEPTH_FUNC, &v);
    printf("depth func restored: %s\n", v == GL_LESS ? "yes" : "no");
    printf("depth test restored: %s\n", glIsEnabled(GL_DEPTH_TEST) ? "no" : "yes");
    glGetIntegerv(GL_MATRIX_MODE, &v);
    printf("matrix mode restored: %s\n", v == GL_MODELVIEW ? "yes" : "no");
    printf("clip plane 2 restored: %s\n", glIsEnabled(GL_CLIP_PLANE2) ? "no" : "yes");
    GLfloat size;
    glGetFloatv(GL_POINT_SIZE, &size);
    printf("point size not restored (not pushed): %s\n", size == 5.0f ? "yes" : "no");
    glPointSize(1.0f);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_CULL_FACE);
    glEnable(GL_SCISSOR_TEST);
    glCullFace(GL_FRONT);
    glPopAttrib();
    glGetIntegerv(GL_CULL_FACE_MODE, &v);
    printf("GL_ENABLE_BIT: cull and scissor off again: %s, cull mode kept: %s\n",
           !glIsEnabled(GL_CULL_FACE) && !glIsEnabled(GL_SCISSOR_TEST) ? "yes" : "no",
           v == GL_FRONT ? "yes" : "no");
    glCullFace(GL_BACK);
    glBegin(GL_POINTS);
    glPushAttrib(GL_CURRENT_BIT);
    glEnd();
    probe_error("glPushAttrib inside glBegin/glEnd");
    probe_error("final attribute stacks");
}

static void lists(void)
{
    GLint v;
    glEndList();
    probe_error("glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    probe_error("glNewList(0)");
    glNewList(1, GL_RENDER);
    probe_error("glNewList with a bad mode");
    glGetIntegerv(GL_MAX_LIST_NESTING, &v);
    printf("GL_MAX_LIST_NESTING >= 64: %s\n", v >= 64 ? "yes" : "no");

    GLuint base = glGenLists(3);
    printf("glGenLists(3) nonzero: %s\n", base ? "yes" : "no");
    printf("glIsList(base + 2) after glGenLists: %s\n", glIsList(base + 2) ? "yes" : "no");
    glNewList(base, GL_COMPILE);
    probe_error("glNewList(base, GL_COMPILE)");
    glGetIntegerv(GL_LIST_INDEX, &v);
    printf("GL_LIST_INDEX is base: %s\n", (GLuint)v == base ? "yes" : "no");
    glGetIntegerv(GL_LIST_MODE, &v);
    printf("GL_LIST_MODE is GL_COMPILE: %s\n", v == GL_COMPILE ? "yes" : "no");
    glNewList(base + 1, GL_COMPILE);
    probe_error("glNewList inside glNewList");
    glEnable(0x7777);           /* compiled: no error now */
    glTranslatef(1.0f, 0.0f, 0.0f);
    probe_error("compiled glEnable(bad) and glTranslatef");
    GLuint more = glGenLists(1); /* executed now */
    printf("glGenLists while compiling works: %s\n", more ? "yes" : "no");
    glEnableClientState(GL_VERTEX_ARRAY); /* client state: executed now */
    printf("glEnableClientState while compiling took effect: %s\n",
           glIsEnabled(GL_VERTEX_ARRAY) ? "yes" : "no");
    glDisableClientState(GL_VERTEX_ARRAY);
    glEndList();
    probe_error("glEndList");
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("the compiled glTranslatef did not execute: %s\n", m[12] == 0.0f ? "yes" : "no");
    glGetIntegerv(GL_LIST_INDEX, &v);
    probe_int("GL_LIST_INDEX after glEndList", v);
    glCallList(base);
    probe_error("calling the list: its glEnable(bad) errs now");
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("the list's glTranslatef executed: %s\n", m[12] == 1.0f ? "yes" : "no");
    glLoadIdentity();

    /* A list that calls itself stops at the nesting limit, each level translating. */
    glNewList(base + 1, GL_COMPILE);
    glTranslatef(0.0f, 1.0f, 0.0f);
    glCallList(base + 1);
    glEndList();
    glCallList(base + 1);
    probe_error("a list calling itself");
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    glGetIntegerv(GL_MAX_LIST_NESTING, &v);
    printf("it ran GL_MAX_LIST_NESTING levels: %s\n", m[13] == (GLfloat)v ? "yes" : "no");
    glLoadIdentity();

    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glGetIntegerv(GL_LIST_MODE, &v);
    printf("GL_LIST_MODE is GL_COMPILE_AND_EXECUTE: %s\n", v == GL_COMPILE_AND_EXECUTE ? "yes" : "no");
    glTranslatef(2.0f, 0.0f, 0.0f);
    glEndList();
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("GL_COMPILE_AND_EXECUTE executed: %s\n", m[12] == 2.0f ? "yes" : "no");
    glLoadIdentity();

    printf("glGenLists(0) = %u\n", glGenLists(0));
    probe_error("glGenLists(0)");
    printf("glGenLists(-1) = %u\n", glGenLists(-1));
    probe_error("glGenLists(-1)");
    glDeleteLists(base, -1);
    probe_error("glDeleteLists with a negative range");
    glDeleteLists(base, 0);
    printf("glDeleteLists(base, 0) keeps it: %s\n", glIsList(base) ? "yes" : "no");
    GLubyte names[2] = {0, 1};
    glCallLists(-1, GL_UNSIGNED_BYTE, names);
    probe_error("glCallLists with a negative count");
    glCallLists(2, GL_DOUBLE, names);
    probe_error("glCallLists with GL_DOUBLE");
    glListBase(base);
    glGetIntegerv(GL_LIST_BASE, &v);
    printf("GL_LIST_BASE set: %s\n", (GLuint)v == base ? "yes" : "no");
    glListBase(0);
    glDeleteLists(base, 3);
    glDeleteLists(more, 1);
    printf("glIsList after glDeleteLists: %s\n", glIsList(base) || glIsList(base + 2) ? "yes" : "no");
    glCallList(base);
    probe_error("calling a deleted list");
    glBegin(GL_POINTS);
    glNewList(5, GL_COMPILE);
    glEnd();
    probe_error("glNewList inside glBegin/glEnd");
    probe_error("final lists");
}

static void arrays(void)
{
    GLint v;
    GLvoid *p = (GLvoid *)&v;
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
    probe_int("initial GL_VERTEX_ARRAY_SIZE", v);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &v);
    probe_int("initial GL_COLOR_ARRAY_SIZE", v);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &v);
    probe_int("initial GL_TEXTURE_COORD_ARRAY_SIZE", v);
    glGetIntegerv(GL_NORMAL_ARRAY_TYPE, &v);
    printf("initial GL_NORMAL_ARRAY_TYPE is GL_FLOAT: %s\n", v == GL_FLOAT ? "yes" : "no");
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
    probe_int("initial GL_VERTEX_ARRAY_STRIDE", v);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("initial GL_VERTEX_ARRAY_POINTER is NULL: %s\n", p == NULL ? "yes" : "no");
    printf("GL_VERTEX_ARRAY initially enabled: %s\n", glIsEnabled(GL_VERTEX_ARRAY) ? "yes" : "no");

    static GLfloat data[64];
    glVertexPointer(1, GL_FLOAT, 0, data);
    probe_error("glVertexPointer size 1");
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, data);
    probe_error("glVertexPointer GL_UNSIGNED_BYTE");
    glVertexPointer(3, GL_FLOAT, -4, data);
    probe_error("glVertexPointer stride -4");
    glColorPointer(2, GL_FLOAT, 0, data);
    probe_error("glColorPointer size 2");
    glNormalPointer(GL_UNSIGNED_SHORT, 0, data);
    probe_error("glNormalPointer GL_UNSIGNED_SHORT");
    glTexCoordPointer(5, GL_FLOAT, 0, data);
    probe_error("glTexCoordPointer size 5");
    glTexCoordPointer(2, GL_BYTE, 0, data);
    probe_error("glTexCoordPointer GL_BYTE");
    glEdgeFlagPointer(-1, data);
    probe_error("glEdgeFlagPointer stride -1");
    glVertexPointer(3, GL_SHORT, 12, data);
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &v);
    printf("GL_VERTEX_ARRAY_TYPE is GL_SHORT: %s\n", v == GL_SHORT ? "yes" : "no");
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
    probe_int("GL_VERTEX_ARRAY_STRIDE", v);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("GL_VERTEX_ARRAY_POINTER is the array: %s\n", p == (GLvoid *)data ? "yes" : "no");
    glGetPointerv(GL_VERTEX_ARRAY_SIZE, &p);
    probe_error("glGetPointerv(GL_VERTEX_ARRAY_SIZE)");
    glEnableClientState(GL_DEPTH_TEST);
    probe_error("glEnableClientState(GL_DEPTH_TEST)");
    glEnableClientState(GL_COLOR_ARRAY);
    printf("GL_COLOR_ARRAY enabled: %s\n", glIsEnabled(GL_COLOR_ARRAY) ? "yes" : "no");
    glDisableClientState(GL_COLOR_ARRAY);

    glVertexPointer(2, GL_FLOAT, 0, data);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    probe_error("glDrawArrays count -1");
    glDrawArrays(0x7777, 0, 3);
    probe_error("glDrawArrays bad mode");
    GLubyte ix[3] = {0, 1, 2};
    glDrawElements(GL_TRIANGLES, 3, GL_BYTE, ix);
    probe_error("glDrawElements GL_BYTE indices");
    glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_BYTE, ix);
    probe_error("glDrawElements count -3");
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, ix);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    probe_error("valid draws");
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glEnd();
    probe_error("glArrayElement inside glBegin/glEnd");
    glInterleavedArrays(0x7777, 0, data);
    probe_error("glInterleavedArrays bad format");
    glInterleavedArrays(GL_C3F_V3F, -1, data);
    probe_error("glInterleavedArrays stride -1");
    glInterleavedArrays(GL_T2F_C4UB_V3F, 0, data);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
    probe_int("GL_T2F_C4UB_V3F vertex stride", v);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &v);
    printf("its colour type is GL_UNSIGNED_BYTE: %s\n", v == GL_UNSIGNED_BYTE ? "yes" : "no");
    printf("texture coordinate array enabled: %s, normal array enabled: %s\n",
           glIsEnabled(GL_TEXTURE_COORD_ARRAY) ? "yes" : "no",
           glIsEnabled(GL_NORMAL_ARRAY) ? "yes" : "no");
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(4, GL_DOUBLE, 0, data);
    glPopClientAttrib();
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
    printf("glPopClientAttrib restored the array (size 3, enabled): %s\n",
           v == 3 && glIsEnabled(GL_VERTEX_ARRAY) ? "yes" : "no");
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPopClientAttrib();
    glGetIntegerv(GL_PACK_ALIGNMENT, &v);
    probe_int("GL_PACK_ALIGNMENT after glPopClientAttrib", v);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glFinish();
    probe_error("final arrays");
}

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    attrib_stacks();
    lists();
    arrays();
    probe_done(ctx);
    return 0;
}
