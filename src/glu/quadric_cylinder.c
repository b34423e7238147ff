/* gluCylinder (GLU 1.3 section 6.6): a cylinder or cone along +z from z = 0 (radius
 * `base`) to z = height (radius `top`), slices around the axis (slice 0 on +y, turning
 * toward +x), stacks along it.
 *
 * What is drawn, as Mesa's GLU draws it (the comparison test holds every combination):
 *   - GLU_FILL: one GL_QUAD_STRIP per stack, bottom to top;
 *   - GLU_LINE: a GL_LINE_STRIP around each inner stack boundary, then as GLU_SILHOUETTE;
 *   - GLU_SILHOUETTE: the bottom and top circles, then a GL_LINE_STRIP along each slice;
 *   - GLU_POINT: one GL_POINTS, slice by slice, each bottom to top.
 * The normal leans with the cone's slope; GLU_FLAT takes each facet's middle (half a
 * slice back), and the lines along the slices get the slice's normal with no z part.
 * Where Mesa's GLU reads normals it never computed (GLU_FLAT with GLU_SILHOUETTE or
 * GLU_POINT) PGL gives those of GLU_SMOOTH. GLU_INSIDE negates the normals' x and y (not
 * z: Mesa's GLU does the same) and reverses every strip's winding.
 *
 * Workload: O(slices x stacks) vertices; the tables are on the stack (a few KB). */
#include "glu/quadric.h"

#include <math.h>
#include <stdbool.h>

#include "pgl_visibility.h"

#define PI 3.14159265358979323846
#define TABLE (PGL_QUADRIC_MAX_DIVISIONS + 1)

typedef struct cylinder_grid {
    int slices, stacks;
    bool textured;
    double base, top, height;
    /* By slice boundary i (entry `slices` repeats entry 0): the direction, the normal's
     * x and y (the slope and orientation applied), and the normal of the facet before. */
    float around_sin[TABLE], around_cos[TABLE];
    float normal_x[TABLE], normal_y[TABLE];
    float mid_normal_x[TABLE], mid_normal_y[TABLE];
    float normal_z;
} cylinder_grid;

static void build_grid(cylinder_grid *g, float xy_ratio, bool inside)
{
    const float sign = inside ? -1.0f : 1.0f;
    const int n = g->slices;

    for (int i = 0; i < n; i++) {
        const float angle = (float)(2 * PI * i / n);
        const float mid = (float)(2 * PI * (i - 0.5) / n);
        g->around_sin[i] = pgl_quadric_sin(angle);
        g->around_cos[i] = pgl_quadric_cos(angle);
        g->normal_x[i] = sign * xy_ratio * pgl_quadric_sin(angle);
        g->normal_y[i] = sign * xy_ratio * pgl_quadric_cos(angle);
        g->mid_normal_x[i] = sign * xy_ratio * pgl_quadric_sin(mid);
        g->mid_normal_y[i] = sign * xy_ratio * pgl_quadric_cos(mid);
    }
    g->around_sin[n] = g->around_sin[0];
    g->around_cos[n] = g->around_cos[0];
    g->normal_x[n] = g->normal_x[0];
    g->normal_y[n] = g->normal_y[0];
    g->mid_normal_x[n] = g->mid_normal_x[0];
    g->mid_normal_y[n] = g->mid_normal_y[0];
}

static void emit_normal(const cylinder_grid *g, bool mid, int i)
{
    if (mid)
        glNormal3f(g->mid_normal_x[i], g->mid_normal_y[i], g->normal_z);
    else
        glNormal3f(g->normal_x[i], g->normal_y[i], g->normal_z);
}

/* The vertex at slice boundary i, stack boundary j. */
static void emit_vertex(const cylinder_grid *g, int i, int j)
{
    const float z = (float)(j * g->height / g->stacks);
    const double radius = g->base - (g->base - g->top) * ((float)j / g->stacks);

    if (g->textured)
        glTexCoord2f(1 - (float)i / g->slices, (float)j / g->stacks);
    glVertex3f((float)(radius * g->around_sin[i]), (float)(radius * g->around_cos[i]), z);
}

static void draw_fill(const cylinder_grid *g, GLenum normals, bool inside)
{
    for (int j = 0; j < g->stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= g->slices; i++) {
            if (normals != GLU_NONE)
                emit_normal(g, normals == GLU_FLAT, i);
            emit_vertex(g, i, inside ? j + 1 : j);
            emit_vertex(g, i, inside ? j : j + 1);
        }
        glEnd();
    }
}

static void draw_circle(const cylinder_grid *g, GLenum normals, int j)
{
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= g->slices; i++) {
        if (normals != GLU_NONE)
            emit_normal(g, normals == GLU_FLAT, i);
        emit_vertex(g, i, j);
    }
    glEnd();
}

static void draw_lines(const cylinder_grid *g, GLenum normals, bool inner_circles)
{
    if (inner_circles)
        for (int j = 1; j < g->stacks; j++)
            draw_circle(g, normals, j);
    draw_circle(g, normals, 0);
    draw_circle(g, normals, g->stacks);
    for (int i = 0; i < g->slices; i++) {
        if (normals != GLU_NONE)
            glNormal3f(g->normal_x[i], g->normal_y[i], 0.0f);
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= g->stacks; j++)
            emit_vertex(g, i, j);
        glEnd();
    }
}

static void draw_points(const cylinder_grid *g, GLenum normals)
{
    glBegin(GL_POINTS);
    for (int i = 0; i < g->slices; i++) {
        if (normals != GLU_NONE)
            emit_normal(g, false, i);
        for (int j = 0; j <= g->stacks; j++)
            emit_vertex(g, i, j);
    }
    glEnd();
}

PGL_API void GLAPIENTRY gluCylinder(GLUquadric *quad, GLdouble base, GLdouble top,
                                    GLdouble height, GLint slices, GLint stacks)
{
    if (!quad)
        return;
    if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) {
        pgl_quadric_error(quad, GLU_INVALID_VALUE);
        return;
    }
    /* The normal's slope: along (height, base - top) in the plane through the axis. */
    const double slope_length = sqrt((base - top) * (base - top) + height * height);
    if (slope_length == 0.0) {
        pgl_quadric_error(quad, GLU_INVALID_VALUE);
        return;
    }
    const bool inside = quad->orientation == GLU_INSIDE;
    cylinder_grid g;

    g.slices = pgl_quadric_divisions(slices);
    g.stacks = stacks;      /* not capped: nothing is kept per stack */
    g.textured = quad->textured;
    g.base = base;
    g.top = top;
    g.height = height;
    g.normal_z = (float)((base - top) / slope_length);
    build_grid(&g, (float)(height / slope_length), inside);
    switch (quad->draw_style) {
    case GLU_FILL: draw_fill(&g, quad->normals, inside); break;
    case GLU_LINE: draw_lines(&g, quad->normals, true); break;
    case GLU_SILHOUETTE: draw_lines(&g, quad->normals, false); break;
    case GLU_POINT: draw_points(&g, quad->normals); break;
    default: break;
    }
}
