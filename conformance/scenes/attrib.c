/* Scene: glPushAttrib/glPopAttrib of each attribute group PGL implements, and
 * glPushClientAttrib/glPopClientAttrib (GL 1.1 section 6.1.12).
 *
 * Each row of the picture changes one group's state inside a push/pop and draws the
 * same shapes before, inside and after, so a group that is not restored (or restored
 * when it should not be) changes the third copy. The groups: current, viewport,
 * transform (matrix mode, clip planes and their enables), point, line, polygon (mode,
 * culling), lighting (shade model), scissor, depth buffer, colour buffer (mask, clear
 * colour), enable, hint, list base, and several at once, nested; then the vertex-array
 * client state. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene_png.h"

enum { W = 180, H = 150 };

/* A smooth-free test shape at (x, y): a quad, a line and a point, in the current
 * colour. */
static void shapes(float x, float y)
{
    glBegin(GL_QUADS);
    glVertex3f(x + 0.25f, y + 0.25f, 0.5f);
    glVertex3f(x + 8.25f, y + 0.25f, 0.5f);
    glVertex3f(x + 8.25f, y + 7.25f, 0.5f);
    glVertex3f(x + 0.25f, y + 7.25f, 0.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(x + 10.5f, y + 0.5f);
    glVertex2f(x + 13.5f, y + 7.5f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(x + 15.5f, y + 3.5f);
    glEnd();
}

/* Draws before, inside (after change) and after the pop, in a row at y. */
static void row(int index, GLbitfield mask, void (*change)(void))
{
    float y = 4.0f + (float)index * 10.0f;
    glColor3f(0.9f, 0.9f, 0.9f);
    shapes(4.0f, y);
    glPushAttrib(mask);
    change();
    shapes(60.0f, y);
    glPopAttrib();
    shapes(120.0f, y);
}

static void c_current(void) { glColor3f(1.0f, 0.2f, 0.2f); }
static void c_viewport(void) { glViewport(10, 0, W, H); }
static void c_transform(void)
{
    static const GLdouble plane[4] = {-1.0, 0.0, 0.0, 66.0};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glMatrixMode(GL_PROJECTION); /* restored to GL_MODELVIEW by the pop */
}
static void c_point(void) { glPointSize(3.0f); }
static void c_line(void) { glLineWidth(3.0f); }
static void c_polygon(void) { glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); glEnable(GL_CULL_FACE); glCullFace(GL_FRONT); }
static void c_lighting(void) { glShadeModel(GL_SMOOTH); glColor3f(0.2f, 1.0f, 0.2f); }
static void c_scissor(void) { glEnable(GL_SCISSOR_TEST); glScissor(62, 0, 5, H); }
static void c_depth(void) { glEnable(GL_DEPTH_TEST); glDepthFunc(GL_NEVER); }
static void c_color(void) { glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE); glClearColor(1, 0, 0, 1); }
static void c_enable(void) { glEnable(GL_SCISSOR_TEST); glScissor(0, 0, 64, H); glEnable(GL_CULL_FACE); glCullFace(GL_FRONT_AND_BACK); }
static void c_hint(void) { glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST); }
static void c_list(void) { glListBase(5); }
static void c_nested(void)
{
    glPushAttrib(GL_POINT_BIT | GL_CURRENT_BIT);
    glPointSize(4.0f);
    glColor3f(0.3f, 0.3f, 1.0f);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glLineWidth(2.0f);
    glPopAttrib();
    glPopAttrib(); /* back to the row's level: point size 1 */
    glLineWidth(2.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.png\n", argv[0]);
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
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    int i = 0;
    row(i++, GL_CURRENT_BIT, c_current);
    row(i++, GL_VIEWPORT_BIT, c_viewport);
    row(i++, GL_TRANSFORM_BIT, c_transform);
    row(i++, GL_POINT_BIT, c_point);
    row(i++, GL_LINE_BIT, c_line);
    row(i++, GL_POLYGON_BIT, c_polygon);
    row(i++, GL_LIGHTING_BIT, c_lighting);
    row(i++, GL_SCISSOR_BIT, c_scissor);
    row(i++, GL_DEPTH_BUFFER_BIT, c_depth);
    row(i++, GL_COLOR_BUFFER_BIT, c_color);
    row(i++, GL_ENABLE_BIT, c_enable);
    row(i++, GL_HINT_BIT | GL_LIST_BIT, c_hint);
    row(i++, GL_LIST_BIT, c_list);
    /* A group not pushed is not restored: only GL_CURRENT_BIT here. */
    row(i++, GL_CURRENT_BIT, c_nested);

    /* Client state: the vertex array pushed, replaced, popped. */
    static const GLfloat a[8] = {4.25f, 144.25f, 20.25f, 144.25f, 20.25f, 148.25f, 4.25f, 148.25f};
    static const GLfloat b[8] = {30.25f, 140.25f, 50.25f, 140.25f, 50.25f, 148.25f, 30.25f, 148.25f};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, a);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_FLOAT, 0, b);
    glColor3f(0.0f, 1.0f, 1.0f);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    glTranslatef(60.0f, 0.0f, 0.0f);
    glDrawArrays(GL_QUADS, 0, 4); /* array a again, enabled again */
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "GL error during the scene\n");

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
