/* Rasterization against Mesa: PGL's src/raster versus OSMesa (llvmpipe), pixel by pixel.
 *
 * Each case is a list of window-space primitives. Mesa draws them through an orthographic
 * projection glOrtho(0, W, 0, H, -1, 1) with identity modelview, so object coordinates
 * are window coordinates (the mapping is exact in float for the power-of-two size and
 * the 1/1024-grid coordinates used here). PGL's rasterizer draws the same primitives
 * into a plain RGBA8 buffer through a small span walker that converts colour as Mesa
 * does, round-to-nearest-even of clamp(c) * 255 (measured: ties of k + 0.5 go to even).
 *
 * Coverage must agree exactly. Colour may differ by one unit: GL 1.1 section 3.5.1 and
 * 3.4.1 define interpolated colour by barycentric / along-the-line formulas but leave
 * the arithmetic precision to the implementation (section 2.1.1, "Floating-Point
 * Computation"), and llvmpipe evaluates its planes in a different order (and in its own
 * y-down space), so a value that lands within float error of k + 0.5 may round either
 * way. Anything beyond one unit is a real difference and fails.
 *
 * This program must not link libpgl (its gl* entry points would clash with libOSMesa),
 * so CMake compiles the src/raster sources into it directly. Run with -v for per-case lines,
 * with -d to print maps of the first mismatching case. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raster/raster.h"

#define W 64
#define H 64
#define MAXP 8192

enum { TRI, LINE, POINT };

typedef struct prim {
    int kind;
    float size;          /* line width or point size */
    pgl_wvertex v[3];
} prim;

static prim prims[MAXP];
static int nprims;
static int flat_mode, persp_mode;
static unsigned char mesa_buf[W * H * 4], pgl_buf[W * H * 4];
static int verbose, dump;

/* Small deterministic generator, so that failures reproduce. */
static uint32_t rng = 12345u;
static uint32_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}
static float frand(float lo, float hi, int grid)  /* on a 1/grid lattice */
{
    float t = (float)(rnd() % 1000000u) / 1000000.0f;
    float v = lo + t * (hi - lo);
    return floorf(v * (float)grid) / (float)grid;
}

static pgl_wvertex vtx(float x, float y)
{
    pgl_wvertex v = {0};
    v.x = x;
    v.y = y;
    v.z = 0.5f;
    v.inv_w = 1.0f;
    for (int i = 0; i < 3; i++)
        v.c[i] = (float)(rnd() % 256u) / 255.0f;
    v.c[3] = 1.0f;
    return v;
}

static void add(int kind, float size, pgl_wvertex a, pgl_wvertex b, pgl_wvertex c)
{
    if (nprims == MAXP)
        return;
    prim *p = &prims[nprims++];
    p->kind = kind;
    p->size = size;
    p->v[0] = a;
    p->v[1] = b;
    p->v[2] = c;
}
static void tri(float x0, float y0, float x1, float y1, float x2, float y2)
{
    add(TRI, 1.0f, vtx(x0, y0), vtx(x1, y1), vtx(x2, y2));
}
static void line(float w, float x0, float y0, float x1, float y1)
{
    pgl_wvertex z = vtx(0, 0);
    add(LINE, w, vtx(x0, y0), vtx(x1, y1), z);
}
static void point(float s, float x, float y)
{
    pgl_wvertex z = vtx(0, 0);
    add(POINT, s, vtx(x, y), z, z);
}

/* -i: every primitive gets its index as its colour, to name the one that owns a pixel. */
static int id_mode;
static void apply_ids(void)
{
    for (int i = 0; i < nprims; i++)
        for (int k = 0; k < 3; k++) {
            prims[i].v[k].c[0] = (float)(i & 255) / 255.0f;
            prims[i].v[k].c[1] = (float)((i >> 8) & 255) / 255.0f;
            prims[i].v[k].c[2] = 0.0f;
        }
}

static void draw_mesa(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(flat_mode ? GL_FLAT : GL_SMOOTH);
    for (int i = 0; i < nprims; i++) {
        const prim *p = &prims[i];
        int nv = p->kind == TRI ? 3 : p->kind == LINE ? 2 : 1;
        if (p->kind == LINE)
            glLineWidth(p->size);
        if (p->kind == POINT)
            glPointSize(p->size);
        glBegin(p->kind == TRI ? GL_TRIANGLES : p->kind == LINE ? GL_LINES : GL_POINTS);
        for (int k = 0; k < nv; k++) {
            glColor4fv(p->v[k].c);
            /* (x w, y w, 0, w) lands on the same window position; with w a power of two
             * the mapping stays exact, and colour becomes perspective-correct. */
            float w = 1.0f / p->v[k].inv_w;
            glVertex4f(p->v[k].x * w, p->v[k].y * w, 0.0f, w);
        }
        glEnd();
    }
    glFinish();
}

static int to8(float c)
{
    c = c < 0.0f ? 0.0f : c > 1.0f ? 1.0f : c;
    return (int)lrintf(c * 255.0f);
}

/* The test's own span walker: writes the span's colour at each pixel. */
static long spans_seen, span_errors;
static void sink(void *user, const pgl_span *s)
{
    (void)user;
    spans_seen++;
    if (s->n < 1 || s->y < 0 || s->y >= H || s->x < 0 || s->x + s->n > W) {
        span_errors++;
        return;
    }
    for (int i = 0; i < s->n; i++) {
        unsigned char *px = &pgl_buf[(s->y * W + s->x + i) * 4];
        for (int k = 0; k < 4; k++) {
            float c = s->c[k] + (float)i * s->dc[k];
            if (s->flags & PGL_SPAN_PERSPECTIVE)
                c /= s->q + (float)i * s->dq;
            px[k] = (unsigned char)to8(c);
        }
    }
}

static void draw_pgl(void)
{
    memset(pgl_buf, 0, sizeof pgl_buf);
    pgl_raster_params par;
    memset(&par, 0, sizeof par);
    par.clip_x0 = 0;
    par.clip_y0 = 0;
    par.clip_x1 = W;
    par.clip_y1 = H;
    par.flags = flat_mode ? PGL_SPAN_FLAT : persp_mode ? PGL_SPAN_PERSPECTIVE : 0;
    for (int i = 0; i < nprims; i++) {
        const prim *p = &prims[i];
        par.order = (uint32_t)i;
        par.line_width = p->size;
        par.point_size = p->size;
        /* GL's provoking vertex is the last one of the primitive. */
        int last = p->kind == TRI ? 2 : p->kind == LINE ? 1 : 0;
        memcpy(par.flat_color, p->v[last].c, sizeof par.flat_color);
        if (p->kind == TRI)
            pgl_raster_triangle(&par, &p->v[0], &p->v[1], &p->v[2], sink, NULL);
        else if (p->kind == LINE)
            pgl_raster_line(&par, &p->v[0], &p->v[1], sink, NULL);
        else
            pgl_raster_point(&par, &p->v[0], sink, NULL);
    }
}

static void print_maps(void)
{
    printf("   mesa%*s pgl\n", W - 4, "");
    for (int y = H - 1; y >= 0; y--) {
        printf("%2d ", y);
        for (int x = 0; x < W; x++)
            putchar(mesa_buf[(y * W + x) * 4 + 3] ? '#' : '.');
        putchar(' ');
        for (int x = 0; x < W; x++) {
            int m = mesa_buf[(y * W + x) * 4 + 3] != 0, g = pgl_buf[(y * W + x) * 4 + 3] != 0;
            putchar(m == g ? (g ? '#' : '.') : (g ? '+' : '-'));
        }
        putchar('\n');
    }
}

/* Mesa clips primitives that leave the window in clip space (new vertices, rounded),
 * which PGL does in its geometry stage, not here: where clipped primitives overlap or
 * share an edge, which one owns a pixel near the clipped edges may then differ, so such
 * cases check the union of coverage only. */
static int coverage_only;
static int cases, failed;
static long total_px, cov_bad, col_bad, hist[4];

static void run(const char *name)
{
    if (id_mode)
        apply_ids();
    draw_mesa();
    draw_pgl();
    long cov = 0, col = 0, px = 0;
    int maxd = 0;
    for (int i = 0; i < W * H; i++) {
        int m = mesa_buf[i * 4 + 3] != 0, g = pgl_buf[i * 4 + 3] != 0;
        if (m != g) {
            if (dump && cov < 8) {
                printf("  coverage (%d, %d): mesa %d pgl %d\n", i % W, i / W, m, g);
                for (int k = 0; k < nprims; k++) {
                    const prim *p = &prims[k];
                    float x = (float)(i % W) + 0.5f, y = (float)(i / W) + 0.5f, r = 4.0f;
                    float x0 = fminf(p->v[0].x, p->v[1].x), x1 = fmaxf(p->v[0].x, p->v[1].x);
                    float y0 = fminf(p->v[0].y, p->v[1].y), y1 = fmaxf(p->v[0].y, p->v[1].y);
                    if (p->kind != TRI && x > x0 - r && x < x1 + r && y > y0 - r && y < y1 + r)
                        printf("    near: kind %d size %.9g (%.9g, %.9g) (%.9g, %.9g)\n", p->kind,
                               (double)p->size, (double)p->v[0].x, (double)p->v[0].y,
                               (double)p->v[1].x, (double)p->v[1].y);
                }
            }
            cov++;
            continue;
        }
        if (!m || coverage_only)
            continue;
        px++;
        int d = 0;
        for (int k = 0; k < 3; k++) {
            int e = abs(mesa_buf[i * 4 + k] - pgl_buf[i * 4 + k]);
            if (e > d)
                d = e;
        }
        hist[d > 3 ? 3 : d]++;
        if (d > maxd)
            maxd = d;
        if (d > 1) {
            if (dump && col < 8) {
                printf("  pixel (%d, %d): mesa %d %d %d, pgl %d %d %d\n", i % W, i / W,
                       mesa_buf[i * 4], mesa_buf[i * 4 + 1], mesa_buf[i * 4 + 2],
                       pgl_buf[i * 4], pgl_buf[i * 4 + 1], pgl_buf[i * 4 + 2]);
                if (id_mode) {
                    int ids[2] = {mesa_buf[i * 4] + 256 * mesa_buf[i * 4 + 1],
                                  pgl_buf[i * 4] + 256 * pgl_buf[i * 4 + 1]};
                    for (int k = 0; k < 2; k++) {
                        const prim *p = &prims[ids[k]];
                        printf("    %s owner %d: (%.9g, %.9g) (%.9g, %.9g) (%.9g, %.9g)\n",
                               k ? "pgl" : "mesa", ids[k], (double)p->v[0].x,
                               (double)p->v[0].y, (double)p->v[1].x, (double)p->v[1].y,
                               (double)p->v[2].x, (double)p->v[2].y);
                    }
                }
            }
            col++;
        }
    }
    cases++;
    total_px += px;
    cov_bad += cov;
    col_bad += col;
    int bad = cov || col;
    if (bad)
        failed++;
    if (verbose || bad)
        printf("%-28s %5ld px  coverage mismatches %4ld  max colour diff %3d%s\n", name, px,
               cov, maxd, bad ? "  FAIL" : "");
    if (bad && dump == 1) {
        if (getenv("MAPS"))
            print_maps();
        for (int i = 0; i < nprims && getenv("PRIMS"); i++)
            printf("  prim %d kind %d size %.9g: (%.9g, %.9g) (%.9g, %.9g)\n", i, prims[i].kind,
                   (double)prims[i].size, (double)prims[i].v[0].x, (double)prims[i].v[0].y,
                   (double)prims[i].v[1].x, (double)prims[i].v[1].y);
    }
    nprims = 0;
    coverage_only = 0;
}

/* ---- the cases ---- */

static void triangle_cases(void)
{
    char name[64];
    /* Vertices on pixel centres, edges through centres in every direction. */
    tri(2.5f, 2.5f, 40.5f, 2.5f, 2.5f, 40.5f);
    tri(40.5f, 2.5f, 40.5f, 40.5f, 2.5f, 40.5f);
    run("centres: split square");
    tri(10.5f, 10.5f, 30.5f, 10.5f, 20.5f, 30.5f);
    tri(10.5f, 10.5f, 20.5f, 30.5f, 0.5f, 30.5f);
    tri(20.5f, 30.5f, 30.5f, 10.5f, 40.5f, 30.5f);
    run("centres: fan of three");
    /* Pixel-corner vertices: edges along pixel boundaries. */
    tri(4, 4, 20, 4, 4, 20);
    tri(20, 4, 20, 20, 4, 20);
    run("corners: split square");
    /* Slopes of 1/2, 2, -1, through centres, both windings. */
    tri(0.5f, 0.5f, 60.5f, 30.5f, 0.5f, 60.5f);
    tri(60.5f, 30.5f, 0.5f, 0.5f, 60.5f, 0.5f);
    run("centres: slope 1/2 CW/CCW");
    tri(5.5f, 5.5f, 25.5f, 45.5f, 5.5f, 45.5f);
    tri(5.5f, 5.5f, 25.5f, 5.5f, 25.5f, 45.5f);
    run("centres: slope 2");
    /* Sub-pixel slivers and tiny triangles. */
    for (int i = 0; i < 200; i++) {
        float x = frand(1, 62, 1024), y = frand(1, 62, 1024);
        tri(x, y, x + frand(-1, 1, 1024), y + frand(-1, 1, 1024), x + frand(-1, 1, 1024),
            y + frand(-1, 1, 1024));
    }
    run("tiny random");
    for (int i = 0; i < 60; i++) {
        float x = frand(0, 64, 1024), y = frand(0, 64, 1024);
        float dx = frand(-30, 30, 1024), dy = frand(-30, 30, 1024);
        float e = frand(-0.3f, 0.3f, 1024);
        tri(x, y, x + dx, y + dy, x + dx * 0.5f + e, y + dy * 0.5f - e);
    }
    run("slivers");
    /* Random triangles on a coarse lattice: many exact edge hits. */
    for (int r = 0; r < 20; r++) {
        for (int i = 0; i < 10; i++)
            tri(frand(0, 64, 2) + 0.5f, frand(0, 64, 2) + 0.5f, frand(0, 64, 2) + 0.5f,
                frand(0, 64, 2) + 0.5f, frand(0, 64, 2) + 0.5f, frand(0, 64, 2) + 0.5f);
        snprintf(name, sizeof name, "half-lattice random %d", r);
        run(name);
    }
    for (int r = 0; r < 20; r++) {
        for (int i = 0; i < 10; i++)
            tri(frand(0, 64, 1024), frand(0, 64, 1024), frand(0, 64, 1024),
                frand(0, 64, 1024), frand(0, 64, 1024), frand(0, 64, 1024));
        snprintf(name, sizeof name, "fine random %d", r);
        run(name);
    }
    /* Rounding ties of the snap: coordinates at odd multiples of 1/512. */
    for (int i = 0; i < 100; i++)
        tri(frand(0, 64, 512), frand(0, 64, 512), frand(0, 64, 512), frand(0, 64, 512),
            frand(0, 64, 512), frand(0, 64, 512));
    run("snap ties 1/512");
    /* Huge triangles, mostly off-screen. */
    tri(-3000.25f, -2000.5f, 5000.75f, 31.5f, 20.5f, 4000.125f);
    run("huge");
    tri(-500.0f, 10.5f, 600.0f, 12.5f, 30.3f, 700.0f);
    tri(-500.0f, 10.5f, 30.3f, -700.0f, 600.0f, 12.5f);
    coverage_only = 1;
    run("huge pair shared edge");
    /* Shared-edge meshes: a jittered grid. */
    for (int m = 0; m < 4; m++) {
        enum { G = 9 };
        float gx[G][G], gy[G][G];
        int grid = m == 0 ? 2 : m == 1 ? 4 : 1024;
        for (int j = 0; j < G; j++)
            for (int i = 0; i < G; i++) {
                gx[j][i] = i * 7.0f + (i > 0 && i < G - 1 ? frand(-3, 3, grid) : 0) + 3.5f;
                gy[j][i] = j * 7.0f + (j > 0 && j < G - 1 ? frand(-3, 3, grid) : 0) + 3.5f;
            }
        for (int j = 0; j + 1 < G; j++)
            for (int i = 0; i + 1 < G; i++) {
                tri(gx[j][i], gy[j][i], gx[j][i + 1], gy[j][i + 1], gx[j + 1][i + 1],
                    gy[j + 1][i + 1]);
                tri(gx[j][i], gy[j][i], gx[j + 1][i + 1], gy[j + 1][i + 1], gx[j + 1][i],
                    gy[j + 1][i]);
            }
        snprintf(name, sizeof name, "mesh grid=1/%d", grid);
        run(name);
    }
    /* A fan around a centre vertex sitting on a pixel centre. */
    for (int i = 0; i < 16; i++) {
        float a0 = (float)i / 16 * 6.2831853f, a1 = (float)(i + 1) / 16 * 6.2831853f;
        tri(32.5f, 32.5f, 32.5f + 25 * cosf(a0), 32.5f + 25 * sinf(a0),
            32.5f + 25 * cosf(a1), 32.5f + 25 * sinf(a1));
    }
    run("fan on centre");
}

static void line_cases(void)
{
    char name[64];
    for (int w = 1; w <= 5; w++) {
        /* Every octant from a centre, a corner and fractional start points. */
        const float starts[4][2] = {{32.5f, 32.5f}, {32, 32}, {32.3f, 31.8f}, {31.5f, 32}};
        for (int s = 0; s < 4; s++) {
            for (int k = 0; k < 16; k++) {
                float a = (float)k / 16 * 6.2831853f + 0.05f;
                float x0 = starts[s][0], y0 = starts[s][1];
                line((float)w, x0 + 3 * cosf(a), y0 + 3 * sinf(a), x0 + 28 * cosf(a),
                     y0 + 28 * sinf(a));
            }
            snprintf(name, sizeof name, "line octants w=%d start %d", w, s);
            run(name);
        }
        /* Axis-aligned and diagonal, on centres and on corners, both directions. */
        line((float)w, 2.5f, 10.5f, 60.5f, 10.5f);
        line((float)w, 60.5f, 20.5f, 2.5f, 20.5f);
        line((float)w, 10.5f, 30.5f, 10.5f, 62.5f);
        line((float)w, 20.5f, 62.5f, 20.5f, 30.5f);
        line((float)w, 30, 30, 60, 60);
        line((float)w, 60, 30, 30, 60);
        line((float)w, 30.5f, 5.5f, 50.5f, 25.5f);
        line((float)w, 5, 5, 25, 5);
        line((float)w, 5, 8, 5, 28);
        snprintf(name, sizeof name, "line axes/diagonals w=%d", w);
        run(name);
        /* Random, some on the half-pixel lattice, some fine. */
        for (int i = 0; i < 30; i++)
            line((float)w, frand(0, 64, 2), frand(0, 64, 2), frand(0, 64, 2), frand(0, 64, 2));
        snprintf(name, sizeof name, "line half-lattice w=%d", w);
        run(name);
        for (int i = 0; i < 30; i++)
            line((float)w, frand(0, 64, 1024), frand(0, 64, 1024), frand(0, 64, 1024),
                 frand(0, 64, 1024));
        snprintf(name, sizeof name, "line fine w=%d", w);
        run(name);
        for (int i = 0; i < 60; i++) {
            float x = frand(2, 62, 256), y = frand(2, 62, 256);
            line((float)w, x, y, x + frand(-2, 2, 256), y + frand(-2, 2, 256));
        }
        snprintf(name, sizeof name, "line short w=%d", w);
        run(name);
    }
    /* Fractional widths: llvmpipe rounds to nearest, halves to even. */
    const float fw[] = {0.3f, 1.4f, 1.5f, 2.5f, 2.6f, 3.5f};
    for (unsigned k = 0; k < sizeof fw / sizeof fw[0]; k++) {
        for (int i = 0; i < 20; i++)
            line(fw[k], frand(0, 64, 16), frand(0, 64, 16), frand(0, 64, 16), frand(0, 64, 16));
        snprintf(name, sizeof name, "line width %.1f", (double)fw[k]);
        run(name);
    }
    /* A line strip's worth of connected segments: shared end points. */
    float px = 5.25f, py = 5.75f;
    for (int i = 0; i < 40; i++) {
        float nx = frand(2, 62, 8), ny = frand(2, 62, 8);
        line(1, px, py, nx, ny);
        px = nx;
        py = ny;
    }
    run("line connected");
}

/* Random 1/w per vertex, powers of two from 1/8 to 8. */
static void perspective_cases(void)
{
    char name[64];
    persp_mode = 1;
    for (int r = 0; r < 10; r++) {
        for (int i = 0; i < 12; i++)
            tri(frand(0, 64, 1024), frand(0, 64, 1024), frand(0, 64, 1024),
                frand(0, 64, 1024), frand(0, 64, 1024), frand(0, 64, 1024));
        for (int i = 0; i < 12; i++)
            line((float)(1 + i % 3), frand(0, 64, 256), frand(0, 64, 256), frand(0, 64, 256),
                 frand(0, 64, 256));
        for (int i = 0; i < nprims; i++)
            for (int k = 0; k < 3; k++)
                prims[i].v[k].inv_w = ldexpf(1.0f, (int)(rnd() % 7u) - 3);
        snprintf(name, sizeof name, "perspective %d", r);
        run(name);
    }
    persp_mode = 0;
}

static void point_cases(void)
{
    char name[64];
    const float sizes[] = {1, 2, 3, 4, 5, 6, 0.4f, 1.5f, 2.5f, 2.51f, 3.49f, 4.5f};
    for (unsigned k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        for (int i = 0; i < 7; i++)
            for (int j = 0; j < 7; j++) {
                float fx = (float)i / 8 + (i == 6 ? 0.25f : 0.0f);
                float fy = (float)j / 8;
                point(sizes[k], 4 + i * 8 + fx, 4 + j * 8 + fy);
            }
        snprintf(name, sizeof name, "points size %.2f lattice", (double)sizes[k]);
        run(name);
        for (int i = 0; i < 40; i++)
            point(sizes[k], frand(0, 64, 1024), frand(0, 64, 1024));
        snprintf(name, sizeof name, "points size %.2f random", (double)sizes[k]);
        run(name);
    }
    /* Near the edges of the window: clipping of the square, centres inside. */
    point(6, 0.5f, 0.5f);
    point(5, 63.5f, 63.5f);
    point(4, 0.2f, 63.9f);
    point(3, 63.9f, 0.1f);
    run("points at the border");
}

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-v"))
            verbose = 1;
        else if (!strcmp(argv[i], "-d"))
            dump = 1;
        else if (!strcmp(argv[i], "-i"))
            id_mode = 1;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, mesa_buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "raster_vs_mesa: cannot create an OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DITHER);

    for (flat_mode = 0; flat_mode < 2; flat_mode++) {
        printf("-- %s shading\n", flat_mode ? "flat" : "smooth");
        triangle_cases();
        line_cases();
        point_cases();
        if (!flat_mode)
            perspective_cases();
    }
    printf("%d cases, %d failed; %ld covered pixels, %ld coverage mismatches, %ld colour "
           "differences > 1; colour diff histogram 0:%ld 1:%ld 2:%ld >=3:%ld; %ld spans, %ld "
           "out of bounds\n",
           cases, failed, total_px, cov_bad, col_bad, hist[0], hist[1], hist[2], hist[3],
           spans_seen, span_errors);
    OSMesaDestroyContext(ctx);
    return failed || span_errors ? 1 : 0;
}
