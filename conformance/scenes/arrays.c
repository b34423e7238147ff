/* Scene: vertex arrays (GL 1.1 section 2.8).
 *
 *   arrays types        every vertex type and size, every colour type and size, each
 *                       with a tight and a padded stride; edge flag arrays (polygon
 *                       mode GL_LINE); disabled arrays taking the current colour
 *   arrays interleaved  the fourteen glInterleavedArrays formats, tight and padded
 *   arrays elements     glDrawElements with each index type and several modes,
 *                       glArrayElement between glBegin and glEnd, glDrawArrays with a
 *                       first element, and the array changed after each draw (GL: the
 *                       contents are taken at the call)
 *   arrays lists        draw calls compiled into display lists, arrays changed and
 *                       freed after compiling
 *   arrays enable       legacy programs' glEnable(GL_VERTEX_ARRAY), glEnable(GL_COLOR_ARRAY)
 *                       (Mesa takes them as glEnableClientState): drawn, glDisable'd,
 *                       left alone by glPopAttrib(GL_ENABLE_BIT), and through a list
 *                       whose compiled glEnable runs when it is called
 *   arrays nocopy       "types" and "elements" again; against PGL with
 *                       pglArraysStable(GL_TRUE), the arrays left untouched until the
 *                       frame ends (the Mesa side draws the same without it)
 * Coordinates are window pixels, flat shading, vertices a quarter pixel off the grid. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif

#include "scene_png.h"

enum { W = 200, H = 160 };

static int stable; /* nocopy: arrays stay untouched until glFinish */

/* Writes component c of element i of an array of type into base with stride bytes. */
static void put(void *base, GLenum type, size_t stride, int i, int c, double v)
{
    unsigned char *p = (unsigned char *)base + (size_t)i * stride;
    /* Through memcpy: a padded stride may leave elements unaligned for their type. */
#define PUT(ctype) do { ctype x_ = (ctype)v; memcpy(p + (size_t)c * sizeof x_, &x_, sizeof x_); } while (0)
    switch (type) {
    case GL_BYTE: PUT(GLbyte); break;
    case GL_UNSIGNED_BYTE: PUT(GLubyte); break;
    case GL_SHORT: PUT(GLshort); break;
    case GL_UNSIGNED_SHORT: PUT(GLushort); break;
    case GL_INT: PUT(GLint); break;
    case GL_UNSIGNED_INT: PUT(GLuint); break;
    case GL_FLOAT: PUT(GLfloat); break;
    default: PUT(GLdouble); break;
    }
#undef PUT
}

static size_t type_bytes(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
    }
}

/* A colour component of level f in {0, 1/3, 2/3, 1} in an array of type. Signed types
 * get -max for 0 and 2/3 for 1/3: GL 1.1 table 2.6 maps signed c to (2c + 1) /
 * (2^b - 1), so 0 is not black, while Mesa 22 uses the later rule max(c / (2^(b-1) - 1),
 * -1); the two agree on -max, 2/3 max and max once rounded to 8 bits. */
static double colour_value(GLenum type, double f)
{
    int is_signed = type == GL_BYTE || type == GL_SHORT || type == GL_INT;
    if (is_signed && f < 0.5)
        f = f == 0.0 ? -1.0 : 2.0 / 3.0;
    switch (type) {
    case GL_BYTE: return f * 127.0;
    case GL_UNSIGNED_BYTE: return f * 255.0;
    case GL_SHORT: return f * 32767.0;
    case GL_UNSIGNED_SHORT: return f * 65535.0;
    case GL_INT: return f * 2147483647.0;
    case GL_UNSIGNED_INT: return f * 4294967295.0;
    default: return f;
    }
}

/* Storage that outlives the frame in nocopy mode: freed at the end of main. */
static void *keep[256];
static int kept;
static void *scratch(size_t bytes)
{
    void *p = calloc(1, bytes);
    if (!p)
        exit(1);
    keep[kept++] = p;
    return p;
}

/* Under GL's rule a draw call has taken the data; spoil it to prove that, unless the
 * arrays were promised stable. */
static void spoil(void *p, size_t bytes)
{
    if (!stable)
        memset(p, 0x5A, bytes);
}

static void types(void)
{
    static const GLenum vtypes[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    static const GLenum ctypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                    GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    glEnableClientState(GL_VERTEX_ARRAY);
    int cell = 0;
    /* Vertex types x sizes x strides: a quad each, in the current colour. */
    for (int t = 0; t < 4; t++)
        for (int size = 2; size <= 4; size++)
            for (int pad = 0; pad < 2; pad++, cell++) {
                size_t stride = (size_t)size * type_bytes(vtypes[t]) + (size_t)pad * 8;
                void *v = scratch(4 * stride);
                /* Integer corners: edges on pixel boundaries, never through centres.
                 * Size 4 carries w = 2 with doubled x and y. */
                double x = 4 + (cell % 8) * 24, y = 4 + (cell / 8) * 14;
                double xs[4] = {x, x + 17, x + 17, x}, ys[4] = {y, y, y + 9, y + 9};
                for (int i = 0; i < 4; i++) {
                    double w = size == 4 ? 2.0 : 1.0;
                    put(v, vtypes[t], stride, i, 0, xs[i] * w);
                    put(v, vtypes[t], stride, i, 1, ys[i] * w);
                    if (size >= 3)
                        put(v, vtypes[t], stride, i, 2, 0.0);
                    if (size == 4)
                        put(v, vtypes[t], stride, i, 3, w);
                }
                glColor3f(0.2f + 0.1f * (float)t, 0.3f + 0.2f * (float)(size - 2),
                          pad ? 1.0f : 0.5f);
                glVertexPointer(size, vtypes[t], pad ? (GLsizei)stride : 0, v);
                glDrawArrays(GL_QUADS, 0, 4);
                spoil(v, 4 * stride);
            }
    /* Colour types x sizes x strides over float triangles. */
    glEnableClientState(GL_COLOR_ARRAY);
    cell = 0;
    for (int t = 0; t < 8; t++)
        for (int size = 3; size <= 4; size++)
            for (int pad = 0; pad < 2; pad++, cell++) {
                float x = 4.25f + (float)(cell % 8) * 24, y = 64.25f + (float)(cell / 8) * 14;
                float *v = scratch(3 * 2 * sizeof *v);
                const float tri[6] = {x, y, x + 18, y, x + 9, y + 11};
                memcpy(v, tri, sizeof tri);
                size_t stride = (size_t)size * type_bytes(ctypes[t]) + (size_t)pad * 4;
                void *c = scratch(3 * stride);
                for (int i = 0; i < 3; i++)
                    for (int k = 0; k < size; k++)
                        put(c, ctypes[t], stride, i, k,
                            colour_value(ctypes[t], (double)((i + k + t) % 4) / 3.0));
                glVertexPointer(2, GL_FLOAT, 0, v);
                glColorPointer(size, ctypes[t], pad ? (GLsizei)stride : 0, c);
                glDrawArrays(GL_TRIANGLES, 0, 3);
                spoil(c, 3 * stride);
            }
    glDisableClientState(GL_COLOR_ARRAY);
    /* Edge flags: a quad outlined with two of its edges hidden. */
    static GLboolean edges[8] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE,
                                 GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE};
    float *q = scratch(8 * 2 * sizeof *q);
    const float quads[16] = {10.25f, 130.25f, 40.25f, 130.25f, 40.25f, 150.25f, 10.25f, 150.25f,
                             60.25f, 130.25f, 90.25f, 131.25f, 85.25f, 152.25f, 62.25f, 148.25f};
    memcpy(q, quads, sizeof quads);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertexPointer(2, GL_FLOAT, 0, q);
    glEdgeFlagPointer(0, edges);
    glDrawArrays(GL_QUADS, 0, 8);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* Without the vertex array nothing is drawn. */
    glDrawArrays(GL_QUADS, 0, 8);
}

static void interleaved(void)
{
    static const GLenum formats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F,
                                     GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F,
                                     GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
                                     GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
    /* Per format: floats of texture coordinates, colour (0, 3, 4 floats; -4 for
     * 4 bytes), normal, and the vertex size. */
    static const int layout[14][4] = {
        {0, 0, 0, 2}, {0, 0, 0, 3}, {0, -4, 0, 2}, {0, -4, 0, 3}, {0, 3, 0, 3},
        {0, 0, 3, 3}, {0, 4, 3, 3}, {2, 0, 0, 3}, {4, 0, 0, 4}, {2, -4, 0, 3},
        {2, 3, 0, 3}, {2, 0, 3, 3}, {2, 4, 3, 3}, {4, 4, 3, 4},
    };
    glColor3f(0.6f, 0.6f, 0.6f);
    for (int f = 0; f < 14; f++)
        for (int pad = 0; pad < 2; pad++) {
            const int *l = layout[f];
            size_t bytes = (size_t)(l[0] + (l[1] < 0 ? 1 : l[1]) + l[2] + l[3]) * 4;
            size_t stride = bytes + (size_t)pad * 12;
            unsigned char *buf = scratch(4 * stride);
            float x = 6.25f + (float)(f % 7) * 27, y = 6.25f + (float)(f / 7 * 2 + pad) * 30;
            const float xs[4] = {x, x + 20, x + 20, x}, ys[4] = {y, y, y + 20, y + 20};
            for (int i = 0; i < 4; i++) {
                unsigned char *p = buf + (size_t)i * stride;
                float *fp = (float *)(void *)p;
                int at = l[0]; /* texture coordinates: left as zeros */
                if (l[1] < 0) {
                    GLubyte rgba[4] = {(GLubyte)(60 * i), (GLubyte)(255 - 40 * f), 200, 255};
                    memcpy(p + at * 4, rgba, 4);
                    at += 1;
                } else {
                    for (int k = 0; k < l[1]; k++)
                        fp[at + k] = (float)((i + k + f) % 4) / 3.0f;
                    at += l[1];
                }
                at += l[2]; /* normals: zeros */
                fp[at] = xs[i];
                fp[at + 1] = ys[i];
                if (l[3] >= 3)
                    fp[at + 2] = 0.0f;
                if (l[3] == 4)
                    fp[at + 3] = 1.0f;
            }
            glInterleavedArrays(formats[f], pad ? (GLsizei)stride : 0, buf);
            glDrawArrays(GL_QUADS, 0, 4);
            spoil(buf, 4 * stride);
        }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

/* A 4 x 3 grid of points as a vertex array, with a colour per point. */
static void grid(float x, float y, float *v, GLubyte *c)
{
    for (int i = 0; i < 12; i++) {
        v[2 * i] = x + (float)(i % 4) * 12.0f;
        v[2 * i + 1] = y + (float)(i / 4) * 12.0f;
        c[3 * i] = (GLubyte)(40 + 18 * i);
        c[3 * i + 1] = (GLubyte)(255 - 20 * i);
        c[3 * i + 2] = (GLubyte)(i % 2 ? 255 : 60);
    }
}

static void elements(void)
{
    static const GLenum modes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                                   GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_LINE_LOOP,
                                   GL_POINTS, GL_LINES};
    static const GLuint order[12] = {0, 1, 5, 4, 8, 9, 10, 6, 7, 3, 2, 11};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (int m = 0; m < 9; m++)
        for (int t = 0; t < 3; t++) {
            float *v = scratch(12 * 2 * sizeof *v);
            GLubyte *c = scratch(12 * 3);
            grid(4.5f + (float)(t * 3 + (m % 2)) * 6.0f + (float)(m % 3) * 66.0f,
                 4.5f + (float)(m / 3) * 44.0f + (float)(t % 2) * 2.0f, v, c);
            glVertexPointer(2, GL_FLOAT, 0, v);
            glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
            void *ix;
            size_t ixbytes;
            GLenum type = t == 0 ? GL_UNSIGNED_BYTE : t == 1 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
            ixbytes = 12 * (t == 0 ? 1 : t == 1 ? 2 : 4);
            ix = scratch(ixbytes);
            for (int i = 0; i < 12; i++)
                put(ix, type, ixbytes / 12, i, 0, order[i]);
            if (t == 0 || m < 6) {
                glDrawElements(modes[m], 12, type, ix);
            } else {
                /* The same through glArrayElement. */
                glBegin(modes[m]);
                for (int i = 0; i < 12; i++)
                    glArrayElement((GLint)order[i]);
                glEnd();
            }
            spoil(v, 12 * 2 * sizeof *v);
            spoil(ix, ixbytes);
        }
    /* glDrawArrays from a first element. */
    float *v = scratch(12 * 2 * sizeof *v);
    GLubyte *c = scratch(12 * 3);
    grid(150.5f, 140.5f, v, c);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
    glDrawArrays(GL_TRIANGLE_STRIP, 3, 6);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void enable_arrays(void)
{
    float *v = scratch(12 * 2 * sizeof *v);
    GLubyte *c = scratch(12 * 3);
    grid(10.5f, 10.5f, v, c);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
    glEnable(GL_VERTEX_ARRAY);
    glEnable(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 8);
    /* The colour array off: the current colour. */
    glDisable(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.6f, 0.1f);
    glTranslatef(60.0f, 0.0f, 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 4, 8);
    /* GL_ENABLE_BIT does not hold the arrays: the colour array stays on after the pop. */
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_COLOR_ARRAY);
    glPopAttrib();
    glTranslatef(60.0f, 0.0f, 0.0f);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, (const GLubyte[]){0, 1, 5, 5, 4, 0});
    /* glDisable(GL_VERTEX_ARRAY): nothing drawn. */
    glDisable(GL_VERTEX_ARRAY);
    glTranslatef(-120.0f, 50.0f, 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 8);
    /* A list's glEnable runs when the list is called, not when it is compiled. */
    glNewList(3, GL_COMPILE);
    glEnable(GL_VERTEX_ARRAY);
    glDisable(GL_COLOR_ARRAY);
    glEndList();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 8); /* still disabled: nothing */
    glCallList(3);
    glTranslatef(60.0f, 0.0f, 0.0f);
    glColor3f(0.2f, 0.5f, 1.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 2, 8);
    glDeleteLists(3, 1);
    glDisable(GL_VERTEX_ARRAY);
}

static void lists(void)
{
    float *v = malloc(12 * 2 * sizeof *v);
    GLubyte *c = malloc(12 * 3);
    GLushort ix[6] = {0, 1, 5, 5, 4, 0};
    grid(10.5f, 10.5f, v, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    /* Colour array off: the list's vertices take the colour current at the call. */
    glNewList(1, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, ix);
    glEndList();
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
    glNewList(2, GL_COMPILE);
    glDrawArrays(GL_QUAD_STRIP, 0, 8);
    glBegin(GL_TRIANGLES);
    glArrayElement(8);
    glArrayElement(9);
    glArrayElement(11);
    glEnd();
    glEndList();
    /* Change and free the arrays: the lists keep what they read. */
    memset(v, 0, 12 * 2 * sizeof *v);
    free(v);
    free(c);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    for (int i = 0; i < 3; i++) {
        glLoadIdentity();
        glTranslatef((float)i * 60.0f, (float)i * 20.0f, 0.0f);
        glColor3f(1.0f, 0.3f * (float)i, 0.2f);
        glCallList(1);
        glTranslatef(0.0f, 50.0f, 0.0f);
        glCallList(2);
    }
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png types|interleaved|elements|lists|enable|nocopy\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!strcmp(argv[2], "types")) {
        types();
    } else if (!strcmp(argv[2], "interleaved")) {
        interleaved();
    } else if (!strcmp(argv[2], "elements")) {
        elements();
    } else if (!strcmp(argv[2], "lists")) {
        lists();
    } else if (!strcmp(argv[2], "enable")) {
        enable_arrays();
    } else if (!strcmp(argv[2], "nocopy")) {
        stable = 1;
#ifdef PGL_H
        pglArraysStable(GL_TRUE);
#endif
        types();
        glTranslatef(0.0f, 0.0f, 0.0f);
        elements();
    } else {
        return 2;
    }
    glFinish();
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "GL error during the scene\n");

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    for (int i = 0; i < kept; i++)
        free(keep[i]);
    return status ? 1 : 0;
}
