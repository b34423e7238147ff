/* Probe: errors of the vertex-array draw calls and of the list names (GL 1.1 sections
 * 2.8 and 5.4) on arguments a hostile program passes.
 *
 * glDrawArrays with a negative first (GL 1.1 says nothing; Mesa 22 gives no error),
 * directly and compiled into a list; glDrawElements with type 0 and other types that
 * are not index types, directly (type 0 must not pass for glDrawArrays); enabled
 * arrays with a NULL pointer drawn from, and the NULL arguments Mesa survives;
 * glIsList on names glGenLists gave but no glNewList compiled, and glGenLists and
 * glDeleteLists around them. The vertex array points into the middle of a buffer, so
 * that a draw the reference did not refuse would still read memory the program owns. */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>

#include "probe.h"

static GLfloat verts[64][2];

static void draw_arrays(GLuint list)
{
    glVertexPointer(2, GL_FLOAT, 0, verts[32]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_POINTS, -1, 1);
    probe_error("glDrawArrays(first -1)");
    glDrawArrays(GL_POINTS, INT_MIN, 1);
    probe_error("glDrawArrays(first INT_MIN)");
    glDrawArrays(GL_POINTS, -1, 0);
    probe_error("glDrawArrays(first -1, count 0)");
    glDrawArrays(GL_POINTS, -1, -1);
    probe_error("glDrawArrays(first -1, count -1)");
    glDrawArrays(BAD_ENUM, -1, 1);
    probe_error("glDrawArrays(bad mode, first -1)");
    glDrawArrays(GL_POINTS, 0, 1);
    probe_error("glDrawArrays(first 0)");
    BAD_CALL(list, "glDrawArrays(first -1)", glDrawArrays(GL_POINTS, -1, 1));
    BAD_CALL(list, "glDrawArrays(first INT_MIN)", glDrawArrays(GL_POINTS, INT_MIN, 1));
    glDisableClientState(GL_VERTEX_ARRAY);
    /* Without the vertex array enabled the error is the same. */
    glDrawArrays(GL_POINTS, -1, 1);
    probe_error("glDrawArrays(first -1) without arrays");
}

/* Compiled into a list, Mesa 22 gives these GL_INVALID_VALUE at execution, PGL
 * GL_INVALID_ENUM (docs/differences.md; robust.hostile_arrays holds PGL's answer). */
static void draw_elements(void)
{
    static const GLuint idx[2] = {0, 1};
    static const GLenum types[] = {0, GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, BAD_ENUM};
    static const char *names[] = {"0", "GL_BYTE", "GL_SHORT", "GL_INT", "GL_FLOAT", "bad"};
    glVertexPointer(2, GL_FLOAT, 0, verts[32]);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (unsigned t = 0; t < sizeof types / sizeof types[0]; t++) {
        char what[96];
        glDrawElements(GL_POINTS, 2, types[t], idx);
        snprintf(what, sizeof what, "glDrawElements(type %s)", names[t]);
        probe_error(what);
        glDrawElements(GL_POINTS, 0, types[t], idx);
        snprintf(what, sizeof what, "glDrawElements(type %s, count 0)", names[t]);
        probe_error(what);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDrawElements(GL_POINTS, 2, 0, idx);
    probe_error("glDrawElements(type 0) without arrays");
}

/* Enabled arrays with a NULL pointer, drawn from directly (compiled, Mesa crashes:
 * robust.hostile_arrays holds PGL's answer), and glInterleavedArrays from NULL: its
 * pointers are the offsets. */
static void null_arrays(void)
{
    static const GLuint idx[3] = {0, 1, 2};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    probe_error("glDrawArrays from a NULL vertex array");
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx);
    probe_error("glDrawElements from a NULL vertex array");
    glVertexPointer(2, GL_FLOAT, 0, verts[32]);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, NULL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    probe_error("glDrawArrays from a NULL colour array");
    glDisableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, NULL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    probe_error("glDrawArrays from a NULL normal array");
    glDisableClientState(GL_NORMAL_ARRAY);
    static const GLenum formats[] = {GL_V3F, GL_C4UB_V3F, GL_T2F_C4F_N3F_V3F};
    for (unsigned f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        glInterleavedArrays(formats[f], 0, NULL);
        probe_error("glInterleavedArrays(NULL)");
        GLvoid *v = NULL;
        glGetPointerv(GL_VERTEX_ARRAY_POINTER, &v);
        printf("its vertex pointer = %lu\n", (unsigned long)(uintptr_t)v);
        /* Mesa reads from the small pointers of the other formats and crashes. */
        if (formats[f] == GL_V3F) {
            glDrawArrays(GL_TRIANGLES, 0, 3);
            probe_error("glDrawArrays from it");
        }
    }
    glInterleavedArrays(GL_V3F, 0, verts);
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* The NULL arguments Mesa survives, directly (the others: robust.null_pointers). */
static void null_arguments(void)
{
    glCallLists(3, GL_UNSIGNED_INT, NULL);
    probe_error("glCallLists(NULL)");
    glLoadMatrixf(NULL);
    probe_error("glLoadMatrixf(NULL)");
    glLoadMatrixd(NULL);
    probe_error("glLoadMatrixd(NULL)");
    glMultMatrixf(NULL);
    probe_error("glMultMatrixf(NULL)");
    glMultMatrixd(NULL);
    probe_error("glMultMatrixd(NULL)");
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("the modelview matrix is still the identity: %s\n",
           m[0] == 1 && m[5] == 1 && m[10] == 1 && m[15] == 1 && m[12] == 0 ? "yes" : "no");
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    probe_error("glReadPixels(NULL)");
}

static void list_names(void)
{
    GLuint base = glGenLists(3);
    probe_error("glGenLists(3)");
    printf("glIsList(generated, never compiled) = %s\n",
           glIsList(base + 1) ? "GL_TRUE" : "GL_FALSE");
    printf("glIsList(after the range) = %s\n", glIsList(base + 3) ? "GL_TRUE" : "GL_FALSE");
    GLuint next = glGenLists(2);
    printf("the next glGenLists(2) follows the range: %s\n", next == base + 3 ? "yes" : "no");
    glDeleteLists(base + 1, 1);
    probe_error("glDeleteLists(the middle name)");
    printf("glIsList(deleted) = %s\n", glIsList(base + 1) ? "GL_TRUE" : "GL_FALSE");
    printf("glIsList(first, kept) = %s\n", glIsList(base) ? "GL_TRUE" : "GL_FALSE");
    printf("glIsList(last, kept) = %s\n", glIsList(base + 2) ? "GL_TRUE" : "GL_FALSE");
    glNewList(base + 1, GL_COMPILE);
    glEndList();
    printf("glIsList(deleted, then compiled) = %s\n", glIsList(base + 1) ? "GL_TRUE" : "GL_FALSE");
    glCallList(base + 2);
    probe_error("glCallList(generated, never compiled)");
    glDeleteLists(base, 5);
    for (GLuint i = 0; i < 5; i++)
        if (glIsList(base + i))
            printf("glIsList(base + %u) after deleting all = GL_TRUE\n", i);
    GLuint again = glGenLists(1);
    printf("glGenLists(1) after deleting all follows the largest name: %s\n",
           again == base + 5 ? "yes" : again == base ? "reuses the first" : "other");
    probe_error("glGenLists(1)");
    glGenLists(-1);
    probe_error("glGenLists(-1)");
    printf("glGenLists(0) = %u\n", glGenLists(0));
    probe_error("glGenLists(0)");
}

int main(void)
{
    OSMesaContext ctx = probe_context(8, 8);
    GLuint list = glGenLists(1);
    draw_arrays(list);
    draw_elements();
    glDeleteLists(list, 1);
    null_arrays();
    null_arguments();
    list_names();
    probe_error("end");
    probe_done(ctx);
    return 0;
}
