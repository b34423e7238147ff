/* Unit tests of src/geometry/clip.c: trivial accept/reject, each view-volume plane, the
 * near plane under a real perspective, primitives behind the eye and across w = 0, user
 * planes and their edge flags, the guard band, hostile input (NaN, Inf, 1e30, degenerate,
 * bad counts), capacity, and crack-free cuts on edges shared by neighbouring triangles.
 *
 * Vertices carry attributes that are linear functions of their clip coordinates, so any
 * output vertex can be checked for correct interpolation; eye = clip unless stated. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "geometry/clip.h"
#include "math/matrix.h"

static pgl_cvertex vtx(float x, float y, float z, float w)
{
    pgl_cvertex v;
    memset(&v, 0, sizeof v);
    v.clip[0] = x; v.clip[1] = y; v.clip[2] = z; v.clip[3] = w;
    memcpy(v.eye, v.clip, sizeof v.eye);
    /* colour: linear in clip coordinates */
    v.attr[0] = 0.5f * x + 0.25f * w;
    v.attr[1] = y - z;
    v.attr[2] = 0.5f * w;
    v.attr[3] = 1.0f;
    v.edge = 1;
    return v;
}

static double vmax(const pgl_cvertex *v)
{
    double m = 1.0;
    for (int i = 0; i < 4; i++)
        m = fmax(m, fabs(v->clip[i]));
    return m;
}

/* Every output vertex: finite, inside every enabled plane (to rounding), with w > 0, and
 * with attributes that still match the linear functions of vtx(). */
static void check_vertices(const pgl_clip_config *cfg, const pgl_cvertex *out, int n,
                           const char *what)
{
    const double g = cfg->guard_band > 1.0f ? cfg->guard_band : 1.0;
    for (int i = 0; i < n; i++) {
        const pgl_cvertex *v = &out[i];
        const double x = v->clip[0], y = v->clip[1], z = v->clip[2], w = v->clip[3];
        const double tol = 1e-6 * vmax(v);
        float f[PGL_CVERTEX_FLOATS];
        int finite = 1;
        memcpy(f, v->clip, sizeof f);
        for (int k = 0; k < PGL_CVERTEX_FLOATS; k++)
            finite &= isfinite(f[k]);
        CHECK(finite, "%s: vertex %d not finite", what, i);
        CHECK(w > 0.0, "%s: vertex %d has w = %g", what, i, w);
        CHECK(fabs(x) <= g * w + tol && fabs(y) <= g * w + tol && fabs(z) <= w + tol,
              "%s: vertex %d (%g %g %g %g) outside", what, i, x, y, z, w);
        for (int p = 0; p < PGL_CLIP_MAX_USER_PLANES; p++) {
            if (!(cfg->user_enabled >> p & 1))
                continue;
            const float *c = cfg->user_plane[p];
            const double d = (double)c[0] * v->eye[0] + (double)c[1] * v->eye[1] +
                             (double)c[2] * v->eye[2] + (double)c[3] * v->eye[3];
            CHECK(d >= -tol, "%s: vertex %d outside user plane %d by %g", what, i, p, d);
        }
        const pgl_cvertex ref = vtx(v->clip[0], v->clip[1], v->clip[2], v->clip[3]);
        for (int k = 0; k < 3; k++)
            CHECK(fabs(v->attr[k] - ref.attr[k]) <= 4e-6 * vmax(v) * 4,
                  "%s: vertex %d attr %d = %g, expected %g", what, i, k, v->attr[k],
                  ref.attr[k]);
    }
}

static void check_output(const pgl_clip_config *cfg, const pgl_cvertex *out, int n,
                         const char *what)
{
    CHECK(n == 0 || (n >= 3 && n <= PGL_CLIP_MAX_VERTS), "%s: bad count %d", what, n);
    check_vertices(cfg, out, n, what);
}

static int has_point(const pgl_cvertex *out, int n, float x, float y, float z, float w)
{
    for (int i = 0; i < n; i++)
        if (fabsf(out[i].clip[0] - x) < 1e-6f && fabsf(out[i].clip[1] - y) < 1e-6f &&
            fabsf(out[i].clip[2] - z) < 1e-6f && fabsf(out[i].clip[3] - w) < 1e-6f)
            return 1;
    return 0;
}

static void test_trivial(void)
{
    const pgl_clip_config cfg = { 0 };
    pgl_cvertex in[3] = { vtx(-0.5f, -0.5f, 0, 1), vtx(0.5f, -0.5f, 0.5f, 1), vtx(0, 1, -1, 1) };
    pgl_cvertex out[PGL_CLIP_MAX_VERTS];

    in[1].edge = 0;
    int n = pgl_clip_polygon(&cfg, in, 3, out);
    CHECK(n == 3 && memcmp(out, in, sizeof in) == 0, "inside triangle changed (n = %d)", n);
    CHECK(pgl_clip_outcode(&cfg, &in[2]) == 0, "vertex on z = -w flagged");

    /* entirely outside each plane in turn */
    for (int p = 0; p < 6; p++) {
        pgl_cvertex o[3];
        for (int i = 0; i < 3; i++) {
            float c[4] = { (float)check_rand(-0.9, 0.9), (float)check_rand(-0.9, 0.9),
                           (float)check_rand(-0.9, 0.9), 1.0f };
            c[p / 2] = (p % 2 ? -1.0f : 1.0f) * (float)check_rand(1.01, 5.0);
            o[i] = vtx(c[0], c[1], c[2], c[3]);
        }
        CHECK(pgl_clip_polygon(&cfg, o, 3, out) == 0, "triangle outside plane %d kept", p);
        CHECK(pgl_clip_outcode(&cfg, &o[0]) == (1u << p), "outcode %x for plane %d",
              pgl_clip_outcode(&cfg, &o[0]), p);
    }
}

static void test_each_plane(void)
{
    const pgl_clip_config cfg = { 0 };
    pgl_cvertex out[PGL_CLIP_MAX_VERTS];

    /* For each axis and side: triangle (0,0), (2,0), (0,1) along that axis pair, with the
     * far vertex beyond the plane: expect the quad (0,0) (1,0) (1,0.5) (0,1). */
    for (int p = 0; p < 6; p++) {
        const int ax = p / 2, other = (ax + 1) % 3;
        const float sgn = p % 2 ? -1.0f : 1.0f;
        float c[3][4] = { { 0 } };
        for (int i = 0; i < 3; i++)
            c[i][3] = 1.0f;
        c[1][ax] = 2.0f * sgn;
        c[2][other] = 1.0f;
        pgl_cvertex in[3];
        for (int i = 0; i < 3; i++)
            in[i] = vtx(c[i][0], c[i][1], c[i][2], c[i][3]);
        in[0].edge = 1; in[1].edge = 1; in[2].edge = 0;
        const int n = pgl_clip_polygon(&cfg, in, 3, out);
        check_output(&cfg, out, n, "plane");
        CHECK(n == 4, "plane %d: %d vertices", p, n);
        float e1[4] = { 0, 0, 0, 1 }, e2[4] = { 0, 0, 0, 1 };
        e1[ax] = sgn;
        e2[ax] = sgn;
        e2[other] = 0.5f;
        CHECK(has_point(out, n, e1[0], e1[1], e1[2], e1[3]) &&
                  has_point(out, n, e2[0], e2[1], e2[2], e2[3]),
              "plane %d: cut points missing", p);
        /* order and flags: v0 (flag 1), cut on edge 0-1 (flag 0: runs along the plane),
         * cut on edge 1-2 (flag of vertex 1), v2 (flag 0) */
        if (n == 4) {
            CHECK(memcmp(&out[0], &in[0], sizeof out[0]) == 0, "plane %d: out[0] != in[0]", p);
            CHECK(out[0].edge == 1 && out[1].edge == 0 && out[2].edge == 1 && out[3].edge == 0,
                  "plane %d: edge flags %d %d %d %d", p, out[0].edge, out[1].edge,
                  out[2].edge, out[3].edge);
            /* on an exact plane the cut coordinate equals +-w exactly */
            CHECK(out[1].clip[ax] == sgn * out[1].clip[3], "plane %d: cut not snapped", p);
        }
    }

    /* A triangle bigger than the view volume in x and y becomes the (clipped) square. */
    pgl_cvertex big[3] = { vtx(-10, -10, 0, 1), vtx(10, -10, 0, 1), vtx(0, 10, 0, 1) };
    const int n = pgl_clip_polygon(&cfg, big, 3, out);
    check_output(&cfg, out, n, "big");
    CHECK(n >= 4 && has_point(out, n, -1, -1, 0, 1) && has_point(out, n, 1, -1, 0, 1),
          "big triangle: %d vertices", n);

    /* quads are accepted whole, larger polygons are refused */
    pgl_cvertex quad[5] = { vtx(-2, -0.5f, 0, 1), vtx(2, -0.5f, 0, 1), vtx(2, 0.5f, 0, 1),
                            vtx(-2, 0.5f, 0, 1), vtx(0, 0, 0, 1) };
    const int q = pgl_clip_polygon(&cfg, quad, 4, out);
    check_output(&cfg, out, q, "quad");
    CHECK(q == 4 && has_point(out, q, -1, -0.5f, 0, 1) && has_point(out, q, 1, 0.5f, 0, 1),
          "quad: %d vertices", q);
    CHECK(pgl_clip_polygon(&cfg, quad, 5, out) == 0, "5-gon accepted");
    CHECK(pgl_clip_polygon(&cfg, quad, 2, out) == 0, "2-gon accepted");
    CHECK(pgl_clip_polygon(&cfg, quad, -1, out) == 0, "negative count accepted");
}

/* Eye-space triangle through a frustum: the near plane cut, and the behind-the-eye cases. */
static void test_perspective(void)
{
    const pgl_clip_config cfg = { 0 };
    float proj[16];
    pgl_cvertex out[PGL_CLIP_MAX_VERTS];

    pgl_mat4_frustum(proj, -1, 1, -1, 1, 1, 100);
    const float eye[][4] = {
        { 0.0f, 0.0f, -0.5f, 1 }, { 1.0f, 0.0f, -5.0f, 1 }, { -1.0f, 1.0f, -5.0f, 1 }, /* near */
        { 0.0f, 0.0f, 3.0f, 1 }, { 1.0f, 0.0f, 2.0f, 1 }, { -1.0f, 1.0f, 5.0f, 1 },    /* behind */
        { 0.1f, 0.1f, 2.0f, 1 }, { 0.5f, 0.0f, -5.0f, 1 }, { -0.5f, 0.5f, -5.0f, 1 }, /* across w=0 */
        { 0.0f, 0.0f, 0.0f, 1 }, { 0.5f, 0.0f, -5.0f, 1 }, { -0.5f, 0.5f, -5.0f, 1 }, /* at eye */
    };
    for (int t = 0; t < 4; t++) {
        pgl_cvertex in[3];
        for (int i = 0; i < 3; i++) {
            float c[4];
            pgl_mat4_transform(c, proj, eye[t * 3 + i]);
            in[i] = vtx(c[0], c[1], c[2], c[3]);
        }
        const int n = pgl_clip_polygon(&cfg, in, 3, out);
        check_output(&cfg, out, n, "perspective");
        if (t == 1)
            CHECK(n == 0, "triangle behind the eye kept (%d)", n);
        else
            CHECK(n >= 3, "perspective case %d lost (%d)", t, n);
        for (int i = 0; i < n; i++) {
            CHECK(out[i].clip[2] >= -out[i].clip[3], "case %d: in front of near plane", t);
            /* after the divide, inside the unit cube */
            const float x = out[i].clip[0] / out[i].clip[3], y = out[i].clip[1] / out[i].clip[3];
            CHECK(fabsf(x) <= 1.000001f && fabsf(y) <= 1.000001f, "case %d: ndc %g %g", t, x, y);
        }
    }

    /* all w < 0 with x, y, z "inside" in magnitude: gone */
    pgl_cvertex neg[3] = { vtx(0, 0, 0, -1), vtx(0.5f, 0, 0, -1), vtx(0, 0.5f, 0, -2) };
    CHECK(pgl_clip_polygon(&cfg, neg, 3, out) == 0, "w < 0 triangle kept");
    /* the clip-space origin cannot be divided by its w: such a primitive is dropped */
    pgl_cvertex orig[3] = { vtx(0, 0, 0, 0), vtx(0.5f, 0, 0, 1), vtx(0, 0.5f, 0, 1) };
    CHECK(pgl_clip_outcode(&cfg, &orig[0]) == PGL_CLIP_W, "origin outcode %x",
          pgl_clip_outcode(&cfg, &orig[0]));
    CHECK(pgl_clip_polygon(&cfg, orig, 3, out) == 0, "triangle with a w = 0 vertex kept");
    /* ... also when clipping creates that point: an edge through the origin */
    pgl_cvertex through[3] = { vtx(0.5f, 0, 0, 1), vtx(-0.5f, 0, 0, -1), vtx(0, 0.5f, 0, 1) };
    const int n = pgl_clip_polygon(&cfg, through, 3, out);
    check_output(&cfg, out, n, "through origin");
    pgl_cvertex la = vtx(0.5f, 0, 0, 1), lb = vtx(-0.5f, 0, 0, -1);
    CHECK(pgl_clip_line(&cfg, &la, &lb) == 0 || (la.clip[3] > 0 && lb.clip[3] > 0),
          "line through the origin kept a w = 0 end");
}

static void test_user_planes(void)
{
    pgl_clip_config cfg = { 0 };
    pgl_cvertex out[PGL_CLIP_MAX_VERTS];

    cfg.user_enabled = 1u << 2;
    cfg.user_plane[2][0] = -1.0f;     /* inside when x <= 0.25 */
    cfg.user_plane[2][3] = 0.25f;
    pgl_cvertex in[3] = { vtx(-0.5f, -0.5f, 0, 1), vtx(0.5f, -0.5f, 0, 1), vtx(0, 0.5f, 0, 1) };
    CHECK(pgl_clip_outcode(&cfg, &in[1]) == PGL_CLIP_USER0 << 2, "user outcode %x",
          pgl_clip_outcode(&cfg, &in[1]));
    int n = pgl_clip_polygon(&cfg, in, 3, out);
    check_output(&cfg, out, n, "user");
    CHECK(n == 4, "user plane: %d vertices", n);
    /* the edge along a user plane is visible in polygon mode GL_LINE */
    int along = 0;
    for (int i = 0; i < n; i++) {
        const pgl_cvertex *a = &out[i], *b = &out[(i + 1) % n];
        if (fabsf(a->clip[0] - 0.25f) < 1e-6f && fabsf(b->clip[0] - 0.25f) < 1e-6f) {
            along++;
            CHECK(a->edge == 1, "edge along user plane has flag 0");
        }
    }
    CHECK(along == 1, "%d edges along the user plane", along);

    /* eye coordinates, not clip coordinates, decide */
    for (int i = 0; i < 3; i++)
        in[i].eye[0] = -5.0f;
    n = pgl_clip_polygon(&cfg, in, 3, out);
    CHECK(n == 3, "user plane read clip instead of eye coordinates (%d)", n);

    /* disabled planes do nothing, six planes at once keep a hexagon-ish centre */
    cfg.user_enabled = 0;
    for (int i = 0; i < 3; i++)
        in[i].eye[0] = in[i].clip[0];
    CHECK(pgl_clip_polygon(&cfg, in, 3, out) == 3, "disabled user plane clipped");
    cfg.user_enabled = 0x3f;
    for (int p = 0; p < 6; p++) {
        const double a = p * 2.0 * 3.14159265358979 / 6.0;
        cfg.user_plane[p][0] = (float)-cos(a);
        cfg.user_plane[p][1] = (float)-sin(a);
        cfg.user_plane[p][3] = 0.2f;
    }
    pgl_cvertex tri[3] = { vtx(-0.9f, -0.9f, 0, 1), vtx(0.9f, -0.9f, 0, 1), vtx(0, 0.9f, 0, 1) };
    n = pgl_clip_polygon(&cfg, tri, 3, out);
    check_output(&cfg, out, n, "six user planes");
    CHECK(n == 6, "six user planes: %d vertices", n);
}

static void test_guard_band(void)
{
    pgl_clip_config cfg = { 0 };
    pgl_cvertex out[PGL_CLIP_MAX_VERTS];

    cfg.guard_band = 4.0f;
    pgl_cvertex in[3] = { vtx(-3, -0.5f, 0, 1), vtx(3, -0.5f, 0, 1), vtx(0, 0.5f, 0, 1) };
    CHECK(pgl_clip_outcode(&cfg, &in[0]) == 0, "inside the guard band flagged");
    int n = pgl_clip_polygon(&cfg, in, 3, out);
    CHECK(n == 3 && memcmp(out, in, sizeof in) == 0, "guard band clipped x");
    in[0] = vtx(-9.0f, -0.5f, 0, 1);
    n = pgl_clip_polygon(&cfg, in, 3, out);
    check_output(&cfg, out, n, "guard");
    CHECK(n == 4, "beyond the guard band: %d vertices", n);
    /* z is exact whatever the guard band */
    pgl_cvertex z[3] = { vtx(0, 0, -3, 1), vtx(0.5f, 0, 0, 1), vtx(0, 0.5f, 0, 1) };
    n = pgl_clip_polygon(&cfg, z, 3, out);
    check_output(&cfg, out, n, "guard z");
    CHECK(n == 4, "guard band z: %d vertices", n);
    /* nonsense guard bands mean 1 */
    cfg.guard_band = NAN;
    CHECK(pgl_clip_outcode(&cfg, &in[1]) == PGL_CLIP_RIGHT, "NaN guard band");
    cfg.guard_band = INFINITY;
    CHECK(pgl_clip_outcode(&cfg, &in[1]) == PGL_CLIP_RIGHT, "infinite guard band");
}

static void test_hostile(void)
{
    const pgl_clip_config cfg = { 0 };
    pgl_cvertex out[PGL_CLIP_MAX_VERTS];
    const float bad[] = { NAN, INFINITY, -INFINITY };

    for (int b = 0; b < 3; b++)
        for (int k = 0; k < 4; k++) {
            pgl_cvertex in[3] = { vtx(-0.5f, 0, 0, 1), vtx(0.5f, 0, 0, 1), vtx(0, 0.5f, 0, 1) };
            in[1].clip[k] = bad[b];
            CHECK(pgl_clip_polygon(&cfg, in, 3, out) == 0, "non-finite coordinate %d kept", k);
            pgl_cvertex a = in[0], c = in[1];
            CHECK(pgl_clip_line(&cfg, &a, &c) == 0, "non-finite line kept");
        }
    /* non-finite eye coordinates only matter with user planes */
    pgl_clip_config ucfg = { 0 };
    pgl_cvertex in[3] = { vtx(-0.5f, 0, 0, 1), vtx(0.5f, 0, 0, 1), vtx(0, 0.5f, 0, 1) };
    in[2].eye[1] = NAN;
    CHECK(pgl_clip_polygon(&ucfg, in, 3, out) == 3, "eye NaN without user planes dropped");
    ucfg.user_enabled = 1;
    ucfg.user_plane[0][3] = 1.0f;
    CHECK(pgl_clip_polygon(&ucfg, in, 3, out) == 0, "eye NaN with user planes kept");

    /* huge but finite */
    const float huge[] = { 1e30f, -1e30f, 3e38f, -3e38f };
    for (int h = 0; h < 4; h++)
        for (int k = 0; k < 4; k++) {
            float hc[4] = { 0.5f, 0, 0, 1 };
            hc[k] = huge[h];
            pgl_cvertex t[3] = { vtx(-0.5f, 0, 0, 1), vtx(hc[0], hc[1], hc[2], hc[3]),
                                 vtx(0, 0.5f, 0, 1) };
            const int n = pgl_clip_polygon(&cfg, t, 3, out);
            check_output(&cfg, out, n, "huge");
            pgl_cvertex a = t[0], c = t[1];
            if (pgl_clip_line(&cfg, &a, &c)) {
                check_vertices(&cfg, &a, 1, "huge line a");
                check_vertices(&cfg, &c, 1, "huge line b");
            }
        }

    /* degenerate: a point, a sliver across a plane, a vertex on a plane */
    pgl_cvertex pt[3] = { vtx(0.2f, 0.2f, 0, 1), vtx(0.2f, 0.2f, 0, 1), vtx(0.2f, 0.2f, 0, 1) };
    CHECK(pgl_clip_polygon(&cfg, pt, 3, out) == 3, "point triangle");
    pgl_cvertex line[3] = { vtx(-3, 0, 0, 1), vtx(0, 0, 0, 1), vtx(3, 0, 0, 1) };
    int n = pgl_clip_polygon(&cfg, line, 3, out);
    check_output(&cfg, out, n, "sliver");
    pgl_cvertex touch[3] = { vtx(1, 0, 0, 1), vtx(2, -0.5f, 0, 1), vtx(2, 0.5f, 0, 1) };
    CHECK(pgl_clip_polygon(&cfg, touch, 3, out) == 0, "triangle touching x = w kept");
    pgl_cvertex on[3] = { vtx(1, 0, 0, 1), vtx(2, 0.5f, 0, 1), vtx(0, 0.5f, 0, 1) };
    on[0].edge = 1;
    n = pgl_clip_polygon(&cfg, on, 3, out);
    check_output(&cfg, out, n, "on plane");
    CHECK(n == 3 && out[0].edge == 0, "vertex on the plane: n %d, flag %d", n, out[0].edge);
}

static void test_lines(void)
{
    const pgl_clip_config cfg = { 0 };
    pgl_cvertex a = vtx(-0.5f, 0, 0, 1), b = vtx(0.5f, 0.5f, 0, 1);
    const pgl_cvertex a0 = a, b0 = b;

    CHECK(pgl_clip_line(&cfg, &a, &b) == 1 && !memcmp(&a, &a0, sizeof a) &&
              !memcmp(&b, &b0, sizeof b), "inside line changed");
    a = vtx(-3, 0, 0, 1);
    b = vtx(3, 1, 0, 1);
    CHECK(pgl_clip_line(&cfg, &a, &b) == 1, "crossing line dropped");
    check_vertices(&cfg, &a, 1, "line a");
    check_vertices(&cfg, &b, 1, "line b");
    CHECK(a.clip[0] == -1.0f && b.clip[0] == 1.0f && fabsf(a.clip[1] - 1.0f / 3) < 1e-6f,
          "line cut at %g %g", a.clip[0], a.clip[1]);
    a = vtx(2, 0, 0, 1);
    b = vtx(3, 1, 0, 1);
    CHECK(pgl_clip_line(&cfg, &a, &b) == 0, "outside line kept");
    a = vtx(2, 0, 0, 1);
    b = vtx(0, 2.5f, 0, 1); /* misses the square's corner: outside two planes in turn */
    CHECK(pgl_clip_line(&cfg, &a, &b) == 0, "corner-missing line kept");
    a = vtx(2, 0, 0, 1);
    b = vtx(0, 2, 0, 1);    /* touches the corner: a single point is left */
    CHECK(pgl_clip_line(&cfg, &a, &b) == 1 && a.clip[0] == 1.0f && a.clip[1] == 1.0f &&
              b.clip[0] == 1.0f && b.clip[1] == 1.0f, "corner-touching line");

    /* direction does not matter: bit-identical endpoints either way */
    for (int t = 0; t < 500; t++) {
        pgl_cvertex p = vtx((float)check_rand(-4, 4), (float)check_rand(-4, 4),
                            (float)check_rand(-4, 4), (float)check_rand(-2, 3));
        pgl_cvertex q = vtx((float)check_rand(-4, 4), (float)check_rand(-4, 4),
                            (float)check_rand(-4, 4), (float)check_rand(-2, 3));
        pgl_cvertex p1 = p, q1 = q, p2 = q, q2 = p;
        const int r1 = pgl_clip_line(&cfg, &p1, &q1), r2 = pgl_clip_line(&cfg, &p2, &q2);
        CHECK(r1 == r2, "line visibility depends on direction");
        if (r1 && r2) {
            check_vertices(&cfg, &p1, 1, "random line");
            check_vertices(&cfg, &q1, 1, "random line");
            CHECK(!memcmp(p1.clip, q2.clip, sizeof(float) * PGL_CVERTEX_FLOATS) &&
                      !memcmp(q1.clip, p2.clip, sizeof(float) * PGL_CVERTEX_FLOATS),
                  "line endpoints depend on direction");
        }
    }
}

/* Random triangles of every kind: never more than the capacity, always valid output. */
static void test_fuzz(void)
{
    pgl_clip_config cfg = { 0 };
    pgl_cvertex out[PGL_CLIP_MAX_VERTS + 1];
    int kept = 0;

    cfg.user_enabled = 0x3f;
    for (int p = 0; p < 6; p++)
        for (int k = 0; k < 4; k++)
            cfg.user_plane[p][k] = (float)check_rand(-1, 1) + (k == 3 ? 1.5f : 0.0f);
    for (int t = 0; t < 20000; t++) {
        const double range = t % 3 == 0 ? 1e6 : 4.0;
        pgl_cvertex in[4];
        for (int i = 0; i < 4; i++)
            in[i] = vtx((float)check_rand(-range, range), (float)check_rand(-range, range),
                        (float)check_rand(-range, range), (float)check_rand(-range / 2, range));
        cfg.guard_band = t % 2 ? 1.0f : 2.5f;
        cfg.user_enabled = t % 4 < 2 ? 0x3f : 0;
        memset(&out[PGL_CLIP_MAX_VERTS], 0xAB, sizeof out[0]);
        const int n = pgl_clip_polygon(&cfg, in, 3 + t % 2, out);
        check_output(&cfg, out, n, "fuzz");
        unsigned char canary[sizeof out[0]];
        memset(canary, 0xAB, sizeof canary);
        CHECK(!memcmp(&out[PGL_CLIP_MAX_VERTS], canary, sizeof canary), "wrote past capacity");
        kept += n > 0;
    }
    CHECK(kept > 1000, "fuzz kept only %d triangles: test too weak", kept);
}

/* The outcode as GL 1.1 section 2.11 states it, one plane at a time: inside when the
 * distance (in double, as the clipper computes it) is >= 0. pgl_clip_outcode is an
 * unrolled fast path of this; the two must agree on every bit, or triangles would be
 * accepted whole that the clipper would cut. */
static unsigned reference_outcode(const pgl_clip_config *cfg, const pgl_cvertex *v)
{
    const double g = cfg->guard_band > 1.0f && cfg->guard_band <= 1e30f ? cfg->guard_band
                                                                          : 1.0;
    const double x = v->clip[0], y = v->clip[1], z = v->clip[2], w = v->clip[3];
    const double d[6] = {g * w - x, g * w + x, g * w - y, g * w + y, w - z, w + z};
    unsigned code = 0;
    for (int p = 0; p < 6; p++)
        if (!(d[p] >= 0.0))
            code |= 1u << p;
    for (int p = 0; p < PGL_CLIP_MAX_USER_PLANES; p++) {
        if (!(cfg->user_enabled >> p & 1u))
            continue;
        const float *a = cfg->user_plane[p];
        double du = 0.0;
        for (int k = 0; k < 4; k++)
            du += (double)a[k] * v->eye[k];
        if (!(du >= 0.0))
            code |= PGL_CLIP_USER0 << p;
    }
    if (!(v->clip[3] > 0.0f))
        code |= PGL_CLIP_W;
    return code;
}

/* Random, boundary and hostile vertices under every kind of guard band and plane set. */
static void test_outcode_fast_path(void)
{
    const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 2.5f, -2.5f, 1e-30f, 1e30f,
                             INFINITY, -INFINITY, NAN};
    const float bands[] = {0.0f, 1.0f, 2.5f, 0.5f, 1e31f, INFINITY, NAN};
    const int nspecial = (int)(sizeof special / sizeof special[0]);
    pgl_clip_config cfg = { 0 };
    for (int p = 0; p < 6; p++)
        for (int k = 0; k < 4; k++)
            cfg.user_plane[p][k] = (float)check_rand(-1, 1);
    int mismatches = 0, clipped = 0;
    for (int t = 0; t < 60000; t++) {
        float c[4];
        for (int i = 0; i < 4; i++)
            c[i] = t % 5 == 0 ? special[(t / 5 + 3 * i) % nspecial]
                              : (float)check_rand(-3.0, 3.0);
        if (t % 7 == 1) /* exactly on a plane */
            c[t % 3] = t % 2 ? c[3] : -c[3];
        pgl_cvertex v = vtx(c[0], c[1], c[2], c[3]);
        cfg.guard_band = bands[t % (int)(sizeof bands / sizeof bands[0])];
        cfg.user_enabled = t % 3 == 0 ? 0u : (unsigned)(t % 64);
        const unsigned want = reference_outcode(&cfg, &v), got = pgl_clip_outcode(&cfg, &v);
        if (want != got && mismatches++ < 10)
            CHECK(want == got, "outcode of (%g %g %g %g), band %g, planes %x: %x, want %x",
                  c[0], c[1], c[2], c[3], cfg.guard_band, cfg.user_enabled, got, want);
        clipped += want != 0;
    }
    CHECK(mismatches == 0, "%d outcode mismatches", mismatches);
    CHECK(clipped > 1000 && clipped < 59000, "%d of 60000 outside: test too weak", clipped);
}

static int cmp_vertex(const void *a, const void *b)
{
    return memcmp(((const pgl_cvertex *)a)->clip, ((const pgl_cvertex *)b)->clip,
                  sizeof(float) * PGL_CVERTEX_FLOATS);
}

/* Collect the output vertices lying on edge A-C: those with alpha exactly 0, since A and
 * C carry alpha 0 and the other vertices alpha 1. */
static int on_edge(const pgl_cvertex *out, int n, pgl_cvertex *found)
{
    int m = 0;
    for (int i = 0; i < n; i++)
        if (out[i].attr[3] == 0.0f)
            found[m++] = out[i];
    qsort(found, (size_t)m, sizeof found[0], cmp_vertex);
    return m;
}

/* A perspective view of a wavy terrain that crosses every plane; each pair of triangles
 * sharing an edge must cut that edge at bit-identical points. */
static void test_shared_edges(void)
{
    pgl_clip_config cfg = { 0 };
    float proj[16], view[16], mvp[16];
    enum { N = 24 };
    static float grid[N + 1][N + 1][4];
    int pairs = 0, cut_pairs = 0;

    cfg.user_enabled = 1;
    cfg.user_plane[0][0] = 0.3f;
    cfg.user_plane[0][1] = 1.0f;
    cfg.user_plane[0][3] = 2.0f;
    pgl_mat4_frustum(proj, -0.5f, 0.5f, -0.4f, 0.4f, 1.0f, 30.0f);
    pgl_mat4_identity(view);
    pgl_mat4_rotate(view, 20.0f, 1, 0, 0);
    pgl_mat4_translate(view, 0, -2.0f, -6.0f);
    pgl_mat4_multiply(mvp, proj, view);
    for (int i = 0; i <= N; i++)
        for (int j = 0; j <= N; j++) {
            const float obj[4] = { (i - N / 2) * 1.5f, (float)check_rand(-1, 1),
                                   (j - N / 2) * 1.5f, 1 };
            pgl_mat4_transform(grid[i][j], mvp, obj);
        }

    for (int g = 0; g < 2; g++) {
        cfg.guard_band = g ? 1.0f : 3.0f;
        for (int i = 0; i < N; i++)
            for (int j = 0; j < N; j++) {
                /* quad (i,j) (i+1,j) (i+1,j+1) (i,j+1), diagonal from (i,j) to (i+1,j+1)
                 * shared by triangles A B C and A C D, walked in opposite directions */
                const float *A = grid[i][j], *B = grid[i + 1][j], *C = grid[i + 1][j + 1],
                            *D = grid[i][j + 1];
                pgl_cvertex t1[3] = { vtx(A[0], A[1], A[2], A[3]), vtx(B[0], B[1], B[2], B[3]),
                                      vtx(C[0], C[1], C[2], C[3]) };
                pgl_cvertex t2[3] = { vtx(A[0], A[1], A[2], A[3]), vtx(C[0], C[1], C[2], C[3]),
                                      vtx(D[0], D[1], D[2], D[3]) };
                /* eye coordinates for the user plane: use clip ones, same for both */
                t1[0].attr[3] = t1[2].attr[3] = t2[0].attr[3] = t2[1].attr[3] = 0.0f;
                pgl_cvertex o1[PGL_CLIP_MAX_VERTS], o2[PGL_CLIP_MAX_VERTS];
                pgl_cvertex e1[PGL_CLIP_MAX_VERTS], e2[PGL_CLIP_MAX_VERTS];
                const int n1 = pgl_clip_polygon(&cfg, t1, 3, o1);
                const int n2 = pgl_clip_polygon(&cfg, t2, 3, o2);
                check_output(&cfg, o1, n1, "terrain");
                check_output(&cfg, o2, n2, "terrain");
                const int m1 = on_edge(o1, n1, e1), m2 = on_edge(o2, n2, e2);
                pairs++;
                /* one side may lose the edge entirely when its area is clipped away
                 * and the edge only touches the volume; otherwise they must agree */
                if (m1 && m2) {
                    CHECK(m1 == m2, "shared edge (%d,%d): %d vs %d points", i, j, m1, m2);
                    if (m1 == m2)
                        for (int k = 0; k < m1; k++)
                            CHECK(!cmp_vertex(&e1[k], &e2[k]),
                                  "shared edge (%d,%d): point %d differs", i, j, k);
                    if (n1 != 3 || n2 != 3)
                        cut_pairs++;
                }
            }
    }
    CHECK(cut_pairs > 50, "only %d of %d pairs were clipped: test too weak", cut_pairs, pairs);
}

int main(void)
{
    test_trivial();
    test_each_plane();
    test_perspective();
    test_user_planes();
    test_guard_band();
    test_hostile();
    test_lines();
    test_fuzz();
    test_outcode_fast_path();
    test_shared_edges();
    return check_result("test_clip");
}
