/* Unit test of polygon offset and the stipples' pure parts (src/geometry/rastops.c,
 * src/raster/fill.c's stippled fill), against their definitions:
 *   - the offset of a triangle on a known plane z = a + b x + c y is
 *     max(|b|, |c|) factor + r units, whatever the triangle's shape and winding;
 *   - the runs of a stippled segment are exactly the steps whose pattern bit is set, in
 *     order, and cutting a strip anywhere and carrying the counter gives the same runs
 *     as one pass (the property the ranks' batches rely on);
 *   - a stippled fill covers exactly the unstippled fill's pixels whose pattern bit is
 *     set, each with the value the planes give at that pixel. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "geometry/rastops.h"
#include "raster/fill.h"
#include "raster/raster.h"

static void test_offset(void)
{
    for (int k = 0; k < 2000; k++) {
        const double a = check_rand(0.2, 0.8), b = check_rand(-0.02, 0.02),
                     c = check_rand(-0.02, 0.02);
        float x[3], y[3], z[3];
        for (int i = 0; i < 3; i++) {
            x[i] = (float)check_rand(0.0, 200.0);
            y[i] = (float)check_rand(0.0, 200.0);
            z[i] = (float)(a + b * x[i] + c * y[i]);
        }
        const double area = ((double)x[1] - x[0]) * ((double)y[2] - y[0]) -
                            ((double)x[2] - x[0]) * ((double)y[1] - y[0]);
        if (fabs(area) < 200.0)
            continue; /* thin triangles make the float slopes inexact */
        pgl_polygon_state p = {0};
        p.offset_factor = (float)check_rand(-4.0, 4.0);
        p.offset_units = (float)check_rand(-10.0, 10.0);
        const float r = 2.0f / 16777215.0f;
        const double m = fabs(b) > fabs(c) ? fabs(b) : fabs(c);
        const double want = m * p.offset_factor + (double)r * p.offset_units;
        const float got = pgl_polygon_offset(&p, r, x, y, z);
        CHECK(fabs((double)got - want) < 2e-6 + 1e-3 * fabs(want), "offset %g, want %g", got,
              want);
    }
    pgl_polygon_state p = {0};
    p.offset_factor = 1.0f;
    p.offset_units = 1.0f;
    const float x[3] = {1, 2, 3}, y[3] = {1, 2, 3}, z[3] = {0, 0.5f, 1};
    CHECK(pgl_polygon_offset(&p, 1.0f, x, y, z) == 0.0f, "a degenerate triangle has none");
}

typedef struct runs {
    double t[64][2];
    int n;
} runs;

static void collect(void *user, float t0, float t1)
{
    runs *r = user;
    if (r->n < 64) {
        r->t[r->n][0] = t0;
        r->t[r->n][1] = t1;
    }
    r->n++;
}

static void test_line_stipple(void)
{
    for (int k = 0; k < 3000; k++) {
        pgl_line_state line = {0};
        line.stipple_factor = 1 + (int)check_rand(0.0, 4.0);
        line.stipple_pattern = (GLint)check_rand(0.0, 65535.0);
        const float x0 = (float)check_rand(0.0, 100.0), y0 = (float)check_rand(0.0, 100.0);
        const float x1 = (float)check_rand(0.0, 100.0), y1 = (float)check_rand(0.0, 100.0);
        const uint32_t c0 = (uint32_t)check_rand(0.0, 16.0 * line.stipple_factor - 1.0);
        runs r = {.n = 0};
        const uint32_t c1 = pgl_stipple_runs(&line, c0, x0, y0, x1, y1, collect, &r);
        const uint32_t steps = pgl_stipple_steps(x0, y0, x1, y1);
        const double length = fmax(fabs((double)x1 - x0), fabs((double)y1 - y0));
        CHECK(c1 == pgl_stipple_advance(&line, c0, steps), "counter after %u steps", steps);
        if (r.n > 64)
            continue;
        /* Which steps the runs cover, against the pattern. */
        for (uint32_t i = 0; i < steps; i++) {
            const uint32_t counter = (c0 + i) % (16u * (uint32_t)line.stipple_factor);
            const int want = (line.stipple_pattern >> ((counter / (uint32_t)line.stipple_factor) & 15)) & 1;
            /* Run j covers steps [t0 l, t1 l), the last one up to the end. */
            int got = 0;
            for (int j = 0; j < r.n; j++) {
                const long first = lround(r.t[j][0] * length);
                const long end = r.t[j][1] == 1.0 ? (long)steps : lround(r.t[j][1] * length);
                got |= (long)i >= first && (long)i < end;
            }
            CHECK(got == want, "step %u of %u: drawn %d, pattern %d", i, steps, got, want);
        }
        for (int j = 1; j < r.n; j++)
            CHECK(r.t[j][0] > r.t[j - 1][1], "runs in order, apart");
        /* A strip cut after the first segment: the second continues the counter. */
        const float x2 = (float)check_rand(0.0, 100.0), y2 = (float)check_rand(0.0, 100.0);
        runs whole = {.n = 0}, cut = {.n = 0};
        uint32_t c = pgl_stipple_runs(&line, 0, x0, y0, x1, y1, collect, &whole);
        memset(&whole, 0, sizeof whole);
        pgl_stipple_runs(&line, c, x1, y1, x2, y2, collect, &whole);
        const uint32_t carried =
            pgl_stipple_advance(&line, 0, pgl_stipple_steps(x0, y0, x1, y1));
        pgl_stipple_runs(&line, carried, x1, y1, x2, y2, collect, &cut);
        CHECK(whole.n == cut.n && memcmp(whole.t, cut.t, sizeof whole.t) == 0,
              "the second segment's runs do not depend on where the strip was cut");
    }
}

typedef struct pixels {
    uint8_t covered[64][64];
    float z[64][64];
} pixels;

static void record(void *user, const pgl_span *s)
{
    pixels *p = user;
    for (int i = 0; i < s->n; i++) {
        p->covered[s->y][s->x + i]++;
        p->z[s->y][s->x + i] = s->z + (float)i * s->dz;
    }
}

static void test_polygon_stipple(void)
{
    static pixels plain, stippled;
    uint32_t rows[32];
    for (int k = 0; k < 300; k++) {
        for (int r = 0; r < 32; r++)
            rows[r] = (uint32_t)check_rand(0.0, 4294967295.0);
        pgl_raster_params params = {0};
        params.clip_x1 = params.clip_y1 = 64;
        params.flags = 0;
        pgl_wvertex v[3] = {{0}};
        for (int i = 0; i < 3; i++) {
            v[i].x = (float)check_rand(-5.0, 69.0);
            v[i].y = (float)check_rand(-5.0, 69.0);
            v[i].z = (float)check_rand(0.0, 1.0);
            v[i].inv_w = 1.0f;
        }
        memset(&plain, 0, sizeof plain);
        memset(&stippled, 0, sizeof stippled);
        pgl_raster_triangle(&params, &v[0], &v[1], &v[2], record, &plain);
        params.stipple_rows = rows;
        pgl_raster_triangle(&params, &v[0], &v[1], &v[2], record, &stippled);
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++) {
                const int on = (rows[y & 31] >> (x & 31)) & 1u;
                CHECK(stippled.covered[y][x] == (on ? plain.covered[y][x] : 0),
                      "pixel %d %d: %d, unstippled %d, bit %d", x, y, stippled.covered[y][x],
                      plain.covered[y][x], on);
                if (stippled.covered[y][x] && plain.covered[y][x])
                    CHECK(fabsf(stippled.z[y][x] - plain.z[y][x]) < 1e-5f, "depth at %d %d", x, y);
            }
    }
}

int main(void)
{
    test_offset();
    test_line_stipple();
    test_polygon_stipple();
    return check_result("test_rastops");
}
