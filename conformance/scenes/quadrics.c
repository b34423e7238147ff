/* Scene: GLU quadrics (GLU 1.3 chapter 6) drawn through the GL, one variant per argument:
 *
 *   lit       spheres, a cylinder, a cone, a disk with a hole and partial disks, lit,
 *             smooth normals, in a row under a perspective projection
 *   flat      the same with GLU_FLAT normals under GL_FLAT shading
 *   inside    GLU_INSIDE: open cylinders and half-cut spheres (a clip plane) seen into,
 *             two-sided lighting off, so the inside faces are the lit front faces
 *   line, silhouette, point
 *             every shape in that draw style, lit, with smooth and with flat normals
 *             (unlit for the last two: see one_style), and inside
 *   textured  a textured sphere, cylinder, disk and partial disk (a checker texture,
 *             GL_NEAREST, GL_MODULATE over the lighting)
 *   unlit     every shape in every draw style, no lighting, no normals (GLU_NONE)
 *   list      spheres and cylinders compiled into display lists and called many times
 *
 * The Mesa build draws with Mesa's libGLU, the PGL build with PGL's: what is compared
 * is the GLU's vertices, normals and texture coordinates as much as the GL's drawing. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 240, H = 160 };

static void light4(GLenum pname, float x, float y, float z, float w)
{
    const GLfloat v[4] = { x, y, z, w };
    glLightfv(GL_LIGHT0, pname, v);
}

static void material4(GLenum pname, float r, float g, float b, float a)
{
    const GLfloat v[4] = { r, g, b, a };
    glMaterialfv(GL_FRONT_AND_BACK, pname, v);
}

static void lights_on(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    light4(GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
    light4(GL_DIFFUSE, 0.9f, 0.85f, 0.8f, 1.0f);
    light4(GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    material4(GL_DIFFUSE, 0.3f, 0.6f, 0.9f, 1.0f);
    material4(GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

/* Places the next shape in cell (col, row) of a 5 x 3 grid, tilted to show its depth. */
static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(-4.4f + 2.2f * (float)col, 2.6f - 2.6f * (float)row, -10.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
}

/* The five shapes of a row. */
static void shapes(GLUquadric *q, int row)
{
    cell(0, row);
    gluSphere(q, 0.9, 18, 12);
    cell(1, row);
    glTranslatef(0.0f, 0.0f, -0.8f);
    gluCylinder(q, 0.6, 0.6, 1.6, 16, 3);
    cell(2, row);
    glTranslatef(0.0f, 0.0f, -0.8f);
    gluCylinder(q, 0.9, 0.1, 1.6, 14, 4);
    cell(3, row);
    gluDisk(q, 0.35, 0.9, 16, 3);
    cell(4, row);
    gluPartialDisk(q, 0.0, 0.9, 12, 3, 30.0, 250.0);
}

static GLUquadric *quadric(GLenum style, GLenum normals, GLenum orientation, GLboolean tex)
{
    GLUquadric *q = gluNewQuadric();
    if (!q)
        return NULL;
    gluQuadricDrawStyle(q, style);
    gluQuadricNormals(q, normals);
    gluQuadricOrientation(q, orientation);
    gluQuadricTexture(q, tex);
    return q;
}

static void checker_texture(void)
{
    GLubyte texels[16][16][4];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            const int on = ((x / 2) + (y / 2)) & 1;
            texels[y][x][0] = on ? 255 : 40;
            texels[y][x][1] = on ? 230 : 90;
            texels[y][x][2] = on ? 120 : 200;
            texels[y][x][3] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

/* Rows: smooth normals, flat normals, inside. Mesa's GLU gives spheres and cylinders
 * normals it never computed for GLU_FLAT with GLU_SILHOUETTE or GLU_POINT (see
 * docs/differences.md), so there the middle row is drawn unlit without normals. */
static int one_style(GLenum style)
{
    const int flat_defined = style == GLU_LINE;

    lights_on();
    GLUquadric *smooth = quadric(style, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
    GLUquadric *flat = quadric(style, flat_defined ? GLU_FLAT : GLU_NONE, GLU_OUTSIDE,
                               GL_FALSE);
    GLUquadric *inside = quadric(style, GLU_SMOOTH, GLU_INSIDE, GL_FALSE);
    if (!smooth || !flat || !inside)
        return 1;
    glPointSize(2.0f);
    shapes(smooth, 0);
    if (!flat_defined) {
        glDisable(GL_LIGHTING);
        glColor3f(0.9f, 0.7f, 0.3f);
    }
    shapes(flat, 1);
    glEnable(GL_LIGHTING);
    shapes(inside, 2);
    gluDeleteQuadric(smooth);
    gluDeleteQuadric(flat);
    gluDeleteQuadric(inside);
    return 0;
}

static int scene(const char *v)
{
    if (!strcmp(v, "lit") || !strcmp(v, "flat")) {
        const int flat = !strcmp(v, "flat");
        lights_on();
        if (flat)
            glShadeModel(GL_FLAT);
        GLUquadric *q = quadric(GLU_FILL, flat ? GLU_FLAT : GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
        if (!q)
            return 1;
        shapes(q, 0);
        gluQuadricTexture(q, GL_TRUE);      /* textured spheres are drawn without fans */
        shapes(q, 1);
        gluQuadricDrawStyle(q, GLU_FILL);
        cell(0, 2);
        gluSphere(q, 1.0, 40, 30);
        cell(2, 2);
        gluSphere(q, 1.0, 5, 3);
        cell(4, 2);
        gluSphere(q, 1.0, 400, 300);        /* above the library's cap */
        gluDeleteQuadric(q);
        return 0;
    }
    if (!strcmp(v, "inside")) {
        lights_on();
        glEnable(GL_CULL_FACE);
        const GLdouble plane[4] = { 0.0, 0.0, -1.0, 0.0 };
        GLUquadric *q = quadric(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_FALSE);
        if (!q)
            return 1;
        for (int col = 0; col < 5; col++) {
            cell(col, 0);
            glTranslatef(0.0f, 0.0f, -0.8f);
            gluCylinder(q, 0.8, 0.3 + 0.2 * col, 1.6, 8 + 4 * col, 1 + col);
            cell(col, 1);
            glClipPlane(GL_CLIP_PLANE0, plane);
            glEnable(GL_CLIP_PLANE0);
            gluSphere(q, 0.9, 10 + 4 * col, 6 + 2 * col);
            glDisable(GL_CLIP_PLANE0);
            cell(col, 2);
            gluQuadricOrientation(q, col & 1 ? GLU_OUTSIDE : GLU_INSIDE);
            gluPartialDisk(q, 0.2 * col, 0.9, 10, 2, -30.0 * col, -200.0);
            gluQuadricOrientation(q, GLU_INSIDE);
        }
        gluDeleteQuadric(q);
        return 0;
    }
    if (!strcmp(v, "line"))
        return one_style(GLU_LINE);
    if (!strcmp(v, "silhouette"))
        return one_style(GLU_SILHOUETTE);
    if (!strcmp(v, "point"))
        return one_style(GLU_POINT);
    if (!strcmp(v, "textured")) {
        lights_on();
        material4(GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
        checker_texture();
        GLUquadric *q = quadric(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_TRUE);
        if (!q)
            return 1;
        shapes(q, 0);
        gluQuadricOrientation(q, GLU_INSIDE);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        shapes(q, 1);
        glDisable(GL_CULL_FACE);
        gluQuadricOrientation(q, GLU_OUTSIDE);
        glDisable(GL_LIGHTING);
        gluQuadricDrawStyle(q, GLU_LINE);
        shapes(q, 2);
        gluDeleteQuadric(q);
        return 0;
    }
    if (!strcmp(v, "list")) {
        /* A molecule viewer's idiom: one sphere and one bond compiled once, called at
         * every atom; the quadric changed after compiling changes nothing drawn. */
        lights_on();
        GLUquadric *q = quadric(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
        if (!q)
            return 1;
        const GLuint atom = glGenLists(2), bond = atom + 1;
        glNewList(atom, GL_COMPILE);
        gluSphere(q, 0.45, 16, 10);
        glEndList();
        glNewList(bond, GL_COMPILE);
        gluCylinder(q, 0.12, 0.12, 1.0, 10, 1);
        glEndList();
        gluQuadricDrawStyle(q, GLU_POINT);
        for (int k = 0; k < 12; k++) {
            glLoadIdentity();
            glTranslatef(-4.5f + 0.8f * (float)k, 0.8f * (float)((k % 3) - 1), -10.0f);
            material4(GL_DIFFUSE, 0.3f + 0.05f * k, 0.8f - 0.05f * k, 0.4f, 1.0f);
            glCallList(atom);
            glRotatef(90.0f, 0.0f, 1.0f, 0.0f);
            glRotatef(-30.0f + 20.0f * (float)(k % 4), 1.0f, 0.0f, 0.0f);
            glCallList(bond);
        }
        glDeleteLists(atom, 2);
        gluDeleteQuadric(q);
        return 0;
    }
    if (!strcmp(v, "unlit")) {
        static const GLenum styles[] = { GLU_FILL, GLU_LINE, GLU_SILHOUETTE };
        for (int row = 0; row < 3; row++) {
            GLUquadric *q = quadric(styles[row], GLU_NONE, GLU_OUTSIDE, GL_FALSE);
            if (!q)
                return 1;
            glColor3f(0.3f + 0.3f * row, 0.9f - 0.2f * row, 0.5f);
            shapes(q, row);
            gluDeleteQuadric(q);
        }
        return 0;
    }
    return 2;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png variant\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)W / H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const int status = scene(argv[2]);
    if (status != 0) {
        fprintf(stderr, status == 2 ? "unknown variant %s\n" : "%s: no quadric\n", argv[2]);
        return status;
    }
    glFinish();
    const int written = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return written ? 1 : 0;
}
