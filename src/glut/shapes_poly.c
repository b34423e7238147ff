/* GLUT's polyhedra: cube, tetrahedron, octahedron, dodecahedron, icosahedron, and
 * freeglut's rhombic dodecahedron and Sierpinski sponge, solid and wire.
 *
 * Each solid is given by its vertices alone, placed and sized as freeglut places them
 * (tetrahedron and icosahedron with a vertex on +x, radius 1; octahedron on the axes;
 * dodecahedron on the cube (+-1, +-1, +-1), radius sqrt 3; cube of edge `size`; rhombic
 * dodecahedron with vertices on +-z). Its faces are found once, as the planes through
 * three vertices that have every vertex on one side, each face's vertices ordered
 * counter-clockwise seen from outside. A face is drawn with one normal, as freeglut
 * gives it: of unit length, except the icosahedron's (the cross product of two edges,
 * 0.957 long) and the rhombic dodecahedron's slanted faces (0.707 long), which
 * freeglut leaves unnormalised; under lighting without GL_NORMALIZE the length shows.
 * Solid faces are fans of triangles, wire faces line loops (each edge drawn once for
 * each of its two faces, in opposite directions, as freeglut draws them).
 * Work: finding faces is O(v^4) for v <= 20 vertices, once per solid. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

#define MAX_VERTS 20
#define MAX_FACES 20
#define MAX_FACE_VERTS 5

typedef struct polyhedron {
    int ready;
    int nverts, nfaces;
    float v[MAX_VERTS][3];
    int face[MAX_FACES][MAX_FACE_VERTS];
    int face_size[MAX_FACES];
    float normal[MAX_FACES][3];
} polyhedron;

enum { CUBE, TETRAHEDRON, OCTAHEDRON, DODECAHEDRON, ICOSAHEDRON, RHOMBIC, SOLIDS };

static polyhedron solids[SOLIDS];

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The faces of the convex hull of p's vertices (all on the hull). */
static void find_faces(polyhedron *p, const double (*v)[3], int shape)
{
    const int n = p->nverts;
    const double eps = 1e-6;
    for (int a = 0; a < n; a++)
        for (int b = a + 1; b < n; b++)
            for (int c = b + 1; c < n; c++) {
                double e1[3], e2[3], nrm[3];
                for (int k = 0; k < 3; k++) {
                    e1[k] = v[b][k] - v[a][k];
                    e2[k] = v[c][k] - v[a][k];
                }
                cross(e1, e2, nrm);
                const double len = sqrt(dot(nrm, nrm));
                if (len < eps)
                    continue;
                for (int k = 0; k < 3; k++)
                    nrm[k] /= len;
                const double d = dot(nrm, v[a]);
                if (d < 0.0) { /* point it away from the centre */
                    for (int k = 0; k < 3; k++)
                        nrm[k] = -nrm[k];
                }
                const double off = fabs(d);
                int on[MAX_VERTS], count = 0, outside = 0;
                for (int i = 0; i < n && !outside; i++) {
                    const double s = dot(nrm, v[i]) - off;
                    if (s > eps)
                        outside = 1;
                    else if (s > -eps)
                        on[count++] = i;
                }
                /* Keep a plane once: when a, b, c are its first three vertices. */
                if (outside || count > MAX_FACE_VERTS || on[0] != a || on[1] != b ||
                    on[2] != c || p->nfaces == MAX_FACES)
                    continue;
                /* Counter-clockwise about the outward normal, from the face's centre. */
                double centre[3] = {0, 0, 0}, u[3], w[3], angle[MAX_FACE_VERTS];
                for (int i = 0; i < count; i++)
                    for (int k = 0; k < 3; k++)
                        centre[k] += v[on[i]][k] / count;
                for (int k = 0; k < 3; k++)
                    u[k] = v[on[0]][k] - centre[k];
                cross(nrm, u, w);
                for (int i = 0; i < count; i++) {
                    double r[3];
                    for (int k = 0; k < 3; k++)
                        r[k] = v[on[i]][k] - centre[k];
                    angle[i] = atan2(dot(r, w), dot(r, u));
                    if (angle[i] < -1e-9)
                        angle[i] += 2.0 * 3.14159265358979323846;
                }
                for (int i = 1; i < count; i++) /* insertion sort by angle */
                    for (int j = i; j > 0 && angle[j] < angle[j - 1]; j--) {
                        double ta = angle[j];
                        angle[j] = angle[j - 1];
                        angle[j - 1] = ta;
                        int tv = on[j];
                        on[j] = on[j - 1];
                        on[j - 1] = tv;
                    }
                const int f = p->nfaces++;
                memcpy(p->face[f], on, sizeof(int) * (size_t)count);
                p->face_size[f] = count;
                double scale = 1.0;
                if (shape == ICOSAHEDRON) { /* the edges' cross product, unnormalised */
                    double x1[3], x2[3], cr[3];
                    for (int k = 0; k < 3; k++) {
                        x1[k] = v[on[1]][k] - v[on[0]][k];
                        x2[k] = v[on[2]][k] - v[on[0]][k];
                    }
                    cross(x1, x2, cr);
                    scale = sqrt(dot(cr, cr));
                } else if (shape == RHOMBIC && fabs(nrm[2]) > eps) {
                    scale = sqrt(0.5);
                }
                for (int k = 0; k < 3; k++)
                    p->normal[f][k] = (float)(nrm[k] * scale);
            }
}

static void add(double (*v)[3], int *n, double x, double y, double z)
{
    v[*n][0] = x;
    v[*n][1] = y;
    v[*n][2] = z;
    (*n)++;
}

static polyhedron *solid(int shape)
{
    polyhedron *p = &solids[shape];
    if (p->ready)
        return p;
    double v[MAX_VERTS][3];
    int n = 0;
    const double phi = (1.0 + sqrt(5.0)) / 2.0, s2 = sqrt(2.0), r2 = sqrt(0.5);
    switch (shape) {
    case CUBE:
        for (int i = 0; i < 8; i++)
            add(v, &n, (i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
        break;
    case TETRAHEDRON:
        add(v, &n, 1.0, 0.0, 0.0);
        add(v, &n, -1.0 / 3.0, 2.0 * s2 / 3.0, 0.0);
        add(v, &n, -1.0 / 3.0, -s2 / 3.0, sqrt(6.0) / 3.0);
        add(v, &n, -1.0 / 3.0, -s2 / 3.0, -sqrt(6.0) / 3.0);
        break;
    case OCTAHEDRON:
        for (int axis = 0; axis < 3; axis++)
            for (int sign = -1; sign <= 1; sign += 2)
                add(v, &n, axis == 0 ? sign : 0, axis == 1 ? sign : 0, axis == 2 ? sign : 0);
        break;
    case DODECAHEDRON:
        for (int i = 0; i < 8; i++)
            add(v, &n, (i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
        for (int i = 0; i < 4; i++) {
            const double a = (i & 1) ? phi : -phi, b = (i & 2) ? 1.0 / phi : -1.0 / phi;
            add(v, &n, 0.0, a, b);
            add(v, &n, b, 0.0, a);
            add(v, &n, a, b, 0.0);
        }
        break;
    case ICOSAHEDRON: {
        /* The poles on x, and two rings of five at x = +-1/sqrt 5, radius 2/sqrt 5,
         * the -x ring turned half a step. */
        const double x = 1.0 / sqrt(5.0), r = 2.0 / sqrt(5.0), step = 2.0 * 3.14159265358979323846 / 5.0;
        add(v, &n, 1.0, 0.0, 0.0);
        for (int k = 0; k < 5; k++)
            add(v, &n, x, r * cos(step * k), r * sin(step * k));
        for (int k = 0; k < 5; k++)
            add(v, &n, -x, r * cos(step * k + step / 2.0), r * sin(step * k + step / 2.0));
        add(v, &n, -1.0, 0.0, 0.0);
        break;
    }
    case RHOMBIC:
        add(v, &n, 0.0, 0.0, 1.0);
        add(v, &n, 0.0, 0.0, -1.0);
        for (int z = -1; z <= 1; z += 2) {
            add(v, &n, r2, 0.0, 0.5 * z);
            add(v, &n, -r2, 0.0, 0.5 * z);
            add(v, &n, 0.0, r2, 0.5 * z);
            add(v, &n, 0.0, -r2, 0.5 * z);
        }
        for (int i = 0; i < 4; i++)
            add(v, &n, (i & 1) ? -r2 : r2, (i & 2) ? -r2 : r2, 0.0);
        break;
    }
    p->nverts = n;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            p->v[i][k] = (float)v[i][k];
    find_faces(p, (const double (*)[3])v, shape);
    p->ready = 1;
    return p;
}

/* Draws p scaled by scale about offset (single precision, as freeglut scales). */
static void draw(const polyhedron *p, int wire, float scale, const float offset[3])
{
    for (int f = 0; f < p->nfaces; f++) {
        const int m = p->face_size[f];
        glBegin(wire ? GL_LINE_LOOP : GL_TRIANGLES);
        glNormal3fv(p->normal[f]);
        if (wire) {
            for (int i = 0; i < m; i++) {
                const float *v = p->v[p->face[f][i]];
                glVertex3f(offset[0] + scale * v[0], offset[1] + scale * v[1],
                           offset[2] + scale * v[2]);
            }
        } else {
            for (int i = 1; i + 1 < m; i++) {
                const int tri[3] = {p->face[f][0], p->face[f][i], p->face[f][i + 1]};
                for (int k = 0; k < 3; k++) {
                    const float *v = p->v[tri[k]];
                    glVertex3f(offset[0] + scale * v[0], offset[1] + scale * v[1],
                               offset[2] + scale * v[2]);
                }
            }
        }
        glEnd();
    }
}

static const float origin[3] = {0.0f, 0.0f, 0.0f};

PGL_API void glutSolidCube(double size) { draw(solid(CUBE), 0, (float)size, origin); }
PGL_API void glutWireCube(double size) { draw(solid(CUBE), 1, (float)size, origin); }
PGL_API void glutSolidTetrahedron(void) { draw(solid(TETRAHEDRON), 0, 1.0f, origin); }
PGL_API void glutWireTetrahedron(void) { draw(solid(TETRAHEDRON), 1, 1.0f, origin); }
PGL_API void glutSolidOctahedron(void) { draw(solid(OCTAHEDRON), 0, 1.0f, origin); }
PGL_API void glutWireOctahedron(void) { draw(solid(OCTAHEDRON), 1, 1.0f, origin); }
PGL_API void glutSolidDodecahedron(void) { draw(solid(DODECAHEDRON), 0, 1.0f, origin); }
PGL_API void glutWireDodecahedron(void) { draw(solid(DODECAHEDRON), 1, 1.0f, origin); }
PGL_API void glutSolidIcosahedron(void) { draw(solid(ICOSAHEDRON), 0, 1.0f, origin); }
PGL_API void glutWireIcosahedron(void) { draw(solid(ICOSAHEDRON), 1, 1.0f, origin); }
PGL_API void glutSolidRhombicDodecahedron(void) { draw(solid(RHOMBIC), 0, 1.0f, origin); }
PGL_API void glutWireRhombicDodecahedron(void) { draw(solid(RHOMBIC), 1, 1.0f, origin); }

/* The sponge: level 0 is the tetrahedron at offset, of radius scale; level n is four
 * sponges of level n - 1 and half the scale, one toward each vertex. */
static void sponge(int levels, const double offset[3], double scale, int wire)
{
    const polyhedron *t = solid(TETRAHEDRON);
    if (levels == 0) {
        const float off[3] = {(float)offset[0], (float)offset[1], (float)offset[2]};
        draw(t, wire, (float)scale, off);
        return;
    }
    const float half = (float)(scale / 2.0);
    for (int i = 0; i < t->nverts; i++) {
        const double sub[3] = {offset[0] + (double)(half * t->v[i][0]),
                               offset[1] + (double)(half * t->v[i][1]),
                               offset[2] + (double)(half * t->v[i][2])};
        sponge(levels - 1, sub, half, wire);
    }
}

static void sponge_entry(int levels, double offset[3], double scale, int wire)
{
    /* 4^levels tetrahedra: past 10 levels (a million) there is nothing to see. */
    if (levels < 0 || levels > 10)
        return;
    const double origin_d[3] = {0.0, 0.0, 0.0};
    sponge(levels, offset ? offset : origin_d, (double)(float)scale, wire);
}

PGL_API void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale)
{
    sponge_entry(num_levels, offset, scale, 0);
}

PGL_API void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale)
{
    sponge_entry(num_levels, offset, scale, 1);
}
