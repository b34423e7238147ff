/* The tessellator's last stage: the result handed to the program's callbacks
 * (GLU 1.3 sections 5.2 and 5.5).
 *
 * Filled polygons go out as one GL_TRIANGLES primitive, counter-clockwise about the
 * normal. When an EDGE_FLAG callback is set it is called before a vertex whenever the
 * flag changes (and before the first): GL_TRUE when the edge from that vertex to the
 * triangle's next one lies on the boundary of the interior. GLU may use fans and strips
 * when no EDGE_FLAG callback is set; PGL always uses triangles, which GLU allows.
 *
 * GLU_TESS_BOUNDARY_ONLY: each closed boundary loop goes out as a GL_LINE_LOOP, the
 * interior on its left (outer loops counter-clockwise, holes clockwise). Where loops
 * touch at a vertex, the walk takes the next boundary edge clockwise from the edge it
 * came by, so that each loop bounds one face. Nothing is drawn when there is nothing
 * inside: no BEGIN/END pair at all. */
#include <math.h>
#include <stdlib.h>

#include "glu/tess.h"

static void call_begin(GLUtesselator *tess, GLenum mode)
{
    if (tess->cb.begin_data)
        tess->cb.begin_data(mode, tess->polygon_data);
    else if (tess->cb.begin)
        tess->cb.begin(mode);
}

static void call_vertex(GLUtesselator *tess, void *data)
{
    if (tess->cb.vertex_data)
        tess->cb.vertex_data(data, tess->polygon_data);
    else if (tess->cb.vertex)
        tess->cb.vertex(data);
}

static void call_end(GLUtesselator *tess)
{
    if (tess->cb.end_data)
        tess->cb.end_data(tess->polygon_data);
    else if (tess->cb.end)
        tess->cb.end();
}

static void emit_triangles(GLUtesselator *tess, const pgl_tess_mesh *mesh)
{
    const bool flags = tess->cb.edge_flag_data || tess->cb.edge_flag;
    int last_flag = -1;

    if (mesh->triangle_count == 0)
        return;
    call_begin(tess, GL_TRIANGLES);
    for (int i = 0; i < mesh->triangle_count; i++) {
        const int *t = &mesh->triangles[3 * i];
        for (int k = 0; k < 3; k++) {
            if (flags) {
                const int seg = pgl_tess_find_segment(mesh, t[k], t[(k + 1) % 3]);
                const int flag = seg >= 0 && mesh->segments[seg].boundary;
                if (flag != last_flag) {
                    if (tess->cb.edge_flag_data)
                        tess->cb.edge_flag_data((GLboolean)flag, tess->polygon_data);
                    else
                        tess->cb.edge_flag((GLboolean)flag);
                    last_flag = flag;
                }
            }
            call_vertex(tess, mesh->vertices[t[k]].data);
        }
    }
    call_end(tess);
}

/* A boundary segment directed with the interior on its left. */
typedef struct directed {
    int from, to;
    bool used;
} directed;

static int cmp_from(const void *x, const void *y)
{
    const directed *p = x, *q = y;
    return (p->from > q->from) - (p->from < q->from);
}

/* Clockwise turn, in (0, 2 pi], from direction (ds0, dt0) to (ds1, dt1). */
static double clockwise_turn(double ds0, double dt0, double ds1, double dt1)
{
    double a = atan2(dt0, ds0) - atan2(dt1, ds1);
    while (a <= 0)
        a += 2 * 3.14159265358979323846;
    while (a > 2 * 3.14159265358979323846)
        a -= 2 * 3.14159265358979323846;
    return a;
}

static bool emit_boundary(GLUtesselator *tess, const pgl_tess_mesh *mesh)
{
    int n = 0;
    for (int i = 0; i < mesh->segment_count; i++)
        n += mesh->segments[i].boundary;
    if (n == 0)
        return true;
    directed *d = malloc((size_t)n * sizeof *d);
    int *first = calloc((size_t)mesh->vertex_count + 1, sizeof *first);
    if (!d || !first) {
        free(d);
        free(first);
        return false;
    }
    int k = 0;
    for (int i = 0; i < mesh->segment_count; i++) {
        const pgl_tess_segment *s = &mesh->segments[i];
        if (!s->boundary)
            continue;
        d[k].from = s->inside_above ? s->a : s->b;
        d[k].to = s->inside_above ? s->b : s->a;
        d[k].used = false;
        k++;
    }
    qsort(d, (size_t)n, sizeof *d, cmp_from);
    for (int i = 0; i < n; i++)
        first[d[i].from + 1]++;
    for (int v = 0; v < mesh->vertex_count; v++)
        first[v + 1] += first[v];

    const pgl_tess_vertex *V = mesh->vertices;
    for (int start = 0; start < n; start++) {
        if (d[start].used)
            continue;
        call_begin(tess, GL_LINE_LOOP);
        int cur = start;
        /* At most n steps: each takes an unused edge. */
        for (int steps = 0; steps < n; steps++) {
            d[cur].used = true;
            call_vertex(tess, V[d[cur].from].data);
            const int v = d[cur].to;
            const double bs = V[d[cur].from].s - V[v].s, bt = V[d[cur].from].t - V[v].t;
            int next = -1;
            double best = 0;
            for (int j = first[v]; j < first[v + 1]; j++) {
                if (d[j].used && j != start)
                    continue;
                const double turn = clockwise_turn(bs, bt, V[d[j].to].s - V[v].s,
                                                   V[d[j].to].t - V[v].t);
                if (next < 0 || turn < best)
                    next = j, best = turn;
            }
            if (next < 0 || next == start)
                break;
            cur = next;
        }
        call_end(tess);
    }
    free(d);
    free(first);
    return true;
}

bool pgl_tess_emit(GLUtesselator *tess, const pgl_tess_mesh *mesh)
{
    if (tess->boundary_only)
        return emit_boundary(tess, mesh);
    emit_triangles(tess, mesh);
    return true;
}
