/* The rows of docs/differences.md that no other test holds: what PGL answers where it
 * differs from Mesa on purpose, until the feature behind each exists (then the row and
 * its check here go, and the case joins the probes against Mesa). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

/* Whether the pixel at (x, y) is not black. */
static int lit(int x, int y)
{
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return p[0] || p[1] || p[2];
}

/* A list whose glBegin/glEnd is split by a glMaterial, called between glBegin and
 * glEnd, is replayed call by call (GL 1.1 section 5.4): its glBegin is
 * GL_INVALID_OPERATION, its four vertices join the open GL_TRIANGLES after the two
 * given there (two triangles: the open one's two vertices with the square's first,
 * then the square's upper right half) and its glEnd ends the primitive, so that the
 * last glVertex goes nowhere and the last glEnd is GL_INVALID_OPERATION too. Mesa's
 * loopback of such a list draws the first of those triangles and loses the second.
 * Then draw calls compiled inside a list's own glBegin/glEnd (below). */
static void lists_in_begin_end(void)
{
    static unsigned char buffer[32 * 32 * 4];
    static const GLfloat red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 32, 32), "a 32 x 32 context");
    if (!ctx)
        return;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_QUADS);
    glVertex2f(0.25f, 0.25f);
    glVertex2f(16.25f, 0.25f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glVertex2f(16.25f, 16.25f);
    glVertex2f(0.25f, 16.25f);
    glEnd();
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(20.0f, 20.0f);
    glVertex2f(30.0f, 20.0f);
    glCallList(list);
    glVertex2f(20.0f, 30.0f);
    glEnd();
    check(glGetError() == GL_INVALID_OPERATION, "the split list's glBegin is refused");
    check(lit(4, 14), "the square's last vertices make a triangle of the open primitive");
    check(!lit(22, 22), "the list's glEnd ended the open primitive: the last vertex went nowhere");

    /* glRect, glDrawArrays, glDrawElements compiled between the list's own glBegin
     * and glEnd: each keeps its GL_INVALID_OPERATION for the execution and draws
     * nothing; the list's triangle is drawn. Mesa draws the rectangle (or the array's
     * quad) and loses the triangle. */
    static const GLfloat square[8] = {16.25f, 16.25f, 30.25f, 16.25f, 30.25f, 30.25f,
                                      16.25f, 30.25f};
    static const GLubyte order[4] = {0, 1, 2, 3};
    glVertexPointer(2, GL_FLOAT, 0, square);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (int which = 0; which < 3; which++) {
        for (int execute = 0; execute < 2; execute++) {
            glClear(GL_COLOR_BUFFER_BIT);
            glNewList(list, execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
            glBegin(GL_TRIANGLES);
            glVertex2f(1.0f, 1.0f);
            glVertex2f(14.0f, 1.0f);
            if (which == 0)
                glRectf(16.25f, 16.25f, 30.25f, 30.25f);
            else if (which == 1)
                glDrawArrays(GL_QUADS, 0, 4);
            else
                glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, order);
            glVertex2f(1.0f, 14.0f);
            glEnd();
            glEndList();
            check(glGetError() == (execute ? GL_INVALID_OPERATION : GL_NO_ERROR),
                  "compiling a draw call inside the list's glBegin/glEnd");
            if (execute)
                check(lit(4, 4) && !lit(23, 23),
                      "GL_COMPILE_AND_EXECUTE: the triangle drawn, the draw call not");
            glClear(GL_COLOR_BUFFER_BIT);
            glCallList(list);
            check(glGetError() == GL_INVALID_OPERATION, "the draw call errs at each execution");
            check(lit(4, 4), "the list's triangle is drawn");
            check(!lit(23, 23), "the draw call inside it is not");
        }
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDeleteLists(list, 1);
    OSMesaDestroyContext(ctx);
}

/* Texturing where Mesa 22 answers as a later GL than 1.1 (docs/differences.md). */
static void textures(void)
{
    static unsigned char buffer[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8), "a texturing context");
    if (!ctx)
        return;
    static unsigned char texels[16 * 16 * 4];
    for (size_t i = 0; i < sizeof texels; i++)
        texels[i] = (unsigned char)(i * 7);
    GLint v = -1;
    /* Sizes not 2^n + 2 border: GL_INVALID_VALUE, nothing specified (Mesa takes them). */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    check(glGetError() == GL_INVALID_VALUE, "a 6 x 8 texture image is GL_INVALID_VALUE");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    check(glGetError() == GL_INVALID_VALUE, "a 10 x 10 one without a border too");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 12, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check(glGetError() == GL_INVALID_VALUE, "and a 12 x 16 proxy");
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    check(glGetError() == GL_INVALID_VALUE, "and a 1D image of 7");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    check(v == 0, "the level stays unspecified");
    /* An unspecified level's internal format is the initial 1 (table 6.14). */
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_COMPONENTS, &v);
    check(v == 1, "an unspecified level's internal format is 1");
    /* A proxy too large to be held: all of its state 0 (3.8.1). */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8192, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check(glGetError() == GL_NO_ERROR, "a proxy too wide is no error");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPONENTS, &v);
    check(v == 0, "and its internal format is 0");
    /* A 1-texel border is kept (Mesa drops it): width 10, border 1, a sub-image at -1. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    GLint border = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &border);
    check(glGetError() == GL_NO_ERROR && v == 10 && border == 1, "a bordered level keeps its border");
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    check(glGetError() == GL_NO_ERROR, "a sub-image may start in the border");
    /* Depth and stencil are not texture formats in GL 1.1: GL_INVALID_ENUM. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, texels);
    check(glGetError() == GL_INVALID_ENUM, "GL_DEPTH_COMPONENT pixels are GL_INVALID_ENUM");
    /* glCopyTexImage: a bad internal format, and 1 ... 4, are GL_INVALID_VALUE. */
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 4, 4, 0);
    check(glGetError() == GL_INVALID_VALUE, "glCopyTexImage2D with internal format 3");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0);
    check(glGetError() == GL_INVALID_VALUE, "glCopyTexImage2D with a bad internal format");
    /* The scalar glTexGen sets the mode only. */
    glTexGeni(GL_S, GL_OBJECT_PLANE, 1);
    check(glGetError() == GL_INVALID_ENUM, "glTexGeni of GL_OBJECT_PLANE");
    /* GL_LUMINANCE read back from an RGBA level: R + G + B, clamped (4.3.2). */
    static const unsigned char rgba[4] = {40, 60, 80, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    GLfloat lum = -1.0f;
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, &lum);
    check(glGetError() == GL_NO_ERROR && lum > 0.705f && lum < 0.707f,
          "glGetTexImage luminance is R + G + B");
    /* GL_MAX_TEXTURE_SIZE 4096 (Mesa 16384). */
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &v);
    check(v == 4096, "GL_MAX_TEXTURE_SIZE is 4096");
    OSMesaDestroyContext(ctx);
}

/* The colour operations (issue 15) where PGL keeps GL 1.1 and Mesa 22 does not: blend
 * factors outside tables 4.1 and 4.2, glIndexPointer with a negative stride, glClearIndex
 * compiled into a list, glCopyTexImage from the read buffer GL_NONE. */
static void color_ops(void)
{
    static unsigned char buffer[4 * 4 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4), "a 4 x 4 context");
    if (!ctx)
        return;
    static const GLenum pairs[][2] = {
        {GL_SRC_COLOR, GL_ONE}, {GL_ONE_MINUS_SRC_COLOR, GL_ONE}, {GL_ONE, GL_DST_COLOR},
        {GL_ONE, GL_ONE_MINUS_DST_COLOR}, {GL_ONE, GL_SRC_ALPHA_SATURATE},
        {0x8001 /* GL_CONSTANT_COLOR */, GL_ONE}, {GL_ONE, 0x8003 /* GL_CONSTANT_ALPHA */},
    };
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        glBlendFunc(pairs[i][0], pairs[i][1]);
        check(glGetError() == GL_INVALID_ENUM, "glBlendFunc with a factor outside GL 1.1's tables");
    }
    GLint src = 0, dst = 0;
    glGetIntegerv(GL_BLEND_SRC, &src);
    glGetIntegerv(GL_BLEND_DST, &dst);
    check(src == GL_SRC_ALPHA && dst == GL_ONE_MINUS_SRC_ALPHA, "the refused factors changed nothing");

    glIndexPointer(GL_SHORT, 6, (const GLvoid *)(size_t)64);
    glIndexPointer(GL_INT, -1, NULL);
    check(glGetError() == GL_INVALID_VALUE, "glIndexPointer with a negative stride");
    GLint type = 0, stride = 0;
    GLvoid *pointer = NULL;
    glGetIntegerv(GL_INDEX_ARRAY_TYPE, &type);
    glGetIntegerv(GL_INDEX_ARRAY_STRIDE, &stride);
    glGetPointerv(GL_INDEX_ARRAY_POINTER, &pointer);
    check(type == GL_SHORT && stride == 6 && pointer == (GLvoid *)(size_t)64,
          "the refused glIndexPointer changed nothing");

    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glClearIndex(3.0f);
    glEndList();
    glCallList(list);
    GLfloat clear = 0.0f;
    glGetFloatv(GL_INDEX_CLEAR_VALUE, &clear);
    check(clear == 3.0f, "glClearIndex(3.0) from a list reads back 3");
    glDeleteLists(list, 1);

    glReadBuffer(GL_NONE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    check(glGetError() == GL_INVALID_OPERATION, "glCopyTexImage2D with the read buffer GL_NONE");
    GLint width = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    check(width == 0, "and no image made");
    glReadBuffer(GL_FRONT);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    glReadBuffer(GL_NONE);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    check(glGetError() == GL_INVALID_OPERATION, "glCopyTexSubImage2D with the read buffer GL_NONE");
    glReadBuffer(GL_FRONT);
    OSMesaDestroyContext(ctx);
}

/* glReadPixels(GL_STENCIL_INDEX, GL_BITMAP): GL 1.1 section 4.3.2 takes it (each index's
 * low bit, eight to a byte, most significant first unless GL_PACK_LSB_FIRST); Mesa 22
 * reports an unsupported format and type and never returns the values. */
static void stencil_bitmap(void)
{
    static unsigned char buffer[16 * 2 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 2), "a stencil context");
    if (!ctx)
        return;
    /* Column x holds x * 3 on row 0 and 0 on row 1: low bits 0 1 0 1 ... on row 0. */
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (int x = 0; x < 16; x++) {
        glScissor(x, 0, 1, 1);
        glClearStencil(x * 3);
        glClear(GL_STENCIL_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    GLubyte bytes[16] = {0}, bits[8];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 16, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, bytes);
    int ramp = 1;
    for (int x = 0; x < 16; x++)
        ramp &= bytes[x] == x * 3;
    check(glGetError() == GL_NO_ERROR && ramp, "the stencil ramp reads back as bytes");
    memset(bits, 0xFF, sizeof bits);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, 16, 2, GL_STENCIL_INDEX, GL_BITMAP, bits);
    /* Rows of 2 bytes padded to 4: row 0 is 0101... (0x55 0x55), row 1 all 0. */
    check(glGetError() == GL_NO_ERROR && bits[0] == 0x55 && bits[1] == 0x55 &&
              bits[4] == 0 && bits[5] == 0 && bits[2] == 0xFF && bits[6] == 0xFF,
          "GL_BITMAP packs the low bits, most significant first, rows aligned to 4");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glReadPixels(0, 0, 16, 1, GL_STENCIL_INDEX, GL_BITMAP, bits);
    check(glGetError() == GL_NO_ERROR && bits[0] == 0xAA && bits[1] == 0xAA,
          "GL_PACK_LSB_FIRST packs them least significant first");
    OSMesaDestroyContext(ctx);
}

/* Polygon offset: a filled polygon is offset only under GL_POLYGON_OFFSET_FILL (GL 1.1
 * section 3.5.5 gives each polygon mode its own enable); Mesa 22 offsets it when any of
 * the three is on. A sloped square drawn with GL_ALWAYS, then again with a large offset
 * and GL_POLYGON_OFFSET_LINE (or _POINT) alone, must leave the depths as they were. */
static void offset_other_mode(void)
{
    static unsigned char buffer[16 * 16 * 4];
    static GLuint plain[16 * 16], offset[16 * 16];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16), "a 16 x 16 context");
    if (!ctx)
        return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    static const GLenum others[2] = {GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT};
    for (int k = 0; k < 3; k++) {
        glClear(GL_DEPTH_BUFFER_BIT);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glDisable(GL_POLYGON_OFFSET_POINT);
        glRectf(-1.0f, -1.0f, 1.0f, 1.0f); /* z = 0 everywhere: m = 0, units decide */
        glReadPixels(0, 0, 16, 16, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, plain);
        glPolygonOffset(1.0f, 1000.0f);
        if (k < 2)
            glEnable(others[k]);
        else
            glEnable(GL_POLYGON_OFFSET_FILL);
        glClear(GL_DEPTH_BUFFER_BIT);
        glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
        glReadPixels(0, 0, 16, 16, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, offset);
        const int same = memcmp(plain, offset, sizeof plain) == 0;
        if (k < 2)
            check(same, "a filled polygon is not offset under GL_POLYGON_OFFSET_LINE or _POINT");
        else
            check(!same, "but is under GL_POLYGON_OFFSET_FILL");
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    OSMesaDestroyContext(ctx);
}

/* The line stipple of a GL_POLYGON outline in GL_LINE mode starts at the polygon's
 * first edge only (GL 1.1 section 3.5.4), also when clipping cuts the polygon; Mesa
 * starts it again at each of its triangles that is clipped. The pentagon's last
 * triangle (0, 3, 4) loses vertex 4 to a clip plane: the pixels along edge 3 -> 4 near
 * vertex 3, far from the cut, must be those of the unclipped outline (92 steps of the
 * counter come before vertex 3; started again there the 0x0F0F dashes would shift by
 * half a period). */
static void stipple_clipped_polygon(void)
{
    enum { S = 64 };
    static unsigned char buffer[S * S * 4];
    static GLubyte whole[S * S * 4], clipped[S * S * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, S, S), "a 64 x 64 context");
    if (!ctx)
        return;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, S, 0.0, S, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0F0F);
    const GLdouble keep_right[4] = {1.0, 0.0, 0.0, -10.0}; /* x >= 10 */
    glClipPlane(GL_CLIP_PLANE0, keep_right);
    for (int pass = 0; pass < 2; pass++) {
        if (pass)
            glEnable(GL_CLIP_PLANE0);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_POLYGON);
        glVertex2f(10.5f, 10.5f);
        glVertex2f(50.5f, 12.5f);
        glVertex2f(54.5f, 40.5f);
        glVertex2f(30.5f, 56.5f);
        glVertex2f(6.5f, 40.5f);
        glEnd();
        glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, pass ? clipped : whole);
    }
    int same = 1, on = 0, off = 0;
    for (int y = 48; y <= 58; y++)
        for (int x = 20; x <= 31; x++) {
            const GLubyte *a = &whole[(y * S + x) * 4], *b = &clipped[(y * S + x) * 4];
            same &= memcmp(a, b, 4) == 0;
            on += a[0] != 0;
        }
    for (int x = 20; x <= 31; x++) {
        /* The edge's own pixels: some drawn, some dropped by the pattern. */
        int column = 0;
        for (int y = 48; y <= 58; y++)
            column |= whole[(y * S + x) * 4] != 0;
        off += !column;
    }
    check(on > 0 && off > 0, "the outline near vertex 3 is dashed");
    check(same, "a clipped polygon's outline keeps its stipple counter");
    OSMesaDestroyContext(ctx);
}

/* The polygon stipple only discards fragments (GL 1.1 section 3.5.2): a textured
 * polygon's kept pixels are the pixels it has unstippled. Mesa 22 samples a stippled
 * textured polygon at other texels: a neighbouring one at 276 of the 1150 kept pixels
 * of this quad (GL_NEAREST, 8 x 8 texels over some 50 pixels; measured). */
static void stipple_textured(void)
{
    enum { S = 64 };
    static unsigned char buffer[S * S * 4];
    static GLubyte plain[S * S * 4], stippled[S * S * 4], texels[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, S, S), "a 64 x 64 context");
    if (!ctx)
        return;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, S, 0.0, S, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    for (int t = 0; t < 8; t++)
        for (int u = 0; u < 8; u++) {
            GLubyte *px = &texels[(t * 8 + u) * 4];
            px[0] = (GLubyte)(u * 32 + 1);
            px[1] = (GLubyte)(t * 32 + 1);
            px[2] = (GLubyte)((u + t) % 2 ? 255 : 40);
            px[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    GLubyte pattern[128];
    for (int k = 0; k < 128; k++)
        pattern[k] = (GLubyte)(k % 8 < 4 ? 0xCC : 0x33);
    glPolygonStipple(pattern);
    for (int pass = 0; pass < 2; pass++) {
        if (pass)
            glEnable(GL_POLYGON_STIPPLE);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2f(4.0f, 4.0f);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2f(54.0f, 8.0f);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2f(50.0f, 58.0f);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2f(8.0f, 54.0f);
        glEnd();
        glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, pass ? stippled : plain);
    }
    int kept = 0, dropped = 0, same = 1;
    for (int i = 0; i < S * S; i++) {
        if (!stippled[i * 4] && !stippled[i * 4 + 1]) {
            dropped += plain[i * 4] != 0;
            continue;
        }
        kept++;
        same &= memcmp(&stippled[i * 4], &plain[i * 4], 4) == 0;
    }
    check(kept > 500 && dropped > 500, "the stipple keeps some of the quad and drops some");
    check(same, "a stippled textured polygon's pixels are its unstippled ones");
    OSMesaDestroyContext(ctx);
}

/* Found by probe.api_fuzz, where the specification speaks and Mesa 22 answers otherwise:
 * the fuzzer's calls avoid these cases, and this holds PGL's answers. */
static void fuzz_found(void)
{
    static unsigned char buffer[4 * 4 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4), "a fuzz context");
    if (!ctx)
        return;
    glCallList(0);
    check(glGetError() == GL_NO_ERROR, "glCallList(0) calls no list and is no error (5.4)");
    static const GLuint names[1] = {1};
    static const GLclampf priorities[1] = {0.5f};
    glPrioritizeTextures(-1, names, priorities);
    check(glGetError() == GL_INVALID_VALUE, "glPrioritizeTextures(-1) is GL_INVALID_VALUE");
    /* Compiled between the list's own glBegin and glEnd, a command forbidden there is
     * kept, and errs when the list runs. */
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    glShadeModel(GL_FLAT);
    check(glGetError() == GL_NO_ERROR, "glShadeModel compiled inside the list's glBegin");
    glEnd();
    glEndList();
    glCallList(1);
    check(glGetError() == GL_INVALID_OPERATION, "and errs when the list runs");
    /* Executed too: glGetError there answers 0, its own error kept for after glEnd. */
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glShadeModel(GL_FLAT);
    check(glGetError() == GL_NO_ERROR, "glGetError between glBegin and glEnd answers 0");
    glEnd();
    check(glGetError() == GL_INVALID_OPERATION, "the error is read after glEnd");
    glEndList();
    OSMesaDestroyContext(ctx);
}

/* GLU and OSMesaPostprocess (issue 16): GLU_EXTENSIONS names none of Mesa's NURBS
 * extensions; the 3D mipmap builders give what Mesa's GLU gives on a GL without 3D
 * textures (0, and the GL's GL_INVALID_ENUM); no post-process filter runs; the normals
 * Mesa's GLU leaves uncomputed for GLU_FLAT points and silhouettes are defined; NULL
 * arguments that crash Mesa do nothing. */
static void glu_and_postprocess(void)
{
    static unsigned char buffer[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) {
        check(0, "a context for the GLU checks");
        return;
    }
    OSMesaPostprocess(ctx, "pp_noblue", 1);   /* before the first OSMesaMakeCurrent */
    OSMesaPostprocess(NULL, "pp_noblue", 1);
    OSMesaPostprocess(ctx, NULL, 1);
    check(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8), "an 8 x 8 context");
    glClearColor(0.2f, 0.6f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    check(buffer[2] == 204, "pp_noblue is not applied: the cleared blue stays");

    const char *ext = (const char *)gluGetString(GLU_EXTENSIONS);
    check(ext && ext[0] == 0, "GLU_EXTENSIONS is empty");

    static const GLubyte texels[2 * 2 * 2 * 4];
    check(gluBuild3DMipmaps(0x806F, GL_RGBA, 2, 2, 2, GL_RGBA,
                            GL_UNSIGNED_BYTE, texels) == 0 &&
              glGetError() == GL_INVALID_ENUM,
          "gluBuild3DMipmaps of GL_TEXTURE_3D returns 0, the GL refusing with GL_INVALID_ENUM");
    check(gluBuild3DMipmapLevels(0x806F, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 1,
                                 texels) == 0 && glGetError() == GL_INVALID_ENUM,
          "gluBuild3DMipmapLevels likewise");
    check(gluBuild3DMipmaps(0x806F, GL_RGBA, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels) ==
              GLU_INVALID_VALUE && glGetError() == GL_NO_ERROR,
          "gluBuild3DMipmaps' own argument errors are GLU's, without a GL error");

    GLUquadric *q = gluNewQuadric();
    check(q != NULL, "a quadric");
    if (q) {
        GLfloat n[3] = { 9, 9, 9 };
        gluQuadricNormals(q, GLU_FLAT);
        gluQuadricDrawStyle(q, GLU_POINT);
        gluSphere(q, 1.0, 8, 4);       /* the last point is the -z pole's */
        glGetFloatv(GL_CURRENT_NORMAL, n);
        check(fabsf(n[0]) < 1e-6f && fabsf(n[1]) < 1e-6f && fabsf(n[2] + 1) < 1e-6f,
              "a GLU_FLAT GLU_POINT sphere's points have the smooth normals");
        gluQuadricDrawStyle(q, GLU_SILHOUETTE);
        gluCylinder(q, 1.0, 1.0, 1.0, 8, 1);   /* the last slice line's, z 0 */
        glGetFloatv(GL_CURRENT_NORMAL, n);
        check(fabsf(n[0] + 0.70710678f) < 1e-6f && fabsf(n[1] - 0.70710678f) < 1e-6f &&
                  n[2] == 0.0f,
              "a GLU_FLAT GLU_SILHOUETTE cylinder's slice lines have GLU_LINE's normals");
        gluDeleteQuadric(q);
    }
    gluQuadricDrawStyle(NULL, GLU_LINE);
    gluQuadricCallback(NULL, GLU_ERROR, NULL);
    gluSphere(NULL, 1.0, 8, 4);
    gluCylinder(NULL, 1.0, 1.0, 1.0, 8, 4);
    gluPartialDisk(NULL, 0.0, 1.0, 8, 4, 0.0, 90.0);
    gluDeleteQuadric(NULL);
    gluPickMatrix(1.0, 1.0, 2.0, 2.0, NULL);
    GLdouble m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }, w[4];
    const GLint view[4] = { 0, 0, 8, 8 };
    check(gluUnProject4(1, 1, 0.5, 1, NULL, m, view, 0, 1, &w[0], &w[1], &w[2], &w[3]) ==
              GL_FALSE &&
              gluUnProject4(1, 1, 0.5, 1, m, m, view, 0, 1, &w[0], &w[1], &w[2], NULL) ==
                  GL_FALSE,
          "gluUnProject4 with a NULL argument fails");
    check(!gluCheckExtension(NULL, (const GLubyte *)"A") &&
              !gluCheckExtension((const GLubyte *)"A", NULL),
          "gluCheckExtension with a NULL string is false");
    check(glGetError() == GL_NO_ERROR, "no GL error from the NULL calls");
    OSMesaDestroyContext(ctx);
}

/* Selection and feedback (select/select.h), where PGL follows GL 1.1 and Mesa 22 does
 * not: a refused glRenderMode leaves the mode; a buffer of size 0 is a buffer; a refused
 * glFeedbackBuffer changes nothing; hit depths are z (2^32 - 1) rounded, 1 included;
 * each segment of GL_LINES and the first of a strip or loop is GL_LINE_RESET_TOKEN;
 * glEdgeFlag does not stop feedback. */
static void select_feedback(void)
{
    static unsigned char buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16), "a 16 x 16 context");
    if (!ctx)
        return;
    GLint mode = 0, size = -1;
    check(glRenderMode(GL_SELECT) == 0 && glGetError() == GL_INVALID_OPERATION,
          "GL_SELECT before any glSelectBuffer is GL_INVALID_OPERATION");
    glGetIntegerv(GL_RENDER_MODE, &mode);
    check(mode == GL_RENDER, "and leaves the mode GL_RENDER (Mesa enters GL_SELECT)");
    glRenderMode(GL_FEEDBACK);
    glGetIntegerv(GL_RENDER_MODE, &mode);
    check(glGetError() == GL_INVALID_OPERATION && mode == GL_RENDER,
          "GL_FEEDBACK before any glFeedbackBuffer likewise");

    GLuint sb[8];
    glSelectBuffer(0, sb);
    glRenderMode(GL_SELECT);
    check(glGetError() == GL_NO_ERROR, "GL_SELECT with a buffer of size 0 (Mesa refuses it)");
    glRecti(-1, -1, 1, 1);
    check(glRenderMode(GL_RENDER) == -1, "a hit does not fit a buffer of size 0");
    GLfloat fb[64];
    glFeedbackBuffer(64, GL_3D, fb);
    glFeedbackBuffer(8, GL_2D, NULL);
    check(glGetError() == GL_INVALID_VALUE, "a NULL feedback buffer of size 8 is refused");
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &size);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &mode);
    check(size == 64 && mode == GL_3D, "and keeps the buffer before it (Mesa's size becomes 0)");

    /* Depth values: the far plane is 2^32 - 1 (Mesa's single-precision product wraps to
     * 0), a quarter is 2^30 - 0.25 rounded (Mesa's truncation gives 2^30 too, but an
     * odd z shows the rounding: 0.3 gives 1288490188.5 rounded up, not a multiple of
     * 256). */
    glSelectBuffer(8, sb);
    glRenderMode(GL_SELECT);
    glPushName(1);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 1.0f);
    glEnd();
    GLint hits = glRenderMode(GL_RENDER);
    check(hits == 1 && sb[0] == 1 && sb[1] == 0xFFFFFFFFu && sb[2] == 0xFFFFFFFFu,
          "a hit at window z 1 records 2^32 - 1");
    glDepthRange(0.3, 0.3);
    glRenderMode(GL_SELECT);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
    hits = glRenderMode(GL_RENDER);
    const double expect = (double)0.3f * 4294967295.0;
    check(hits == 1 && sb[1] == (GLuint)(expect + 0.5), "a hit at z 0.3 records z (2^32 - 1) rounded");
    glDepthRange(0.0, 1.0);

    /* GL_LINE_RESET_TOKEN where the stipple counter starts (3.4.2, 5.3). */
    glFeedbackBuffer(64, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_LINES);
    glVertex2f(-0.5f, 0.0f);
    glVertex2f(0.5f, 0.0f);
    glVertex2f(-0.5f, 0.5f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(-0.5f, 0.0f);
    glVertex2f(0.5f, 0.0f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    GLint n = glRenderMode(GL_RENDER);
    check(n == 20 && fb[0] == GL_LINE_RESET_TOKEN && fb[5] == GL_LINE_RESET_TOKEN &&
              fb[10] == GL_LINE_RESET_TOKEN && fb[15] == GL_LINE_TOKEN,
          "GL_LINES segments and a strip's first are GL_LINE_RESET_TOKEN, the strip's next "
          "GL_LINE_TOKEN (Mesa: all GL_LINE_TOKEN)");

    /* Polygon offset moves fragments, not the vertices fed back (Mesa moves them). */
    glPolygonOffset(4, 8);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glFeedbackBuffer(64, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.0f);
    glVertex3f(0.5f, -0.5f, 0.5f);
    glVertex3f(0.0f, 0.5f, -0.5f);
    glEnd();
    n = glRenderMode(GL_RENDER);
    check(n == 11 && fb[4] == 0.5f && fb[7] == 0.75f && fb[10] == 0.25f,
          "an offset triangle feeds back its vertices' own depths");
    glDisable(GL_POLYGON_OFFSET_FILL);
    glFeedbackBuffer(64, GL_2D, fb);

    /* An edge flag in a feedback pass (Mesa then feeds nothing back at all). */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_TRUE);
    glVertex2f(-0.5f, -0.5f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.5f, -0.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(0.0f, 0.5f);
    glEnd();
    n = glRenderMode(GL_RENDER);
    check(n == 10 && fb[0] == GL_LINE_RESET_TOKEN && fb[5] == GL_LINE_TOKEN,
          "a triangle with one edge flag off feeds back its two other edges");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    OSMesaDestroyContext(ctx);
}

/* Evaluation changes no current value (GL 1.1 section 5.1): after glColor3f, Mesa 22's
 * glEvalCoord with a colour map leaves the current alpha 0 (and the next glVertex takes
 * it); PGL keeps 1. */
static void eval_keeps_current_alpha(void)
{
    static unsigned char buffer[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8), "an 8 x 8 context");
    if (!ctx)
        return;
    static const GLfloat colors[2][4] = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f, 1.0f}};
    static const GLfloat line[2][3] = {{-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &colors[0][0]);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, &line[0][0]);
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(0.5f, 0.5f, 0.5f);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glVertex2f(0.9f, 0.9f);
    glEnd();
    glFinish();
    GLfloat current[4];
    glGetFloatv(GL_CURRENT_COLOR, current);
    check(current[0] == 0.5f && current[3] == 1.0f,
          "glEvalCoord with a colour map leaves the current colour's alpha 1");
    const unsigned char *corner = &buffer[(7 * 8 + 7) * 4];
    check(corner[0] == 128 && corner[3] == 255,
          "a glVertex after glEvalCoord takes the current alpha 1");
    OSMesaDestroyContext(ctx);
}

/* glEvalMesh2(GL_FILL) is quad strips (GL 1.1 section 5.1); Mesa 22 sends triangle
 * strips, so outlined its quads show a diagonal. PGL's outline of a one-quad mesh has
 * none (its flat-shaded quads take the colour of their last vertex, as quads do). */
static void eval_mesh_quads(void)
{
    enum { S = 32 };
    static unsigned char buffer[S * S * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, S, S), "a 32 x 32 context");
    if (!ctx)
        return;
    static const GLfloat square[2][2][3] = {{{-0.8f, -0.8f, 0.0f}, {-0.8f, 0.8f, 0.0f}},
                                            {{0.8f, -0.8f, 0.0f}, {0.8f, 0.8f, 0.0f}}};
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &square[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(1, 0.0f, 1.0f, 1, 0.0f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    glFinish();
    int lit = 0, centre = 0;
    for (int i = 0; i < S * S; i++)
        lit += buffer[i * 4] != 0;
    for (int y = S / 2 - 3; y <= S / 2 + 3; y++)
        for (int x = S / 2 - 3; x <= S / 2 + 3; x++)
            centre += buffer[(y * S + x) * 4] != 0;
    check(lit > 60 && centre == 0, "an outlined glEvalMesh2(GL_FILL) quad has no diagonal");
    /* glMap2 of NULL points is GL_INVALID_VALUE, as glMap1's is in Mesa too; Mesa's
     * glMap2 takes it and answers zeros for its points. */
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 2.0f, 3, 2, 0.0f, 3.0f, 6, 2, NULL);
    check(glGetError() == GL_INVALID_VALUE, "glMap2f of NULL points is GL_INVALID_VALUE");
    GLfloat domain[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glGetMapfv(GL_MAP2_VERTEX_3, GL_DOMAIN, domain);
    check(domain[1] == 1.0f && domain[3] == 1.0f, "and leaves the map as it was");
    /* GL_COLOR_MATERIAL follows the current colour, which evaluation leaves alone; after
     * evaluated colours Mesa lights the next vertices with the material glMaterial set
     * (orange), as if the tracking had stopped. */
    static const GLfloat colors[2][2][4] = {{{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}},
                                            {{0.0f, 0.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.0f, 1.0f}}};
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    static const GLfloat orange[4] = {0.9f, 0.6f, 0.2f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, orange);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.8f, 0.8f, 0.8f, 1.0f);
    glMapGrid2f(4, 0.0f, 1.0f, 4, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    glFinish();
    /* Then a quad of plain vertices in the current grey, lit head on: grey. */
    glDisable(GL_MAP2_COLOR_4);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
    glFinish();
    const unsigned char *middle = &buffer[(S / 2 * S + S / 2) * 4];
    check(middle[0] > 100 && middle[0] == middle[1] && middle[1] == middle[2],
          "lit vertices after evaluated colours take GL_COLOR_MATERIAL's current grey");
    OSMesaDestroyContext(ctx);
}

/* A frame whose only change is glAccum(GL_RETURN) reaches the application's buffer at its
 * end (section 5.5: glFinish completes every command's effect), where Mesa 22 leaves the
 * buffer as the previous frame end copied it (glReadPixels sees the result there). */
static void accum_return_frame(void)
{
    static unsigned char buffer[4 * 4 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 16, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4),
          "a context with an accumulation buffer");
    if (!ctx)
        return;
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 1.0f);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    check(buffer[0] == 255 && buffer[1] == 0, "the red frame is in the buffer");
    glAccum(GL_RETURN, 1.0f);
    glFinish();
    check(buffer[0] == 0 && buffer[1] == 255 && buffer[2] == 0 && buffer[3] == 255,
          "a frame of glAccum(GL_RETURN) alone reaches the application's buffer");
    check(glGetError() == GL_NO_ERROR, "without errors");
    OSMesaDestroyContext(ctx);
}

/* Smooth points and polygons carry their coverage in alpha (sections 3.3.1, 3.5.1,
 * 3.10), where Mesa 22 writes alpha 1 or nothing: some pixel of each has an alpha
 * strictly between 0 and 1, and none outside the region is written. */
static void smooth_coverage(void)
{
    enum { S = 16 };
    static unsigned char buffer[S * S * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, S, S), "a context");
    if (!ctx)
        return;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, S, 0.0, S, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    for (int prim = 0; prim < 2; prim++) {
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
        if (prim == 0) {
            glEnable(GL_POINT_SMOOTH);
            glPointSize(5.0f);
            glBegin(GL_POINTS);
            glVertex2f(8.3f, 7.6f);
            glEnd();
            glDisable(GL_POINT_SMOOTH);
        } else {
            glEnable(GL_POLYGON_SMOOTH);
            glBegin(GL_TRIANGLES);
            glVertex2f(1.3f, 1.2f);
            glVertex2f(14.6f, 3.7f);
            glVertex2f(5.2f, 13.9f);
            glEnd();
            glDisable(GL_POLYGON_SMOOTH);
        }
        glFinish();
        int partial = 0, full = 0;
        for (int i = 0; i < S * S; i++) {
            partial += buffer[i * 4 + 3] > 0 && buffer[i * 4 + 3] < 255;
            full += buffer[i * 4 + 3] == 255;
        }
        check(partial > 0 && full > 0, prim == 0 ? "a smooth point has partly covered pixels"
                                                 : "a smooth triangle has partly covered pixels");
    }
    check(glGetError() == GL_NO_ERROR, "without errors");
    OSMesaDestroyContext(ctx);
}

/* A smooth line under a perspective projection takes the coverage of its window-space
 * rectangle (section 3.4.2), where Mesa 22's ramp across the line is distorted by the
 * depth of its ends: a line level in window space has the same coverage in every
 * column between its ends. */
static void smooth_line_perspective(void)
{
    enum { W = 60, H = 40 };
    static unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H), "a context");
    if (!ctx)
        return;
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(3.0f);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    /* Eye y proportional to depth: both ends at window y = H / 2 + 5.3. */
    glBegin(GL_LINES);
    glVertex3f(-0.9f, 0.2f * 1.5f, -1.5f);
    glVertex3f(4.0f, 0.2f * 12.0f, -12.0f);
    glEnd();
    glFinish();
    int same = 1, seen = 0;
    for (int x = 16; x < 34; x++)
        for (int y = 0; y < H; y++) {
            seen |= buffer[(y * W + x) * 4 + 3] != 0;
            same &= buffer[(y * W + x) * 4 + 3] == buffer[(y * W + 15) * 4 + 3];
        }
    check(seen && same, "a smooth line level in window space covers every column alike "
                        "under a perspective projection");
    OSMesaDestroyContext(ctx);
}

/* The GLU tessellator on a single contour that crosses itself, (3,2) (0,0) (3,1) (3,3)
 * (1,0), which Mesa's GLU takes for convex and draws as one fan of those five vertices:
 * PGL makes the three crossings by COMBINE and covers what the ODD winding rule says,
 * checked on a grid of samples against winding numbers counted from the contour. */
static GLdouble tess_pool[16][3];
static int tess_pooled, tess_triangle_vertices;
static GLdouble tess_tri[3 * 64][2];

static void GLAPIENTRY tess_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    (void)d;
    (void)w;
    *out = NULL;
    if (tess_pooled < 16) {
        memcpy(tess_pool[tess_pooled], c, sizeof tess_pool[0]);
        *out = tess_pool[tess_pooled++];
    }
}

static void GLAPIENTRY tess_vertex(void *data)
{
    const GLdouble *v = data;
    if (tess_triangle_vertices < 3 * 64) {
        tess_tri[tess_triangle_vertices][0] = v[0];
        tess_tri[tess_triangle_vertices][1] = v[1];
    }
    tess_triangle_vertices++;
}

static void tess_fan_shortcut(void)
{
    static GLdouble contour[5][3] = { { 3, 2, 0 }, { 0, 0, 0 }, { 3, 1, 0 }, { 3, 3, 0 },
                                      { 1, 0, 0 } };
    GLUtesselator *t = gluNewTess();
    check(t != NULL, "gluNewTess");
    if (!t)
        return;
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)tess_vertex);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)tess_combine);
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    for (int i = 0; i < 5; i++)
        gluTessVertex(t, contour[i], contour[i]);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    gluDeleteTess(t);
    check(tess_pooled == 3, "the self-crossing contour's three crossings made by COMBINE");
    check(tess_triangle_vertices % 3 == 0 && tess_triangle_vertices <= 3 * 64,
          "whole triangles");
    int wrong = 0;
    for (int iy = 0; iy < 97; iy++)
        for (int ix = 0; ix < 97; ix++) {
            const double x = 3.0 * (ix + 0.5371) / 97, y = 3.0 * (iy + 0.4417) / 97;
            int winding = 0;
            for (int i = 0; i < 5; i++) {
                const double *a = contour[i], *b = contour[(i + 1) % 5];
                if ((a[1] <= y) != (b[1] <= y) &&
                    a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) > x)
                    winding += b[1] > a[1] ? 1 : -1;
            }
            int covered = 0;
            for (int k = 0; k + 2 < tess_triangle_vertices && k + 2 < 3 * 64; k += 3) {
                double e[3];
                for (int q = 0; q < 3; q++) {
                    const double *p = tess_tri[k + q], *r = tess_tri[k + (q + 1) % 3];
                    e[q] = (r[0] - p[0]) * (y - p[1]) - (r[1] - p[1]) * (x - p[0]);
                }
                covered += (e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0);
            }
            wrong += covered != (winding & 1);
        }
    check(wrong == 0, "the tessellated contour covers its ODD region, each point once");
}

/* Bitmaps (issue 16): a zero-size glBitmap compiled into a list moves the raster
 * position (Mesa 22: GL_OUT_OF_MEMORY, no move); a bitmap is drawn with the fragment
 * state of its call and fogged with the raster distance (Mesa 22 keeps glyphs in a
 * cache drawn later with the state of then, and does not fog them). */
static void bitmaps(void)
{
    unsigned char buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16), "a bitmap context");
    if (!ctx)
        return;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos2i(2, 3);
    glNewList(1, GL_COMPILE);
    glBitmap(0, 0, 0.0f, 0.0f, 4.0f, 5.0f, NULL);
    glEndList();
    glCallList(1);
    GLfloat pos[4] = {0};
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    check(glGetError() == GL_NO_ERROR && pos[0] == 6.0f && pos[1] == 8.0f,
          "a compiled zero-size glBitmap moves the raster position, without an error");

    static const GLubyte ones[4 * 4] = {0xff, 0, 0, 0, 0xff, 0, 0, 0,
                                         0xff, 0, 0, 0, 0xff, 0, 0, 0};
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(4, 4);
    glBitmap(8, 4, 0.0f, 0.0f, 0.0f, 0.0f, ones); /* fails the depth test of its call */
    glDisable(GL_DEPTH_TEST);
    glFinish();
    check(buffer[(4 * 16 + 5) * 4] == 0, "a bitmap is depth-tested with the state of its call");

    const GLfloat grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glFogfv(GL_FOG_COLOR, grey);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRasterPos2i(4, 10); /* the raster distance is above 10: all fog */
    glBitmap(8, 4, 0.0f, 0.0f, 0.0f, 0.0f, ones);
    glDisable(GL_FOG);
    glFinish();
    const unsigned char *p = &buffer[(11 * 16 + 5) * 4];
    check(p[0] == 128 && p[1] == 128 && p[2] == 128, "a bitmap is fogged by the raster distance");
    OSMesaDestroyContext(ctx);
}

/* glDrawPixels' transfer where Mesa 22 differs (issue 16): index shift and offset on
 * colour and stencil indices, GL_BITMAP indices, the blue and alpha maps, S_TO_S. */
static void draw_pixels_transfer(void)
{
    unsigned char buffer[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8), "a pixels context");
    if (!ctx)
        return;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 8, 0, 8, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLfloat ramp[8];
    for (int i = 0; i < 8; i++)
        ramp[i] = (float)i / 7.0f;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, ramp);
    const GLubyte one = 1;
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    glRasterPos2i(0, 0);
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &one);
    const GLubyte bit = 0x80;
    glRasterPos2i(1, 0);
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_BITMAP, &bit);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    const GLfloat full[2] = {1.0f, 1.0f};
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, full);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, full);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    const GLubyte dark[4] = {0, 0, 0, 0};
    glRasterPos2i(2, 0);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, dark);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glRasterPos2i(0, 1);
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &one);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glRasterPos2i(1, 1);
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_BITMAP, &bit);
    const GLfloat s_to_s[2] = {9.0f, 200.0f};
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, s_to_s);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glRasterPos2i(2, 1);
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &one);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    /* A fractional raster position is not rounded: 3.6 with zoom 1 covers centre 4.5. */
    const GLubyte white[4] = {255, 255, 255, 255};
    glRasterPos2f(3.6f, 3.0f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glFinish();
    check(glGetError() == GL_NO_ERROR, "the transfer draws give no error");
    check(buffer[0] == 109, "a colour index is shifted and offset (1 -> 3) before I_TO_R");
    check(buffer[4] == 109,
          "a GL_BITMAP colour index is 1, shifted and offset likewise");
    check(buffer[8 + 2] == 255 && buffer[8 + 3] == 255, "B_TO_B and A_TO_A map blue and alpha");
    check(buffer[(3 * 8 + 4) * 4] == 255 && buffer[(3 * 8 + 3) * 4] == 0,
          "a fractional raster position is not rounded");
    GLubyte st[3] = {0, 0, 0};
    glReadPixels(0, 1, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    check(st[0] == 4, "a stencil index is shifted (1 << 2)");
    check(st[1] == 1, "GL_STENCIL_INDEX with GL_BITMAP draws the bits");
    check(st[2] == 200, "S_TO_S maps stencil index 1 to its entry");
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check(glGetError() == GL_NO_ERROR, "glDrawPixels of a NULL image is no error");
    /* glReadPixels as GL_FLOAT through a scale clamps to [0, 1] (4.3.2). */
    glPixelTransferf(GL_RED_SCALE, 4.0f);
    GLfloat red = 0.0f;
    glReadPixels(0, 0, 1, 1, GL_RED, GL_FLOAT, &red);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    check(glGetError() == GL_NO_ERROR && red == 1.0f, "a scaled GL_FLOAT read clamps to 1");
    /* glCopyPixels(GL_STENCIL) applies the index offset too. */
    glPixelTransferi(GL_INDEX_OFFSET, 5);
    glRasterPos2i(4, 1);
    glCopyPixels(0, 1, 1, 1, GL_STENCIL);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    GLubyte copied = 0;
    glReadPixels(4, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &copied);
    check(glGetError() == GL_NO_ERROR && copied == 9, "glCopyPixels(GL_STENCIL) offsets the index (4 + 5)");
    OSMesaDestroyContext(ctx);
}

int main(void)
{
    static unsigned char buffer[4 * 4 * 4];
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL); /* 8 stencil bits, as Mesa */
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4), "a context");
    if (!ctx)
        return 1;
    GLint stencil = -1;
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    check(stencil == 8, "GL_STENCIL_BITS is 8, as Mesa's (probe.osmesa_sizes compares)");
    OSMesaDestroyContext(ctx);

    /* A request PGL cannot satisfy (more depth than 24 bits, more than 8 stencil bits)
     * is met as Mesa meets one it cannot: a context with the nearest buffers there are,
     * 8 stencil bits and Mesa's depth bits for the request (probe.osmesa_sizes holds
     * those, and the 16 accumulation bits, against Mesa). */
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 64, 16, 64, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4),
          "a context for depth 64, stencil 16, accumulation 64");
    if (!ctx)
        return 1;
    GLint accum = -1, depth = -1;
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    glGetIntegerv(GL_ACCUM_RED_BITS, &accum);
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    check(stencil == 8 && accum == 16, "asking for stencil and accumulation bits gives 8 and 16");
    check(depth == 24, "and the 24 depth bits Mesa gives");
    /* The accumulation clear value -1 as an integer: the most negative one (6.1.2),
     * where Mesa answers -(2^31 - 1). */
    glClearAccum(-1.0f, -2.0f, 1.0f, 0.0f);
    GLint clear[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_ACCUM_CLEAR_VALUE, clear);
    check(clear[0] == INT32_MIN && clear[1] == INT32_MIN && clear[2] == INT32_MAX && clear[3] == 0,
          "glGetIntegerv(GL_ACCUM_CLEAR_VALUE) maps -1 to the most negative integer");
    OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    check(ctx && OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4), "a context asking for stencil");
    if (!ctx)
        return 1;
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    check(stencil == 8, "asking for stencil bits gives 8");
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strcmp(ext, "GL_EXT_rescale_normal") == 0,
          "GL_EXTENSIONS names the one extension PGL has");
    OSMesaDestroyContext(ctx);
    lists_in_begin_end();
    glu_and_postprocess();
    textures();
    color_ops();
    stencil_bitmap();
    offset_other_mode();
    stipple_clipped_polygon();
    stipple_textured();
    fuzz_found();
    select_feedback();
    eval_keeps_current_alpha();
    eval_mesh_quads();
    accum_return_frame();
    smooth_coverage();
    smooth_line_perspective();
    tess_fan_shortcut();
    bitmaps();
    draw_pixels_transfer();
    if (failures)
        return 1;
    printf("differences from Mesa: all checks passed\n");
    return 0;
}
