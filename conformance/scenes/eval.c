/* Scene: evaluators (GL 1.1 section 5.1), one picture per argument:
 *   patch_fill: a lit bicubic Bezier patch (GL_MAP2_VERTEX_3, GL_AUTO_NORMAL, two-sided
 *     lighting) by glEvalMesh2(GL_FILL) in perspective, a second patch beside it as a
 *     rational GL_MAP2_VERTEX_4 with auto normals over a domain given from high to low;
 *   patch_line: the patch as glEvalMesh2(GL_LINE) with a GL_MAP2_COLOR_4 map, and its
 *     grid points by glEvalMesh2(GL_POINT), unlit; glEvalCoord2 and glEvalPoint2 mixed
 *     with glVertex in one line strip;
 *   patch_normal: the patch lit through a GL_MAP2_NORMAL map (no GL_AUTO_NORMAL), a
 *     sub-range of the grid in each direction;
 *   patch_texture: the patch textured by a GL_MAP2_TEXTURE_COORD_2 map (a checker),
 *     with GL_MAP2_COLOR_4 modulating it;
 *   patch_color_material: the lit patch's material from a GL_MAP2_COLOR_4 map through
 *     GL_COLOR_MATERIAL;
 *   curves: GL_MAP1_VERTEX_3 and GL_MAP1_VERTEX_4 curves of orders 2 to 8 by
 *     glEvalMesh1(GL_LINE), with colour maps; glEvalCoord1 in a line strip of its own;
 *     glEvalPoint1 and glEvalMesh1(GL_POINT) points; a glVertex after glEvalCoord calls
 *     takes the current colour, not the evaluated one;
 *   lists: glMap2 and glEvalMesh2 compiled into a list, the map redefined after
 *     compiling (the list keeps its points), a list of glEvalMesh2 alone (it takes the
 *     maps current when called), glEvalCoord2 and glEvalPoint2 compiled between a list's
 *     glBegin and glEnd; glPushAttrib(GL_EVAL_BIT) around a changed grid and enables.
 * Depth is 24 bits. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120 };

/* A 4 x 4 bicubic patch over [-1, 1]^2, rows of constant u. */
static GLfloat patch[4][4][3];
static GLfloat rational[4][4][4];

static void make_patches(void)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            const float x = -1.0f + 2.0f * (float)i / 3.0f, y = -1.0f + 2.0f * (float)j / 3.0f;
            float z = 0.6f * sinf(1.3f * (float)i + 0.4f) * cosf(1.1f * (float)j - 0.3f);
            patch[i][j][0] = x;
            patch[i][j][1] = y;
            patch[i][j][2] = z;
            const float w = 1.0f + 0.5f * (float)((i + j) % 3);
            rational[i][j][0] = x * w;
            rational[i][j][1] = y * w;
            rational[i][j][2] = -z * w;
            rational[i][j][3] = w;
        }
}

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

static void lights(void)
{
    const GLfloat position[4] = {0.4f, 0.6f, 1.0f, 0.0f};
    const GLfloat front[4] = {0.9f, 0.6f, 0.2f, 1.0f}, back[4] = {0.2f, 0.5f, 0.9f, 1.0f};
    const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glPushMatrix(); /* the light in eye space, from over the viewer's shoulder */
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    /* The mesh's quads run (u, v), (u, v + dv), (u + du, v + dv): clockwise seen from
     * the side dp/du x dp/dv points to, so that side is the back unless GL_CW. */
    glFrontFace(GL_CW);
}

static const GLfloat corner_colors[2][2][4] = {
    {{1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.2f, 1.0f}},
    {{0.2f, 0.3f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.3f, 1.0f}},
};

static void patch_fill(void)
{
    perspective();
    lights();
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_VERTEX_3);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glMapGrid2f(16, 0.0f, 1.0f, 12, 0.0f, 1.0f);
    glPushMatrix();
    glTranslatef(-1.1f, 0.0f, 0.0f);
    glEvalMesh2(GL_FILL, 0, 16, 0, 12);
    glPopMatrix();
    /* The rational patch, by glMap2d, its domain [4, 2] x [-1, 1] (from high to low: the
     * normal is not turned over); the 4-component map wins over the 3-component one,
     * both enabled. */
    GLdouble d[4][4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            for (int c = 0; c < 4; c++)
                d[i][j][c] = rational[i][j][c];
    glMap2d(GL_MAP2_VERTEX_4, 4.0, 2.0, 16, 4, -1.0, 1.0, 4, 4, &d[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glMapGrid2d(10, 2.0, 4.0, 10, -1.0, 1.0);
    glTranslatef(1.1f, 0.0f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    glEvalMesh2(GL_FILL, 0, 10, 0, 10);
}

static void color_map2(void)
{
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &corner_colors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
}

static void patch_line(void)
{
    perspective();
    glMap2f(GL_MAP2_VERTEX_3, -1.0f, 1.0f, 12, 4, -1.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    color_map2();
    glMap2f(GL_MAP2_COLOR_4, -1.0f, 1.0f, 8, 2, -1.0f, 1.0f, 4, 2, &corner_colors[0][0][0]);
    glMapGrid2f(10, -1.0f, 1.0f, 8, -1.0f, 1.0f);
    glEvalMesh2(GL_LINE, 0, 10, 0, 8);
    glPointSize(3.0f);
    glDisable(GL_MAP2_COLOR_4);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTranslatef(0.0f, 0.0f, 0.05f);
    glEvalMesh2(GL_POINT, 0, 10, 0, 8);
    /* Immediate glEvalCoord2 and glEvalPoint2 in one strip with plain vertices: these
     * take the current colour and normal, the evaluated ones the colour map's. */
    glEnable(GL_MAP2_COLOR_4);
    glColor4f(0.9f, 0.9f, 0.9f, 1.0f);
    glTranslatef(0.0f, 0.0f, 0.1f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 10; i++) {
        glEvalCoord2f(-1.0f + 0.2f * (float)i, -1.0f + 0.2f * (float)i);
        glEvalPoint2(i, 8 - (i * 8) / 10);
        if (i % 3 == 0)
            glVertex3f(-1.0f + 0.2f * (float)i, 0.0f, 0.8f);
    }
    glEnd();
}

static void patch_normal(void)
{
    perspective();
    lights();
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    /* A bilinear normal map, deliberately not the patch's own normals. */
    static const GLfloat normals[2][2][3] = {{{-0.5f, -0.5f, 1.0f}, {-0.5f, 0.5f, 1.0f}},
                                             {{0.5f, -0.5f, 1.0f}, {0.8f, 0.8f, 0.3f}}};
    glMap2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &normals[0][0][0]);
    glEnable(GL_MAP2_NORMAL);
    glMapGrid2f(20, 0.0f, 1.0f, 20, 0.0f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.0f);
    glEvalMesh2(GL_FILL, 2, 18, 0, 20);
    glPopMatrix();
    /* (Flat shaded, Mesa 22 draws triangle strips: docs/differences.md.) */
    glTranslatef(1.1f, 0.0f, 0.0f);
    glScalef(0.7f, 0.7f, 0.7f);
    glEvalMesh2(GL_FILL, 0, 20, 4, 16);
}

static void patch_texture(void)
{
    perspective();
    GLubyte checker[16][16][4];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            const GLubyte c = ((x / 4 + y / 4) & 1) ? 255 : 60;
            checker[y][x][0] = c;
            checker[y][x][1] = c;
            checker[y][x][2] = (GLubyte)(255 - c / 2);
            checker[y][x][3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    static const GLfloat tex[2][2][2] = {{{0.0f, 0.0f}, {0.0f, 2.0f}}, {{2.0f, 0.0f}, {2.0f, 2.0f}}};
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 2, 2, &tex[0][0][0]);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    color_map2();
    glMapGrid2f(12, 0.0f, 1.0f, 12, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
}

/* Lit, the material's diffuse colour from a colour map (GL_COLOR_MATERIAL). */
static void patch_color_material(void)
{
    perspective();
    lights();
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor4f(0.8f, 0.8f, 0.8f, 1.0f);
    glEnable(GL_AUTO_NORMAL);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    color_map2();
    glMapGrid2f(12, 0.0f, 1.0f, 12, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    /* (Drawn again without the colour map, Mesa 22 lights it with the material of
     * lights(), not the current colour: docs/differences.md.) */
}

static void curves(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    static const GLfloat colors[2][4] = {{1.0f, 0.3f, 0.1f, 1.0f}, {0.1f, 0.6f, 1.0f, 1.0f}};
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    for (int order = 2; order <= 8; order++) {
        GLfloat pts[8][3];
        for (int i = 0; i < order; i++) {
            pts[i][0] = -0.9f + 1.8f * (float)i / (float)(order - 1);
            pts[i][1] = 0.9f - 0.2f * (float)(order - 2) + ((i & 1) ? 0.25f : -0.05f);
            pts[i][2] = 0.0f;
        }
        /* A stride of 4 floats reads every point's x, y, z and skips nothing: here the
         * points are 3 floats apart. */
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, order, &pts[0][0]);
        if (order & 1)
            glEnable(GL_MAP1_COLOR_4);
        else
            glDisable(GL_MAP1_COLOR_4);
        glColor3f(0.8f, 0.8f, 0.8f);
        glMapGrid1f(8 * order, 0.0f, 1.0f);
        glEvalMesh1(GL_LINE, 0, 8 * order);
    }
    /* A rational quarter circle, by hand: glEvalCoord1 in a line strip, the last vertex a
     * plain glVertex in the current colour (grey), not the last evaluated one. */
    static const GLfloat arc[3][4] = {{0.9f, -0.5f, 0.0f, 1.0f},
                                      {0.9f * 0.70710678f, 0.4f * 0.70710678f, 0.0f, 0.70710678f},
                                      {0.0f, 0.4f, 0.0f, 1.0f}};
    glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 3, &arc[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_COLOR_4);
    /* glColor4f: after glColor3f Mesa 22 loses the current alpha to evaluation
     * (docs/differences.md). */
    glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 20; i++)
        glEvalCoord1f((float)i / 20.0f);
    glVertex2f(-0.9f, -0.9f);
    glEnd();
    /* Points of the grid by glEvalPoint1 and glEvalMesh1(GL_POINT), half the curve. */
    glPointSize(3.0f);
    glMapGrid1d(10, 0.0, 0.5);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 10; i += 2)
        glEvalPoint1(i);
    glEnd();
    glTranslatef(-0.3f, -0.3f, 0.0f);
    glEvalMesh1(GL_POINT, 1, 9);
}

static void lists(void)
{
    perspective();
    glMapGrid2f(8, 0.0f, 1.0f, 8, 0.0f, 1.0f);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &corner_colors[0][0][0]);
    GLuint base = glGenLists(3);
    /* List 1 defines its map: redefining the map afterwards does not change the list. */
    glNewList(base, GL_COMPILE);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glEvalMesh2(GL_FILL, 0, 8, 0, 8);
    glEndList();
    /* List 2 only evaluates: it draws whatever maps are current when it runs. */
    glNewList(base + 1, GL_COMPILE);
    glEvalMesh2(GL_LINE, 0, 8, 0, 8);
    glEndList();
    /* List 3: evaluation between the list's own glBegin and glEnd. */
    glNewList(base + 2, GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 8; i++) {
        glEvalCoord2f((float)i / 8.0f, 0.0f);
        glEvalPoint2(i, 2);
    }
    glEnd();
    glEndList();
    static GLfloat flat[2][2][3] = {{{-1.0f, -1.0f, 0.0f}, {-1.0f, 1.0f, 0.0f}},
                                    {{1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.3f}}};
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &flat[0][0][0]);
    glPushMatrix();
    glTranslatef(-1.1f, 0.0f, 0.0f);
    glCallList(base); /* the patch: and it leaves the patch as the current map */
    glPopMatrix();
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &flat[0][0][0]);
    glPushMatrix();
    glTranslatef(1.1f, 0.0f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    glCallList(base + 1); /* the flat map's wireframe */
    /* A changed grid and no colour map inside a GL_EVAL_BIT push: restored after. */
    glPushAttrib(GL_EVAL_BIT);
    glDisable(GL_MAP2_COLOR_4);
    glMapGrid2f(3, 0.0f, 1.0f, 3, 0.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTranslatef(0.0f, 0.0f, 0.1f);
    glCallList(base + 1);
    glPopAttrib();
    glTranslatef(0.0f, 0.0f, -0.6f);
    glCallList(base + 2); /* coloured again, the 8 x 8 grid */
    glPopMatrix();
    glDeleteLists(base, 3);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png patch_fill|patch_line|patch_normal|patch_texture|"
                        "curves|lists\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    make_patches();
    const char *what = argv[2];
    if (!strcmp(what, "patch_fill"))
        patch_fill();
    else if (!strcmp(what, "patch_line"))
        patch_line();
    else if (!strcmp(what, "patch_normal"))
        patch_normal();
    else if (!strcmp(what, "patch_texture"))
        patch_texture();
    else if (!strcmp(what, "patch_color_material"))
        patch_color_material();
    else if (!strcmp(what, "curves"))
        curves();
    else if (!strcmp(what, "lists"))
        lists();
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
