/* PGL's GLU tessellator against Mesa's libGLU (the SGI sample implementation), both run
 * in this process on the same contours, with callbacks that record everything they are
 * given. The triangles need not be the same ones, so what is compared is:
 *   - the covered region: a grid of sample points, each inside some triangle of PGL's
 *     exactly when inside some triangle of Mesa's, and the summed areas, unsigned (no
 *     overlaps) and signed (the same orientation);
 *   - COMBINE: the same calls, matched by the vertices they combine, with the same
 *     weights and coordinates;
 *   - with an EDGE_FLAG callback: only GL_TRIANGLES, and the same total length of the
 *     edges flagged as boundary;
 *   - GLU_TESS_BOUNDARY_ONLY: GL_LINE_LOOPs with the same count, signed area and length;
 *   - every vertex pointer one the program gave or a COMBINE result; the polygon data
 *     passed back; the sequence of errors; the properties read back.
 * Built against the system headers; PGL's side is pgl_side_tess.c. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

GLUtesselator *pgltest_gluNewTess(void);
void pgltest_gluDeleteTess(GLUtesselator *);
void pgltest_gluTessBeginPolygon(GLUtesselator *, GLvoid *);
void pgltest_gluTessBeginContour(GLUtesselator *);
void pgltest_gluTessVertex(GLUtesselator *, GLdouble *, GLvoid *);
void pgltest_gluTessEndContour(GLUtesselator *);
void pgltest_gluTessEndPolygon(GLUtesselator *);
void pgltest_gluTessCallback(GLUtesselator *, GLenum, _GLUfuncptr);
void pgltest_gluTessProperty(GLUtesselator *, GLenum, GLdouble);
void pgltest_gluGetTessProperty(GLUtesselator *, GLenum, GLdouble *);
void pgltest_gluTessNormal(GLUtesselator *, GLdouble, GLdouble, GLdouble);
void pgltest_gluBeginPolygon(GLUtesselator *);
void pgltest_gluNextContour(GLUtesselator *, GLenum);
void pgltest_gluEndPolygon(GLUtesselator *);

typedef struct impl {
    const char *name;
    GLUtesselator *(*new_tess)(void);
    void (*delete_tess)(GLUtesselator *);
    void (*begin_polygon)(GLUtesselator *, GLvoid *);
    void (*begin_contour)(GLUtesselator *);
    void (*vertex)(GLUtesselator *, GLdouble *, GLvoid *);
    void (*end_contour)(GLUtesselator *);
    void (*end_polygon)(GLUtesselator *);
    void (*callback)(GLUtesselator *, GLenum, _GLUfuncptr);
    void (*property)(GLUtesselator *, GLenum, GLdouble);
    void (*get_property)(GLUtesselator *, GLenum, GLdouble *);
    void (*normal)(GLUtesselator *, GLdouble, GLdouble, GLdouble);
    void (*begin_polygon10)(GLUtesselator *);
    void (*next_contour10)(GLUtesselator *, GLenum);
    void (*end_polygon10)(GLUtesselator *);
} impl;

static const impl mesa = {
    "mesa", gluNewTess, gluDeleteTess, gluTessBeginPolygon, gluTessBeginContour,
    gluTessVertex, gluTessEndContour, gluTessEndPolygon, gluTessCallback, gluTessProperty,
    gluGetTessProperty, gluTessNormal, gluBeginPolygon, gluNextContour, gluEndPolygon,
};
static const impl pgl = {
    "pgl", pgltest_gluNewTess, pgltest_gluDeleteTess, pgltest_gluTessBeginPolygon,
    pgltest_gluTessBeginContour, pgltest_gluTessVertex, pgltest_gluTessEndContour,
    pgltest_gluTessEndPolygon, pgltest_gluTessCallback, pgltest_gluTessProperty,
    pgltest_gluGetTessProperty, pgltest_gluTessNormal, pgltest_gluBeginPolygon,
    pgltest_gluNextContour, pgltest_gluEndPolygon,
};

/* A vertex's data: its coordinates and who made it (input index, or 1000 + COMBINE
 * call number). */
typedef struct vrec {
    double xyz[3];
    int id;
} vrec;

enum { MAX_V = 16384, MAX_PRIMS = 2048, MAX_CALLS = 4096, MAX_ERRORS = 32, MAX_INPUT = 256 };

typedef struct combine_call {
    double coords[3];
    int ids[4];
    float w[4];
} combine_call;

typedef struct record {
    GLenum modes[MAX_PRIMS];
    int prim_first[MAX_PRIMS], prim_count[MAX_PRIMS];
    int nprims;
    bool in_prim, nested;
    vrec *verts[MAX_V];
    int flags[MAX_V];   /* the edge flag in force at each vertex, -1 for none yet */
    int nverts, flag;
    combine_call calls[MAX_CALLS];
    int ncalls;
    GLenum errors[MAX_ERRORS];
    int nerrors;
    bool bad_polygon_data;
    vrec pool[MAX_CALLS];
    vrec inputs[MAX_INPUT];
    int ninputs;
} record;

static record *current;     /* for the plain (non-_DATA) callbacks */

static void rec_begin(record *r, GLenum mode)
{
    if (r->in_prim)
        r->nested = true;
    r->in_prim = true;
    if (r->nprims < MAX_PRIMS) {
        r->modes[r->nprims] = mode;
        r->prim_first[r->nprims] = r->nverts;
        r->prim_count[r->nprims] = 0;
    }
    r->nprims++;
}

static void rec_vertex(record *r, void *data)
{
    if (r->nverts < MAX_V) {
        r->verts[r->nverts] = data;
        r->flags[r->nverts] = r->flag;
        r->nverts++;
        if (r->nprims > 0 && r->nprims <= MAX_PRIMS)
            r->prim_count[r->nprims - 1]++;
    }
}

static void rec_combine(record *r, GLdouble coords[3], void *data[4], GLfloat w[4],
                        void **out)
{
    if (r->ncalls >= MAX_CALLS) {
        *out = NULL;
        return;
    }
    combine_call *c = &r->calls[r->ncalls];
    memcpy(c->coords, coords, sizeof c->coords);
    for (int i = 0; i < 4; i++) {
        c->ids[i] = data[i] ? ((vrec *)data[i])->id : -1;
        c->w[i] = w[i];
    }
    vrec *v = &r->pool[r->ncalls];
    memcpy(v->xyz, coords, sizeof v->xyz);
    v->id = 1000 + r->ncalls;
    r->ncalls++;
    *out = v;
}

static void GLAPIENTRY cb_begin_data(GLenum mode, void *pd) { rec_begin(pd, mode); }
static void GLAPIENTRY cb_vertex_data(void *d, void *pd) { rec_vertex(pd, d); }
static void GLAPIENTRY cb_end_data(void *pd) { ((record *)pd)->in_prim = false; }
static void GLAPIENTRY cb_error_data(GLenum e, void *pd)
{
    record *r = pd ? pd : current;
    if (pd && pd != current)
        r->bad_polygon_data = true;
    if (r->nerrors < MAX_ERRORS)
        r->errors[r->nerrors++] = e;
}
static void GLAPIENTRY cb_flag_data(GLboolean f, void *pd) { ((record *)pd)->flag = f; }
static void GLAPIENTRY cb_combine_data(GLdouble c[3], void *d[4], GLfloat w[4], void **out,
                                       void *pd)
{
    rec_combine(pd, c, d, w, out);
}
static void GLAPIENTRY cb_begin(GLenum mode) { rec_begin(current, mode); }
static void GLAPIENTRY cb_vertex(void *d) { rec_vertex(current, d); }
static void GLAPIENTRY cb_end(void) { current->in_prim = false; }
static void GLAPIENTRY cb_error(GLenum e)
{
    if (current->nerrors < MAX_ERRORS)
        current->errors[current->nerrors++] = e;
}
static void GLAPIENTRY cb_flag(GLboolean f) { current->flag = f; }
static void GLAPIENTRY cb_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    rec_combine(current, c, d, w, out);
}

/* One test polygon. */
typedef struct tess_case {
    const char *name;
    int ncontours;
    const int *lengths;
    const double (*points)[3];
    GLenum rule;
    bool boundary_only, edge_flags, no_combine, plain_callbacks, glu10;
    bool combine_positions_only;    /* many crossings: the order, so the data, may differ */
    double normal[3];
    int plane;      /* the axis the analysis drops: 2 for the xy plane */
} tess_case;

static void run(const impl *im, const tess_case *tc, record *r)
{
    memset(r, 0, sizeof *r);
    r->flag = -1;
    current = r;
    GLUtesselator *t = im->new_tess();
    if (tc->plain_callbacks) {
        im->callback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
        im->callback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
        im->callback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
        im->callback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
        if (tc->edge_flags)
            im->callback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)cb_flag);
        if (!tc->no_combine)
            im->callback(t, GLU_TESS_COMBINE, (_GLUfuncptr)cb_combine);
    } else {
        im->callback(t, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)cb_begin_data);
        im->callback(t, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)cb_vertex_data);
        im->callback(t, GLU_TESS_END_DATA, (_GLUfuncptr)cb_end_data);
        im->callback(t, GLU_TESS_ERROR_DATA, (_GLUfuncptr)cb_error_data);
        if (tc->edge_flags)
            im->callback(t, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)cb_flag_data);
        if (!tc->no_combine)
            im->callback(t, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)cb_combine_data);
    }
    im->property(t, GLU_TESS_WINDING_RULE, tc->rule ? tc->rule : GLU_TESS_WINDING_ODD);
    im->property(t, GLU_TESS_BOUNDARY_ONLY, tc->boundary_only);
    im->normal(t, tc->normal[0], tc->normal[1], tc->normal[2]);

    int k = 0;
    if (tc->glu10) {
        /* GLU 1.0: no polygon data, so these runs use the plain callbacks. */
        im->begin_polygon10(t);
    } else {
        im->begin_polygon(t, r);
    }
    for (int c = 0; c < tc->ncontours; c++) {
        if (tc->glu10) {
            if (c > 0)
                im->next_contour10(t, GLU_INTERIOR);
        } else {
            im->begin_contour(t);
        }
        for (int i = 0; i < tc->lengths[c]; i++, k++) {
            vrec *v = &r->inputs[r->ninputs];
            memcpy(v->xyz, tc->points[k], sizeof v->xyz);
            v->id = r->ninputs++;
            double scratch[3];
            memcpy(scratch, v->xyz, sizeof scratch);
            im->vertex(t, scratch, v);
            scratch[0] = scratch[1] = scratch[2] = -777;  /* coordinates are copied */
        }
        if (!tc->glu10)
            im->end_contour(t);
    }
    if (tc->glu10)
        im->end_polygon10(t);
    else
        im->end_polygon(t);
    im->delete_tess(t);
}

/* The analysis plane's coordinates of a vertex. */
static void uv(const tess_case *tc, const vrec *v, double *u, double *w)
{
    const int a = (tc->plane + 1) % 3, b = (tc->plane + 2) % 3;
    *u = v->xyz[a];
    *w = v->xyz[b];
}

typedef struct tri {
    double x[3], y[3];
} tri;

static int triangles(const tess_case *tc, const record *r, tri *out, int max)
{
    int n = 0;
    for (int p = 0; p < r->nprims && p < MAX_PRIMS; p++) {
        const int f = r->prim_first[p], c = r->prim_count[p];
        for (int i = 0; i + 2 < c || (r->modes[p] == GL_TRIANGLES && i + 2 < c); ) {
            int idx[3];
            if (r->modes[p] == GL_TRIANGLES) {
                idx[0] = f + i, idx[1] = f + i + 1, idx[2] = f + i + 2;
                i += 3;
            } else if (r->modes[p] == GL_TRIANGLE_FAN) {
                idx[0] = f, idx[1] = f + i + 1, idx[2] = f + i + 2;
                i++;
            } else if (r->modes[p] == GL_TRIANGLE_STRIP) {
                idx[0] = f + i + (i & 1), idx[1] = f + i + 1 - (i & 1), idx[2] = f + i + 2;
                i++;
            } else {
                break;
            }
            if (n < max) {
                for (int k = 0; k < 3; k++)
                    uv(tc, r->verts[idx[k]], &out[n].x[k], &out[n].y[k]);
                n++;
            }
        }
    }
    return n;
}

static double signed_area(const tri *t)
{
    return 0.5 * ((t->x[1] - t->x[0]) * (t->y[2] - t->y[0]) -
                  (t->x[2] - t->x[0]) * (t->y[1] - t->y[0]));
}

static bool covers(const tri *t, double x, double y)
{
    const double eps = 1e-9;
    double e[3];
    if (fabs(signed_area(t)) < 1e-12)
        return false;   /* a degenerate triangle covers nothing */
    for (int k = 0; k < 3; k++) {
        const int j = (k + 1) % 3;
        e[k] = (t->x[j] - t->x[k]) * (y - t->y[k]) - (t->y[j] - t->y[k]) * (x - t->x[k]);
    }
    return (e[0] >= -eps && e[1] >= -eps && e[2] >= -eps) ||
           (e[0] <= eps && e[1] <= eps && e[2] <= eps);
}

static bool known_pointer(const record *r, const vrec *v)
{
    return (v >= r->inputs && v < r->inputs + r->ninputs) ||
           (v >= r->pool && v < r->pool + r->ncalls);
}

/* COMBINE's coordinates are weighted with GLfloat weights, so they carry float
 * rounding: 1e-6 of the polygon's size. */
static double coord_tolerance = 1e-6;

static bool call_matches(const combine_call *a, const combine_call *b, bool positions_only)
{
    if (positions_only) {
        for (int k = 0; k < 3; k++)
            if (fabs(a->coords[k] - b->coords[k]) > coord_tolerance)
                return false;
        return true;
    }
    /* The same vertices with the same weights, in any order. */
    for (int i = 0; i < 4; i++) {
        if (a->ids[i] < 0)
            continue;
        bool found = false;
        for (int j = 0; j < 4 && !found; j++)
            found = b->ids[j] == a->ids[i] && fabsf(b->w[j] - a->w[i]) < 1e-4f;
        if (!found)
            return false;
    }
    for (int i = 0; i < 4; i++)
        if (b->ids[i] >= 0) {
            bool found = false;
            for (int j = 0; j < 4 && !found; j++)
                found = a->ids[j] == b->ids[i];
            if (!found)
                return false;
        }
    for (int k = 0; k < 3; k++)
        if (fabs(a->coords[k] - b->coords[k]) > coord_tolerance)
            return false;
    return true;
}

static double flagged_length(const tess_case *tc, const record *r)
{
    double len = 0;
    for (int p = 0; p < r->nprims && p < MAX_PRIMS; p++) {
        const int f = r->prim_first[p];
        for (int i = 0; i + 2 < r->prim_count[p]; i += 3)
            for (int k = 0; k < 3; k++) {
                const int a = f + i + k, b = f + i + (k + 1) % 3;
                if (r->flags[a] != 1)
                    continue;
                double ax, ay, bx, by;
                uv(tc, r->verts[a], &ax, &ay);
                uv(tc, r->verts[b], &bx, &by);
                len += hypot(bx - ax, by - ay);
            }
    }
    return len;
}

static void loops(const tess_case *tc, const record *r, double *area, double *length)
{
    *area = 0, *length = 0;
    for (int p = 0; p < r->nprims && p < MAX_PRIMS; p++) {
        const int f = r->prim_first[p], c = r->prim_count[p];
        for (int i = 0; i < c; i++) {
            double ax, ay, bx, by;
            uv(tc, r->verts[f + i], &ax, &ay);
            uv(tc, r->verts[f + (i + 1) % c], &bx, &by);
            *area += 0.5 * (ax * by - bx * ay);
            *length += hypot(bx - ax, by - ay);
        }
    }
}

/* Whether a single contour is convex: every turn the same way (straight on allowed,
 * repeated points skipped) and one turn in all. */
static bool convex_contour(const tess_case *tc, const record *r)
{
    double x[MAX_INPUT], y[MAX_INPUT];
    int n = 0;
    for (int i = 0; i < r->ninputs; i++) {
        uv(tc, &r->inputs[i], &x[n], &y[n]);
        if (n == 0 || x[n] != x[n - 1] || y[n] != y[n - 1])
            n++;
    }
    while (n > 1 && x[n - 1] == x[0] && y[n - 1] == y[0])
        n--;
    if (n < 3)
        return false;
    double total = 0;
    int sign = 0;
    for (int i = 0; i < n; i++) {
        const int j = (i + 1) % n, k = (i + 2) % n;
        const double ax = x[j] - x[i], ay = y[j] - y[i], bx = x[k] - x[j], by = y[k] - y[j];
        const double cross = ax * by - ay * bx, dot = ax * bx + ay * by;
        if (cross == 0 && dot < 0)
            return false;   /* doubles back */
        const int s = (cross > 0) - (cross < 0);
        if (s && sign && s != sign)
            return false;
        if (s)
            sign = s;
        total += atan2(cross, dot);
    }
    return fabs(fabs(total) - 2 * 3.14159265358979323846) < 1e-6;
}

/* The winding number of the contours about (x, y) in the analysis plane, counted
 * directly: edges crossing the ray to the right, upwards +1, downwards -1. */
static int winding_at(const tess_case *tc, const record *r, double x, double y)
{
    int w = 0;
    for (int c = 0, k0 = 0; c < tc->ncontours; k0 += tc->lengths[c], c++)
        for (int i = 0; i < tc->lengths[c]; i++) {
            double ax, ay, bx, by;
            uv(tc, &r->inputs[k0 + i], &ax, &ay);
            uv(tc, &r->inputs[k0 + (i + 1) % tc->lengths[c]], &bx, &by);
            if ((ay <= y) == (by <= y))
                continue;
            const double cx = ax + (y - ay) * (bx - ax) / (by - ay);
            if (cx > x)
                w += by > ay ? 1 : -1;
        }
    return w;
}

static bool rule_inside(GLenum rule, int w)
{
    switch (rule) {
    case GLU_TESS_WINDING_NONZERO: return w != 0;
    case GLU_TESS_WINDING_POSITIVE: return w > 0;
    case GLU_TESS_WINDING_NEGATIVE: return w < 0;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return w >= 2 || w <= -2;
    default: return (w & 1) != 0;
    }
}

static record rec_mesa, rec_pgl;
static int mesa_fan_shortcuts, orientation_free;
static tri tri_mesa[MAX_V], tri_pgl[MAX_V];

static void compare_run(const tess_case *tc, const char *name);

static void compare_case(const tess_case *tc)
{
    const char *name = tc->name;
    const int failures_before = check_failures;
    compare_run(tc, name);
    if (check_failures > failures_before)
        fprintf(stderr, "FAILED: %s (%d checks)\n", name, check_failures - failures_before);
}

static void compare_run(const tess_case *tc, const char *name)
{
    run(&mesa, tc, &rec_mesa);
    run(&pgl, tc, &rec_pgl);
    const record *m = &rec_mesa, *p = &rec_pgl;

    CHECK(m->nerrors == p->nerrors, "%s: %d errors from Mesa, %d from PGL", name, m->nerrors,
          p->nerrors);
    for (int i = 0; i < m->nerrors && i < p->nerrors; i++)
        CHECK(m->errors[i] == p->errors[i], "%s: error %d: Mesa %u, PGL %u", name, i,
              m->errors[i], p->errors[i]);
    CHECK(!p->nested && !p->in_prim, "%s: PGL's BEGIN/END unbalanced", name);
    CHECK(!p->bad_polygon_data, "%s: PGL passed other polygon data", name);
    for (int i = 0; i < p->nverts; i++)
        CHECK(known_pointer(p, p->verts[i]), "%s: PGL vertex %d is no known data", name, i);
    /* PGL against the winding rule itself, on a grid of samples: the winding numbers
     * counted from the contours, their sign as PGL's plane faces (the normal given, or
     * the contours' total area made positive). With cancelling areas the sign is
     * GLU's arbitrary choice, and POSITIVE and NEGATIVE are left to the Mesa check. */
    double area_uv = 0;
    for (int c = 0, k0 = 0; c < tc->ncontours; k0 += tc->lengths[c], c++)
        for (int i = 0; i < tc->lengths[c]; i++) {
            double ax, ay, bx, by;
            uv(tc, &p->inputs[k0 + i], &ax, &ay);
            uv(tc, &p->inputs[k0 + (i + 1) % tc->lengths[c]], &bx, &by);
            area_uv += 0.5 * (ax * by - bx * ay);
        }
    const bool given = tc->normal[0] != 0 || tc->normal[1] != 0 || tc->normal[2] != 0;
    const int facing = given ? (tc->normal[tc->plane] > 0 ? 1 : -1) : (area_uv < 0 ? -1 : 1);
    const bool sign_free = tc->rule == GLU_TESS_WINDING_ODD ||
                           tc->rule == GLU_TESS_WINDING_NONZERO ||
                           tc->rule == GLU_TESS_WINDING_ABS_GEQ_TWO || tc->rule == 0;
    if (!tc->boundary_only && !tc->no_combine && (given || sign_free || fabs(area_uv) > 1e-9)) {
        static tri own[MAX_V];
        const int n = triangles(tc, p, own, MAX_V);
        double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
        for (int i = 0; i < p->ninputs; i++) {
            double u, w;
            uv(tc, &p->inputs[i], &u, &w);
            lo[0] = fmin(lo[0], u), hi[0] = fmax(hi[0], u);
            lo[1] = fmin(lo[1], w), hi[1] = fmax(hi[1], w);
        }
        int wrong = 0;
        const int N = 53;
        for (int iy = 0; iy < N; iy++)
            for (int ix = 0; ix < N; ix++) {
                const double x = lo[0] + (hi[0] - lo[0]) * (ix + 0.5371) / N;
                const double y = lo[1] + (hi[1] - lo[1]) * (iy + 0.4417) / N;
                bool in = false;
                for (int i = 0; i < n && !in; i++)
                    in = covers(&own[i], x, y);
                const bool want = rule_inside(tc->rule, facing * winding_at(tc, p, x, y));
                if (in != want && getenv("TESS_DEBUG"))
                    fprintf(stderr, "  %s: (%g, %g) pgl %d rule %d\n", name, x, y, in, want);
                wrong += in != want;
            }
        CHECK(wrong == 0, "%s: %d of %d samples against the winding rule", name, wrong, N * N);
    }
    double size = 0;
    for (int i = 0; i < m->ninputs; i++)
        for (int k = 0; k < 3; k++)
            size = fmax(size, fabs(m->inputs[i].xyz[k]));
    coord_tolerance = 1e-6 * (1 + size);
    CHECK(m->ncalls == p->ncalls || tc->combine_positions_only || m->ncalls == 0, "%s: %d COMBINE calls from Mesa, %d from PGL", name,
          m->ncalls, p->ncalls);
    bool used[MAX_CALLS] = { false };
    for (int i = 0; i < m->ncalls; i++) {
        /* With many crossings, Mesa's rounding sometimes finds a crossing exactly at a
         * vertex (then merged into it), which PGL treats as the vertex lying on the
         * edge, without COMBINE; such calls are not asked for. */
        bool at_vertex = false;
        for (int k = 0; k < m->ninputs && tc->combine_positions_only; k++)
            at_vertex = at_vertex || (fabs(m->inputs[k].xyz[0] - m->calls[i].coords[0]) < 1e-6 &&
                                      fabs(m->inputs[k].xyz[1] - m->calls[i].coords[1]) < 1e-6 &&
                                      fabs(m->inputs[k].xyz[2] - m->calls[i].coords[2]) < 1e-6);
        for (int k = 0; k < i && tc->combine_positions_only; k++)
            at_vertex = at_vertex || (fabs(m->calls[k].coords[0] - m->calls[i].coords[0]) < 1e-6 &&
                                      fabs(m->calls[k].coords[1] - m->calls[i].coords[1]) < 1e-6 &&
                                      fabs(m->calls[k].coords[2] - m->calls[i].coords[2]) < 1e-6);
        if (at_vertex || (tc->combine_positions_only && m->calls[i].ids[2] < 0))
            continue;
        int hit = -1;
        for (int j = 0; j < p->ncalls && hit < 0; j++)
            if (!used[j] && call_matches(&m->calls[i], &p->calls[j], tc->combine_positions_only))
                hit = j;
        CHECK(hit >= 0, "%s: Mesa's COMBINE of %d,%d,%d,%d (%g,%g,%g %g) at (%g,%g,%g) has no "
              "match in PGL's", name, m->calls[i].ids[0], m->calls[i].ids[1],
              m->calls[i].ids[2], m->calls[i].ids[3], m->calls[i].w[0], m->calls[i].w[1],
              m->calls[i].w[2], m->calls[i].w[3], m->calls[i].coords[0],
              m->calls[i].coords[1], m->calls[i].coords[2]);
        if (hit >= 0)
            used[hit] = true;
    }

    /* Mesa draws a single contour that its convexity test passes as one fan of the
     * vertices as given, without looking for crossings or coincident vertices; a few
     * self-crossing or self-overlapping contours pass that test (docs/differences.md),
     * and then Mesa's picture is not the winding rule's. Such cases (Mesa's one fan or
     * nothing, no COMBINE, where PGL needed COMBINE) are counted, not compared. */
    bool mesa_fan = m->nprims == 1 && m->modes[0] == GL_TRIANGLE_FAN &&
                    m->prim_count[0] == m->ninputs;
    for (int i = 0; mesa_fan && i < m->ninputs; i++)
        mesa_fan = m->verts[i] == &m->inputs[i];
    if (tc->ncontours == 1 && m->ncalls == 0 &&
        (mesa_fan || (m->nprims == 0 && tc->combine_positions_only)) &&
        !convex_contour(tc, m)) {
        mesa_fan_shortcuts++;
        return;
    }
    /* When the contours' areas cancel, which way up the plane is taken is arbitrary
     * (GLU picks it from a heuristic normal, which PGL's follows but Mesa's shortcut
     * path does not always); then the winding numbers' signs may differ, and so the
     * regions of POSITIVE and NEGATIVE and the orientation. Such cases are counted. */
    double input_area = 0;
    for (int c = 0, k0 = 0; c < tc->ncontours; k0 += tc->lengths[c], c++)
        for (int i = 0; i < tc->lengths[c]; i++) {
            double ax, ay, bx, by;
            uv(tc, &m->inputs[k0 + i], &ax, &ay);
            uv(tc, &m->inputs[k0 + (i + 1) % tc->lengths[c]], &bx, &by);
            input_area += 0.5 * (ax * by - bx * ay);
        }
    if (fabs(input_area) < 1e-9 && tc->rule != GLU_TESS_WINDING_ODD &&
        tc->rule != GLU_TESS_WINDING_NONZERO && tc->rule != GLU_TESS_WINDING_ABS_GEQ_TWO) {
        orientation_free++;
        return;
    }
    if (tc->boundary_only) {
        double am, lm, ap, lp;
        loops(tc, m, &am, &lm);
        loops(tc, p, &ap, &lp);
        for (int i = 0; i < p->nprims; i++)
            CHECK(p->modes[i] == GL_LINE_LOOP, "%s: PGL boundary primitive %u", name,
                  p->modes[i]);
        /* Where loops touch at a vertex, how they are cut into loops, and whether a
         * sliver of no area is walked, may differ: with many crossings only the area
         * is compared. */
        CHECK(tc->combine_positions_only || m->nprims == p->nprims, "%s: %d loops from Mesa, %d from PGL", name, m->nprims,
              p->nprims);
        CHECK(fabs(am - ap) < 1e-5 * (1 + fabs(am)), "%s: loop area Mesa %g, PGL %g", name,
              am, ap);
        CHECK(tc->combine_positions_only || fabs(lm - lp) < 1e-5 * (1 + lm), "%s: loop length Mesa %g, PGL %g", name, lm,
              lp);
        return;
    }
    if (tc->edge_flags) {
        for (int i = 0; i < p->nprims; i++)
            CHECK(p->modes[i] == GL_TRIANGLES, "%s: PGL primitive %u with edge flags", name,
                  p->modes[i]);
        const double fm = flagged_length(tc, m), fp = flagged_length(tc, p);
        /* With many crossings Mesa sometimes leaves a spike of no area on the boundary
         * (an edge walked there and back); only the simpler cases compare lengths. */
        CHECK(tc->combine_positions_only || fabs(fm - fp) < 1e-5 * (1 + fm), "%s: boundary edge length Mesa %g, PGL %g",
              name, fm, fp);
    }
    const int nm = triangles(tc, m, tri_mesa, MAX_V), np = triangles(tc, p, tri_pgl, MAX_V);
    double sm = 0, sp = 0, um = 0, up = 0;
    for (int i = 0; i < nm; i++)
        sm += signed_area(&tri_mesa[i]), um += fabs(signed_area(&tri_mesa[i]));
    for (int i = 0; i < np; i++)
        sp += signed_area(&tri_pgl[i]), up += fabs(signed_area(&tri_pgl[i]));
    /* With many crossings and coincidences, COMBINE results built from COMBINE results
     * with float weights drift apart a little (coverage is compared exactly below). */
    const double area_tolerance = tc->combine_positions_only ? 1e-3 : 1e-5;
    CHECK(fabs(um - up) < area_tolerance * (1 + um), "%s: area Mesa %.12g, PGL %.12g", name, um, up);
    CHECK(fabs(input_area) < 1e-9 || fabs(sm - sp) < area_tolerance * (1 + um), "%s: signed area Mesa %.12g, PGL %.12g", name, sm,
          sp);

    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    for (int i = 0; i < m->ninputs; i++) {
        double u, w;
        uv(tc, &m->inputs[i], &u, &w);
        lo[0] = fmin(lo[0], u), hi[0] = fmax(hi[0], u);
        lo[1] = fmin(lo[1], w), hi[1] = fmax(hi[1], w);
    }
    int differ = 0, covered = 0;
    const int N = 61;
    for (int iy = 0; iy < N; iy++)
        for (int ix = 0; ix < N; ix++) {
            /* Off-grid offsets keep samples off the test polygons' edges. */
            const double x = lo[0] + (hi[0] - lo[0]) * (ix + 0.5123) / N;
            const double y = lo[1] + (hi[1] - lo[1]) * (iy + 0.4871) / N;
            bool in_m = false, in_p = false;
            for (int i = 0; i < nm && !in_m; i++)
                in_m = covers(&tri_mesa[i], x, y);
            for (int i = 0; i < np && !in_p; i++)
                in_p = covers(&tri_pgl[i], x, y);
            differ += in_m != in_p;
            covered += in_m;
        }
    CHECK(differ == 0, "%s: %d of %d samples covered differently (Mesa covers %d)", name,
          differ, N * N, covered);
}

/* Polygons (z = 0 unless said). */
static const double square[][3] = { { 0, 0, 0 }, { 4, 0, 0 }, { 4, 4, 0 }, { 0, 4, 0 } };
static const int len4[] = { 4 };
static const double concave[][3] = {
    { 0, 0, 0 }, { 6, 0, 0 }, { 6, 5, 0 }, { 3, 2, 0 }, { 0, 5, 0 }, { 1, 3, 0 }, { -1, 2, 0 },
};
static const int len7[] = { 7 };
static const double spiral[][3] = {
    { 0, 0, 0 }, { 10, 0, 0 }, { 10, 10, 0 }, { 2, 10, 0 }, { 2, 4, 0 }, { 6, 4, 0 },
    { 6, 7, 0 }, { 4, 7, 0 }, { 4, 6, 0 }, { 5, 6, 0 }, { 5, 5, 0 }, { 3, 5, 0 }, { 3, 8, 0 },
    { 8, 8, 0 }, { 8, 2, 0 }, { 1, 2, 0 }, { 1, 11, 0 }, { 0, 11, 0 },
};
static const int len18[] = { 18 };
static const double star[][3] = {   /* a pentagram: five crossings */
    { 0, 10, 0 }, { 5.878, -8.09, 0 }, { -9.511, 3.09, 0 }, { 9.511, 3.09, 0 },
    { -5.878, -8.09, 0 },
};
static const int len5[] = { 5 };
static const double holes[][3] = {
    { 0, 0, 0 }, { 10, 0, 0 }, { 10, 10, 0 }, { 0, 10, 0 },     /* outer, counter-clockwise */
    { 2, 2, 0 }, { 2, 5, 0 }, { 5, 5, 0 }, { 5, 2, 0 },         /* hole, clockwise */
    { 6, 6, 0 }, { 6, 8, 0 }, { 8, 8, 0 }, { 8, 6, 0 },         /* hole, clockwise */
};
static const int len444[] = { 4, 4, 4 };
static const double overlap[][3] = {    /* two counter-clockwise squares overlapping */
    { 0, 0, 0 }, { 6, 0, 0 }, { 6, 6, 0 }, { 0, 6, 0 },
    { 3, 3, 0 }, { 9, 3, 0 }, { 9, 9, 0 }, { 3, 9, 0 },
};
static const int len44[] = { 4, 4 };
static const double nested[][3] = {     /* three counter-clockwise squares, nested */
    { 0, 0, 0 }, { 12, 0, 0 }, { 12, 12, 0 }, { 0, 12, 0 },
    { 2, 2, 0 }, { 10, 2, 0 }, { 10, 10, 0 }, { 2, 10, 0 },
    { 4, 4, 0 }, { 8, 4, 0 }, { 8, 8, 0 }, { 4, 8, 0 },
};
static const double disjoint[][3] = {
    { 0, 0, 0 }, { 2, 0, 0 }, { 1, 2, 0 },
    { 5, 0, 0 }, { 8, 1, 0 }, { 7, 4, 0 }, { 4, 3, 0 },
};
static const int len34[] = { 3, 4 };
static const double collinear[][3] = {  /* extra points along the edges */
    { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 }, { 3, 1, 0 }, { 3, 2, 0 }, { 1.5, 2, 0 },
    { 0, 2, 0 }, { 0, 1, 0 },
};
static const int len9[] = { 9 };
/* A vertex given twice. Concave: Mesa's GLU draws a single convex contour by a shortcut
 * that passes duplicates through without COMBINE, which PGL does not take. */
static const double duplicate[][3] = {
    { 0, 0, 0 }, { 4, 0, 0 }, { 4, 0, 0 }, { 4, 3, 0 }, { 2, 1, 0 }, { 0, 3, 0 },
};
static const int len6[] = { 6 };
static const double touching[][3] = {   /* two squares sharing a corner position */
    { 0, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 0, 2, 0 },
    { 2, 2, 0 }, { 4, 2, 0 }, { 4, 4, 0 }, { 2, 4, 0 },
};
static const double tjunction[][3] = {  /* the second's corner on the first's edge */
    { 0, 0, 0 }, { 4, 0, 0 }, { 4, 4, 0 }, { 0, 4, 0 },
    { 4, 1, 0 }, { 7, 2, 0 }, { 5, 3, 0 },
};
static const int len43[] = { 4, 3 };
static const double flat[][3] = { { 0, 0, 0 }, { 1, 1, 0 }, { 3, 3, 0 }, { 2, 2, 0 } };
static const double bowtie[][3] = { { 0, 0, 0 }, { 4, 4, 0 }, { 4, 0, 0 }, { 0, 4, 0 } };
static const double clockwise[][3] = {
    { 0, 0, 0 }, { 0, 5, 0 }, { 3, 6, 0 }, { 5, 3, 0 }, { 4, 0, 0 },
};
static const double xz_plane[][3] = {   /* in the plane y = 1 */
    { 0, 1, 0 }, { 3, 1, 0 }, { 3, 1, 3 }, { 2, 1, 1 }, { 0, 1, 3 },
};
static const double tilted[][3] = {     /* a concave polygon in the plane x + y + z = 3 */
    { 3, 0, 0 }, { 0, 3, 0 }, { 0, 0, 3 }, { 1, 1, 1 }, { 2, 0.5, 0.5 },
};

static const GLenum rules[] = { GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO,
                                GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_NEGATIVE,
                                GLU_TESS_WINDING_ABS_GEQ_TWO };

static void compare_shapes(void)
{
    static const struct {
        const char *name;
        int n;
        const int *len;
        const double (*pts)[3];
        int plane;
    } shapes[] = {
        { "square", 1, len4, square, 2 },       { "concave", 1, len7, concave, 2 },
        { "spiral", 1, len18, spiral, 2 },      { "star", 1, len5, star, 2 },
        { "holes", 3, len444, holes, 2 },       { "overlap", 2, len44, overlap, 2 },
        { "nested", 3, len444, nested, 2 },     { "disjoint", 2, len34, disjoint, 2 },
        { "collinear", 1, len9, collinear, 2 }, { "duplicate", 1, len6, duplicate, 2 },
        { "touching", 2, len44, touching, 2 },  { "tjunction", 2, len43, tjunction, 2 },
        { "flat", 1, len4, flat, 2 },           { "bowtie", 1, len4, bowtie, 2 },
        { "clockwise", 1, len5, clockwise, 2 }, { "xz_plane", 1, len5, xz_plane, 1 },
        { "tilted", 1, len5, tilted, 0 },
    };
    char name[128];
    for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++)
        for (size_t r = 0; r < sizeof rules / sizeof rules[0]; r++)
            for (int mode = 0; mode < 4; mode++) {
                tess_case tc = { name, shapes[s].n, shapes[s].len, shapes[s].pts, rules[r],
                                 mode == 1, mode == 2, false, mode == 3, false, false,
                                 { 0, 0, 0 }, shapes[s].plane };
                snprintf(name, sizeof name, "%s/rule %u/%s", shapes[s].name, rules[r] - 100130,
                         mode == 0 ? "fill" : mode == 1 ? "boundary" : mode == 2 ? "edge flags"
                                                                     : "plain callbacks");
                compare_case(&tc);
            }
}

static void compare_special(void)
{
    /* A given normal, either way up: the winding numbers change sign. */
    for (int sign = -1; sign <= 1; sign += 2)
        for (size_t r = 0; r < sizeof rules / sizeof rules[0]; r++) {
            tess_case tc = { "normal", 3, len444, nested, rules[r], false, false, false,
                             false, false, false, { 0, 0, sign }, 2 };
            compare_case(&tc);
            tc.name = "normal/boundary";
            tc.boundary_only = true;
            compare_case(&tc);
        }
    /* No COMBINE callback: crossings need one, coincident vertices do not. */
    tess_case need = { "star/no combine", 1, len5, star, GLU_TESS_WINDING_ODD, false, false,
                       true, false, false, false, { 0, 0, 0 }, 2 };
    compare_case(&need);
    need.plain_callbacks = true;
    compare_case(&need);
    tess_case dup = { "duplicate/no combine", 1, len6, duplicate, GLU_TESS_WINDING_ODD, false,
                      false, true, false, false, false, { 0, 0, 0 }, 2 };
    compare_case(&dup);
    /* A dense star, {61/29}: 1708 crossings, three or more lines nearly through many
     * points; the same COMBINE positions as Mesa's, the same region. */
    static double dense[61][3];
    static const int len61[] = { 61 };
    for (int i = 0; i < 61; i++) {
        const double a = 2 * 3.14159265358979323846 * i * 29 / 61;
        dense[i][0] = 10 * cos(a);
        dense[i][1] = 10 * sin(a);
        dense[i][2] = 0;
    }
    for (size_t r = 0; r < sizeof rules / sizeof rules[0]; r++) {
        tess_case tc = { "dense star", 1, len61, (const double (*)[3])dense, rules[r], false,
                         false, false, false, false, true, { 0, 0, 0 }, 2 };
        compare_case(&tc);
        tc.boundary_only = true;
        compare_case(&tc);
    }
    /* The GLU 1.0 forms. */
    tess_case old = { "glu10/holes", 3, len444, holes, GLU_TESS_WINDING_ODD, false, false,
                      false, true, true, false, { 0, 0, 0 }, 2 };
    compare_case(&old);
}

/* Protocol errors and properties: each script run on both, errors and values compared. */
static void script(const impl *im, int which, record *r, double *values, int *nvalues)
{
    memset(r, 0, sizeof *r);
    current = r;
    *nvalues = 0;
    GLUtesselator *t = im->new_tess();
    im->callback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
    im->callback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
    im->callback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
    im->callback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
    static double pts[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
    static vrec data[4];
    switch (which) {
    case 0:     /* a vertex with no polygon, then no contour */
        im->vertex(t, pts[0], &data[0]);
        im->vertex(t, pts[1], &data[1]);
        im->vertex(t, pts[2], &data[2]);
        im->end_polygon(t);
        break;
    case 1:     /* begin twice: the unfinished polygon is dropped */
        im->begin_polygon(t, NULL);
        im->begin_contour(t);
        for (int i = 0; i < 3; i++)
            im->vertex(t, pts[i], &data[i]);
        im->begin_polygon(t, NULL);
        im->begin_contour(t);
        for (int i = 0; i < 4; i++)
            im->vertex(t, pts[i], &data[i]);
        im->end_polygon(t);
        break;
    case 2:     /* end without begin, contour outside polygon, delete while open */
        im->end_polygon(t);
        im->end_contour(t);
        im->begin_contour(t);
        im->begin_contour(t);
        break;
    case 3: {   /* properties */
        static const GLenum props[] = { GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY,
                                        GLU_TESS_TOLERANCE, 0, GLU_TESS_BEGIN };
        static const double sets[] = { GLU_TESS_WINDING_NONZERO, 100129, 100135, 100131.5,
                                       -1, 0.5, 1.5, 2, 0 };
        for (size_t p = 0; p < sizeof props / sizeof props[0]; p++) {
            im->get_property(t, props[p], &values[(*nvalues)++]);
            for (size_t s = 0; s < sizeof sets / sizeof sets[0]; s++) {
                im->property(t, props[p], sets[s]);
                im->get_property(t, props[p], &values[(*nvalues)++]);
            }
        }
        im->callback(t, 12345, NULL);
        break;
    }
    case 4: {   /* a coordinate beyond GLU_TESS_MAX_COORD */
        double big[3] = { 1e200, 0, 0 };
        im->begin_polygon(t, NULL);
        im->begin_contour(t);
        im->vertex(t, big, &data[0]);
        im->vertex(t, pts[1], &data[1]);
        im->vertex(t, pts[2], &data[2]);
        im->end_contour(t);
        im->end_polygon(t);
        break;
    }
    case 5:     /* an empty polygon and an empty contour draw nothing */
        im->begin_polygon(t, NULL);
        im->end_polygon(t);
        im->begin_polygon(t, NULL);
        im->begin_contour(t);
        im->end_contour(t);
        im->end_polygon(t);
        break;
    }
    im->delete_tess(t);
}

static void compare_scripts(void)
{
    for (int which = 0; which < 6; which++) {
        double vm[64], vp[64];
        int nm, np;
        script(&mesa, which, &rec_mesa, vm, &nm);
        script(&pgl, which, &rec_pgl, vp, &np);
        CHECK(rec_mesa.nerrors == rec_pgl.nerrors, "script %d: %d errors from Mesa, %d from PGL",
              which, rec_mesa.nerrors, rec_pgl.nerrors);
        for (int i = 0; i < rec_mesa.nerrors && i < rec_pgl.nerrors; i++)
            CHECK(rec_mesa.errors[i] == rec_pgl.errors[i], "script %d: error %d: Mesa %u, PGL %u",
                  which, i, rec_mesa.errors[i], rec_pgl.errors[i]);
        CHECK(nm == np, "script %d: value counts", which);
        for (int i = 0; i < nm && i < np; i++)
            CHECK(vm[i] == vp[i], "script %d: value %d: Mesa %g, PGL %g", which, i, vm[i], vp[i]);
        CHECK(rec_mesa.nprims == rec_pgl.nprims, "script %d: %d primitives from Mesa, %d from PGL",
              which, rec_mesa.nprims, rec_pgl.nprims);
        double am = 0, ap = 0;
        tess_case xy = { 0 };
        xy.plane = 2;
        const int tm = triangles(&xy, &rec_mesa, tri_mesa, MAX_V);
        const int tp = triangles(&xy, &rec_pgl, tri_pgl, MAX_V);
        for (int i = 0; i < tm; i++)
            am += fabs(signed_area(&tri_mesa[i]));
        for (int i = 0; i < tp; i++)
            ap += fabs(signed_area(&tri_pgl[i]));
        CHECK(fabs(am - ap) < 1e-9, "script %d: area Mesa %g, PGL %g", which, am, ap);
    }
}

/* Random polygons: many crossings at once, every rule, compared like the fixed ones. */
static void compare_random(void)
{
    static double pts[40][3];
    static const int len[] = { 12, 9, 7 };
    for (int round = 0; round < 60; round++) {
        for (int i = 0; i < 28; i++) {
            /* On a coarse grid half the time, so that collinear and coincident points
             * come up too. */
            const bool grid = round % 2;
            pts[i][0] = grid ? floor(check_rand(0, 8)) : check_rand(0, 8);
            pts[i][1] = grid ? floor(check_rand(0, 8)) : check_rand(0, 8);
            pts[i][2] = 0;
        }
        for (size_t r = 0; r < sizeof rules / sizeof rules[0]; r++) {
            char name[64];
            snprintf(name, sizeof name, "random %d/rule %u", round, rules[r] - 100130);
            tess_case tc = { name, 1 + round % 3, len, (const double (*)[3])pts, rules[r],
                             false, false, false, false, false, true, { 0, 0, 0 }, 2 };
            compare_case(&tc);
            tc.boundary_only = true;
            compare_case(&tc);
            tc.boundary_only = false;
            tc.edge_flags = true;
            compare_case(&tc);
        }
    }
}

/* Hostile input to PGL alone (Mesa's GLU crashes on some): NULL objects and pointers,
 * NaN and infinite coordinates, a contour of thousands of crossing edges. Nothing may
 * crash; what is drawn must be bounded and its pointers known. */
static void hostile(void)
{
    record *r = &rec_pgl;
    memset(r, 0, sizeof *r);
    current = r;
    pgl.delete_tess(NULL);
    pgl.begin_polygon(NULL, NULL);
    pgl.begin_contour(NULL);
    pgl.vertex(NULL, NULL, NULL);
    pgl.end_contour(NULL);
    pgl.end_polygon(NULL);
    pgl.callback(NULL, GLU_TESS_BEGIN, NULL);
    pgl.property(NULL, GLU_TESS_WINDING_RULE, 0);
    pgl.get_property(NULL, GLU_TESS_WINDING_RULE, NULL);
    pgl.normal(NULL, 0, 0, 1);
    pgl.begin_polygon10(NULL);
    pgl.next_contour10(NULL, GLU_CW);
    pgl.end_polygon10(NULL);

    GLUtesselator *t = pgl.new_tess();
    pgl.get_property(t, GLU_TESS_WINDING_RULE, NULL);
    pgl.callback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
    pgl.callback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
    pgl.callback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
    pgl.callback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
    pgl.callback(t, GLU_TESS_COMBINE, (_GLUfuncptr)cb_combine);
    const double nan = strtod("nan", NULL), inf = strtod("inf", NULL);
    double odd[][3] = { { 0, 0, 0 }, { nan, 1, 0 }, { 4, 0, 0 }, { inf, 2, 0 },
                        { 4, 4, 0 }, { -inf, nan, 0 }, { 0, 4, 0 } };
    pgl.begin_polygon(t, NULL);
    pgl.begin_contour(t);
    for (size_t i = 0; i < sizeof odd / sizeof odd[0]; i++) {
        r->inputs[i].id = (int)i;
        pgl.vertex(t, odd[i], &r->inputs[i]);
    }
    r->ninputs = (int)(sizeof odd / sizeof odd[0]);
    pgl.vertex(t, NULL, NULL);
    pgl.end_contour(t);
    pgl.end_polygon(t);
    for (int i = 0; i < r->nverts; i++)
        CHECK(known_pointer(r, r->verts[i]), "hostile: vertex %d is no known data", i);
    CHECK(!r->in_prim, "hostile: BEGIN without END");

    /* A zig-zag of 6000 edges, all crossed by the closing one: the pool of COMBINE results runs
     * out, which the callback answers with NULL, and then nothing is drawn. */
    static double zig[6000][3];
    memset(r, 0, sizeof *r);
    current = r;
    pgl.begin_polygon(t, NULL);
    pgl.begin_contour(t);
    for (int i = 0; i < 6000; i++) {
        zig[i][0] = i % 2 ? 100 : 0;
        zig[i][1] = i * 0.37;
        zig[i][2] = 0;
        pgl.vertex(t, zig[i], &r->inputs[i % MAX_INPUT]);
    }
    pgl.end_contour(t);
    pgl.end_polygon(t);
    CHECK(r->nerrors == 1 && r->errors[0] == GLU_TESS_NEED_COMBINE_CALLBACK,
          "hostile: %d errors, the first %u", r->nerrors, r->nerrors ? r->errors[0] : 0);
    CHECK(r->nprims == 0, "hostile: %d primitives drawn without COMBINE data", r->nprims);
    pgl.delete_tess(t);
}

int main(void)
{
    hostile();
    compare_shapes();
    compare_special();
    compare_scripts();
    const int fixed_shortcuts = mesa_fan_shortcuts;
    CHECK(fixed_shortcuts == 0, "Mesa took its fan shortcut on %d fixed cases", fixed_shortcuts);
    compare_random();
    printf("random cases where Mesa drew a self-crossing contour as one fan: %d; with "
           "cancelling areas under POSITIVE/NEGATIVE: %d\n", mesa_fan_shortcuts, orientation_free);
    return check_result("test_tess_mesa");
}
