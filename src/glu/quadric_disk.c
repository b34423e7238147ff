/* gluDisk and gluPartialDisk (GLU 1.3 section 6.6): a flat ring in z = 0 between the
 * inner and outer radius, slices around it and loops across it from the outer edge in.
 * Angles are in degrees from +y toward +x; a negative sweep is the same sector swept
 * the other way (start + sweep, -sweep); a sweep beyond +-360 is the whole disk, as is a
 * gluDisk. Texture coordinates map the outer circle onto the unit square's inscribed
 * circle.
 *
 * What is drawn, as Mesa's GLU draws it (the comparison test holds every combination):
 *   - GLU_FILL: one GL_QUAD_STRIP per loop, outermost first; with no hole, the innermost
 *     loop is a GL_TRIANGLE_FAN about the centre instead, drawn first;
 *   - GLU_LINE: a GL_LINE_STRIP around each loop boundary, then one along each slice
 *     boundary (both edges of a partial disk); a ring of no width is one circle;
 *   - GLU_SILHOUETTE: a partial disk's two straight edges, then the outer and inner
 *     circles (one, for a ring of no width);
 *   - GLU_POINT: one GL_POINTS, slice boundary by boundary, each from the outside in.
 * One normal, (0, 0, 1) or (0, 0, -1) for GLU_INSIDE, is given before anything is drawn;
 * GLU_INSIDE also reverses the fills' winding.
 *
 * Workload: O(slices x loops) vertices; the tables are on the stack (2 KB). */
#include "glu/quadric.h"

#include <stdbool.h>

#include "pgl_visibility.h"

#define PI 3.14159265358979323846
#define TABLE (PGL_QUADRIC_MAX_DIVISIONS + 1)

typedef struct disk_grid {
    int slices, loops;
    bool textured;
    double inner, outer;
    float around_sin[TABLE], around_cos[TABLE];   /* by slice boundary */
} disk_grid;

static double loop_radius(const disk_grid *g, int j)
{
    return g->outer - (g->outer - g->inner) * ((float)j / g->loops);
}

/* The vertex at slice boundary i on the circle of the given radius. */
static void emit_vertex(const disk_grid *g, int i, double radius)
{
    if (g->textured) {
        const double scale = radius / g->outer / 2;
        glTexCoord2f((float)(scale * g->around_sin[i] + 0.5),
                     (float)(scale * g->around_cos[i] + 0.5));
    }
    glVertex3f((float)(radius * g->around_sin[i]), (float)(radius * g->around_cos[i]), 0.0f);
}

static void draw_fill(const disk_grid *g, bool inside)
{
    int strips = g->loops;

    if (g->inner == 0.0) {
        const double radius = loop_radius(g, g->loops - 1);
        strips = g->loops - 1;
        glBegin(GL_TRIANGLE_FAN);
        if (g->textured)
            glTexCoord2f(0.5f, 0.5f);
        glVertex3f(0.0f, 0.0f, 0.0f);
        for (int k = 0; k <= g->slices; k++)
            emit_vertex(g, inside ? k : g->slices - k, radius);
        glEnd();
    }
    for (int j = 0; j < strips; j++) {
        const double outer = loop_radius(g, j), inner = loop_radius(g, j + 1);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= g->slices; i++) {
            emit_vertex(g, i, inside ? inner : outer);
            emit_vertex(g, i, inside ? outer : inner);
        }
        glEnd();
    }
}

static void draw_circle(const disk_grid *g, double radius)
{
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= g->slices; i++)
        emit_vertex(g, i, radius);
    glEnd();
}

static void draw_radial(const disk_grid *g, int i)
{
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= g->loops; j++)
        emit_vertex(g, i, loop_radius(g, j));
    glEnd();
}

PGL_API void GLAPIENTRY gluPartialDisk(GLUquadric *quad, GLdouble inner, GLdouble outer,
                                       GLint slices, GLint loops, GLdouble start,
                                       GLdouble sweep)
{
    if (!quad)
        return;
    if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) {
        pgl_quadric_error(quad, GLU_INVALID_VALUE);
        return;
    }
    if (sweep < -360.0 || sweep > 360.0)
        sweep = 360.0;
    if (sweep < 0.0) {
        start += sweep;
        sweep = -sweep;
    }
    const bool whole = sweep == 360.0;
    disk_grid g;

    g.slices = pgl_quadric_divisions(slices);
    g.loops = loops;        /* not capped: nothing is kept per loop */
    g.textured = quad->textured;
    g.inner = inner;
    g.outer = outer;
    /* Slice boundaries: a partial disk has one more than it has slices. */
    const int boundaries = whole ? g.slices : g.slices + 1;
    const double first = start / 180.0 * PI, span = PI * sweep / 180.0;
    for (int i = 0; i <= g.slices; i++) {
        const float angle = (float)(first + span * i / g.slices);
        g.around_sin[i] = pgl_quadric_sin(angle);
        g.around_cos[i] = pgl_quadric_cos(angle);
    }
    if (whole) {
        g.around_sin[g.slices] = g.around_sin[0];
        g.around_cos[g.slices] = g.around_cos[0];
    }

    if (quad->normals != GLU_NONE)
        glNormal3f(0.0f, 0.0f, quad->orientation == GLU_INSIDE ? -1.0f : 1.0f);
    switch (quad->draw_style) {
    case GLU_FILL:
        draw_fill(&g, quad->orientation == GLU_INSIDE);
        break;
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int i = 0; i < boundaries; i++)
            for (int j = 0; j <= g.loops; j++)
                emit_vertex(&g, i, loop_radius(&g, j));
        glEnd();
        break;
    case GLU_LINE:
        if (inner == outer) {
            draw_circle(&g, inner);
            break;
        }
        for (int j = 0; j <= g.loops; j++)
            draw_circle(&g, loop_radius(&g, j));
        for (int i = 0; i < boundaries; i++)
            draw_radial(&g, i);
        break;
    case GLU_SILHOUETTE:
        if (!whole) {
            draw_radial(&g, 0);
            draw_radial(&g, g.slices);
        }
        draw_circle(&g, outer);
        if (inner != outer)
            draw_circle(&g, inner);
        break;
    default:
        break;
    }
}

PGL_API void GLAPIENTRY gluDisk(GLUquadric *quad, GLdouble inner, GLdouble outer,
                                GLint slices, GLint loops)
{
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}
