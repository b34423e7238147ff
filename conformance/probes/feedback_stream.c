/* Probe: feedback (GL 1.1 section 5.3), PGL's stream against Mesa's as text: every
 * feedback type; points, lines, strips and loops, triangles, strips, fans, quads, quad
 * strips and polygons; clipped and culled polygons, polygon modes GL_LINE and GL_POINT
 * (and the GL_LINE_RESET_TOKEN of polygon outlines, which start the stipple counter
 * again per triangle, per quad, once per polygon); flat and smooth colours, lighting,
 * current and per-vertex texture coordinates, the clip w of a perspective projection;
 * glPassThrough between primitives, from a display list, primitives from vertex arrays
 * and display lists; the overflow (a cut record, -1); glRenderMode's counts.
 *
 * Each section is one feedback pass of numbered objects (one glBegin/glEnd each). Run
 * under mpiexec with partitioned streams, each rank draws the objects select_share()
 * gives it, and every rank must print the one-rank answer.
 *
 * Left out where PGL and Mesa differ (docs/differences.md, api.differences): any
 * glEdgeFlag call in a feedback pass makes Mesa 22 feed back nothing at all; a size-0
 * buffer; polygon offset, which Mesa adds to the vertices fed back. And the first segment of a line strip or loop and every
 * segment of GL_LINES start the stipple counter (3.4.2), so GL 1.1 marks them
 * GL_LINE_RESET_TOKEN; Mesa 22 marks them GL_LINE_TOKEN. The line-primitive sections
 * print both tokens alike, and api.differences checks PGL's tokens. */
#include <stdio.h>

#include "probe.h"
#include "select_print.h"

#define FB_SIZE 4096
static GLfloat fb[FB_SIZE];
static int object_number;

static void pass_begin(const char *what, GLenum type)
{
    printf("== %s\n", what);
    glFeedbackBuffer(FB_SIZE, type, fb);
    GLint r = glRenderMode(GL_FEEDBACK);
    printf("  entering: %d, error %s\n", r, probe_error_name(glGetError()));
    object_number = 0;
}

static void pass_end(GLenum type, int lines_alike)
{
    GLint n = glRenderMode(GL_RENDER);
    printf("  values: %d, error %s\n", n, probe_error_name(glGetError()));
    print_feedback(fb, n, type, lines_alike);
}

/* Whether this rank draws the next object (see select_print.h). */
static int next_object(void)
{
    return select_mine(object_number++);
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 48, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Every object sets the colours it is drawn with: a rank that draws only some objects
 * must have the same current colour at each as one rank drawing all. */
static void tri(float x, float y, float s, float z)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(x, y, z);
    glColor3f(0, 1, 0);
    glVertex3f(x + s, y, z);
    glColor3f(0, 0, 1);
    glVertex3f(x, y + s, z);
    glEnd();
}

static void shapes(GLenum type, int lines_alike)
{
    /* One of each primitive type; every object drawn by one rank. */
    if (next_object()) {
        glBegin(GL_POINTS);
        glColor3f(0.25f, 0.5f, 0.75f);
        glVertex3f(5, 5, 0.5f);
        glVertex3f(100, 5, 0); /* clipped away */
        glVertex3f(6, 7, -0.5f);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_LINES);
        glColor3f(1, 1, 0);
        glVertex2f(1, 1);
        glVertex2f(10, 1);
        glVertex2f(1, 5);
        glColor3f(0, 1, 1);
        glVertex2f(10, 5);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_LINE_STRIP);
        glColor3f(0.5f, 0, 1);
        glVertex2f(-10, 1);
        glVertex2f(10, 1);
        glVertex2f(10, 100);
        glVertex2f(20, 10);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_LINE_LOOP);
        glColor3f(1, 0.5f, 0);
        glVertex2f(1, 1);
        glVertex2f(10, 1);
        glVertex2f(10, 10);
        glEnd();
    }
    if (next_object())
        tri(20, 20, 10, 0.25f);
    if (next_object()) {
        glBegin(GL_TRIANGLE_STRIP);
        glColor3f(1, 0, 0);
        glVertex2f(30, 1);
        glVertex2f(40, 1);
        glColor3f(0, 1, 0);
        glVertex2f(30, 10);
        glVertex2f(40, 10);
        glColor3f(0, 0, 1);
        glVertex2f(30, 20);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_TRIANGLE_FAN);
        glColor3f(0.2f, 0.4f, 0.6f);
        glVertex2f(50, 10);
        glVertex2f(60, 10);
        glVertex2f(58, 16);
        glVertex2f(52, 18);
        glVertex2f(44, 12);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_QUADS);
        glColor3f(1, 0, 0);
        glVertex2f(1, 30);
        glVertex2f(10, 30);
        glColor3f(0, 1, 0);
        glVertex2f(10, 40);
        glVertex2f(1, 40);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_QUAD_STRIP);
        glColor3f(0.6f, 0.4f, 0.2f);
        glVertex2f(12, 30);
        glVertex2f(12, 40);
        glVertex2f(18, 30);
        glVertex2f(18, 40);
        glVertex2f(24, 31);
        glVertex2f(24, 41);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_POLYGON);
        glColor3f(0.1f, 0.9f, 0.3f);
        glVertex2f(30, 30);
        glVertex2f(40, 30);
        glVertex2f(42, 35);
        glVertex2f(40, 40);
        glVertex2f(30, 40);
        glEnd();
    }
    (void)type;
    (void)lines_alike;
}

int main(void)
{
    OSMesaContext ctx = probe_context(64, 48);
    GLint v;
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    probe_int("initial GL_FEEDBACK_BUFFER_TYPE is GL_2D", v == GL_2D);
    ortho();

    static const GLenum types[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                   GL_4D_COLOR_TEXTURE};
    static const char *const type_names[] = {"GL_2D", "GL_3D", "GL_3D_COLOR",
                                             "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"};
    glTexCoord4f(0.5f, 0.25f, 2, 1);
    for (int t = 0; t < 5; t++) {
        char what[80];
        snprintf(what, sizeof what, "every primitive, %s", type_names[t]);
        pass_begin(what, types[t]);
        shapes(types[t], 1);
        pass_end(types[t], 1);
    }

    pass_begin("flat shading, GL_3D_COLOR", GL_3D_COLOR);
    glShadeModel(GL_FLAT);
    shapes(GL_3D_COLOR, 1);
    glShadeModel(GL_SMOOTH);
    pass_end(GL_3D_COLOR, 1);

    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    pass_begin("polygon mode GL_LINE, GL_2D", GL_2D);
    shapes(GL_2D, 0);
    pass_end(GL_2D, 1);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F0F);
    pass_begin("polygon mode GL_LINE, stippled: polygon outlines' reset tokens", GL_2D);
    /* Unclipped: Mesa starts the counter again at each triangle of a clipped polygon,
     * GL 1.1 once per polygon (docs/differences.md). */
    if (next_object())
        tri(20, 20, 10, 0.25f);
    if (next_object()) {
        glBegin(GL_TRIANGLE_STRIP);
        glVertex2f(30, 1);
        glVertex2f(40, 1);
        glVertex2f(30, 10);
        glVertex2f(40, 10);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_QUADS);
        glVertex2f(1, 30);
        glVertex2f(10, 30);
        glVertex2f(10, 40);
        glVertex2f(1, 40);
        glVertex2f(11, 30);
        glVertex2f(20, 30);
        glVertex2f(20, 40);
        glVertex2f(11, 40);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_POLYGON);
        glVertex2f(30, 30);
        glVertex2f(40, 30);
        glVertex2f(42, 35);
        glVertex2f(40, 40);
        glVertex2f(30, 40);
        glEnd();
    }
    pass_end(GL_2D, 0);
    glDisable(GL_LINE_STIPPLE);
    glPolygonMode(GL_FRONT, GL_POINT);
    glPolygonMode(GL_BACK, GL_FILL);
    pass_begin("front GL_POINT, back GL_FILL", GL_2D);
    shapes(GL_2D, 0);
    pass_end(GL_2D, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    pass_begin("clipped and culled triangles", GL_3D);
    if (next_object())
        tri(-10, 1, 20, 0);
    if (next_object())
        tri(50, 40, 20, 0);
    if (next_object())
        tri(10, 10, 10, 1.5f); /* beyond the far plane */
    glEnable(GL_CULL_FACE);
    if (next_object()) {
        glBegin(GL_TRIANGLES); /* clockwise: culled */
        glVertex2f(1, 1);
        glVertex2f(1, 10);
        glVertex2f(10, 1);
        glEnd();
    }
    if (next_object())
        tri(5, 5, 5, 0);
    glCullFace(GL_FRONT);
    if (next_object())
        tri(5, 5, 5, 0);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);
    glEnable(GL_CLIP_PLANE0);
    {
        const GLdouble plane[4] = {-1, 0, 0, 25};
        glClipPlane(GL_CLIP_PLANE0, plane);
    }
    if (next_object())
        tri(20, 20, 10, 0);
    glDisable(GL_CLIP_PLANE0);
    pass_end(GL_3D, 1);

    pass_begin("perspective, GL_4D_COLOR_TEXTURE", GL_4D_COLOR_TEXTURE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    if (next_object()) {
        glBegin(GL_TRIANGLES);
        glColor3f(0.3f, 0.6f, 0.9f);
        glTexCoord2f(0, 0);
        glVertex3f(0, 0, -2);
        glTexCoord2f(1, 0);
        glVertex3f(1, 0, -3);
        glTexCoord2f(0, 1);
        glVertex3f(0, 1, -5);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_TRIANGLES); /* crosses the near plane */
        glColor3f(1, 0, 0);
        glTexCoord2f(0.5f, 0.5f);
        glVertex3f(0, 0, -0.5f);
        glVertex3f(1, 0, -3);
        glVertex3f(0, 1, -3);
        glEnd();
    }
    glDepthRange(0.25, 0.75);
    if (next_object()) {
        glBegin(GL_POINTS);
        glColor3f(0, 1, 0);
        glTexCoord2f(0.5f, 0.25f);
        glVertex3f(0.1f, 0.2f, -4);
        glEnd();
    }
    glDepthRange(0, 1);
    ortho();
    pass_end(GL_4D_COLOR_TEXTURE, 1);

    pass_begin("lighting, GL_3D_COLOR", GL_3D_COLOR);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    {
        const GLfloat pos[4] = {0, 0, 1, 0};
        const GLfloat diffuse[4] = {0.8f, 0.4f, 0.2f, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    }
    if (next_object()) {
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glVertex2f(1, 1);
        glNormal3f(0, 0.6f, 0.8f);
        glVertex2f(10, 1);
        glNormal3f(0.6f, 0, 0.8f);
        glVertex2f(1, 10);
        glEnd();
    }
    if (next_object()) {
        glBegin(GL_POINTS);
        glNormal3f(0, 0, 1);
        glVertex2f(5, 5);
        glEnd();
    }
    glDisable(GL_LIGHTING);
    pass_end(GL_3D_COLOR, 1);

    pass_begin("texture matrix (texturing off), GL_3D_COLOR_TEXTURE", GL_3D_COLOR_TEXTURE);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 3, 4);
    glMatrixMode(GL_MODELVIEW);
    if (next_object()) {
        glBegin(GL_POINTS);
        glColor3f(0, 0, 1);
        glTexCoord4f(0.5f, 0.25f, 0.125f, 1);
        glVertex2f(3, 3);
        glEnd();
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    pass_end(GL_3D_COLOR_TEXTURE, 1);

    pass_begin("texturing on: texture matrix and texgen, GL_4D_COLOR_TEXTURE", GL_4D_COLOR_TEXTURE);
    {
        static const GLubyte texels[4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255,
                                              0, 0, 255, 255, 255, 255, 255, 255};
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glMatrixMode(GL_TEXTURE);
        glTranslatef(0.5f, 0.25f, 0);
        glScalef(2, 3, 4);
        glMatrixMode(GL_MODELVIEW);
        if (next_object()) {
            glBegin(GL_TRIANGLES);
            glColor3f(1, 1, 1);
            glTexCoord2f(0, 0);
            glVertex2f(1, 1);
            glTexCoord2f(1, 0);
            glVertex2f(10, 1);
            glTexCoord4f(0, 1, 0.5f, 2);
            glVertex2f(1, 10);
            glEnd();
        }
        const GLfloat plane_s[4] = {0.1f, 0, 0, 0}, plane_t[4] = {0, 0.05f, 0, 0.5f};
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(GL_T, GL_EYE_PLANE, plane_t);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        if (next_object()) {
            glBegin(GL_LINES);
            glColor3f(1, 1, 1);
            glTexCoord2f(0.5f, 0.5f);
            glVertex2f(-10, 20); /* clipped: coordinates interpolated */
            glVertex2f(30, 20);
            glEnd();
        }
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glDisable(GL_TEXTURE_2D);
    }
    pass_end(GL_4D_COLOR_TEXTURE, 1);

    pass_begin("two-sided lighting, flat outlines, GL_3D_COLOR", GL_3D_COLOR);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    {
        const GLfloat back[4] = {0.1f, 0.7f, 0.3f, 1};
        glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    }
    if (next_object()) {
        glBegin(GL_TRIANGLES); /* back-facing */
        glNormal3f(0, 0, 1);
        glVertex2f(1, 1);
        glVertex2f(1, 10);
        glVertex2f(10, 1);
        glEnd();
    }
    if (next_object())
        tri(12, 1, 8, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    if (next_object()) {
        glBegin(GL_TRIANGLES);
        glColor3f(1, 1, 1);
        glVertex3f(20, 20, 0);
        glVertex3f(30, 20, 0.5f);
        glVertex3f(20, 30, -0.5f);
        glEnd();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glShadeModel(GL_FLAT);
    if (next_object())
        tri(40, 20, 8, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    if (next_object())
        tri(40, 30, 8, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    if (next_object()) {
        glBegin(GL_QUADS); /* back-facing, lit, flat, outlined */
        glNormal3f(0, 0, 1);
        glVertex2f(50, 1);
        glNormal3f(0, 0.6f, 0.8f);
        glVertex2f(50, 10);
        glNormal3f(0.6f, 0, 0.8f);
        glVertex2f(60, 10);
        glNormal3f(0, 0, 1);
        glVertex2f(60, 1);
        glEnd();
    }
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    pass_end(GL_3D_COLOR, 1);

    /* glPassThrough between objects (the owner of the next object writes it), compiled
     * into a list, and primitives from arrays and lists. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPassThrough(7.5f);
    glBegin(GL_TRIANGLES);
    glVertex2f(1, 1);
    glVertex2f(3, 1);
    glVertex2f(1, 3);
    glEnd();
    glEndList();
    static const GLfloat array[] = {10, 10, 20, 10, 10, 20, 30, 30, 40, 30, 30, 40};
    pass_begin("glPassThrough, display lists, vertex arrays", GL_2D);
    for (int i = 0; i < 6; i++) {
        if (!next_object())
            continue;
        glPassThrough((GLfloat)i);
        if (i == 1 || i == 4) {
            glCallList(list);
        } else if (i == 2) {
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(2, GL_FLOAT, 0, array);
            glDrawArrays(GL_TRIANGLES, 0, 6);
            glDisableClientState(GL_VERTEX_ARRAY);
        } else if (i == 3) {
            static const GLubyte indices[] = {2, 1, 0};
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(2, GL_FLOAT, 0, array);
            glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);
            glDisableClientState(GL_VERTEX_ARRAY);
        } else {
            glRectf(2, 2, 6, 5);
        }
    }
    pass_end(GL_2D, 1);
    glDeleteLists(list, 1);

    /* Overflow: a buffer of 9 values takes the pass-through (2) and the first
     * polygon's token, count and two vertices' x and y, cut in the third vertex. */
    {
        GLfloat small[16];
        for (int i = 0; i < 16; i++)
            small[i] = -7.0f;
        printf("== overflow\n");
        glFeedbackBuffer(9, GL_2D, small);
        glRenderMode(GL_FEEDBACK);
        object_number = 0;
        if (next_object()) {
            glPassThrough(1); /* goes with the rank's next batch (docs/parallel.md) */
            tri(1, 1, 5, 0);
        }
        if (next_object())
            tri(10, 1, 5, 0);
        GLint n = glRenderMode(GL_RENDER);
        printf("  glRenderMode: %d, error %s\n  buffer:", n, probe_error_name(glGetError()));
        for (int i = 0; i < 16; i++)
            printf(" %.3f", (double)small[i]);
        printf("\n");
        probe_error("  overflow");
    }

    probe_error("end");
    probe_done(ctx);
    return 0;
}
