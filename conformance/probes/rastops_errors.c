/* Probe: polygon offset and the stipples (GL 1.1 sections 3.5.5, 3.4.2, 3.5.2): initial
 * state, what glGet and glIsEnabled answer, the factor's clamp, the glBegin/glEnd
 * errors (also from a display list), glPushAttrib with GL_POLYGON_BIT, GL_LINE_BIT,
 * GL_POLYGON_STIPPLE_BIT and GL_ENABLE_BIT, and the polygon stipple's bytes through
 * glPolygonStipple and glGetPolygonStipple under unpack and pack settings (LSB first,
 * skips, row length, alignment; the bytes around what is written show what is left). */
#include <stdio.h>
#include <string.h>

#include "probe.h"

static void print_state(const char *when)
{
    GLfloat f[2];
    GLint i[2];
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f[0]);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &f[1]);
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &i[0]);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &i[1]);
    printf("%s: offset %g %g, stipple 0x%04x x%d, enabled fill %d line %d point %d "
           "line stipple %d polygon stipple %d\n",
           when, (double)f[0], (double)f[1], (unsigned)i[0], i[1],
           glIsEnabled(GL_POLYGON_OFFSET_FILL), glIsEnabled(GL_POLYGON_OFFSET_LINE),
           glIsEnabled(GL_POLYGON_OFFSET_POINT), glIsEnabled(GL_LINE_STIPPLE),
           glIsEnabled(GL_POLYGON_STIPPLE));
    GLboolean b = GL_FALSE;
    glGetBooleanv(GL_POLYGON_STIPPLE, &b);
    printf("  glGetBooleanv(GL_POLYGON_STIPPLE) = %d\n", b);
    probe_error("  queries");
}

static void print_bytes(const char *what, const GLubyte *bytes, int n)
{
    printf("%s:", what);
    for (int k = 0; k < n; k++)
        printf("%s%02x", k % 16 ? " " : "\n  ", bytes[k]);
    printf("\n");
}

static void set_pack(GLenum base, GLboolean lsb, GLint skip_pixels, GLint skip_rows,
                     GLint row_length, GLint alignment)
{
    const int pack = base == GL_PACK_SWAP_BYTES;
    glPixelStorei(pack ? GL_PACK_LSB_FIRST : GL_UNPACK_LSB_FIRST, lsb);
    glPixelStorei(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, skip_pixels);
    glPixelStorei(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, skip_rows);
    glPixelStorei(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, row_length);
    glPixelStorei(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, alignment);
}

int main(void)
{
    OSMesaContext ctx = probe_context(16, 16);
    print_state("initial");
    GLubyte mask[512];
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    print_bytes("initial pattern (then 4 bytes past it)", mask, 132);

    glPolygonOffset(2.5f, -3.0f);
    glLineStipple(3, 0xBEEF);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glEnable(GL_LINE_STIPPLE);
    print_state("set");
    glLineStipple(0, 0x1234);
    print_state("factor 0");
    glLineStipple(-5, 0x1234);
    print_state("factor -5");
    glLineStipple(1000, 0x1234);
    print_state("factor 1000");
    glLineStipple(256, 0xFFFF);
    print_state("factor 256");

    /* Between glBegin and glEnd: refused, nothing changed. */
    glBegin(GL_TRIANGLES);
    glPolygonOffset(9.0f, 9.0f);
    glEnd();
    probe_error("glPolygonOffset inside glBegin/glEnd");
    glBegin(GL_LINES);
    glLineStipple(7, 0x0001);
    glEnd();
    probe_error("glLineStipple inside glBegin/glEnd");
    GLubyte zero[128] = {0};
    glBegin(GL_POINTS);
    glPolygonStipple(zero);
    glEnd();
    probe_error("glPolygonStipple inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glGetPolygonStipple(mask);
    glEnd();
    probe_error("glGetPolygonStipple inside glBegin/glEnd");
    print_state("after the refused calls");

    /* From a display list: executed like the calls, refused inside glBegin/glEnd. */
    GLuint list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glPolygonOffset(-1.0f, -2.0f);
    glLineStipple(4, 0x0F0F);
    glEndList();
    probe_error("compiling glPolygonOffset, glLineStipple");
    print_state("after compiling");
    glCallList(list);
    print_state("after calling");
    glNewList(list + 1, GL_COMPILE);
    glPolygonOffset(5.0f, 5.0f);
    glEndList();
    glBegin(GL_TRIANGLES);
    glCallList(list + 1);
    glEnd();
    probe_error("calling glPolygonOffset's list inside glBegin/glEnd");
    print_state("after that");

    /* The attribute groups. */
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonOffset(0.0f, 0.0f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glEnable(GL_POLYGON_STIPPLE);
    glLineStipple(1, 0x0001);
    print_state("GL_POLYGON_BIT pushed, changed");
    glPopAttrib();
    print_state("popped (line stipple stays)");
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(9, 0x00F0);
    glDisable(GL_LINE_STIPPLE);
    glPolygonOffset(1.0f, 1.0f);
    glPopAttrib();
    print_state("GL_LINE_BIT pushed, changed, popped (offset stays)");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glDisable(GL_LINE_STIPPLE);
    glEnable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    print_state("GL_ENABLE_BIT pushed, changed, popped");

    /* The pattern's bytes: a pattern with every row different. */
    GLubyte pattern[128];
    for (int k = 0; k < 128; k++)
        pattern[k] = (GLubyte)(k * 37 + 11);
    glPolygonStipple(pattern);
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    print_bytes("default settings", mask, 132);
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPolygonStipple(zero);
    glPopAttrib();
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    printf("GL_POLYGON_STIPPLE_BIT restores the pattern: %s\n",
           memcmp(mask, pattern, 128) ? "no" : "yes");

    set_pack(GL_PACK_SWAP_BYTES, GL_TRUE, 0, 0, 0, 4);
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    print_bytes("pack LSB first", mask, 132);
    set_pack(GL_PACK_SWAP_BYTES, GL_FALSE, 3, 1, 40, 2);
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    print_bytes("pack skip pixels 3, skip rows 1, row length 40, alignment 2", mask, 6 * 34);
    set_pack(GL_PACK_SWAP_BYTES, GL_TRUE, 13, 0, 0, 8);
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    print_bytes("pack LSB first, skip pixels 13, alignment 8", mask, 8 * 33);
    set_pack(GL_PACK_SWAP_BYTES, GL_FALSE, 0, 0, 0, 4);

    /* Unpack: the same bytes read with other settings, then read back plainly. */
    set_pack(GL_UNPACK_SWAP_BYTES, GL_TRUE, 5, 2, 48, 1);
    GLubyte source[8 * 40];
    for (size_t k = 0; k < sizeof source; k++)
        source[k] = (GLubyte)(k * 13 + 7);
    glPolygonStipple(source);
    set_pack(GL_UNPACK_SWAP_BYTES, GL_FALSE, 0, 0, 0, 4);
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    print_bytes("unpack LSB first, skip pixels 5, skip rows 2, row length 48", mask, 128);
    /* Compiled: the list keeps the pattern read under the settings of compilation. */
    set_pack(GL_UNPACK_SWAP_BYTES, GL_FALSE, 9, 0, 0, 2);
    glNewList(list, GL_COMPILE);
    glPolygonStipple(source);
    glEndList();
    set_pack(GL_UNPACK_SWAP_BYTES, GL_FALSE, 0, 0, 0, 4);
    for (size_t k = 0; k < sizeof source; k++)
        source[k] = 0;
    glPolygonStipple(pattern);
    glCallList(list);
    memset(mask, 0xA5, sizeof mask);
    glGetPolygonStipple(mask);
    print_bytes("compiled under skip pixels 9, alignment 2, source cleared since", mask, 128);
    probe_error("the pattern calls");

    probe_done(ctx);
    return 0;
}
