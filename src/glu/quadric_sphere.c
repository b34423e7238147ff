/* gluSphere (GLU 1.3 section 6.6): a sphere about the origin, its axis along z, slices
 * around it (slice 0 on +y, turning toward +x) and stacks from the +z pole down.
 *
 * What is drawn, as Mesa's GLU draws it (the comparison test holds every combination):
 *   - GLU_FILL: one GL_QUAD_STRIP per stack; without texture coordinates the two polar
 *     stacks are GL_TRIANGLE_FANs about the poles instead, drawn first (+z, then -z);
 *   - GLU_LINE and GLU_SILHOUETTE alike: a GL_LINE_STRIP around each inner stack
 *     boundary, then one from pole to pole along each slice;
 *   - GLU_POINT: one GL_POINTS, every boundary's points, +z pole first.
 * GLU_FLAT normals are those of each facet's middle (half a slice and half a stack
 * back); a line gets the middle of the facets it bounds, a point the smooth normal.
 * Where Mesa's GLU reads normals it never computed (GLU_FLAT with GLU_SILHOUETTE or
 * GLU_POINT) PGL gives those of GLU_LINE and of GLU_SMOOTH. GLU_INSIDE negates every
 * normal and reverses every primitive's winding.
 *
 * Workload: O(slices x stacks) vertices; the tables are on the stack (a few KB). */
#include "glu/quadric.h"

#include <stdbool.h>

#include "pgl_visibility.h"

#define PI 3.14159265358979323846
#define TABLE (PGL_QUADRIC_MAX_DIVISIONS + 1)

typedef struct sphere_grid {
    int slices, stacks;
    bool textured;
    /* Around the axis, by slice boundary i (entry `slices` repeats entry 0) and by the
     * middle of the slice before it. */
    float around_sin[TABLE], around_cos[TABLE];
    float around_mid_sin[TABLE], around_mid_cos[TABLE];
    /* Down from +z, by stack boundary j: the ring's radius and height (radius 0 at the
     * poles exactly), the normal's sin and cos, and those of the stack before's middle;
     * the normal terms carry the orientation's sign. */
    float ring_radius[TABLE], ring_z[TABLE];
    float polar_sin[TABLE], polar_cos[TABLE];
    float polar_mid_sin[TABLE], polar_mid_cos[TABLE];
} sphere_grid;

static void build_grid(sphere_grid *g, GLdouble radius, int slices, int stacks, bool inside)
{
    const float sign = inside ? -1.0f : 1.0f;

    g->slices = slices;
    g->stacks = stacks;
    for (int i = 0; i < slices; i++) {
        const float angle = (float)(2 * PI * i / slices);
        const float mid = (float)(2 * PI * (i - 0.5) / slices);
        g->around_sin[i] = pgl_quadric_sin(angle);
        g->around_cos[i] = pgl_quadric_cos(angle);
        g->around_mid_sin[i] = pgl_quadric_sin(mid);
        g->around_mid_cos[i] = pgl_quadric_cos(mid);
    }
    g->around_sin[slices] = g->around_sin[0];
    g->around_cos[slices] = g->around_cos[0];
    g->around_mid_sin[slices] = g->around_mid_sin[0];
    g->around_mid_cos[slices] = g->around_mid_cos[0];
    for (int j = 0; j <= stacks; j++) {
        const float angle = (float)(PI * j / stacks);
        const float mid = (float)(PI * (j - 0.5) / stacks);
        g->ring_radius[j] = (float)(radius * pgl_quadric_sin(angle));
        g->ring_z[j] = (float)(radius * pgl_quadric_cos(angle));
        g->polar_sin[j] = sign * pgl_quadric_sin(angle);
        g->polar_cos[j] = sign * pgl_quadric_cos(angle);
        g->polar_mid_sin[j] = sign * pgl_quadric_sin(mid);
        g->polar_mid_cos[j] = sign * pgl_quadric_cos(mid);
    }
    g->ring_radius[0] = 0.0f;      /* the poles come to a point */
    g->ring_radius[stacks] = 0.0f;
}

/* The normal at slice boundary i (or the middle before it) and stack boundary j (or
 * the middle before it). */
static void emit_normal(const sphere_grid *g, bool mid_around, int i, bool mid_polar, int j)
{
    const float s = mid_around ? g->around_mid_sin[i] : g->around_sin[i];
    const float c = mid_around ? g->around_mid_cos[i] : g->around_cos[i];
    const float ps = mid_polar ? g->polar_mid_sin[j] : g->polar_sin[j];
    const float pc = mid_polar ? g->polar_mid_cos[j] : g->polar_cos[j];

    glNormal3f(s * ps, c * ps, pc);
}

static void emit_vertex(const sphere_grid *g, int i, int j)
{
    if (g->textured)
        glTexCoord2f(1 - (float)i / g->slices, 1 - (float)j / g->stacks);
    glVertex3f(g->ring_radius[j] * g->around_sin[i], g->ring_radius[j] * g->around_cos[i],
               g->ring_z[j]);
}

/* A fan's flat normals: the facet before boundary i when the fan goes round with i
 * rising (from its first rim vertex on); the facet after it when i falls (from the
 * second on), so that each triangle is given its own facet's normal. */
static void emit_flat_fan_normal(const sphere_grid *g, int i, bool rising, int k, int j)
{
    if (rising)
        emit_normal(g, true, i, true, j);
    else if (k != 0)
        emit_normal(g, true, i + 1, true, j);
}

/* The untextured fill's polar caps: fans about each pole through the next ring. */
static void draw_caps(const sphere_grid *g, GLdouble radius, GLenum normals, bool inside)
{
    const int n = g->slices, m = g->stacks;
    const bool smooth = normals == GLU_SMOOTH, flat = normals == GLU_FLAT;

    if (smooth)
        emit_normal(g, false, 0, false, 0);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0.0f, 0.0f, (float)radius);
    for (int k = 0; k <= n; k++) {
        const int i = inside ? k : n - k;
        if (smooth)
            emit_normal(g, false, i, false, 1);
        else if (flat)
            emit_flat_fan_normal(g, i, inside, k, 1);
        emit_vertex(g, i, 1);
    }
    glEnd();

    /* Mesa's GLU takes the -z pole's normal from slice boundary `stacks`, which it has
     * computed only when stacks <= slices; the slice's part of it is multiplied by
     * sin(pi), so any boundary gives the same normal to within 1e-7. */
    if (smooth)
        emit_normal(g, false, m <= n ? m : n, false, m);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0.0f, 0.0f, (float)-radius);
    for (int k = 0; k <= n; k++) {
        const int i = inside ? n - k : k;
        if (smooth)
            emit_normal(g, false, i, false, m - 1);
        else if (flat)
            emit_flat_fan_normal(g, i, !inside, k, m);
        emit_vertex(g, i, m - 1);
    }
    glEnd();
}

static void draw_fill(const sphere_grid *g, GLdouble radius, GLenum normals, bool inside)
{
    int first = 0, last = g->stacks;

    if (!g->textured) {
        draw_caps(g, radius, normals, inside);
        first = 1;
        last = g->stacks - 1;
    }
    for (int j = first; j < last; j++) {
        const int lead = inside ? j : j + 1, trail = inside ? j + 1 : j;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= g->slices; i++) {
            if (normals == GLU_SMOOTH)
                emit_normal(g, false, i, false, lead);
            emit_vertex(g, i, lead);
            if (normals == GLU_SMOOTH)
                emit_normal(g, false, i, false, trail);
            else if (normals == GLU_FLAT)
                emit_normal(g, true, i, true, j + 1);
            emit_vertex(g, i, trail);
        }
        glEnd();
    }
}

static void draw_lines(const sphere_grid *g, GLenum normals)
{
    for (int j = 1; j < g->stacks; j++) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= g->slices; i++) {
            if (normals != GLU_NONE)
                emit_normal(g, normals == GLU_FLAT, i, false, j);
            emit_vertex(g, i, j);
        }
        glEnd();
    }
    for (int i = 0; i < g->slices; i++) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= g->stacks; j++) {
            if (normals != GLU_NONE)
                emit_normal(g, false, i, normals == GLU_FLAT, j);
            emit_vertex(g, i, j);
        }
        glEnd();
    }
}

static void draw_points(const sphere_grid *g, GLenum normals)
{
    glBegin(GL_POINTS);
    for (int j = 0; j <= g->stacks; j++)
        for (int i = 0; i < g->slices; i++) {
            if (normals != GLU_NONE)
                emit_normal(g, false, i, false, j);
            emit_vertex(g, i, j);
        }
    glEnd();
}

PGL_API void GLAPIENTRY gluSphere(GLUquadric *quad, GLdouble radius, GLint slices,
                                  GLint stacks)
{
    if (!quad)
        return;
    if (slices < 2 || stacks < 1 || radius < 0.0) {
        pgl_quadric_error(quad, GLU_INVALID_VALUE);
        return;
    }
    const bool inside = quad->orientation == GLU_INSIDE;
    sphere_grid g;

    build_grid(&g, radius, pgl_quadric_divisions(slices), pgl_quadric_divisions(stacks),
               inside);
    g.textured = quad->textured;
    switch (quad->draw_style) {
    case GLU_FILL: draw_fill(&g, radius, quad->normals, inside); break;
    case GLU_LINE: case GLU_SILHOUETTE: draw_lines(&g, quad->normals); break;
    case GLU_POINT: draw_points(&g, quad->normals); break;
    default: break;
    }
}
