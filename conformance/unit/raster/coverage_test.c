/* Coverage invariants of src/raster, no Mesa needed.
 *
 * 1. A mesh of triangles sharing edges (a jittered grid, random windings, vertices on
 *    fine and on coarse lattices so that many centres fall exactly on edges) covers
 *    every pixel centre inside its rectangular outline exactly once and nothing outside,
 *    under random clip rectangles, also far from the origin.
 * 2. A fan of triangles around a vertex on a pixel centre covers its inside once.
 * 3. Spans come in increasing y, lie inside the clip rectangle and have n >= 1; their
 *    colour steps reproduce the vertex colours of a constant-colour triangle.
 * 4. A point of integer size w far from the clip edges covers w x w pixels.
 * Exit status 1 on any violation, with the first few printed. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raster/raster.h"

#define S 96
static unsigned char count[S * S];
static int ox, oy;                 /* window position of count[0] */
static int errors;
static pgl_raster_params par;
static int last_y;

static void fail(const char *what, int a, int b)
{
    if (errors++ < 10)
        printf("FAIL: %s (%d, %d)\n", what, a, b);
}

static void sink(void *user, const pgl_span *s)
{
    (void)user;
    if (s->n < 1 || s->x < par.clip_x0 || s->x + s->n > par.clip_x1 || s->y < par.clip_y0
        || s->y >= par.clip_y1) {
        fail("span outside the clip rectangle or empty", s->x, s->y);
        return;
    }
    if (s->y <= last_y)
        fail("spans not in increasing y", s->y, last_y);
    last_y = s->y;
    for (int i = 0; i < s->n; i++) {
        int x = s->x + i - ox, y = s->y - oy;
        if (x < 0 || y < 0 || x >= S || y >= S) {
            fail("span outside the test area", x, y);
            continue;
        }
        count[y * S + x]++;
    }
}

static uint32_t rng = 2024u;
static uint32_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}
static float frand(float lo, float hi, int grid)
{
    float t = (float)(rnd() % 1000000u) / 1000000.0f;
    return floorf((lo + t * (hi - lo)) * (float)grid) / (float)grid;
}

static pgl_wvertex V(float x, float y)
{
    pgl_wvertex v;
    memset(&v, 0, sizeof v);
    v.x = x;
    v.y = y;
    v.inv_w = 1.0f;
    v.c[0] = 0.25f;
    v.c[1] = 0.5f;
    v.c[2] = 0.75f;
    v.c[3] = 1.0f;
    return v;
}

static void tri(pgl_wvertex a, pgl_wvertex b, pgl_wvertex c)
{
    last_y = INT32_MIN;
    if (rnd() & 1)
        pgl_raster_triangle(&par, &a, &b, &c, sink, NULL);
    else
        pgl_raster_triangle(&par, &a, &c, &b, sink, NULL);
}

static void random_clip(void)
{
    par.clip_x0 = ox + (int)(rnd() % 20u);
    par.clip_y0 = oy + (int)(rnd() % 20u);
    par.clip_x1 = ox + S - (int)(rnd() % 20u);
    par.clip_y1 = oy + S - (int)(rnd() % 20u);
}

static int in_clip(int x, int y)
{
    return x >= par.clip_x0 && x < par.clip_x1 && y >= par.clip_y0 && y < par.clip_y1;
}

/* Mesh over [x0, x1] x [y0, y1] in window coordinates: the border stays straight, and
 * the jitter (at most 2 on cells of at least 9) cannot fold a quad, so the triangles
 * tile the rectangle. */
static void mesh(int grid)
{
    enum { G = 10 };
    float x0 = (float)ox + frand(2, 6, grid), y0 = (float)oy + frand(2, 6, grid);
    float x1 = (float)ox + S - frand(2, 6, grid), y1 = (float)oy + S - frand(2, 6, grid);
    float gx[G][G], gy[G][G];
    for (int j = 0; j < G; j++)
        for (int i = 0; i < G; i++) {
            float jx = (i > 0 && i < G - 1) ? frand(-2, 2, grid) : 0.0f;
            float jy = (j > 0 && j < G - 1) ? frand(-2, 2, grid) : 0.0f;
            gx[j][i] = i == 0 ? x0 : i == G - 1 ? x1 : x0 + (x1 - x0) * i / (G - 1) + jx;
            gy[j][i] = j == 0 ? y0 : j == G - 1 ? y1 : y0 + (y1 - y0) * j / (G - 1) + jy;
            /* keep border vertices on the border line */
            if (i == 0 || i == G - 1)
                gy[j][i] = j == 0 ? y0 : j == G - 1 ? y1 : floorf(gy[j][i] * grid) / grid;
            if (j == 0 || j == G - 1)
                gx[j][i] = i == 0 ? x0 : i == G - 1 ? x1 : floorf(gx[j][i] * grid) / grid;
        }
    memset(count, 0, sizeof count);
    random_clip();
    for (int j = 0; j + 1 < G; j++)
        for (int i = 0; i + 1 < G; i++) {
            pgl_wvertex a = V(gx[j][i], gy[j][i]), b = V(gx[j][i + 1], gy[j][i + 1]);
            pgl_wvertex c = V(gx[j + 1][i + 1], gy[j + 1][i + 1]), d = V(gx[j + 1][i], gy[j + 1][i]);
            /* alternate diagonals so that both kinds of shared diagonal occur */
            if ((i + j) & 1) {
                tri(a, b, c);
                tri(a, c, d);
            } else {
                tri(a, b, d);
                tri(b, c, d);
            }
        }
    /* Expected: centres inside the half-open rectangle, left and bottom included. Where
     * the border is not on the 1/256 lattice the rasterizer sees the snapped border, so
     * compare against the snapped values. */
    float sx0 = rintf((x0 - 0.5f) * 256) / 256 + 0.5f, sx1 = rintf((x1 - 0.5f) * 256) / 256 + 0.5f;
    float sy0 = rintf((y0 - 0.5f) * 256) / 256 + 0.5f, sy1 = rintf((y1 - 0.5f) * 256) / 256 + 0.5f;
    for (int y = 0; y < S; y++)
        for (int x = 0; x < S; x++) {
            float cx = (float)(ox + x) + 0.5f, cy = (float)(oy + y) + 0.5f;
            int inside = cx >= sx0 && cx < sx1 && cy >= sy0 && cy < sy1 && in_clip(ox + x, oy + y);
            if (count[y * S + x] != inside && getenv("COVDEBUG"))
                printf("  count %d inside %d grid %d  border %.9g %.9g %.9g %.9g\n",
                       count[y * S + x], inside, grid, (double)sx0, (double)sx1, (double)sy0,
                       (double)sy1);
            if (count[y * S + x] != inside)
                fail(inside ? "mesh pixel covered other than once" : "pixel outside mesh covered",
                     ox + x, oy + y);
        }
}

static void fan(void)
{
    memset(count, 0, sizeof count);
    par.clip_x0 = ox;
    par.clip_y0 = oy;
    par.clip_x1 = ox + S;
    par.clip_y1 = oy + S;
    float cx = (float)ox + 48.5f, cy = (float)oy + 48.5f;
    enum { N = 23 };
    float px[N], py[N];
    for (int i = 0; i < N; i++) {
        float a = 6.2831853f * (float)i / N;
        px[i] = floorf((cx + 40 * cosf(a)) * 4) / 4;
        py[i] = floorf((cy + 40 * sinf(a)) * 4) / 4;
    }
    for (int i = 0; i < N; i++)
        tri(V(cx, cy), V(px[i], py[i]), V(px[(i + 1) % N], py[(i + 1) % N]));
    /* Inside the fan's polygon every pixel once: check a disc well inside, and that
     * nothing is covered twice anywhere. */
    for (int y = 0; y < S; y++)
        for (int x = 0; x < S; x++) {
            float dx = (float)(ox + x) + 0.5f - cx, dy = (float)(oy + y) + 0.5f - cy;
            int c = count[y * S + x];
            if (c > 1 || (dx * dx + dy * dy < 30.0f * 30.0f && c != 1))
                fail("fan pixel covered other than once", ox + x, oy + y);
        }
}

static pgl_span first_span;
static int got_span;
static void grab(void *user, const pgl_span *s)
{
    (void)user;
    if (!got_span)
        first_span = *s;
    got_span = 1;
}

static void colour_check(void)
{
    par.clip_x0 = par.clip_y0 = 0;
    par.clip_x1 = par.clip_y1 = 1000;
    pgl_wvertex a = V(10.2f, 10.7f), b = V(80.3f, 20.1f), c = V(30.9f, 90.6f);
    got_span = 0;
    pgl_raster_triangle(&par, &a, &b, &c, grab, NULL);
    if (!got_span)
        fail("triangle produced no span", 0, 0);
    for (int k = 0; k < 4; k++)
        if (fabsf(first_span.c[k] - a.c[k]) > 1e-5f || fabsf(first_span.dc[k]) > 1e-5f)
            fail("constant colour not reproduced", k, 0);
}

static void points(void)
{
    par.clip_x0 = ox;
    par.clip_y0 = oy;
    par.clip_x1 = ox + S;
    par.clip_y1 = oy + S;
    for (int w = 1; w <= 8; w++)
        for (int r = 0; r < 20; r++) {
            memset(count, 0, sizeof count);
            par.point_size = (float)w;
            pgl_wvertex v = V((float)ox + frand(20, 70, 1024), (float)oy + frand(20, 70, 1024));
            last_y = INT32_MIN;
            pgl_raster_point(&par, &v, sink, NULL);
            int total = 0;
            for (int i = 0; i < S * S; i++)
                total += count[i];
            if (total != w * w)
                fail("point of size w does not cover w * w pixels", w, total);
        }
}

int main(void)
{
    const int origins[][2] = {{0, 0}, {37, 11}, {-50, -60}, {10000, 7000}};
    for (unsigned o = 0; o < sizeof origins / sizeof origins[0]; o++) {
        ox = origins[o][0];
        oy = origins[o][1];
        const int grids[] = {1, 2, 4, 256, 1024};
        for (unsigned g = 0; g < sizeof grids / sizeof grids[0]; g++)
            for (int r = 0; r < 20; r++)
                mesh(grids[g]);
        fan();
        points();
    }
    colour_check();
    printf("%s: %d errors\n", errors ? "FAIL" : "ok", errors);
    return errors ? 1 : 0;
}
