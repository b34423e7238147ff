/* Scene: display lists (GL 1.1 section 5.4).
 *
 *   lists nested     a three-level hierarchy of lists, each level with its own
 *                    transform and attribute changes (glPushAttrib/glPopAttrib inside
 *                    the lists), geometry that inherits the colour current at the call
 *                    and geometry that sets its own, glCallLists with glListBase
 *   lists execute    GL_COMPILE_AND_EXECUTE draws while compiling; the list then drawn
 *                    again elsewhere; a GL_COMPILE list draws nothing until called
 *   lists regen      lists deleted and regenerated, and a list redefined between two
 *                    calls in one frame (both versions appear), glGenLists' names
 *   lists types      glCallLists with each of the ten name types
 *   lists open       lists of bare vertices called between glBegin and glEnd: their
 *                    vertices join the open primitive, whole triangles and triangles
 *                    begun in a list and finished by glVertex calls (with replicated
 *                    streams and batches of one or two triangles, glBegin's cut of the
 *                    primitive between the ranks falls inside the lists)
 *   lists forbidden  lists holding commands not allowed between glBegin and glEnd
 *                    (glRect, glDrawArrays, glDrawElements, a whole glBegin/glEnd, a
 *                    glBegin/glEnd split by glMaterial, glClear) called between glBegin and glEnd: each is an error and
 *                    draws nothing, as the same call made there directly; the colour
 *                    the list sets outside the forbidden command still takes effect,
 *                    and the open triangles around the calls are drawn whole
 * Coordinates are window pixels, flat shading, vertices a quarter pixel off the grid,
 * so only coverage and colours are compared, strictly. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120 };

/* A square of side s with its lower left corner at the origin, drawn with whatever
 * colour is current. */
static void square(float s)
{
    glBegin(GL_QUADS);
    glVertex2f(0.25f, 0.25f);
    glVertex2f(s + 0.25f, 0.25f);
    glVertex2f(s + 0.25f, s + 0.25f);
    glVertex2f(0.25f, s + 0.25f);
    glEnd();
}

static void nested(void)
{
    GLuint base = glGenLists(4);
    /* Level 0: a square in the current colour, then a small one in its own colour. */
    glNewList(base, GL_COMPILE);
    square(10.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(2.25f, 2.25f);
    glVertex2f(8.25f, 2.25f);
    glColor3f(0.0f, 1.0f, 1.0f); /* the provoking (last) vertex's colour shows */
    glVertex2f(5.25f, 8.25f);
    glEnd();
    glEndList();
    /* Level 1: two instances of level 0, shifted; the second in a colour of its own,
     * kept from leaking by glPushAttrib(GL_CURRENT_BIT). */
    glNewList(base + 1, GL_COMPILE);
    glCallList(base);
    glTranslatef(14.0f, 0.0f, 0.0f);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(1.0f, 0.0f, 1.0f);
    glCallList(base);
    glPopAttrib();
    glTranslatef(14.0f, 0.0f, 0.0f);
    glCallList(base); /* inherits cyan: the first call of level 0 left it current */
    glEndList();
    /* Level 2: level 1 three times up the window, rotated and scaled, and with a
     * polygon mode change inside a push/pop of GL_POLYGON_BIT. */
    glNewList(base + 2, GL_COMPILE);
    glPushMatrix();
    glCallList(base + 1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, 20.0f, 0.0f);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glCallList(base + 1);
    glPopAttrib();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(20.0f, 56.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.5f, 0.75f, 1.0f);
    glCallList(base + 1);
    glPopMatrix();
    glEndList();

    glColor3f(0.8f, 0.2f, 0.2f);
    glPushMatrix();
    glTranslatef(4.0f, 4.0f, 0.0f);
    glCallList(base + 2);
    glPopMatrix();
    /* The same hierarchy, another colour and place: instances of one geometry. */
    glColor3f(0.2f, 0.8f, 0.2f);
    glPushMatrix();
    glTranslatef(84.0f, 4.0f, 0.0f);
    glCallList(base + 2);
    glPopMatrix();

    /* glCallLists through glListBase: offsets 0 and 1 from base + 0, in a list. */
    glNewList(base + 3, GL_COMPILE);
    glListBase(base);
    static const GLubyte offsets[] = {0, 1};
    glCallLists(2, GL_UNSIGNED_BYTE, offsets);
    glListBase(0);
    glEndList();
    glColor3f(0.4f, 0.4f, 1.0f);
    glPushMatrix();
    glTranslatef(84.0f, 92.0f, 0.0f);
    glCallList(base + 3);
    glPopMatrix();
}

static void execute(void)
{
    glColor3f(1.0f, 0.5f, 0.0f);
    glTranslatef(5.0f, 5.0f, 0.0f);
    glNewList(7, GL_COMPILE_AND_EXECUTE); /* drawn now at (5, 5) */
    square(20.0f);
    glTranslatef(25.0f, 0.0f, 0.0f); /* executed too: the transform moves */
    glColor3f(0.0f, 0.5f, 1.0f);
    square(15.0f);
    glEndList();
    glNewList(8, GL_COMPILE); /* nothing drawn */
    glColor3f(1.0f, 1.0f, 1.0f);
    square(30.0f);
    glEndList();
    glLoadIdentity();
    glTranslatef(5.0f, 60.0f, 0.0f);
    glColor3f(0.5f, 1.0f, 0.5f);
    glCallList(7); /* first square green (inherits), second blue */
    glLoadIdentity();
    glTranslatef(100.0f, 60.0f, 0.0f);
    glCallList(8);
    glCallList(12345); /* no such list: nothing */
}

static void regen(void)
{
    GLuint a = glGenLists(3);
    for (GLuint i = 0; i < 3; i++) {
        glNewList(a + i, GL_COMPILE);
        glColor3f(0.3f * (float)(i + 1), 0.2f, 1.0f - 0.3f * (float)i);
        square(12.0f + 4.0f * (float)i);
        glEndList();
    }
    glTranslatef(5.0f, 5.0f, 0.0f);
    glCallList(a + 1);
    /* Redefine a + 1 in the same frame: the call above keeps the old geometry. */
    glNewList(a + 1, GL_COMPILE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.25f, 0.25f);
    glVertex2f(20.25f, 0.25f);
    glVertex2f(0.25f, 20.25f);
    glEnd();
    glEndList();
    glTranslatef(30.0f, 0.0f, 0.0f);
    glCallList(a + 1);
    /* Delete all three; calls draw nothing, names are free again. */
    glTranslatef(30.0f, 0.0f, 0.0f);
    glCallList(a);
    glDeleteLists(a, 3);
    glCallList(a);
    glCallList(a + 2);
    GLuint b = glGenLists(2);
    glNewList(b, GL_COMPILE);
    glColor3f(0.9f, 0.9f, 0.1f);
    square(25.0f);
    glEndList();
    glNewList(b + 1, GL_COMPILE);
    glCallList(b);
    glTranslatef(0.0f, 30.0f, 0.0f);
    glCallList(b);
    glEndList();
    glLoadIdentity();
    glTranslatef(10.0f, 40.0f, 0.0f);
    glCallList(b + 1);
    /* Delete the inner list: the outer one still runs, drawing nothing of it. */
    glDeleteLists(b, 1);
    glTranslatef(60.0f, 0.0f, 0.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glCallList(b + 1);
    square(5.0f); /* the transform of b + 1 still applies */
}

static void types(void)
{
    GLuint base = glGenLists(10);
    for (int i = 0; i < 10; i++) {
        glNewList(base + (GLuint)i, GL_COMPILE);
        glColor3f((float)(i % 3) / 2.0f, (float)((i / 3) % 3) / 2.0f, (float)i / 9.0f);
        square(11.0f);
        glTranslatef(15.0f, 0.0f, 0.0f);
        glEndList();
    }
    glListBase(base);
    const GLbyte b[] = {0, 1, 2};
    const GLubyte ub[] = {3, 4};
    const GLshort s[] = {5, 6};
    const GLushort us[] = {7, 8, 9};
    const GLint in[] = {9, 0};
    const GLuint ui[] = {1, 2, 3};
    const GLfloat f[] = {4.0f, 5.0f};
    const GLubyte two[] = {0, 6, 0, 7};
    const GLubyte three[] = {0, 0, 8, 0, 0, 9};
    const GLubyte four[] = {0, 0, 0, 2, 0, 0, 0, 4};
    struct { GLenum type; GLsizei n; const void *names; } calls[] = {
        { GL_BYTE, 3, b }, { GL_UNSIGNED_BYTE, 2, ub }, { GL_SHORT, 2, s },
        { GL_UNSIGNED_SHORT, 3, us }, { GL_INT, 2, in }, { GL_UNSIGNED_INT, 3, ui },
        { GL_FLOAT, 2, f }, { GL_2_BYTES, 2, two }, { GL_3_BYTES, 2, three },
        { GL_4_BYTES, 2, four },
    };
    for (int i = 0; i < 10; i++) {
        glLoadIdentity();
        glTranslatef(3.0f + (float)(i % 2) * 80.0f, 3.0f + (float)(i / 2) * 23.0f, 0.0f);
        glCallLists(calls[i].n, calls[i].type, calls[i].names);
    }
    /* A negative offset from the base: list base - 1 + 1. */
    glListBase(base + 1);
    const GLbyte back[] = {-1};
    glLoadIdentity();
    glTranslatef(140.0f, 100.0f, 0.0f);
    glCallLists(1, GL_BYTE, back);
    glListBase(0);
}

static void open_primitive(void)
{
    GLuint base = glGenLists(6);
    for (int i = 0; i < 6; i++) {
        const float x = 3.25f + 25.0f * (float)i;
        glNewList(base + (GLuint)i, GL_COMPILE);
        glColor3f(0.9f, 0.2f + 0.1f * (float)i, 0.1f);
        glVertex2f(x, 3.0f);
        glVertex2f(x + 10.0f, 3.0f);
        glVertex2f(x, 13.0f);
        /* A fourth vertex starts a triangle the caller finishes. */
        glColor3f(0.1f, 0.3f + 0.1f * (float)i, 0.9f);
        glVertex2f(x + 12.0f, 5.0f);
        glEndList();
    }
    glBegin(GL_TRIANGLES);
    for (int row = 0; row < 4; row++)
        for (int i = 0; i < 6; i++) {
            const float x = 3.25f + 25.0f * (float)i, y = 20.25f + 24.0f * (float)row;
            glCallList(base + (GLuint)((i + row) % 6));
            glVertex2f(x + 20.0f, 14.0f + 2.0f * (float)row);
            glVertex2f(x + 15.0f, 18.0f);
            glColor3f(0.5f, 0.9f, (float)row / 4.0f);
            glVertex2f(x, y);
            glVertex2f(x + 18.0f, y + 2.0f);
            glVertex2f(x + 6.0f, y + 19.0f);
        }
    glEnd();
    glDeleteLists(base, 6);
}

/* The lists of the forbidden variant, each drawing a 16 x 16 square at the origin
 * (were it drawn) in a colour of its own, then setting the current colour. */
static const GLfloat forbidden_square[8] = {0.25f, 0.25f, 16.25f, 0.25f, 16.25f, 16.25f,
                                            0.25f, 16.25f};
static const GLubyte forbidden_order[4] = {0, 1, 2, 3};

static void forbidden_list(int which)
{
    glColor3f(0.9f, 0.1f, 0.1f);
    switch (which) {
    case 0: glRectf(0.25f, 0.25f, 16.25f, 16.25f); break;
    case 1: glDrawArrays(GL_QUADS, 0, 4); break;
    case 2: glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, forbidden_order); break;
    case 3: square(16.0f); break;
    default:
        /* A glClear: a state command, refused there too. */
        glClearColor(0.9f, 0.9f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
        break;
    }
    glColor3f(0.2f, 0.4f + 0.1f * (float)which, 0.9f);
}

static void forbidden(void)
{
    enum { KINDS = 5 };
    GLuint base = glGenLists(KINDS);
    glVertexPointer(2, GL_FLOAT, 0, forbidden_square);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (int i = 0; i < KINDS; i++) {
        glNewList(base + (GLuint)i, GL_COMPILE);
        forbidden_list(i);
        glEndList();
    }
    /* The squares drawn properly, outside glBegin/glEnd, in the top row: the lists
     * work there. */
    for (int i = 0; i < KINDS - 1; i++) {
        glLoadIdentity();
        glTranslatef(5.0f + 25.0f * (float)i, 95.0f, 0.0f);
        glCallList(base + (GLuint)i);
    }
    /* Each list between a glBegin and glEnd: two vertices before, one after; the
     * triangle takes the colour the list set last. */
    for (int row = 0; row < 2; row++)
        for (int i = 0; i < KINDS; i++) {
            const float x = 5.0f + 25.0f * (float)i, y = 10.0f + 40.0f * (float)row;
            glLoadIdentity();
            glColor3f(0.5f, 0.5f, 0.5f);
            glBegin(row ? GL_TRIANGLE_STRIP : GL_TRIANGLES);
            glVertex2f(x, y);
            glVertex2f(x + 20.0f, y);
            glTranslatef(0.0f, 0.0f, 0.0f); /* refused too: the triangle goes on */
            glCallList(base + (GLuint)i);
            glVertex2f(x + 2.0f, y + 30.0f);
            glEnd();
        }
    glDisableClientState(GL_VERTEX_ARRAY);
    while (glGetError() != GL_NO_ERROR)
        continue; /* the errors are the probe lists_begin_end's */
    glDeleteLists(base, KINDS);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png nested|execute|regen|types|open|forbidden\n", argv[0]);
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
    if (!strcmp(argv[2], "nested"))
        nested();
    else if (!strcmp(argv[2], "execute"))
        execute();
    else if (!strcmp(argv[2], "regen"))
        regen();
    else if (!strcmp(argv[2], "types"))
        types();
    else if (!strcmp(argv[2], "open"))
        open_primitive();
    else if (!strcmp(argv[2], "forbidden"))
        forbidden();
    else
        return 2;
    glFinish();
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "GL error during the scene\n");

    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
