/* Scene: lighting and fog with display lists and the attribute stack (GL 1.1 sections
 * 5.4, 2.13, 3.9, 6.1.12), one variant per argument.
 *
 *   state     glLight, glLightModel, glMaterial, glColorMaterial and glFog compiled into
 *             lists (float and integer forms) and called under different modelview
 *             matrices: a light's position and spot direction are transformed by the
 *             matrix current when the list runs, so each instance is lit the same way
 *             relative to itself. A sphere drawn after compiling and before any call
 *             shows that compiling executed nothing; GL_COMPILE_AND_EXECUTE executes.
 *   material  glMaterial between glBegin and glEnd inside a list, per vertex pair of
 *             curved quad strips and per quad, called twice under different transforms and different material
 *             state current at the call (the list sets only some parameters); the last
 *             material the list set stays current for what is drawn after it.
 *   attrib    glPushAttrib/glPopAttrib of GL_LIGHTING_BIT, GL_FOG_BIT, GL_TRANSFORM_BIT
 *             (GL_NORMALIZE) and GL_ENABLE_BIT between draws, directly and compiled
 *             into lists: each row draws before, inside and after the push/pop, and the
 *             copy after must match the copy before.
 *
 * Spheres are quad strips with per-vertex normals (no GLU quadrics) under a perspective
 * projection. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 192, H = 128 };

static void v4(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void light4(GLenum light, GLenum pname, float x, float y, float z, float w)
{
    GLfloat v[4];
    v4(v, x, y, z, w);
    glLightfv(light, pname, v);
}

static void material4(GLenum face, GLenum pname, float r, float g, float b, float a)
{
    GLfloat v[4];
    v4(v, r, g, b, a);
    glMaterialfv(face, pname, v);
}

/* A unit sphere at the origin. */
static void sphere(int slices, int stacks)
{
    const float pi = 3.14159265f;
    for (int i = 0; i < stacks; i++) {
        float t0 = pi * (float)i / (float)stacks - pi / 2;
        float t1 = pi * (float)(i + 1) / (float)stacks - pi / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float p = 2 * pi * (float)j / (float)slices;
            float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
            float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
            glNormal3f(x1, y1, z1);
            glVertex3f(x1, y1, z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(x0, y0, z0);
        }
        glEnd();
    }
}

/* Three curved bands (quad strips bending away from the viewer, normals following the
 * curve), the diffuse colour changed by glMaterial at every other vertex pair. */
static void bands(void)
{
    for (int k = 0; k < 3; k++) {
        float y = -0.75f + 0.55f * (float)k;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 16; j++) {
            float a = -1.0f + 2.0f * (float)j / 16.0f;
            if (j & 1)
                material4(GL_FRONT, GL_DIFFUSE, 0.5f + 0.5f * cosf(3.0f * a), 0.3f + 0.2f * (float)k,
                          0.5f + 0.5f * sinf(3.0f * a), 1.0f);
            glNormal3f(sinf(a), 0.0f, cosf(a));
            glVertex3f(sinf(a), y + 0.5f, cosf(a) - 1.0f);
            glVertex3f(sinf(a), y, cosf(a) - 1.0f);
        }
        glEnd();
    }
}

static void at(float x, float y, float z, float s)
{
    glLoadIdentity();
    glTranslatef(x, y, z);
    glScalef(s, s, s);
}

static void state(void)
{
    GLuint base = glGenLists(6);
    const GLuint ball = base, lamp = base + 1, paint = base + 2, fog = base + 3,
                 instance = base + 4, cae = base + 5;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);

    glNewList(ball, GL_COMPILE);
    sphere(24, 16);
    glEndList();
    /* A spot light just in front of the object, pointing at it, in object space. */
    glNewList(lamp, GL_COMPILE);
    glDisable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT1, GL_POSITION, 0.6f, 0.8f, 2.5f, 1.0f);
    light4(GL_LIGHT1, GL_SPOT_DIRECTION, -0.3f, -0.3f, -1.0f, 0.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.0f);
    glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 8);
    light4(GL_LIGHT1, GL_DIFFUSE, 1.0f, 0.9f, 0.7f, 1.0f);
    {
        const GLint spec[4] = {0x7fffffff, 0x7fffffff, 0x3fffffff, 0x7fffffff};
        glLightiv(GL_LIGHT1, GL_SPECULAR, spec);
    }
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    {
        const GLfloat amb[4] = {0.05f, 0.05f, 0.15f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEndList();
    glNewList(paint, GL_COMPILE);
    material4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1.0f);
    {
        const GLint spec[4] = {0x6fffffff, 0x6fffffff, 0x6fffffff, 0x7fffffff};
        glMaterialiv(GL_FRONT, GL_SPECULAR, spec);
    }
    glMateriali(GL_FRONT, GL_SHININESS, 40);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glEndList();
    glNewList(fog, GL_COMPILE);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 6.0f);
    glFogf(GL_FOG_END, 16.0f);
    {
        const GLint c[4] = {0x3fffffff, 0x3fffffff, 0x4fffffff, 0x7fffffff};
        glFogiv(GL_FOG_COLOR, c);
    }
    glEnable(GL_FOG);
    glEndList();
    /* An instance: the lamp and the ball under the same (caller's) matrix. */
    glNewList(instance, GL_COMPILE);
    glPushMatrix();
    glCallList(lamp);
    glCallList(ball);
    glPopMatrix();
    glEndList();

    /* Compiling executed nothing: lit by the default material and light 0. */
    at(-4.2f, 1.3f, -9.0f, 1.1f);
    glCallList(ball);

    glCallList(paint);
    /* Three instances under different translations and rotations. */
    at(-1.4f, 1.3f, -9.0f, 1.1f);
    glCallList(instance);
    at(1.4f, 1.3f, -9.0f, 1.1f);
    glRotatef(50.0f, 0.0f, 1.0f, 0.0f);
    glCallList(instance);
    at(4.2f, 1.3f, -9.0f, 1.1f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glCallList(instance);

    /* Fog from the list, then a row running away from the viewer. */
    glLoadIdentity();
    glCallList(fog);
    for (int i = 0; i < 4; i++) {
        at(-4.0f + 2.6f * (float)i, -1.6f, -7.0f - 3.0f * (float)i, 1.0f);
        glCallList(instance);
    }
    /* GL_COMPILE_AND_EXECUTE: colour material on in emission mode, executed now. */
    glNewList(cae, GL_COMPILE_AND_EXECUTE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.3f, 0.0f, 0.1f);
    glEndList();
    at(5.6f, -2.6f, -8.0f, 0.8f);
    glCallList(instance);
    glDeleteLists(base, 6);
}

static void material(void)
{
    GLuint base = glGenLists(3);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);

    /* Diffuse changed at every other vertex pair of each strip. */
    glNewList(base, GL_COMPILE);
    bands();
    glEndList();
    /* Quads, each with its own diffuse and emission set between glBegin and glEnd,
     * and a triangle fan whose material changes before its first vertex. */
    glNewList(base + 1, GL_COMPILE);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        float x = -1.0f + 0.5f * (float)i;
        material4(GL_FRONT, GL_DIFFUSE, 0.25f * (float)i, 0.8f - 0.2f * (float)i, 0.4f, 1.0f);
        if (i == 2)
            material4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.3f, 1.0f);
        glVertex3f(x, -0.5f, 0.0f);
        glVertex3f(x + 0.45f, -0.5f, 0.0f);
        glVertex3f(x + 0.45f, 0.5f, 0.0f);
        glVertex3f(x, 0.5f, 0.0f);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    material4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.9f, 0.2f, 1.0f);
    glVertex3f(0.0f, -1.2f, 0.0f);
    glVertex3f(0.6f, -0.7f, 0.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    glVertex3f(0.0f, -0.6f, 0.0f);
    glVertex3f(-0.6f, -0.7f, 0.0f);
    glEnd();
    glEndList();

    /* First call: a dull specular current at the call. */
    material4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    at(-3.6f, 1.2f, -9.0f, 1.5f);
    glCallList(base);
    at(-3.6f, -2.0f, -8.0f, 2.0f);
    glCallList(base + 1);
    /* Second call, rotated, with a bright specular and another emission current. */
    material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    material4(GL_FRONT, GL_EMISSION, 0.2f, 0.0f, 0.0f, 1.0f);
    at(0.0f, 1.2f, -9.0f, 1.5f);
    glRotatef(120.0f, 0.0f, 1.0f, 0.0f);
    glCallList(base);
    at(0.0f, -2.0f, -8.0f, 2.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    glCallList(base + 1);
    /* Drawn after the lists: the material the last list left current. */
    at(3.6f, 1.2f, -9.0f, 1.5f);
    sphere(24, 12);
    /* A list compiled and executed at once, with glMaterial inside its glBegin/glEnd. */
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    at(3.6f, -2.0f, -8.0f, 1.2f);
    bands();
    glEndList();
    glDeleteLists(base, 3);
}

/* The pushed state's shapes: a sphere at column x of row y. */
static void ball_at(float x, float y)
{
    at(x, y, -10.0f, 0.75f);
    sphere(16, 10);
}

static void row(float y, GLbitfield mask, void (*change)(void), int compiled)
{
    ball_at(-3.0f, y);
    if (compiled) {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glPushAttrib(mask);
        change();
        glEndList();
        glCallList(l);
        glDeleteLists(l, 1);
    } else {
        glPushAttrib(mask);
        change();
    }
    ball_at(0.0f, y);
    glPopAttrib();
    ball_at(3.0f, y);
}

static void c_lighting(void)
{
    /* Under a different modelview matrix: the pop brings back the eye-space values. */
    glLoadIdentity();
    glRotatef(90.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.3f, 0.2f, 1.0f);
    glEnable(GL_LIGHT2);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.0f, 0.6f, 0.0f, 1.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.5f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    {
        const GLfloat amb[4] = {0.5f, 0.2f, 0.2f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    glShadeModel(GL_FLAT);
    glColorMaterial(GL_FRONT, GL_AMBIENT);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.0f, 0.0f, 0.8f);
}

static void c_fog(void)
{
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.12f);
    const GLfloat c[4] = {0.8f, 0.3f, 0.3f, 1.0f};
    glFogfv(GL_FOG_COLOR, c);
}

static void c_fog_off(void)
{
    glDisable(GL_FOG);
}

static void c_transform(void)
{
    /* Scaled normals, renormalised only inside. */
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glMatrixMode(GL_MODELVIEW);
}

static void c_enable(void)
{
    glDisable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glDisable(GL_FOG);
    glEnable(GL_COLOR_MATERIAL);
}

static void attrib(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.5f, 0.3f, 1.0f);
    glColor3f(0.2f, 0.9f, 0.2f);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 8.0f);
    glFogf(GL_FOG_END, 14.0f);
    {
        const GLfloat c[4] = {0.1f, 0.1f, 0.3f, 1.0f};
        glFogfv(GL_FOG_COLOR, c);
    }
    /* The spheres are scaled by 0.75 without GL_NORMALIZE: their normals are short. */
    const float y0 = 3.3f, dy = 1.65f;
    row(y0, GL_LIGHTING_BIT, c_lighting, 0);
    row(y0 - dy, GL_LIGHTING_BIT, c_lighting, 1);
    row(y0 - 2 * dy, GL_FOG_BIT, c_fog, 0);
    row(y0 - 3 * dy, GL_FOG_BIT, c_fog_off, 1);
    row(y0 - 4 * dy, GL_TRANSFORM_BIT, c_transform, 0);
    row(y0 - 5 * dy, GL_ENABLE_BIT, c_enable, 0);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png state|material|attrib\n", argv[0]);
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
    gluPerspective(45.0, (double)W / H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!strcmp(argv[2], "state"))
        state();
    else if (!strcmp(argv[2], "material"))
        material();
    else if (!strcmp(argv[2], "attrib"))
        attrib();
    else {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    glFinish();
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
