/* The tessellator's edges made to meet only at end points (GLU 1.3 section 5.3), one
 * pass at a time (tess_arrange.c repeats passes, merging coincident vertices between
 * them, until nothing changes):
 *   - an edge through another's end point (exactly, or within rounding), or an
 *     overlapping collinear edge, is split there, with no new vertex;
 *   - then all proper crossings are made, in the sweep order of the crossing points as
 *     a sweep would meet them, each a new vertex made by COMBINE from the end points of
 *     the two edge parts it lies on at that moment, weighted by its (L1) distance from
 *     each end, halved (section 5.3), so that simple crossings name the same vertices
 *     and weights as Mesa's sweep. A crossing within rounding of a vertex goes through
 *     that vertex, so that three lines through one point meet at one vertex, not at
 *     three a rounding apart.
 *
 * Workload: the pair tests meet only edges whose s ranges overlap (sorted by their left
 * ends), so a pass costs about E log E plus the pairs that overlap in s: a 20000-vertex
 * outline takes about 10 ms; a {151/75} star (11023 crossings) about 0.1 s (Mesa's
 * sweep: 0.02 s), its pairs all overlapping. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "glu/tess_arrangement.h"

/* Whether p lies on edge a-b between its ends: exactly, or within rounding (1e-12 of
 * p's coordinates' size). Crossing vertices are rounded, so an edge that
 * passes through one in exact arithmetic passes it at a rounding's distance; taking
 * that as a touch keeps rounding from making ever smaller crossings around it. The
 * distance is relative to p's own coordinates, so a huge edge does not swallow small
 * features near it. */
static bool on_edge(const pgl_tess_vertex *a, const pgl_tess_vertex *b,
                    const pgl_tess_vertex *p)
{
    if (pgl_tess_cmp_st(p, a) == 0 || pgl_tess_cmp_st(p, b) == 0)
        return false;
    const double ds = b->s - a->s, dt = b->t - a->t;
    const double len2 = ds * ds + dt * dt;
    if (!(len2 > 0))
        return false;
    const double along = ((p->s - a->s) * ds + (p->t - a->t) * dt) / len2;
    if (!(along > 0 && along < 1))
        return false;
    const double o = pgl_tess_orient(a, b, p);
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
        return pgl_tess_split_edge(ar, i, ic);
    if (id != ia && id != ib && on_edge(a, b, d))
        return pgl_tess_split_edge(ar, i, id);
    if (ia != ic && ia != id && on_edge(c, d, a))
        return pgl_tess_split_edge(ar, j, ia);
    if (ib != ic && ib != id && on_edge(c, d, b))
        return pgl_tess_split_edge(ar, j, ib);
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
    if (pgl_tess_cmp_st(a, b) > 0) {
        const pgl_tess_vertex *swap = a;
        a = b, b = swap;
    }
    if (pgl_tess_cmp_st(c, d) > 0) {
        const pgl_tess_vertex *swap = c;
        c = d, d = swap;
    }
    if (pgl_tess_cmp_st(c, a) < 0 || (pgl_tess_cmp_st(c, a) == 0 && pgl_tess_cmp_st(d, b) < 0)) {
        const pgl_tess_vertex *sa = a, *sb = b;
        a = c, b = d, c = sa, d = sb;
    }
    const double o1 = pgl_tess_orient(a, b, c), o2 = pgl_tess_orient(a, b, d);
    const double o3 = pgl_tess_orient(c, d, a), o4 = pgl_tess_orient(c, d, b);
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
            if (pgl_tess_l1(&x, &ar->v[ends[q]]) <= snap)
                at = ends[q];
        if (at < 0) {
            const pgl_tess_vertex *a = &ar->v[ends[0]], *b = &ar->v[ends[1]];
            const pgl_tess_vertex *c = &ar->v[ends[2]], *d = &ar->v[ends[3]];
            const double dab = pgl_tess_l1(a, &x) + pgl_tess_l1(b, &x);
            const double dcd = pgl_tess_l1(c, &x) + pgl_tess_l1(d, &x);
            const float w[4] = {
                (float)(0.5 * pgl_tess_l1(b, &x) / dab), (float)(0.5 * pgl_tess_l1(a, &x) / dab),
                (float)(0.5 * pgl_tess_l1(d, &x) / dcd), (float)(0.5 * pgl_tess_l1(c, &x) / dcd),
            };
            if (!pgl_tess_combine(tess, ar, ends, w, true, &x))
                break;
            at = pgl_tess_add_vertex(ar, &x);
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
            pgl_tess_add_edge(ar, ep[k].v, ep[k + 1].v);
    }
    free(first);
    free(count);
    free(pts);
    free(list);
    return changed;
}

/* One pass: end points on edges first (no new vertices), then the crossings. */
bool pgl_tess_intersect_all(GLUtesselator *tess, arrangement *ar)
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
