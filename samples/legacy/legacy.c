/* legacy: an ordinary serial OpenGL 1.1 program written for Mesa's OSMesa, the kind of
 * code a visualization group has kept for decades. It knows nothing of MPI or PGL: it
 * includes only the three standard GL headers (and libpng to save its picture), and is
 * built twice from this one file with no change, against Mesa and against PGL.
 *
 *   legacy OUT.png [WIDTH HEIGHT]      (default 320 x 240)
 *
 * The picture: a lit robot arm standing on a checkered floor beside a sphere, with a
 * small flat-coloured legend drawn over it in window coordinates. What it exercises is
 * the everyday legacy style: a unit cube compiled once into a display list and called
 * for every part, the arm's joints as a hierarchy on the modelview matrix stack, the
 * legend under its own projection pushed and popped on the projection stack,
 * glBegin/glEnd everywhere, two lights (directional and positional with attenuation),
 * glMaterial per part, GL_NORMALIZE for the scaled cubes, smooth shading and the depth
 * test. OSMesa's buffer is bottom row first; the PNG is written top row first.
 *
 * Under mpirun against PGL every rank runs this unchanged program and PGL renders it
 * with replicated streams; every rank's buffer receives the whole picture. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <png.h>

static const double PI = 3.14159265358979323846;

static void set_material(float r, float g, float b, float shininess)
{
    GLfloat diffuse[4] = {r, g, b, 1.0f};
    GLfloat ambient[4] = {0.25f * r, 0.25f * g, 0.25f * b, 1.0f};
    GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

/* A cube of edge 1 centred on the origin, outward normals, counter-clockwise faces. */
static void compile_cube(GLuint list)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const int face[6][4] = {{1, 2, 6, 5}, {0, 4, 7, 3}, {2, 3, 7, 6},
                                   {0, 1, 5, 4}, {4, 5, 6, 7}, {0, 3, 2, 1}};
    float v[8][3];
    for (int i = 0; i < 8; i++) {
        v[i][0] = (i == 1 || i == 2 || i == 5 || i == 6) ? 0.5f : -0.5f;
        v[i][1] = (i == 2 || i == 3 || i == 6 || i == 7) ? 0.5f : -0.5f;
        v[i][2] = i >= 4 ? 0.5f : -0.5f;
    }
    glNewList(list, GL_COMPILE);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glNormal3fv(n[f]);
        for (int k = 0; k < 4; k++)
            glVertex3fv(v[face[f][k]]);
    }
    glEnd();
    glEndList();
}

/* One part of the arm: the cube list stretched to a box, in the current frame. */
static void box(GLuint cube, float sx, float sy, float sz)
{
    glPushMatrix();
    glScalef(sx, sy, sz);
    glCallList(cube);
    glPopMatrix();
}

static void sphere(double r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        double a0 = PI * (-0.5 + (double)i / stacks);
        double a1 = PI * (-0.5 + (double)(i + 1) / stacks);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double b = 2.0 * PI * j / slices;
            glNormal3d(cos(a0) * cos(b), sin(a0), cos(a0) * sin(b));
            glVertex3d(r * cos(a0) * cos(b), r * sin(a0), r * cos(a0) * sin(b));
            glNormal3d(cos(a1) * cos(b), sin(a1), cos(a1) * sin(b));
            glVertex3d(r * cos(a1) * cos(b), r * sin(a1), r * cos(a1) * sin(b));
        }
        glEnd();
    }
}

/* Unlit, one colour per square. */
static void floor_tiles(void)
{
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    for (int i = -5; i < 5; i++)
        for (int j = -5; j < 5; j++) {
            if ((i + j) & 1)
                glColor3f(0.55f, 0.55f, 0.6f);
            else
                glColor3f(0.25f, 0.27f, 0.32f);
            glVertex3f((float)i * 0.6f, 0.0f, (float)j * 0.6f);
            glVertex3f((float)i * 0.6f, 0.0f, (float)(j + 1) * 0.6f);
            glVertex3f((float)(i + 1) * 0.6f, 0.0f, (float)(j + 1) * 0.6f);
            glVertex3f((float)(i + 1) * 0.6f, 0.0f, (float)j * 0.6f);
        }
    glEnd();
    glEnable(GL_LIGHTING);
}

/* Base, turret, upper arm, forearm, and a two-finger gripper: each joint is a rotation
 * about the end of the part before it, so the parts are nested pushes. */
static void robot_arm(GLuint cube)
{
    glPushMatrix();
    set_material(0.3f, 0.35f, 0.8f, 20.0f);
    glTranslatef(0.0f, 0.15f, 0.0f);
    box(cube, 1.2f, 0.3f, 1.2f);

    glTranslatef(0.0f, 0.15f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f); /* turret */
    set_material(0.8f, 0.5f, 0.2f, 40.0f);
    glTranslatef(0.0f, 0.2f, 0.0f);
    box(cube, 0.5f, 0.4f, 0.5f);

    glTranslatef(0.0f, 0.2f, 0.0f);
    glRotatef(-30.0f, 0.0f, 0.0f, 1.0f); /* shoulder */
    glPushMatrix();
    glTranslatef(0.0f, 0.8f, 0.0f);
    set_material(0.85f, 0.85f, 0.8f, 60.0f);
    box(cube, 0.3f, 1.6f, 0.3f);
    glPopMatrix();

    glTranslatef(0.0f, 1.6f, 0.0f);
    glRotatef(-70.0f, 0.0f, 0.0f, 1.0f); /* elbow */
    glPushMatrix();
    glTranslatef(0.0f, 0.6f, 0.0f);
    set_material(0.2f, 0.7f, 0.3f, 60.0f);
    box(cube, 0.22f, 1.2f, 0.22f);
    glPopMatrix();

    glTranslatef(0.0f, 1.2f, 0.0f);
    for (int side = -1; side <= 1; side += 2) { /* fingers */
        glPushMatrix();
        glRotatef(20.0f * (float)side, 0.0f, 0.0f, 1.0f);
        glTranslatef(0.08f * (float)side, 0.2f, 0.0f);
        set_material(0.8f, 0.2f, 0.2f, 10.0f);
        box(cube, 0.06f, 0.4f, 0.18f);
        glPopMatrix();
    }
    glPopMatrix();
}

/* A legend in the lower left corner, in pixels: its own projection on the projection
 * stack, identity modelview, no depth test, no lighting; both stacks restored after. */
static void legend(int width, int height)
{
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0.0, (double)width, 0.0, (double)height);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    static const float colours[4][3] = {
        {0.3f, 0.35f, 0.8f}, {0.8f, 0.5f, 0.2f}, {0.2f, 0.7f, 0.3f}, {0.8f, 0.2f, 0.2f}};
    for (int i = 0; i < 4; i++) {
        glColor3fv(colours[i]);
        glRecti(8 + 14 * i, 8, 18 + 14 * i, 18);
    }
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(5.5f, 5.5f);
    glVertex2f(63.5f, 5.5f);
    glVertex2f(63.5f, 20.5f);
    glVertex2f(5.5f, 20.5f);
    glEnd();
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

static void draw(int width, int height, GLuint cube)
{
    glViewport(0, 0, width, height);
    glClearColor(0.1f, 0.12f, 0.18f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)width / (double)height, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.2, 3.0, 4.6, 0.3, 1.0, 0.0, 0.0, 1.0, 0.0);

    /* Lights are placed in eye space through the current modelview (the view). */
    GLfloat sun[4] = {-0.4f, 1.0f, 0.6f, 0.0f};
    GLfloat lamp[4] = {2.0f, 2.5f, 1.5f, 1.0f};
    GLfloat lamp_colour[4] = {1.0f, 0.9f, 0.7f, 1.0f};
    GLfloat sun_colour[4] = {0.6f, 0.65f, 0.7f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, sun_colour);
    glLightfv(GL_LIGHT1, GL_POSITION, lamp);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, lamp_colour);
    glLightfv(GL_LIGHT1, GL_SPECULAR, lamp_colour);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15f);

    floor_tiles();
    robot_arm(cube);

    glPushMatrix();
    glTranslatef(-1.2f, 0.5f, 1.0f);
    set_material(0.9f, 0.75f, 0.3f, 80.0f);
    sphere(0.5, 24, 12);
    glPopMatrix();

    legend(width, height);
    glFinish();
}

static int write_png(const char *path, const unsigned char *rgba, int width, int height)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return -1;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        fprintf(stderr, "legacy: %s: PNG encoding failed\n", path);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = height - 1; y >= 0; y--)
        png_write_row(png, (png_const_bytep)(rgba + (size_t)y * (size_t)width * 4));
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return fclose(f) == 0 ? 0 : -1;
}

int main(int argc, char **argv)
{
    int width = 320, height = 240;
    if (argc != 2 && argc != 4) {
        fprintf(stderr, "usage: %s OUT.png [WIDTH HEIGHT]\n", argv[0]);
        return 2;
    }
    if (argc == 4) {
        width = atoi(argv[2]);
        height = atoi(argv[3]);
        if (width < 1 || height < 1 || width > 4096 || height > 4096) {
            fprintf(stderr, "legacy: size must be 1..4096 on each side\n");
            return 2;
        }
    }

    unsigned char *pixels = malloc((size_t)width * (size_t)height * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!pixels || !ctx ||
        !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "legacy: cannot create a %dx%d OSMesa context\n", width, height);
        return 1;
    }

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    GLfloat ambient[4] = {0.15f, 0.15f, 0.18f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);

    GLuint cube = glGenLists(1);
    compile_cube(cube);
    draw(width, height, cube);

    int status = 0;
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "legacy: GL error 0x%04x\n", (unsigned)err);
        status = 1;
    }
    if (write_png(argv[1], pixels, width, height) != 0)
        status = 1;
    glDeleteLists(cube, 1);
    OSMesaDestroyContext(ctx);
    free(pixels);
    return status;
}
