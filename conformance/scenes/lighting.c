/* Scene: fixed-function lighting (GL 1.1 section 2.13), one variant per argument.
 *
 *   directional  one directional light: ambient, diffuse, specular, three materials
 *   positional   a point light with constant, linear and quadratic attenuation
 *   spot         spot lights: cutoff and exponent; a cutoff of 180 beside them
 *   multi        all eight lights at once, coloured, with a light-model ambient
 *   shininess    one sphere per shininess 0 ... 128
 *   local_viewer the same specular spheres under GL_LIGHT_MODEL_LOCAL_VIEWER
 *   two_side     open tubes seen inside and out: back faces take the back material and
 *                the reversed normal; then the same without two-sided lighting
 *   two_side_clipped  the same tubes through the near plane and across the window's
 *                edges: clipped triangles interpolate both faces' colours
 *   cm_ambient, cm_diffuse, cm_specular, cm_emission, cm_ambient_and_diffuse, cm_back
 *                GL_COLOR_MATERIAL in each mode (cm_back: GL_BACK, two-sided)
 *   normalize    non-unit normals and a scaled modelview, without and with GL_NORMALIZE
 *   rescale      GL_RESCALE_NORMAL_EXT (EXT_rescale_normal) under uniformly scaled
 *                modelviews (1.6 and 0.6): unit normals without it, with it, with it
 *                and GL_NORMALIZE (which takes precedence), short normals with it (it
 *                rescales, it does not normalize), and enabled from a display list
 *   flat         lit spheres under GL_FLAT: the provoking vertex's lit colour
 *   material_begin_end  glMaterial between glBegin and glEnd, per vertex and per quad
 *
 * Spheres are made of quad strips with per-vertex normals (no GLU quadrics), under a
 * perspective projection so that colours are interpolated with perspective.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"


enum { W = 192, H = 128 };

static void material4(GLenum face, GLenum pname, float r, float g, float b, float a)
{
    const GLfloat v[4] = { r, g, b, a };
    glMaterialfv(face, pname, v);
}

static void light4(GLenum light, GLenum pname, float x, float y, float z, float w)
{
    const GLfloat v[4] = { x, y, z, w };
    glLightfv(light, pname, v);
}

/* A unit sphere at the origin: stacks of quad strips; normals scaled by nscale. */
static void sphere(int slices, int stacks, float nscale)
{
    const float pi = 3.14159265f;
    for (int i = 0; i < stacks; i++) {
        float t0 = pi * (float)i / (float)stacks - pi / 2, t1 = pi * (float)(i + 1) / (float)stacks - pi / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float p = 2 * pi * (float)j / (float)slices;
            float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
            float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
            glNormal3f(x1 * nscale, y1 * nscale, z1 * nscale);
            glVertex3f(x1, y1, z1);
            glNormal3f(x0 * nscale, y0 * nscale, z0 * nscale);
            glVertex3f(x0, y0, z0);
        }
        glEnd();
    }
}

/* An open tube along y, radius 1, height 2, outward normals; seen from above and a
 * little aside its inside shows back faces. */
static void tube(int slices)
{
    const float pi = 3.14159265f;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; j++) {
        float p = 2 * pi * (float)j / (float)slices;
        glNormal3f(cosf(p), 0.0f, sinf(p));
        glVertex3f(cosf(p), 1.0f, sinf(p));
        glVertex3f(cosf(p), -1.0f, sinf(p));
    }
    glEnd();
}

static void at(float x, float y, float z, float s)
{
    glLoadIdentity();
    glTranslatef(x, y, z);
    glScalef(s, s, s);
}

static void default_light(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
}

static void row_of_spheres(int n, const float *shininess)
{
    for (int i = 0; i < n; i++) {
        if (shininess)
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess[i]);
        at(-5.0f + 10.0f * ((float)i + 0.5f) / (float)n, (i & 1) ? -1.0f : 1.0f, -9.0f, 1.3f);
        sphere(24, 16, 1.0f);
    }
}

static int scene(const char *v)
{
    const float shin[6] = { 0.0f, 1.0f, 5.0f, 20.0f, 60.0f, 128.0f };
    if (!strcmp(v, "directional")) {
        default_light();
        light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.2f, 1.0f);
        light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.8f, 0.7f, 1.0f);
        light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
        material4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
        material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.2f, 0.1f, 1.0f);
        at(-3.2f, 0.0f, -8.0f, 1.5f);
        sphere(32, 20, 1.0f);
        material4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.7f, 0.3f, 1.0f);
        material4(GL_FRONT, GL_AMBIENT, 0.5f, 0.1f, 0.1f, 1.0f);
        at(0.0f, 0.0f, -8.0f, 1.5f);
        sphere(32, 20, 1.0f);
        material4(GL_FRONT, GL_EMISSION, 0.0f, 0.1f, 0.3f, 1.0f);
        material4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.6f, 0.9f, 1.0f);
        at(3.2f, 0.0f, -8.0f, 1.5f);
        sphere(32, 20, 1.0f);
    } else if (!strcmp(v, "positional")) {
        default_light();
        glLoadIdentity();
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 1.5f, -6.0f, 1.0f);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.6f);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.15f);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
        material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
        row_of_spheres(4, NULL);
        /* A floor of small quads shows the fall-off. */
        glLoadIdentity();
        glNormal3f(0.0f, 1.0f, 0.0f);
        glBegin(GL_QUADS);
        for (int i = 0; i < 16; i++)
            for (int k = 0; k < 8; k++) {
                float x = -8.0f + (float)i, z = -14.0f + (float)k;
                glVertex3f(x, -2.5f, z + 1.0f);
                glVertex3f(x + 1.0f, -2.5f, z + 1.0f);
                glVertex3f(x + 1.0f, -2.5f, z);
                glVertex3f(x, -2.5f, z);
            }
        glEnd();
    } else if (!strcmp(v, "spot")) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT1);
        glEnable(GL_LIGHT2);
        glLoadIdentity();
        light4(GL_LIGHT1, GL_DIFFUSE, 1.0f, 0.9f, 0.6f, 1.0f);
        light4(GL_LIGHT1, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
        light4(GL_LIGHT1, GL_POSITION, -2.0f, 4.0f, -6.0f, 1.0f);
        light4(GL_LIGHT1, GL_SPOT_DIRECTION, 0.3f, -1.0f, -0.4f, 0.0f);
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 25.0f);
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8.0f);
        /* A spot light given a direction through a rotated modelview. */
        glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
        light4(GL_LIGHT2, GL_DIFFUSE, 0.2f, 0.4f, 1.0f, 1.0f);
        light4(GL_LIGHT2, GL_POSITION, 3.0f, 3.0f, -7.0f, 1.0f);
        light4(GL_LIGHT2, GL_SPOT_DIRECTION, 0.0f, -1.0f, 0.0f, 0.0f);
        glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 40.0f);
        glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 0.0f);
        material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
        row_of_spheres(4, NULL);
        glLoadIdentity();
        glNormal3f(0.0f, 1.0f, 0.0f);
        glBegin(GL_QUADS);
        for (int i = 0; i < 24; i++)
            for (int k = 0; k < 12; k++) {
                float x = -8.0f + 0.66f * (float)i, z = -14.0f + 0.66f * (float)k;
                glVertex3f(x, -2.5f, z + 0.66f);
                glVertex3f(x + 0.66f, -2.5f, z + 0.66f);
                glVertex3f(x + 0.66f, -2.5f, z);
                glVertex3f(x, -2.5f, z);
            }
        glEnd();
    } else if (!strcmp(v, "multi")) {
        static const float col[8][3] = {
            { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 },
            { 1, 0, 1 }, { 0, 1, 1 }, { 0.5f, 0.5f, 0.5f }, { 1, 0.5f, 0 },
        };
        glEnable(GL_LIGHTING);
        const GLfloat amb[4] = { 0.1f, 0.05f, 0.15f, 1.0f };
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glLoadIdentity();
        for (int i = 0; i < 8; i++) {
            float a = 6.2831853f * (float)i / 8.0f;
            glEnable(GL_LIGHT0 + i);
            light4(GL_LIGHT0 + i, GL_DIFFUSE, col[i][0] * 0.5f, col[i][1] * 0.5f, col[i][2] * 0.5f, 1.0f);
            light4(GL_LIGHT0 + i, GL_SPECULAR, col[i][0], col[i][1], col[i][2], 1.0f);
            light4(GL_LIGHT0 + i, GL_AMBIENT, 0.02f, 0.02f, 0.02f, 1.0f);
            light4(GL_LIGHT0 + i, GL_POSITION, 4.0f * cosf(a), 4.0f * sinf(a), (i & 1) ? 1.0f : -4.0f,
                   (i % 3) ? 1.0f : 0.0f);
        }
        material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
        at(-2.0f, 0.0f, -7.0f, 1.8f);
        sphere(32, 20, 1.0f);
        at(2.2f, 0.0f, -7.0f, 1.8f);
        sphere(32, 20, 1.0f);
    } else if (!strcmp(v, "shininess") || !strcmp(v, "local_viewer")) {
        default_light();
        if (!strcmp(v, "local_viewer"))
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
        material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
        material4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.3f, 0.6f, 1.0f);
        row_of_spheres(6, shin);
    } else if (!strcmp(v, "two_side") || !strcmp(v, "one_side")) {
        default_light();
        if (!strcmp(v, "two_side"))
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.3f, 0.2f, 1.0f);
        material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.4f, 0.9f, 1.0f);
        material4(GL_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
        glMaterialf(GL_BACK, GL_SHININESS, 12.0f);
        for (int i = 0; i < 3; i++) {
            glLoadIdentity();
            glTranslatef(-4.0f + 4.0f * (float)i, 0.0f, -9.0f);
            glRotatef(35.0f + 20.0f * (float)i, 1.0f, 0.0f, 0.0f);
            glRotatef(15.0f * (float)i, 0.0f, 0.0f, 1.0f);
            tube(28);
        }
    } else if (!strcmp(v, "two_side_clipped")) {
        default_light();
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        const GLfloat amb[4] = {0.5f, 0.5f, 0.5f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        material4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.3f, 0.2f, 1.0f);
        material4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.4f, 0.9f, 1.0f);
        material4(GL_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
        glMaterialf(GL_BACK, GL_SHININESS, 12.0f);
        /* Along the view axis through the near plane (z = -1), so the inside shows. */
        glLoadIdentity();
        glTranslatef(0.9f, 0.3f, -3.0f);
        glRotatef(65.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
        glScalef(0.7f, 2.5f, 0.7f);
        tube(28);
        /* Across the left and bottom edges of the window. */
        glLoadIdentity();
        glTranslatef(-4.2f, -2.6f, -9.0f);
        glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
        glScalef(1.5f, 2.0f, 1.5f);
        tube(20);
    } else if (!strncmp(v, "cm_", 3)) {
        GLenum mode = !strcmp(v, "cm_ambient") ? GL_AMBIENT
                      : !strcmp(v, "cm_diffuse") ? GL_DIFFUSE
                      : !strcmp(v, "cm_specular") ? GL_SPECULAR
                      : !strcmp(v, "cm_emission") ? GL_EMISSION : GL_AMBIENT_AND_DIFFUSE;
        GLenum face = GL_FRONT_AND_BACK;
        default_light();
        if (!strcmp(v, "cm_back")) {
            face = GL_BACK;
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        }
        const GLfloat amb[4] = { 0.4f, 0.4f, 0.4f, 1.0f };
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 8.0f);
        glColorMaterial(face, mode);
        glEnable(GL_COLOR_MATERIAL);
        for (int i = 0; i < 3; i++) {
            glColor3f(i == 0 ? 0.9f : 0.2f, i == 1 ? 0.9f : 0.2f, i == 2 ? 0.9f : 0.3f);
            at(-3.3f + 3.3f * (float)i, 1.2f, -9.0f, 1.4f);
            sphere(24, 16, 1.0f);
        }
        /* Per-vertex colours on tubes: the tracked parameter varies across them. Not
         * for GL_BACK alone: Mesa 22 then lights the tubes as if the colour's green and
         * blue were lost (red ramps, green stays 0), which the equations of section
         * 2.13 do not give; that case is left out rather than copied. */
        for (int i = 0; i < (face == GL_BACK ? 0 : 2); i++) {
            glLoadIdentity();
            glTranslatef(-2.5f + 5.0f * (float)i, -2.0f, -9.0f);
            glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
            glBegin(GL_QUAD_STRIP);
            for (int j = 0; j <= 24; j++) {
                float p = 6.2831853f * (float)j / 24.0f;
                glColor3f(0.5f + 0.5f * cosf(p), 0.5f + 0.5f * sinf(p), (float)i);
                glNormal3f(cosf(p), 0.0f, sinf(p));
                glVertex3f(cosf(p), 0.8f, sinf(p));
                glVertex3f(cosf(p), -0.8f, sinf(p));
            }
            glEnd();
        }
    } else if (!strcmp(v, "normalize")) {
        default_light();
        material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
        for (int n = 0; n < 2; n++) {
            if (n)
                glEnable(GL_NORMALIZE);
            /* Short normals under a uniform scale, long normals under a non-uniform one. */
            at(-3.5f + 7.0f * (float)n, 1.3f, -9.0f, 1.2f);
            sphere(24, 16, 0.5f);
            glLoadIdentity();
            glTranslatef(-3.5f + 7.0f * (float)n, -1.6f, -9.0f);
            glScalef(2.0f, 0.8f, 1.0f);
            sphere(24, 16, 2.0f);
        }
    } else if (!strcmp(v, "rescale")) {
        default_light();
        material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glEnable(GL_RESCALE_NORMAL_EXT);
        glEndList();
        for (int row = 0; row < 2; row++) {
            const float s = row ? 0.6f : 1.6f, y = row ? -1.8f : 1.4f;
            for (int col = 0; col < 5; col++) {
                switch (col) {
                case 1: glEnable(GL_RESCALE_NORMAL_EXT); break;
                case 2: glEnable(GL_NORMALIZE); break;
                case 3: glDisable(GL_NORMALIZE); break;
                case 4: glDisable(GL_RESCALE_NORMAL_EXT); glCallList(list); break;
                default: break;
                }
                at(-6.0f + 3.0f * (float)col, y, -12.0f, s);
                sphere(24, 16, col == 3 ? 0.6f : 1.0f);
            }
            glDisable(GL_RESCALE_NORMAL_EXT);
        }
        glDeleteLists(list, 1);
    } else if (!strcmp(v, "flat")) {
        default_light();
        glShadeModel(GL_FLAT);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
        material4(GL_BACK, GL_DIFFUSE, 0.1f, 0.8f, 0.2f, 1.0f);
        at(-3.0f, 0.0f, -8.0f, 2.0f);
        sphere(16, 10, 1.0f);
        glLoadIdentity();
        glTranslatef(3.0f, 0.0f, -9.0f);
        glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
        tube(12);
    } else if (!strcmp(v, "material_begin_end")) {
        default_light();
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -8.0f);
        glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 12; j++) {
            float x = -5.0f + 10.0f * (float)j / 12.0f;
            /* A new diffuse colour every other vertex, a new shininess every third. */
            if ((j & 1) == 0)
                material4(GL_FRONT, GL_DIFFUSE, 0.1f + 0.07f * (float)j, 0.8f - 0.05f * (float)j, 0.3f, 1.0f);
            if (j % 3 == 0) {
                material4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
                glMaterialf(GL_FRONT, GL_SHININESS, 4.0f * (float)j);
            }
            glNormal3f(0.3f * sinf((float)j), 0.9f, 0.3f);
            glVertex3f(x, 2.0f, 0.0f);
            glNormal3f(-0.2f, 0.6f, 0.8f);
            glVertex3f(x, -0.5f, 0.0f);
        }
        glEnd();
        /* Separate triangles with an emission change between them; then a sphere drawn
         * after glEnd with the last material. */
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 6; i++) {
            material4(GL_FRONT, GL_EMISSION, 0.05f * (float)i, 0.0f, 0.1f, 1.0f);
            float x = -5.0f + 1.7f * (float)i;
            glNormal3f(0.0f, 0.0f, 1.0f);
            glVertex3f(x, -3.0f, 0.0f);
            glVertex3f(x + 1.5f, -3.0f, 0.0f);
            glVertex3f(x + 0.7f, -1.2f, 0.0f);
        }
        glEnd();
        at(4.0f, 2.5f, -10.0f, 1.0f);
        sphere(20, 12, 1.0f);
    } else {
        return -1;
    }
    return 0;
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
    gluPerspective(45.0, (double)W / H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (scene(argv[2]) != 0) {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    glFinish();
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
