/* The tessellator's first stage: the polygon's contours made into a planar arrangement,
 * segments that meet only at their end points (GLU 1.3 sections 5.3-5.4).
 *
 * Projection: onto the coordinate plane most nearly perpendicular to the normal (the
 * given one, or one found from the vertices), s and t the two remaining axes in the
 * order that keeps (s, t, normal) right-handed. With a found normal, t is negated if
 * the contours' total signed area would be negative, so that counter-clockwise contours
 * wind positively however the polygon faces; that is the SGI GLU's choice, and the
 * axes are its axes, because COMBINE's weights are measured in this plane.
 *
 * Then, until nothing changes: vertices at the same (s, t) are merged, COMBINE called
 * with the two data and weights 1/2, 1/2 (its data replaces theirs when it gives any),
 * and one pass of tess_cross.c splits the edges where they touch or cross. Last, the
 * vertices are sorted into sweep order and the edges summed into weighted segments;
 * segments of weight 0 (an edge and its way back) go, since they bound nothing.
 *
 * Workload: the passes (tess_cross.c), usually two or three, and sorts. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "glu/tess.h"
#include "glu/tess_arrangement.h"

double pgl_tess_orient(const pgl_tess_vertex *a, const pgl_tess_vertex *b,
                       const pgl_tess_vertex *c)
{
    return (b->s - a->s) * (c->t - a->t) - (b->t - a->t) * (c->s - a->s);
}

int pgl_tess_add_vertex(arrangement *ar, const pgl_tess_vertex *v)
{
    if (ar->nv == ar->cap_v) {
        const int cap = ar->cap_v ? ar->cap_v * 2 : 64;
        pgl_tess_vertex *grown = cap < (1 << 26) ? realloc(ar->v, (size_t)cap * sizeof *grown)
                                                 : NULL;
        if (grown)
            ar->v = grown;
        bool *grown_dead = grown ? realloc(ar->dead, (size_t)cap * sizeof *grown_dead) : NULL;
        if (!grown_dead) {
            ar->oom = true;
            return -1;
        }
        ar->dead = grown_dead;
        ar->cap_v = cap;
    }
    ar->v[ar->nv] = *v;
    ar->dead[ar->nv] = false;
    return ar->nv++;
}

bool pgl_tess_add_edge(arrangement *ar, int from, int to)
{
    if (ar->ne == ar->cap_e) {
        const int cap = ar->cap_e ? ar->cap_e * 2 : 64;
        int (*grown)[2] = cap < (1 << 26) ? realloc(ar->e, (size_t)cap * sizeof *grown) : NULL;
        if (!grown) {
            ar->oom = true;
            return false;
        }
        ar->e = grown;
        ar->cap_e = cap;
    }
    ar->e[ar->ne][0] = from;
    ar->e[ar->ne][1] = to;
    ar->ne++;
    return true;
}

bool pgl_tess_combine(GLUtesselator *tess, const arrangement *ar, const int src[4],
                      const float w[4], bool needed, pgl_tess_vertex *out)
{
    void *data[4] = { NULL, NULL, NULL, NULL };
    GLdouble coords[3] = { 0, 0, 0 };

    for (int i = 0; i < 4; i++) {
        if (src[i] < 0)
            continue;
        data[i] = ar->v[src[i]].data;
        for (int k = 0; k < 3; k++)
            coords[k] += w[i] * ar->v[src[i]].coords[k];
    }
    memcpy(out->coords, coords, sizeof coords);
    void *made = NULL;
    GLfloat weights[4] = { w[0], w[1], w[2], w[3] };
    if (tess->cb.combine_data)
        tess->cb.combine_data(coords, data, weights, &made, tess->polygon_data);
    else if (tess->cb.combine)
        tess->cb.combine(coords, data, weights, &made);
    if (made) {
        out->data = made;
        return true;
    }
    out->data = data[0];
    if (!needed)
        return true;
    if (!tess->fatal) {
        pgl_tess_report(tess, GLU_TESS_NEED_COMBINE_CALLBACK);
        tess->fatal = true;
    }
    return false;
}

static int dominant_axis(const double n[3]);

/* The normal to project along: the given one, or one found as the SGI GLU finds it,
 * since a polygon whose contours' areas cancel (a bow tie) faces whichever way this
 * choice says: the two vertices farthest apart along the axis of greatest extent (the
 * first such, in input order), and the vertex making the largest triangle with them. */
static void find_normal(const GLUtesselator *tess, double n[3], bool *computed)
{
    *computed = false;
    if (tess->normal[0] != 0 || tess->normal[1] != 0 || tess->normal[2] != 0) {
        memcpy(n, tess->normal, sizeof tess->normal);
        return;
    }
    *computed = true;
    n[0] = 0, n[1] = 0, n[2] = 1;
    if (tess->input_count == 0)
        return;
    size_t lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    for (size_t i = 1; i < tess->input_count; i++)
        for (int k = 0; k < 3; k++) {
            if (tess->inputs[i].coords[k] < tess->inputs[lo[k]].coords[k])
                lo[k] = i;
            if (tess->inputs[i].coords[k] > tess->inputs[hi[k]].coords[k])
                hi[k] = i;
        }
    double extent[3];
    for (int k = 0; k < 3; k++)
        extent[k] = tess->inputs[hi[k]].coords[k] - tess->inputs[lo[k]].coords[k];
    int axis = 0;
    if (extent[1] > extent[0])
        axis = 1;
    if (extent[2] > extent[axis])
        axis = 2;
    if (!(extent[axis] > 0))
        return;     /* all at one point */
    const double *p1 = tess->inputs[lo[axis]].coords, *p2 = tess->inputs[hi[axis]].coords;
    const double u[3] = { p1[0] - p2[0], p1[1] - p2[1], p1[2] - p2[2] };
    double best = 0;
    for (size_t i = 0; i < tess->input_count; i++) {
        const double *p = tess->inputs[i].coords;
        const double v[3] = { p[0] - p2[0], p[1] - p2[1], p[2] - p2[2] };
        const double c[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                              u[0] * v[1] - u[1] * v[0] };
        const double m = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if (m > best)
            best = m, memcpy(n, c, sizeof c);
    }
    if (best > 0)
        return;
    /* All on one line: any plane through it will do; Mesa's GLU takes the normal
     * along the line's longest axis. */
    n[0] = n[1] = n[2] = 0;
    n[dominant_axis(u)] = 1;
}

static int dominant_axis(const double n[3])
{
    int i = 0;
    if (fabs(n[1]) > fabs(n[0]))
        i = 1;
    if (fabs(n[2]) > fabs(n[i]))
        i = 2;
    return i;
}

int pgl_tess_cmp_st(const pgl_tess_vertex *a, const pgl_tess_vertex *b)
{
    if (a->s != b->s)
        return a->s < b->s ? -1 : 1;
    if (a->t != b->t)
        return a->t < b->t ? -1 : 1;
    return 0;
}

/* A vertex's position and index, sorted by position, then by index so that merges go
 * in input order. */
typedef struct sort_key {
    double s, t;
    int index;
} sort_key;

static int cmp_key(const void *x, const void *y)
{
    const sort_key *p = x, *q = y;
    if (p->s != q->s)
        return p->s < q->s ? -1 : 1;
    if (p->t != q->t)
        return p->t < q->t ? -1 : 1;
    return (p->index > q->index) - (p->index < q->index);
}

/* The live vertices' indices in sweep order; *count of them. */
static int *sorted_indices(const arrangement *ar, int *count)
{
    sort_key *keys = malloc((size_t)(ar->nv ? ar->nv : 1) * sizeof *keys);
    int *order = malloc((size_t)(ar->nv ? ar->nv : 1) * sizeof *order);
    if (!keys || !order) {
        free(keys);
        free(order);
        return NULL;
    }
    int n = 0;
    for (int i = 0; i < ar->nv; i++)
        if (!ar->dead[i])
            keys[n++] = (sort_key){ ar->v[i].s, ar->v[i].t, i };
    qsort(keys, (size_t)n, sizeof *keys, cmp_key);
    for (int i = 0; i < n; i++)
        order[i] = keys[i].index;
    *count = n;
    free(keys);
    return order;
}

/* Merges vertices at equal positions into the first of each run; edges follow, and
 * edges left of zero length go. Returns whether anything merged. */
static bool merge_coincident(GLUtesselator *tess, arrangement *ar)
{
    int live;
    int *order = sorted_indices(ar, &live);
    int *into = malloc((size_t)(ar->nv ? ar->nv : 1) * sizeof *into);
    bool merged = false;

    if (!order || !into) {
        free(order);
        free(into);
        ar->oom = true;
        return false;
    }
    for (int i = 0; i < ar->nv; i++)
        into[i] = i;
    for (int k = 1; k < live; k++) {
        const int keep = into[order[k - 1]], v = order[k];
        if (pgl_tess_cmp_st(&ar->v[keep], &ar->v[v]) != 0)
            continue;
        const int src[4] = { keep, v, -1, -1 };
        const float w[4] = { 0.5f, 0.5f, 0.0f, 0.0f };
        pgl_tess_vertex made = ar->v[keep];
        pgl_tess_combine(tess, ar, src, w, false, &made);
        ar->v[keep] = made;
        into[v] = keep;
        ar->dead[v] = true;
        merged = true;
    }
    if (merged) {
        int kept = 0;
        for (int i = 0; i < ar->ne; i++) {
            const int from = into[ar->e[i][0]], to = into[ar->e[i][1]];
            if (from == to)
                continue;
            ar->e[kept][0] = from;
            ar->e[kept][1] = to;
            kept++;
        }
        ar->ne = kept;
    }
    free(order);
    free(into);
    return merged;
}

bool pgl_tess_split_edge(arrangement *ar, int i, int x)
{
    const int to = ar->e[i][1];
    ar->e[i][1] = x;
    return pgl_tess_add_edge(ar, x, to);
}

double pgl_tess_l1(const pgl_tess_vertex *a, const pgl_tess_vertex *b)
{
    return fabs(a->s - b->s) + fabs(a->t - b->t);
}

static bool project_inputs(GLUtesselator *tess, arrangement *ar, int **contour_first)
{
    double n[3];
    bool computed;
    find_normal(tess, n, &computed);
    const int axis = dominant_axis(n);
    const double sign = n[axis] > 0 ? 1.0 : -1.0;
    const int sa = (axis + 1) % 3, ta = (axis + 2) % 3;

    for (size_t i = 0; i < tess->input_count; i++) {
        const pgl_tess_input *in = &tess->inputs[i];
        pgl_tess_vertex v;
        v.s = in->coords[sa];
        v.t = sign * in->coords[ta];
        memcpy(v.coords, in->coords, sizeof v.coords);
        v.data = in->data;
        const int k = pgl_tess_add_vertex(ar, &v);
        if (k < 0)
            return false;
        /* A NaN coordinate places the vertex nowhere: it takes no part. */
        ar->dead[k] = v.s != v.s || v.t != v.t;
    }
    /* Contour c (numbered from 1) runs over inputs [first[c], first[c + 1]). */
    int *first = malloc(((size_t)tess->contour_count + 2) * sizeof *first);
    if (!first)
        return false;
    for (int c = 0; c <= tess->contour_count + 1; c++)
        first[c] = -1;
    for (size_t i = 0; i < tess->input_count; i++)
        if (first[tess->inputs[i].contour] < 0)
            first[tess->inputs[i].contour] = (int)i;
    first[tess->contour_count + 1] = (int)tess->input_count;
    for (int c = tess->contour_count; c >= 0; c--)
        if (first[c] < 0)
            first[c] = first[c + 1];    /* an empty contour */
    *contour_first = first;

    if (computed) {
        double area = 0;
        for (int c = 1; c <= tess->contour_count; c++) {
            const int lo = first[c], hi = first[c + 1];
            for (int k = lo; k < hi; k++) {
                const pgl_tess_vertex *p = &ar->v[k], *q = &ar->v[k + 1 < hi ? k + 1 : lo];
                area += p->s * q->t - q->s * p->t;
            }
        }
        if (area < 0)
            for (int k = 0; k < ar->nv; k++)
                ar->v[k].t = -ar->v[k].t;
    }
    return true;
}

static bool make_edges(arrangement *ar, const GLUtesselator *tess, const int *first)
{
    for (int c = 1; c <= tess->contour_count; c++) {
        const int lo = first[c], hi = first[c + 1];
        for (int k = lo; k < hi; k++) {
            const int next = k + 1 < hi ? k + 1 : lo;
            const pgl_tess_vertex *p = &ar->v[k];
            if (p->s != p->s || p->t != p->t || ar->v[next].s != ar->v[next].s ||
                ar->v[next].t != ar->v[next].t)
                continue;   /* NaN: no edge can be placed */
            if (next != k && !pgl_tess_add_edge(ar, k, next))
                return false;
        }
    }
    return true;
}

static int cmp_segment(const void *x, const void *y)
{
    const pgl_tess_segment *p = x, *q = y;
    if (p->a != q->a)
        return (p->a > q->a) - (p->a < q->a);
    return (p->b > q->b) - (p->b < q->b);
}

/* Sorts the vertices into sweep order and sums the edges into weighted segments. */
static bool build_mesh(arrangement *ar, pgl_tess_mesh *mesh)
{
    int live;
    int *order = sorted_indices(ar, &live);
    int *rank = malloc((size_t)(ar->nv ? ar->nv : 1) * sizeof *rank);
    mesh->vertices = malloc((size_t)(ar->nv ? ar->nv : 1) * sizeof *mesh->vertices);
    mesh->segments = malloc((size_t)(ar->ne ? ar->ne : 1) * sizeof *mesh->segments);
    if (!order || !rank || !mesh->vertices || !mesh->segments) {
        free(order);
        free(rank);
        return false;
    }
    for (int k = 0; k < live; k++) {
        rank[order[k]] = k;
        mesh->vertices[k] = ar->v[order[k]];
    }
    mesh->vertex_count = live;
    for (int i = 0; i < ar->ne; i++) {
        const int from = rank[ar->e[i][0]], to = rank[ar->e[i][1]];
        pgl_tess_segment *s = &mesh->segments[i];
        s->a = from < to ? from : to;
        s->b = from < to ? to : from;
        s->weight = from < to ? 1 : -1;
        s->boundary = false;
        s->inside_above = false;
    }
    qsort(mesh->segments, (size_t)ar->ne, sizeof *mesh->segments, cmp_segment);
    int kept = 0;
    for (int i = 0; i < ar->ne;) {
        pgl_tess_segment sum = mesh->segments[i];
        int j = i + 1;
        for (; j < ar->ne && cmp_segment(&mesh->segments[j], &sum) == 0; j++)
            sum.weight += mesh->segments[j].weight;
        if (sum.weight != 0)
            mesh->segments[kept++] = sum;
        i = j;
    }
    mesh->segment_count = kept;
    free(order);
    free(rank);
    return true;
}

bool pgl_tess_arrange(GLUtesselator *tess, pgl_tess_mesh *mesh)
{
    arrangement ar;
    int *first = NULL;
    memset(&ar, 0, sizeof ar);

    bool ok = project_inputs(tess, &ar, &first) && make_edges(&ar, tess, first);
    /* A pass that splits nothing and merges nothing ends it; the bound only guards
     * against rounding that keeps making new crossings. */
    for (int pass = 0; ok && pass < 32; pass++) {
        const bool merged = merge_coincident(tess, &ar);
        const bool split = !ar.oom && !tess->fatal && pgl_tess_intersect_all(tess, &ar);
        if (ar.oom || tess->fatal || (!merged && !split))
            break;
    }
    ok = ok && !ar.oom;
    if (ok && !tess->fatal)
        ok = build_mesh(&ar, mesh);
    free(first);
    free(ar.v);
    free(ar.dead);
    free(ar.e);
    if (!ok)
        pgl_tess_mesh_free(mesh);
    return ok;
}

void pgl_tess_mesh_free(pgl_tess_mesh *mesh)
{
    free(mesh->vertices);
    free(mesh->segments);
    free(mesh->triangles);
    memset(mesh, 0, sizeof *mesh);
}

int pgl_tess_find_segment(const pgl_tess_mesh *mesh, int a, int b)
{
    const pgl_tess_segment key = { a < b ? a : b, a < b ? b : a, 0, false, false };
    const pgl_tess_segment *hit = bsearch(&key, mesh->segments, (size_t)mesh->segment_count,
                                          sizeof *mesh->segments, cmp_segment);
    return hit ? (int)(hit - mesh->segments) : -1;
}
