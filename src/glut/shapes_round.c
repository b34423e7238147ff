/* GLUT's round shapes: sphere, cone, cylinder and torus, solid and wire.
 *
 * The shapes are freeglut 3's, vertex for vertex, so that a program's picture is the
 * same on PGL as on freeglut: the same rings of vertices (angles stepping clockwise
 * around z from +x, for the sphere's stacks from +z down; each angle's sine and cosine
 * taken in double of a single-precision angle, as freeglut computes them), the same
 * normals, and the same primitives in the same order (one triangle strip a stack, or a
 * torus side; wire: line strips or lines along the slices, then a line loop a ring).
 * Drawn in immediate mode, so nothing of the program's client state is touched.
 * Work: O(slices x stacks) vertices a call, nothing kept between calls. */
#include <math.h>
#include <stdlib.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

#define PI_F 3.14159265358979323846f

/* n + 1 samples of the unit circle (or of its upper half), the last closing it. A
 * negative n runs clockwise. NULL when n is 0 or memory is short. */
static float *circle(int n, int half)
{
    const int size = abs(n);
    if (n == 0 || size > PGL_GLUT_MAX_SIZE)
        return NULL;
    float *t = malloc(sizeof(float) * 2 * (size_t)(size + 1)); /* sin, cos pairs */
    if (!t)
        return NULL;
    const float step = (half ? 1.0f : 2.0f) * PI_F / (float)n;
    t[0] = 0.0f;
    t[1] = 1.0f;
    for (int i = 1; i < size; i++) {
        t[2 * i] = (float)sin((double)(step * (float)i));
        t[2 * i + 1] = (float)cos((double)(step * (float)i));
    }
    t[2 * size] = half ? 0.0f : t[0];
    t[2 * size + 1] = half ? -1.0f : t[1];
    return t;
}

#define SIN(t, i) ((t)[2 * (i)])
#define COS(t, i) ((t)[2 * (i) + 1])

static void vertex(float x, float y, float z, float nx, float ny, float nz)
{
    glNormal3f(nx, ny, nz);
    glVertex3f(x, y, z);
}

/* Sphere: ring i (1 .. stacks-1) at polar angle pi i / stacks, vertex j of a ring at
 * azimuth -2 pi j / slices; the poles close it. */
static void sphere_point(const float *az, const float *po, int i, int j, float r)
{
    const float x = COS(az, j) * SIN(po, i), y = SIN(az, j) * SIN(po, i), z = COS(po, i);
    vertex(x * r, y * r, z * r, x, y, z);
}

static void sphere(double radius, GLint slices, GLint stacks, int wire)
{
    if (slices <= 0 || stacks < 2 || slices > PGL_GLUT_MAX_SIZE || stacks > PGL_GLUT_MAX_SIZE)
        return;
    const float r = (float)radius;
    float *az = circle(-slices, 0), *po = circle(stacks, 1);
    if (!az || !po) {
        free(az);
        free(po);
        return;
    }
    if (wire) {
        for (int j = 0; j < slices; j++) {
            glBegin(GL_LINE_STRIP);
            vertex(0.0f, 0.0f, r, 0.0f, 0.0f, 1.0f);
            for (int i = 1; i < stacks; i++)
                sphere_point(az, po, i, j, r);
            vertex(0.0f, 0.0f, -r, 0.0f, 0.0f, -1.0f);
            glEnd();
        }
        for (int i = 1; i < stacks; i++) {
            glBegin(GL_LINE_LOOP);
            for (int j = 0; j < slices; j++)
                sphere_point(az, po, i, j, r);
            glEnd();
        }
    } else {
        glBegin(GL_TRIANGLE_STRIP); /* the cap around +z */
        for (int j = 0; j <= slices; j++) {
            sphere_point(az, po, 1, j % slices, r);
            vertex(0.0f, 0.0f, r, 0.0f, 0.0f, 1.0f);
        }
        glEnd();
        for (int i = 1; i < stacks - 1; i++) {
            glBegin(GL_TRIANGLE_STRIP);
            for (int j = 0; j <= slices; j++) {
                sphere_point(az, po, i + 1, j % slices, r);
                sphere_point(az, po, i, j % slices, r);
            }
            glEnd();
        }
        glBegin(GL_TRIANGLE_STRIP); /* the cap around -z */
        for (int j = 0; j <= slices; j++) {
            vertex(0.0f, 0.0f, -r, 0.0f, 0.0f, -1.0f);
            sphere_point(az, po, stacks - 1, j % slices, r);
        }
        glEnd();
    }
    free(az);
    free(po);
}

PGL_API void glutSolidSphere(double radius, GLint slices, GLint stacks)
{
    sphere(radius, slices, stacks, 0);
}

PGL_API void glutWireSphere(double radius, GLint slices, GLint stacks)
{
    sphere(radius, slices, stacks, 1);
}

/* Cone and cylinder share their rings: ring k at the height and radius the stack
 * stepping reaches (single-precision sums, as freeglut steps them). */
typedef struct ring_steps {
    float *z, *r;
} ring_steps;

static int steps(ring_steps *s, int stacks, float height, float base, int narrowing)
{
    s->z = malloc(sizeof(float) * (size_t)(stacks + 1));
    s->r = malloc(sizeof(float) * (size_t)(stacks + 1));
    if (!s->z || !s->r) {
        free(s->z);
        free(s->r);
        return -1;
    }
    const float dz = height / (float)stacks, dr = base / (float)stacks;
    float z = 0.0f, r = base;
    for (int k = 0; k <= stacks; k++) {
        s->z[k] = z;
        s->r[k] = r;
        z += dz;
        if (narrowing)
            r -= dr;
    }
    return 0;
}

static void cone(double base_d, double height_d, GLint slices, GLint stacks, int wire)
{
    if (slices <= 0 || stacks < 1 || slices > PGL_GLUT_MAX_SIZE || stacks > PGL_GLUT_MAX_SIZE)
        return;
    const float base = (float)base_d, height = (float)height_d;
    const float slant = height * height + base * base;
    const float cosn = (float)(height / sqrt(slant)), sinn = (float)(base / sqrt(slant));
    float *az = circle(-slices, 0);
    ring_steps s;
    if (!az || steps(&s, stacks, height, base, 1) != 0) {
        free(az);
        return;
    }
#define SIDE(k, j) vertex(COS(az, j) * s.r[k], SIN(az, j) * s.r[k], s.z[k], \
                          COS(az, j) * cosn, SIN(az, j) * cosn, sinn)
    if (wire) {
        glBegin(GL_LINES);
        for (int j = 0; j < slices; j++) {
            SIDE(0, j);
            SIDE(stacks, j);
        }
        glEnd();
        for (int k = 0; k < stacks; k++) {
            glBegin(GL_LINE_LOOP);
            for (int j = 0; j < slices; j++)
                SIDE(k, j);
            glEnd();
        }
    } else {
        glBegin(GL_TRIANGLE_STRIP); /* the base, facing -z */
        for (int j = 0; j <= slices; j++) {
            vertex(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.0f);
            vertex(COS(az, j % slices) * base, SIN(az, j % slices) * base, 0.0f,
                   0.0f, 0.0f, -1.0f);
        }
        glEnd();
        for (int k = 0; k < stacks; k++) {
            glBegin(GL_TRIANGLE_STRIP);
            for (int j = 0; j <= slices; j++) {
                SIDE(k, j % slices);
                SIDE(k + 1, j % slices);
            }
            glEnd();
        }
    }
#undef SIDE
    free(s.z);
    free(s.r);
    free(az);
}

PGL_API void glutSolidCone(double base, double height, GLint slices, GLint stacks)
{
    cone(base, height, slices, stacks, 0);
}

PGL_API void glutWireCone(double base, double height, GLint slices, GLint stacks)
{
    cone(base, height, slices, stacks, 1);
}

static void cylinder(double radius_d, double height_d, GLint slices, GLint stacks, int wire)
{
    if (slices <= 0 || stacks < 1 || slices > PGL_GLUT_MAX_SIZE || stacks > PGL_GLUT_MAX_SIZE)
        return;
    const float radius = (float)radius_d, height = (float)height_d;
    float *az = circle(-slices, 0);
    ring_steps s;
    if (!az || steps(&s, stacks, height, radius, 0) != 0) {
        free(az);
        return;
    }
#define WALL(k, j) vertex(COS(az, j) * radius, SIN(az, j) * radius, s.z[k], \
                          COS(az, j), SIN(az, j), 0.0f)
    if (wire) {
        glBegin(GL_LINES);
        for (int j = 0; j < slices; j++) {
            WALL(0, j);
            WALL(stacks, j);
        }
        glEnd();
        for (int k = 0; k <= stacks; k++) {
            glBegin(GL_LINE_LOOP);
            for (int j = 0; j < slices; j++)
                WALL(k, j);
            glEnd();
        }
    } else {
        glBegin(GL_TRIANGLE_STRIP); /* the bottom, facing -z */
        for (int j = 0; j <= slices; j++) {
            vertex(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.0f);
            vertex(COS(az, j % slices) * radius, SIN(az, j % slices) * radius, 0.0f,
                   0.0f, 0.0f, -1.0f);
        }
        glEnd();
        for (int k = 0; k < stacks; k++) {
            glBegin(GL_TRIANGLE_STRIP);
            for (int j = 0; j <= slices; j++) {
                WALL(k, j % slices);
                WALL(k + 1, j % slices);
            }
            glEnd();
        }
        /* The top, facing +z, at the height freeglut reaches by stepping one past the
         * last ring and back (which need not be the last ring's in single precision). */
        const float dz = height / (float)stacks, top = (s.z[stacks] + dz) - dz;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= slices; j++) {
            vertex(COS(az, j % slices) * radius, SIN(az, j % slices) * radius, top,
                   0.0f, 0.0f, 1.0f);
            vertex(0.0f, 0.0f, height, 0.0f, 0.0f, 1.0f);
        }
        glEnd();
    }
#undef WALL
    free(s.z);
    free(s.r);
    free(az);
}

PGL_API void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks)
{
    cylinder(radius, height, slices, stacks, 0);
}

PGL_API void glutWireCylinder(double radius, double height, GLint slices, GLint stacks)
{
    cylinder(radius, height, slices, stacks, 1);
}

/* Torus: ring j (nRings of them, counter-clockwise around z) of the tube's circle,
 * side i (nSides, clockwise) around the tube. */
static void torus(double inner_d, double outer_d, GLint sides, GLint rings, int wire)
{
    if (sides < 2 || rings < 2 || sides > PGL_GLUT_MAX_SIZE || rings > PGL_GLUT_MAX_SIZE)
        return;
    const float inner = (float)inner_d, outer = (float)outer_d;
    float *psi = circle(rings, 0), *phi = circle(-sides, 0);
    if (!psi || !phi) {
        free(psi);
        free(phi);
        return;
    }
#define TUBE(j, i) vertex(COS(psi, j) * (outer + COS(phi, i) * inner), \
                          SIN(psi, j) * (outer + COS(phi, i) * inner), SIN(phi, i) * inner, \
                          COS(psi, j) * COS(phi, i), SIN(psi, j) * COS(phi, i), SIN(phi, i))
    if (wire) {
        for (int j = 0; j < rings; j++) {
            glBegin(GL_LINE_LOOP);
            for (int i = 0; i < sides; i++)
                TUBE(j, i);
            glEnd();
        }
        for (int i = 0; i < sides; i++) {
            glBegin(GL_LINE_LOOP);
            for (int j = 0; j < rings; j++)
                TUBE(j, i);
            glEnd();
        }
    } else {
        for (int i = 0; i < sides; i++) {
            const int next = (i + 1) % sides;
            glBegin(GL_TRIANGLE_STRIP);
            for (int j = 0; j <= rings; j++) {
                TUBE(j % rings, i);
                TUBE(j % rings, next);
            }
            glEnd();
        }
    }
#undef TUBE
    free(psi);
    free(phi);
}

PGL_API void glutSolidTorus(double innerRadius, double outerRadius, GLint sides, GLint rings)
{
    torus(innerRadius, outerRadius, sides, rings, 0);
}

PGL_API void glutWireTorus(double innerRadius, double outerRadius, GLint sides, GLint rings)
{
    torus(innerRadius, outerRadius, sides, rings, 1);
}
