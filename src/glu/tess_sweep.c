/* The tessellator's second stage: one sweep over the arrangement (segments that meet
 * only at end points) in sweep order, which
 *   - gives each region between two consecutive active segments its winding number
 *     (the one below plus the weight of the segment between), so that each segment
 *     knows whether the interior, by the winding rule, lies above it, below it, on both
 *     sides (not a boundary) or on neither;
 *   - splits the interior into pieces monotone in the sweep direction and triangulates
 *     each piece as its vertices arrive (the reflex-chain method for monotone
 *     polygons: a piece keeps the vertices not yet cut off, the newest on top, with the
 *     side, upper or lower, of the piece's boundary each lies on).
 *
 * Where two pieces meet at a vertex and the region goes on (a merge), a zero-weight
 * divider is kept between them in the active list until the next vertex that reaches
 * the region, which closes both and to which the divider becomes a diagonal. A vertex
 * that starts segments inside a region (a split) takes a diagonal to the newest vertex
 * of the region's piece. Each region's piece is kept with the active entry below it.
 *
 * Triangles are those of the pieces, so their vertices are the arrangement's: the
 * program's own vertices or COMBINE's. Workload: the active list is a plain array
 * searched linearly, O(V * active) in all, small beside the arrangement's pair tests. */
#include <stdlib.h>
#include <string.h>

#include "glu/tess.h"

enum { SIDE_NONE, SIDE_UPPER, SIDE_LOWER };

typedef struct chain_vertex {
    int v, side;
} chain_vertex;

typedef struct piece {
    chain_vertex *st;
    int n, cap;
} piece;

/* An active segment (b >= 0), or a divider left by a merge at vertex a (b < 0); the
 * region above it has winding number wind_above and, if inside, the piece `piece`. */
typedef struct entry {
    int a, b;
    int wind_above;
    int piece;
} entry;

typedef struct sweep {
    pgl_tess_mesh *mesh;
    GLenum rule;
    bool triangulate;
    entry *entries;
    int ne, cap_e;
    piece *pieces;
    int np, cap_p;
    bool oom;
} sweep;

bool pgl_tess_inside(GLenum winding_rule, int winding)
{
    switch (winding_rule) {
    case GLU_TESS_WINDING_ODD: return (winding & 1) != 0;
    case GLU_TESS_WINDING_NONZERO: return winding != 0;
    case GLU_TESS_WINDING_POSITIVE: return winding > 0;
    case GLU_TESS_WINDING_NEGATIVE: return winding < 0;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return winding >= 2 || winding <= -2;
    default: return false;
    }
}

static double orient_v(const sweep *sw, int a, int b, int c)
{
    const pgl_tess_vertex *p = &sw->mesh->vertices[a], *q = &sw->mesh->vertices[b],
                          *r = &sw->mesh->vertices[c];
    return (q->s - p->s) * (r->t - p->t) - (q->t - p->t) * (r->s - p->s);
}

static void emit_triangle(sweep *sw, int a, int b, int c)
{
    const double o = orient_v(sw, a, b, c);
    if (o == 0 || o != o)
        return;     /* no area to cover */
    pgl_tess_mesh *m = sw->mesh;
    if (m->triangle_count == m->triangle_capacity) {
        const int cap = m->triangle_capacity ? m->triangle_capacity * 2 : 64;
        int *grown = cap < (1 << 26) ? realloc(m->triangles, (size_t)cap * 3 * sizeof *grown)
                                     : NULL;
        if (!grown) {
            sw->oom = true;
            return;
        }
        m->triangles = grown;
        m->triangle_capacity = cap;
    }
    int *t = &m->triangles[3 * m->triangle_count++];
    /* Counter-clockwise in the plane, i.e. about the normal. */
    t[0] = a;
    t[1] = o > 0 ? b : c;
    t[2] = o > 0 ? c : b;
}

static bool push(sweep *sw, piece *pc, int v, int side)
{
    if (pc->n == pc->cap) {
        const int cap = pc->cap ? pc->cap * 2 : 8;
        chain_vertex *grown = cap < (1 << 26) ? realloc(pc->st, (size_t)cap * sizeof *grown)
                                              : NULL;
        if (!grown) {
            sw->oom = true;
            return false;
        }
        pc->st = grown;
        pc->cap = cap;
    }
    pc->st[pc->n].v = v;
    pc->st[pc->n].side = side;
    pc->n++;
    return true;
}

/* A new piece whose chain is the vertices given (v1 < 0 for one). */
static int new_piece(sweep *sw, int v0, int side0, int v1, int side1)
{
    if (!sw->triangulate)
        return -1;
    if (sw->np == sw->cap_p) {
        const int cap = sw->cap_p ? sw->cap_p * 2 : 16;
        piece *grown = cap < (1 << 26) ? realloc(sw->pieces, (size_t)cap * sizeof *grown) : NULL;
        if (!grown) {
            sw->oom = true;
            return -1;
        }
        sw->pieces = grown;
        sw->cap_p = cap;
    }
    piece *pc = &sw->pieces[sw->np];
    memset(pc, 0, sizeof *pc);
    if (!push(sw, pc, v0, side0) || (v1 >= 0 && !push(sw, pc, v1, side1))) {
        free(pc->st);
        return -1;
    }
    return sw->np++;
}

/* Vertex u arrives on the given side of piece index pi: cuts off what it can see. */
static void piece_add(sweep *sw, int pi, int u, int side)
{
    piece *pc = &sw->pieces[pi];
    if (pc->n >= 2 && pc->st[pc->n - 1].side != side) {
        for (int j = 0; j + 1 < pc->n; j++)
            emit_triangle(sw, pc->st[j].v, pc->st[j + 1].v, u);
        pc->st[0] = pc->st[pc->n - 1];
        pc->n = 1;
    } else {
        while (pc->n >= 2) {
            const double o = orient_v(sw, pc->st[pc->n - 2].v, pc->st[pc->n - 1].v, u);
            /* The top vertex is convex, seen from u, when it bulges outwards. */
            if (!(side == SIDE_UPPER ? o < 0 : o > 0))
                break;
            emit_triangle(sw, pc->st[pc->n - 2].v, pc->st[pc->n - 1].v, u);
            pc->n--;
        }
    }
    push(sw, pc, u, side);
}

/* The piece's last vertex: everything left is a fan to it. */
static void piece_finish(sweep *sw, int pi, int u)
{
    piece *pc = &sw->pieces[pi];
    for (int j = 0; j + 1 < pc->n; j++)
        emit_triangle(sw, pc->st[j].v, pc->st[j + 1].v, u);
    pc->n = 0;
}

/* Vertex p starts segments inside the region of piece pi: the diagonal to the piece's
 * newest vertex divides it; the side holding the reflex chain keeps it. */
static void piece_split(sweep *sw, int pi, int p, int *low, int *high)
{
    const chain_vertex top = sw->pieces[pi].st[sw->pieces[pi].n - 1];

    if (sw->pieces[pi].n == 1 || top.side == SIDE_UPPER) {
        piece_add(sw, pi, p, SIDE_UPPER);
        *low = pi;
        *high = new_piece(sw, top.v, top.side, p, SIDE_LOWER);
    } else {
        piece_add(sw, pi, p, SIDE_LOWER);
        *high = pi;
        *low = new_piece(sw, top.v, top.side, p, SIDE_UPPER);
    }
}

static bool insert_entry(sweep *sw, int at, entry e)
{
    if (sw->ne == sw->cap_e) {
        const int cap = sw->cap_e ? sw->cap_e * 2 : 32;
        entry *grown = cap < (1 << 26) ? realloc(sw->entries, (size_t)cap * sizeof *grown) : NULL;
        if (!grown) {
            sw->oom = true;
            return false;
        }
        sw->entries = grown;
        sw->cap_e = cap;
    }
    if (sw->ne > at)
        memmove(&sw->entries[at + 1], &sw->entries[at],
                (size_t)(sw->ne - at) * sizeof *sw->entries);
    sw->entries[at] = e;
    sw->ne++;
    return true;
}

/* Sorts the segments starting at p from bottom to top (insertion sort: few per vertex). */
static void sort_outgoing(const sweep *sw, int p, int *segs, int m)
{
    const pgl_tess_segment *s = sw->mesh->segments;
    for (int i = 1; i < m; i++) {
        const int x = segs[i];
        int j = i;
        while (j > 0 && orient_v(sw, p, s[x].b, s[segs[j - 1]].b) > 0) {
            segs[j] = segs[j - 1];
            j--;
        }
        segs[j] = x;
    }
}

static void sweep_vertex(sweep *sw, int p, int *segs, int r0, int m)
{
    pgl_tess_mesh *mesh = sw->mesh;
    for (int i = 0; i < m; i++)
        segs[i] = r0 + i;
    sort_outgoing(sw, p, segs, m);

    /* j0: the last segment below p; j1: the first above. Between them: the segments
     * that end at p and the dividers of merges in the regions p reaches. */
    int j0 = -1, j1 = sw->ne;
    for (int i = 0; i < sw->ne; i++) {
        const entry *e = &sw->entries[i];
        if (e->b < 0 || e->b == p)
            continue;
        if (orient_v(sw, e->a, e->b, p) > 0) {
            j0 = i;
        } else {
            j1 = i;
            break;
        }
    }
    const int k = j1 - j0 - 1;
    if (k == 0 && m == 0)
        return;     /* a vertex left without segments */
    const int wind0 = j0 >= 0 ? sw->entries[j0].wind_above : 0;
    const int piece0 = j0 >= 0 ? sw->entries[j0].piece : -1;
    int low = -1, high = -1;

    if (k >= 1) {
        if (piece0 >= 0)
            piece_add(sw, piece0, p, SIDE_UPPER);
        for (int i = j0 + 1; i < j1 - 1; i++)
            if (sw->entries[i].piece >= 0)
                piece_finish(sw, sw->entries[i].piece, p);
        high = sw->entries[j1 - 1].piece;
        if (high >= 0)
            piece_add(sw, high, p, SIDE_LOWER);
        low = piece0;
    } else if (piece0 >= 0 && m > 0) {
        piece_split(sw, piece0, p, &low, &high);
    } else {
        low = piece0;
    }
    if (k > 0)
        memmove(&sw->entries[j0 + 1], &sw->entries[j1],
                (size_t)(sw->ne - j1) * sizeof *sw->entries);
    sw->ne -= k;

    if (m == 0) {
        if (low >= 0 && high >= 0)
            insert_entry(sw, j0 + 1, (entry){ p, -1, wind0, high });
        return;
    }
    int wind = wind0;
    for (int i = 0; i < m && !sw->oom; i++) {
        pgl_tess_segment *s = &mesh->segments[segs[i]];
        const bool in_below = pgl_tess_inside(sw->rule, wind);
        wind += s->weight;
        const bool in_above = pgl_tess_inside(sw->rule, wind);
        s->boundary = in_above != in_below;
        s->inside_above = in_above;
        int pc;
        if (i == m - 1 && (high >= 0) == in_above)
            pc = high;
        else
            pc = in_above ? new_piece(sw, p, SIDE_NONE, -1, 0) : -1;
        insert_entry(sw, j0 + 1 + i, (entry){ p, s->b, wind, pc });
    }
    if (j0 >= 0)
        sw->entries[j0].piece = low;
}

bool pgl_tess_sweep(const GLUtesselator *tess, pgl_tess_mesh *mesh)
{
    sweep sw;
    memset(&sw, 0, sizeof sw);
    sw.mesh = mesh;
    sw.rule = tess->winding_rule;
    sw.triangulate = !tess->boundary_only;

    /* Segments are sorted by start vertex: those of vertex p are [first[p], first[p+1]). */
    int *first = calloc((size_t)mesh->vertex_count + 1, sizeof *first);
    int *segs = malloc((size_t)(mesh->segment_count ? mesh->segment_count : 1) * sizeof *segs);
    if (!first || !segs) {
        free(first);
        free(segs);
        return false;
    }
    for (int i = 0; i < mesh->segment_count; i++)
        first[mesh->segments[i].a + 1]++;
    for (int p = 0; p < mesh->vertex_count; p++)
        first[p + 1] += first[p];
    for (int p = 0; p < mesh->vertex_count && !sw.oom; p++)
        sweep_vertex(&sw, p, segs, first[p], first[p + 1] - first[p]);

    for (int i = 0; i < sw.np; i++)
        free(sw.pieces[i].st);
    free(sw.pieces);
    free(sw.entries);
    free(first);
    free(segs);
    return !sw.oom;
}
