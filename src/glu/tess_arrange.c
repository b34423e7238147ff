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
 * with the two data and weights 1/2, 1/2 (its data replaces theirs when it gives any);
 * an edge through another's end point (exactly, or within rounding), or an overlapping
 * collinear edge, is split there; then all proper crossings are made, in the sweep
 * order of the crossing points as a sweep would meet them, each a new vertex made by
 * COMBINE from the end points of the two edge parts it lies on, weighted by its (L1)
 * distance from each end, halved, as GLU 1.3 section 5.3 describes (so that simple
 * crossings name the same vertices and weights as Mesa's sweep). When a new vertex gets
 * no data, GLU_TESS_NEED_COMBINE_CALLBACK is reported and the polygon is not drawn.
 * A crossing within rounding of a vertex goes through that vertex, so that three lines
 * through one point meet at one vertex, not at three a rounding apart.
 *
 * Workload: the pair tests of each pass meet only edges whose s ranges overlap (sorted by
 * their left ends), so a pass costs about E log E plus the pairs that overlap in s: a
 * 20000-vertex outline takes about 10 ms; a {151/75} star (11023 crossings) about 0.1 s
 * (Mesa's sweep: 0.02 s), its pairs all overlapping. Passes: usually two or three. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "glu/tess.h"

/* The working arrangement: vertices in no order, directed edges from the contours. */
typedef struct arrangement {
    pgl_tess_vertex *v;
    int nv, cap_v;
    bool *dead;         /* merged into another vertex */
    int (*e)[2];
    int ne, cap_e;
    bool oom;
} arrangement;

static double orient2(const pgl_tess_vertex *a, const pgl_tess_vertex *b,
                      const pgl_tess_vertex *c)
{
    return (b->s - a->s) * (c->t - a->t) - (b->t - a->t) * (c->s - a->s);
}

static int add_vertex(arrangement *ar, const pgl_tess_vertex *v)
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

static bool add_edge(arrangement *ar, int from, int to)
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

/* Calls COMBINE for the vertices src[] (-1 for none) with weights w[]; fills *out
 * (position given by the caller) with the weighted coordinates and the resulting data.
 * Data that must exist and does not is reported once; returns false then. */
static bool combine(GLUtesselator *tess, const arrangement *ar, const int src[4],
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

static int cmp_st(const pgl_tess_vertex *a, const pgl_tess_vertex *b)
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
        if (cmp_st(&ar->v[keep], &ar->v[v]) != 0)
            continue;
        const int src[4] = { keep, v, -1, -1 };
        const float w[4] = { 0.5f, 0.5f, 0.0f, 0.0f };
        pgl_tess_vertex made = ar->v[keep];
        combine(tess, ar, src, w, false, &made);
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

/* Splits edge i at vertex x: i keeps its start, a new edge takes its end. */
static bool split_edge(arrangement *ar, int i, int x)
{
    const int to = ar->e[i][1];
    ar->e[i][1] = x;
    return add_edge(ar, x, to);
}

static double l1(const pgl_tess_vertex *a, const pgl_tess_vertex *b)
{
    return fabs(a->s - b->s) + fabs(a->t - b->t);
}

/* Whether p lies on edge a-b between its ends: exactly, or within rounding (1e-12 of
 * p's coordinates' size). Crossing vertices are rounded, so an edge that
 * passes through one in exact arithmetic passes it at a rounding's distance; taking
 * that as a touch keeps rounding from making ever smaller crossings around it. The
 * distance is relative to p's own coordinates, so a huge edge does not swallow small
 * features near it. */
static bool on_edge(const pgl_tess_vertex *a, const pgl_tess_vertex *b,
                    const pgl_tess_vertex *p)
{
    if (cmp_st(p, a) == 0 || cmp_st(p, b) == 0)
        return false;
    const double ds = b->s - a->s, dt = b->t - a->t;
    const double len2 = ds * ds + dt * dt;
    if (!(len2 > 0))
        return false;
    const double along = ((p->s - a->s) * ds + (p->t - a->t) * dt) / len2;
    if (!(along > 0 && along < 1))
        return false;
    const double o = orient2(a, b, p);
    if (o == 0)
        return true;
    /* Measured at p: a rounded crossing is off by about its own size times 2^-52. */
    const double size = 1 + fmax(fabs(p->s), fabs(p->t));
    return fabs(o) <= 1e-12 * size * sqrt(len2);
}

/* Tests edges i and j for an end point of one on the other (collinear overlaps are such
 * cases too) and splits the other there. Returns whether anything was split. */
static bool touch_pair(arrangement *ar, int i, int j)
{
    const int ia = ar->e[i][0], ib = ar->e[i][1], ic = ar->e[j][0], id = ar->e[j][1];
    const pgl_tess_vertex *a = &ar->v[ia], *b = &ar->v[ib], *c = &ar->v[ic], *d = &ar->v[id];
    const double slack = 1e-12 * (1 + fmax(fmax(fabs(a->s), fabs(a->t)),
                                           fmax(fabs(b->s), fabs(b->t))));

    if (fmax(a->s, b->s) + slack < fmin(c->s, d->s) ||
        fmax(c->s, d->s) + slack < fmin(a->s, b->s) ||
        fmax(a->t, b->t) + slack < fmin(c->t, d->t) ||
        fmax(c->t, d->t) + slack < fmin(a->t, b->t))
        return false;
    if (ic != ia && ic != ib && on_edge(a, b, c))
        return split_edge(ar, i, ic);
    if (id != ia && id != ib && on_edge(a, b, d))
        return split_edge(ar, i, id);
    if (ia != ic && ia != id && on_edge(c, d, a))
        return split_edge(ar, j, ia);
    if (ib != ic && ib != id && on_edge(c, d, b))
        return split_edge(ar, j, ib);
    return false;
}

/* The first ne edges in order of their smallest s, with each one's s range (widened by
 * the rounding slack), so that the pair tests only meet edges whose ranges overlap: a
 * sweep-and-prune that makes them about linear for the polygons programs draw. */
typedef struct edge_span {
    double lo, hi;
    int edge;
} edge_span;

static int cmp_span(const void *x, const void *y)
{
    const edge_span *p = x, *q = y;
    if (p->lo != q->lo)
        return p->lo < q->lo ? -1 : 1;
    return (p->edge > q->edge) - (p->edge < q->edge);
}

static edge_span *spans_by_left(const arrangement *ar, int ne)
{
    edge_span *sp = malloc((size_t)(ne ? ne : 1) * sizeof *sp);
    if (!sp)
        return NULL;
    for (int i = 0; i < ne; i++) {
        const double s0 = ar->v[ar->e[i][0]].s, s1 = ar->v[ar->e[i][1]].s;
        const double slack = 1e-12 * (1 + fmax(fabs(s0), fabs(s1)));
        sp[i].lo = fmin(s0, s1) - slack;
        sp[i].hi = fmax(s0, s1) + slack;
        sp[i].edge = i;
    }
    qsort(sp, (size_t)ne, sizeof *sp, cmp_span);
    return sp;
}

/* A proper crossing of edges i and j at (s, t). */
typedef struct crossing {
    double s, t;
    int i, j;
} crossing;

static int cmp_crossing(const void *x, const void *y)
{
    const crossing *p = x, *q = y;
    if (p->s != q->s)
        return p->s < q->s ? -1 : 1;
    if (p->t != q->t)
        return p->t < q->t ? -1 : 1;
    if (p->i != q->i)
        return (p->i > q->i) - (p->i < q->i);
    return (p->j > q->j) - (p->j < q->j);
}

/* Where edges i and j cross properly, if they do. */
static bool crossing_of(const arrangement *ar, int i, int j, crossing *out)
{
    const int ia = ar->e[i][0], ib = ar->e[i][1], ic = ar->e[j][0], id = ar->e[j][1];
    const pgl_tess_vertex *a = &ar->v[ia], *b = &ar->v[ib], *c = &ar->v[ic], *d = &ar->v[id];

    if (ia == ic || ia == id || ib == ic || ib == id)
        return false;
    if (fmax(a->s, b->s) < fmin(c->s, d->s) || fmax(c->s, d->s) < fmin(a->s, b->s) ||
        fmax(a->t, b->t) < fmin(c->t, d->t) || fmax(c->t, d->t) < fmin(a->t, b->t))
        return false;
    /* The point is computed from the two segments taken in a canonical order (each
     * from its earlier end, the earlier segment first), so that the same two lines give
     * the same bits however the edges run: edges along one line then cross a third
     * at one vertex, not at two a rounding apart. */
    if (cmp_st(a, b) > 0) {
        const pgl_tess_vertex *swap = a;
        a = b, b = swap;
    }
    if (cmp_st(c, d) > 0) {
        const pgl_tess_vertex *swap = c;
        c = d, d = swap;
    }
    if (cmp_st(c, a) < 0 || (cmp_st(c, a) == 0 && cmp_st(d, b) < 0)) {
        const pgl_tess_vertex *sa = a, *sb = b;
        a = c, b = d, c = sa, d = sb;
    }
    const double o1 = orient2(a, b, c), o2 = orient2(a, b, d);
    const double o3 = orient2(c, d, a), o4 = orient2(c, d, b);
    if (!((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) || !((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return false;
    double ta = o3 / (o3 - o4);
    ta = ta < 0 ? 0 : ta > 1 ? 1 : ta;
    out->s = a->s + ta * (b->s - a->s);
    out->t = a->t + ta * (b->t - a->t);
    out->i = i;
    out->j = j;
    return true;
}

/* A point on an original edge: its parameter from the edge's start, and its vertex. */
typedef struct edge_point {
    double along;
    int v;
} edge_point;

/* The parameter of x along edge i, from its start. */
static double along_edge(const arrangement *ar, int i, const pgl_tess_vertex *x)
{
    const pgl_tess_vertex *a = &ar->v[ar->e[i][0]], *b = &ar->v[ar->e[i][1]];
    const double ds = b->s - a->s, dt = b->t - a->t;
    return ((x->s - a->s) * ds + (x->t - a->t) * dt) / (ds * ds + dt * dt);
}

/* Where `along` goes among an edge's n points sorted by parameter (never before the
 * start or after the end). */
static int point_slot(const edge_point *pts, int n, double along)
{
    int k = 1;
    while (k < n - 1 && pts[k].along < along)
        k++;
    return k;
}

static void point_insert(edge_point *pts, int *n, int at, double along, int v)
{
    memmove(&pts[at + 1], &pts[at], (size_t)(*n - at) * sizeof *pts);
    pts[at].along = along;
    pts[at].v = v;
    (*n)++;
}

/* All proper crossings among the edges, made in the sweep order of the crossing
 * points, as a sweep meets them: each COMBINE names the end points of the edge parts
 * left at that moment (the nearest crossings already made on each side along the edge,
 * or the edge's ends). The parts are found by parameter along the edge, not by sweep
 * order, which rounding can swap for nearly vertical edges. Then every edge is replaced
 * by the chain of its parts. Returns whether anything was split. */
static bool cross_all(GLUtesselator *tess, arrangement *ar)
{
    crossing *list = NULL;
    int n = 0, cap = 0;
    const int ne = ar->ne;
    edge_span *sp = spans_by_left(ar, ne);
    if (!sp) {
        ar->oom = true;
        return false;
    }
    for (int x = 0; x < ne; x++)
        for (int y = x + 1; y < ne && sp[y].lo <= sp[x].hi; y++) {
            const int i = sp[x].edge < sp[y].edge ? sp[x].edge : sp[y].edge;
            const int j = sp[x].edge < sp[y].edge ? sp[y].edge : sp[x].edge;
            crossing c;
            if (!crossing_of(ar, i, j, &c))
                continue;
            if (n == cap) {
                cap = cap ? cap * 2 : 16;
                crossing *grown = cap < (1 << 26) ? realloc(list, (size_t)cap * sizeof *grown)
                                                  : NULL;
                if (!grown) {
                    free(list);
                    free(sp);
                    ar->oom = true;
                    return false;
                }
                list = grown;
            }
            list[n++] = c;
        }
    free(sp);
    if (n == 0)
        return false;
    qsort(list, (size_t)n, sizeof *list, cmp_crossing);

    /* Each edge's points: its two ends and room for each of its crossings. */
    int *first = calloc((size_t)ne + 1, sizeof *first);
    int *count = calloc((size_t)ne + 1, sizeof *count);
    edge_point *pts = first && count ? malloc(((size_t)2 * ne + 2 * (size_t)n) * sizeof *pts)
                                     : NULL;
    if (!pts) {
        free(first);
        free(count);
        free(list);
        ar->oom = true;
        return false;
    }
    for (int k = 0; k < n; k++) {
        first[list[k].i + 1]++;
        first[list[k].j + 1]++;
    }
    for (int i = 0; i < ne; i++) {
        first[i + 1] += first[i] + 2;
        edge_point *ep = &pts[first[i]];
        ep[0] = (edge_point){ 0.0, ar->e[i][0] };
        ep[1] = (edge_point){ 1.0, ar->e[i][1] };
        count[i] = 2;
    }
    bool changed = false;
    for (int k = 0; k < n && !ar->oom && !tess->fatal; k++) {
        const int edges[2] = { list[k].i, list[k].j };
        pgl_tess_vertex x;
        x.s = list[k].s;
        x.t = list[k].t;
        double along[2];
        int slot[2], ends[4];
        for (int q = 0; q < 2; q++) {
            const edge_point *ep = &pts[first[edges[q]]];
            along[q] = along_edge(ar, edges[q], &x);
            slot[q] = point_slot(ep, count[edges[q]], along[q]);
            ends[2 * q] = ep[slot[q] - 1].v;
            ends[2 * q + 1] = ep[slot[q]].v;
        }
        /* Rounded onto a neighbouring point (an end, or a crossing already made where
         * three or more lines meet), within rounding: both edges pass through it. */
        const double snap = 1e-12 * (1 + fabs(x.s) + fabs(x.t));
        int at = -1;
        for (int q = 0; q < 4 && at < 0; q++)
            if (l1(&x, &ar->v[ends[q]]) <= snap)
                at = ends[q];
        if (at < 0) {
            const pgl_tess_vertex *a = &ar->v[ends[0]], *b = &ar->v[ends[1]];
            const pgl_tess_vertex *c = &ar->v[ends[2]], *d = &ar->v[ends[3]];
            const double dab = l1(a, &x) + l1(b, &x), dcd = l1(c, &x) + l1(d, &x);
            const float w[4] = {
                (float)(0.5 * l1(b, &x) / dab), (float)(0.5 * l1(a, &x) / dab),
                (float)(0.5 * l1(d, &x) / dcd), (float)(0.5 * l1(c, &x) / dcd),
            };
            if (!combine(tess, ar, ends, w, true, &x))
                break;
            at = add_vertex(ar, &x);
            if (at < 0)
                break;
        }
        for (int q = 0; q < 2; q++) {
            edge_point *ep = &pts[first[edges[q]]];
            if (ep[slot[q] - 1].v == at || ep[slot[q]].v == at)
                continue;
            point_insert(ep, &count[edges[q]], slot[q], along[q], at);
            changed = true;
        }
    }
    /* Each edge becomes the chain of its points, in its own direction. */
    for (int i = 0; i < ne && !ar->oom; i++) {
        const edge_point *ep = &pts[first[i]];
        ar->e[i][1] = ep[1].v;
        for (int k = 1; k + 1 < count[i] && !ar->oom; k++)
            add_edge(ar, ep[k].v, ep[k + 1].v);
    }
    free(first);
    free(count);
    free(pts);
    free(list);
    return changed;
}

/* One pass: end points on edges first (no new vertices), then the crossings. */
static bool intersect_all(GLUtesselator *tess, arrangement *ar)
{
    bool changed = false;
    /* Edges split here keep their place (a split only shortens them) and the parts
     * split off wait for the next pass. */
    const int ne = ar->ne;
    edge_span *sp = spans_by_left(ar, ne);
    if (!sp) {
        ar->oom = true;
        return false;
    }
    for (int x = 0; x < ne && !ar->oom; x++)
        for (int y = x + 1; y < ne && sp[y].lo <= sp[x].hi && !ar->oom; y++)
            if (touch_pair(ar, sp[x].edge, sp[y].edge))
                changed = true;
    free(sp);
    if (changed || ar->oom)
        return changed;
    return cross_all(tess, ar);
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
        const int k = add_vertex(ar, &v);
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
            if (next != k && !add_edge(ar, k, next))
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
        const bool split = !ar.oom && !tess->fatal && intersect_all(tess, &ar);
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
