/* Rasterization setup throughput: 100,000 small random triangles in a 1024 x 1024
 * window, the shape of PGL's benchmark frame, through pgl_raster_triangle into a sink
 * that only counts spans and pixels (the fragment stage is not measured here).
 * Prints milliseconds per frame. Not a test: timings depend on the machine. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c11 */

#include <stdint.h>
#include <stdio.h>
#include <time.h>

#include "raster/raster.h"

enum { NTRI = 100000, FRAMES = 20 };

static pgl_wvertex verts[NTRI * 3];
static long spans, pixels;

static void sink(void *user, const pgl_span *s)
{
    (void)user;
    spans++;
    pixels += s->n;
}

int main(void)
{
    uint32_t r = 1u;
    for (int i = 0; i < NTRI; i++) {
        r = r * 1664525u + 1013904223u;
        float cx = (float)(r >> 8) / (float)(1u << 24) * 1024.0f;
        r = r * 1664525u + 1013904223u;
        float cy = (float)(r >> 8) / (float)(1u << 24) * 1024.0f;
        for (int k = 0; k < 3; k++) {
            pgl_wvertex *v = &verts[i * 3 + k];
            r = r * 1664525u + 1013904223u;
            v->x = cx + (float)((r >> 8) % 1000u) / 1000.0f * 12.0f - 6.0f;
            r = r * 1664525u + 1013904223u;
            v->y = cy + (float)((r >> 8) % 1000u) / 1000.0f * 12.0f - 6.0f;
            v->z = 0.5f;
            v->inv_w = 1.0f;
            v->c[0] = v->c[1] = v->c[2] = (float)k / 2.0f;
            v->c[3] = 1.0f;
        }
    }
    pgl_raster_params par = {0};
    par.clip_x1 = par.clip_y1 = 1024;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int f = 0; f < FRAMES; f++)
        for (int i = 0; i < NTRI; i++)
            pgl_raster_triangle(&par, &verts[i * 3], &verts[i * 3 + 1], &verts[i * 3 + 2],
                                sink, NULL);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double ms = ((double)(t1.tv_sec - t0.tv_sec) * 1e3 + (double)(t1.tv_nsec - t0.tv_nsec) / 1e6)
                / FRAMES;
    printf("%d triangles: %.2f ms per frame, %.1f spans and %.1f pixels per triangle\n", NTRI,
           ms, (double)spans / FRAMES / NTRI, (double)pixels / FRAMES / NTRI);
    return 0;
}
