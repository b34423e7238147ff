/* Scene: polygon offset and the line and polygon stipples (GL 1.1 sections 3.5.5, 3.4.2,
 * 3.5.2), one picture per argument:
 *   offset_fill, offset_line, offset_point: the hidden-line idiom, a lit wavy surface in
 *     perspective (so the depth slopes differ from quad to quad) drawn filled, then its
 *     wireframe (or its vertices) drawn over it in GL_LINE (GL_POINT) mode; the offset
 *     pushes the fill back (GL_POLYGON_OFFSET_FILL, factor 1 units 1) or pulls the lines
 *     or points forward (factor -1 units -1). Without an offset of the right size the
 *     wireframe breaks up where the depths tie.
 *   lines: dashed GL_LINES (the pattern starts again at each segment), strips and loops
 *     (it carries on from segment to segment), patterns and factors from 1 to 256,
 *     factors outside [1, 256] (clamped), wide stippled lines, a glBegin starting the
 *     pattern again; and outlines of triangles, a quad, a polygon, a triangle strip in
 *     GL_LINE mode, stippled.
 *   lines_clipped: stippled strips, loops, lines and outlines (triangles, a fan) that
 *     clipping cuts.
 *   polygon: a 32 x 32 polygon stipple on overlapping polygons (flat and smooth, a
 *     strip, a quad crossing the window's edge), the pattern set twice: once with the
 *     default unpack settings, once with GL_UNPACK_LSB_FIRST, skip pixels and rows and a
 *     row length, in a display list compiled before the settings change back.
 * Depth is 24 bits, as an OSMesa context with a 24-bit request has it. (Textured
 * stippled polygons are not here: Mesa 22 samples them otherwise than the same polygons
 * unstippled, docs/differences.md; api.differences holds PGL's.) */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120, GRID = 10 };

static float surface_z(int i, int j)
{
    return 0.25f * sinf(0.7f * (float)i) * cosf(0.5f * (float)j);
}

static void surface_vertex(int i, int j)
{
    const float x = -1.0f + 2.0f * (float)i / GRID, y = -1.0f + 2.0f * (float)j / GRID;
    /* The normal of z = f(x, y), roughly: enough for lighting to vary. */
    const float dzdi = surface_z(i + 1, j) - surface_z(i - 1, j);
    const float dzdj = surface_z(i, j + 1) - surface_z(i, j - 1);
    glNormal3f(-dzdi * 2.5f, -dzdj * 2.5f, 1.0f);
    glVertex3f(x, y, surface_z(i, j));
}

static void surface(void)
{
    for (int j = 0; j < GRID; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= GRID; i++) {
            surface_vertex(i, j + 1);
            surface_vertex(i, j);
        }
        glEnd();
    }
}

static void hidden_line(const char *mode)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)W / H, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    const GLfloat diffuse[4] = {0.9f, 0.7f, 0.3f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    if (!strcmp(mode, "offset_fill")) {
        glPolygonOffset(1.0f, 1.0f);
        glEnable(GL_POLYGON_OFFSET_FILL);
    }
    surface();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);

    glColor3f(0.05f, 0.05f, 0.05f);
    if (!strcmp(mode, "offset_point")) {
        glPointSize(2.0f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glPolygonOffset(-1.0f, -1.0f);
        glEnable(GL_POLYGON_OFFSET_POINT);
    } else {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        if (!strcmp(mode, "offset_line")) {
            glPolygonOffset(-1.0f, -1.0f);
            glEnable(GL_POLYGON_OFFSET_LINE);
        }
    }
    surface();
    /* GL lines and points are never offset: these tie with the surface and lose. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    surface_vertex(2, 3);
    surface_vertex(8, 3);
    glEnd();
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void lines(void)
{
    ortho();
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LINE_STIPPLE);
    static const struct { GLint factor; GLushort pattern; } dash[] = {
        {1, 0x00FF}, {2, 0x0F0F}, {1, 0xAAAA}, {3, 0x1C47}, {0, 0x3F07}, {300, 0xFF00},
        {4, 0x5555}, {1, 0xFFFF}, {256, 0x0001},
    };
    for (int k = 0; k < 9; k++) {
        glLineStipple(dash[k].factor, dash[k].pattern);
        const float y = 4.5f + 6.0f * (float)k;
        /* GL_LINES: two segments, each starting the pattern. */
        glBegin(GL_LINES);
        glColor3f(1.0f, 0.3f, 0.2f);
        glVertex2f(2.5f, y);
        glColor3f(0.2f, 1.0f, 0.3f);
        glVertex2f(40.5f, y + 2.0f);
        glVertex2f(42.5f, y);
        glVertex2f(70.3f, y + 3.7f);
        glEnd();
        /* A strip: the pattern carries on at the corners. */
        glColor3f(0.4f, 0.6f, 1.0f);
        glBegin(GL_LINE_STRIP);
        glVertex2f(74.5f, y);
        glVertex2f(87.5f, y + 4.0f);
        glVertex2f(99.5f, y);
        glVertex2f(112.25f, y + 4.5f);
        glVertex2f(125.5f, y);
        glEnd();
    }
    /* Loops, one y-major, and a wide stippled strip. */
    glLineStipple(2, 0x33FF);
    glColor3f(1.0f, 1.0f, 0.3f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(130.5f, 4.5f);
    glVertex2f(155.5f, 8.5f);
    glVertex2f(150.5f, 50.5f);
    glVertex2f(133.5f, 40.5f);
    glEnd();
    glLineWidth(3.0f);
    glLineStipple(3, 0x0F3F);
    glBegin(GL_LINE_STRIP);
    glColor3f(1.0f, 0.5f, 1.0f);
    glVertex2f(4.5f, 62.5f);
    glVertex2f(60.5f, 70.5f);
    glColor3f(0.5f, 1.0f, 1.0f);
    glVertex2f(66.5f, 116.5f);
    glEnd();
    glLineWidth(1.0f);

    /* Outlines in GL_LINE mode. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x0F0F);
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_TRIANGLES);
    glVertex2f(76.5f, 62.5f);
    glVertex2f(102.5f, 64.5f);
    glVertex2f(86.5f, 90.5f);
    glVertex2f(106.5f, 62.5f);
    glVertex2f(126.5f, 70.5f);
    glVertex2f(108.5f, 92.5f);
    glEnd();
    glLineStipple(2, 0x3333);
    glBegin(GL_QUADS);
    glVertex2f(130.5f, 60.5f);
    glVertex2f(156.5f, 60.5f);
    glVertex2f(156.5f, 84.5f);
    glVertex2f(130.5f, 84.5f);
    glEnd();
    glLineStipple(1, 0x00FF);
    glBegin(GL_POLYGON);
    glVertex2f(76.5f, 96.5f);
    glVertex2f(96.5f, 94.5f);
    glVertex2f(104.5f, 110.5f);
    glVertex2f(90.5f, 118.5f);
    glVertex2f(74.5f, 112.5f);
    glEnd();
    glLineStipple(1, 0x1F1F);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(110.5f, 96.5f);
    glVertex2f(114.5f, 116.5f);
    glVertex2f(128.5f, 98.5f);
    glVertex2f(134.5f, 117.5f);
    glVertex2f(150.5f, 97.5f);
    glEnd();
}

/* Stippled lines that clipping cuts: the counter carries on past the part of a strip
 * outside the window (which takes no steps, being clipped away before stippling), and
 * outlines of triangles and a fan that cross the window's edge; then a strip in
 * perspective through the near plane. */
static void lines_clipped(void)
{
    ortho();
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F3F);
    glColor3f(1.0f, 0.8f, 0.3f);
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k < 9; k++)
        glVertex2f(-20.5f + 24.0f * (float)k, k % 2 ? 30.5f : -12.5f);
    glEnd();
    glLineStipple(1, 0x00FF);
    glColor3f(0.3f, 0.8f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-30.5f, 40.5f);
    glVertex2f(60.5f, 36.5f);
    glVertex2f(70.5f, 70.5f);
    glVertex2f(-10.5f, 60.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(150.5f, 40.5f);
    glVertex2f(175.5f, 60.5f);
    glVertex2f(140.5f, 70.5f);
    glVertex2f(100.5f, 40.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x0F0F);
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_TRIANGLES);
    glVertex2f(120.5f, 80.5f);
    glVertex2f(180.5f, 90.5f);
    glVertex2f(130.5f, 130.5f);
    glEnd();
    /* A fan across the top edge: each triangle is a polygon of its own, so the counter
     * starts again at each (a clipped GL_POLYGON's later triangles are where Mesa and
     * GL 1.1 part: docs/differences.md, api.differences). */
    glLineStipple(3, 0x5F5F);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(80.5f, 76.5f);
    glVertex2f(110.5f, 84.5f);
    glVertex2f(104.5f, 125.5f);
    glVertex2f(84.5f, 130.5f);
    glVertex2f(74.5f, 100.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    glViewport(0, 70, 70, 50);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.7, 0.7, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLineStipple(1, 0x33FF);
    glBegin(GL_LINE_STRIP);
    glColor3f(1.0f, 0.4f, 0.4f);
    glVertex3f(-0.8f, -0.5f, 0.5f); /* behind the near plane */
    glColor3f(0.4f, 1.0f, 0.4f);
    glVertex3f(-0.5f, -0.4f, -6.0f);
    glVertex3f(2.0f, 1.5f, -8.0f);
    glColor3f(0.4f, 0.4f, 1.0f);
    glVertex3f(0.6f, -1.0f, -3.0f);
    glVertex3f(-1.5f, 0.5f, -4.0f);
    glEnd();
}

/* A 32 x 32 pattern, row r bit c (c = 0 the leftmost), as bytes MSB first. */
static void make_pattern(GLubyte bytes[128])
{
    for (int r = 0; r < 32; r++)
        for (int c = 0; c < 32; c++) {
            const int on = ((r / 4 + c / 4) % 2 == 0) || (r == c) || (c == 31 - r);
            if (on)
                bytes[r * 4 + c / 8] |= (GLubyte)(0x80 >> (c % 8));
        }
}

static void polygons(void)
{
    ortho();
    GLubyte pattern[128] = {0};
    make_pattern(pattern);
    glPolygonStipple(pattern);
    glEnable(GL_POLYGON_STIPPLE);
    glShadeModel(GL_FLAT);
    glColor3f(0.9f, 0.3f, 0.2f);
    glRectf(5.0f, 5.0f, 75.0f, 70.0f);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.9f, 0.3f);
    glVertex2f(40.0f, 20.0f);
    glColor3f(0.2f, 0.3f, 0.9f);
    glVertex2f(110.0f, 30.0f);
    glColor3f(0.9f, 0.9f, 0.2f);
    glVertex2f(60.0f, 100.0f);
    glEnd();

    /* The same shape of pattern given LSB first with skips and a row length, compiled
     * into a list: the list keeps the pattern as read then. */
    GLubyte packed[8 * 40] = {0};
    for (int r = 0; r < 32; r++)
        for (int c = 0; c < 32; c++) {
            const int on = (c / 2 + r / 3) % 3 == 0;
            const int k = 5 + c; /* skip 5 pixels */
            if (on)
                packed[(size_t)(r + 2) * 8 + (size_t)(k / 8)] |= (GLubyte)(1u << (k % 8));
        }
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPolygonStipple(packed);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glCallList(list);
    glColor3f(0.8f, 0.4f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(90.0f, 50.0f);
    glVertex2f(175.0f, 55.0f);
    glVertex2f(170.0f, 115.0f);
    glVertex2f(95.0f, 110.0f);
    glEnd();
    glPopAttrib();
    /* Back to the first pattern: a strip over everything. */
    glColor3f(0.3f, 0.9f, 0.9f);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(0.0f, 80.0f);
    glVertex2f(10.0f, 118.0f);
    glVertex2f(150.0f, 2.0f);
    glVertex2f(158.0f, 40.0f);
    glEnd();
    /* Lines and outlines are not stippled by it. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(2.5f, 110.5f);
    glVertex2f(80.5f, 112.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glRectf(120.5f, 70.5f, 150.5f, 100.5f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png offset_fill|offset_line|offset_point|lines|polygon\n",
                argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    const char *what = argv[2];
    if (!strncmp(what, "offset_", 7))
        hidden_line(what);
    else if (!strcmp(what, "lines"))
        lines();
    else if (!strcmp(what, "lines_clipped"))
        lines_clipped();
    else if (!strcmp(what, "polygon"))
        polygons();
    else {
        fprintf(stderr, "unknown scene %s\n", what);
        return 2;
    }
    glFinish();
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
