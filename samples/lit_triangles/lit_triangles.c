/* lit_triangles: the figure-7 random-triangle benchmark, lit.
 *
 * The scene of samples/triangles (small isosceles right triangles placed and oriented
 * at random in a cube, random vertex colours, z-buffered, immediate mode), drawn with
 * fixed-function lighting as visualization code draws surfaces: one directional and one
 * positional (point) light, two-sided lighting, GL_COLOR_MATERIAL tracking ambient and
 * diffuse, a specular highlight, and per-triangle normals. Each frame is ended by
 * glFinish; the median time per frame is printed as median_ms=...
 *
 *   lit_triangles [--size N] [--count T] [--frames F] [--report]
 *   defaults: 1024x1024, 100000 triangles, 5 timed frames after one warm-up frame
 * --report makes every rank print its peak memory and stage times for samples/bench
 * (samples/common/rank_report.h).
 *
 * One source, built against Mesa's OSMesa and against PGL (bench.sh runs both); the
 * scene comes from a PRNG of its own, so both draw the same triangles. */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rank_report.h"
#include "sample_util.h"
#include "splitmix.h"

typedef struct tri {
    float pos[3][3];
    float normal[3];
    GLubyte rgb[3][3];
} tri;

/* The scene's splitmix64 sequence (common/splitmix.h), from a fixed seed. */
static uint64_t rng_state = 0x9E3779B97F4A7C15ull;

/* Triangles with legs of 0.02 in the cube [-1, 1]^3, each with its face normal. */
static void make_scene(tri *t, long count)
{
    for (long i = 0; i < count; i++) {
        double p[3], u[3], v[3];
        for (int k = 0; k < 3; k++) {
            p[k] = 2.0 * sample_unit(&rng_state) - 1.0;
            u[k] = 2.0 * sample_unit(&rng_state) - 1.0;
            v[k] = 2.0 * sample_unit(&rng_state) - 1.0;
        }
        double lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) + 1e-9;
        double lv = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 1e-9;
        for (int k = 0; k < 3; k++) {
            t[i].pos[0][k] = (float)p[k];
            t[i].pos[1][k] = (float)(p[k] + 0.02 * u[k] / lu);
            t[i].pos[2][k] = (float)(p[k] + 0.02 * v[k] / lv);
        }
        double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                        u[0] * v[1] - u[1] * v[0] };
        double ln = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) + 1e-9;
        for (int k = 0; k < 3; k++)
            t[i].normal[k] = (float)(n[k] / ln);
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                t[i].rgb[j][k] = (GLubyte)(sample_splitmix64(&rng_state) >> 56);
    }
}

static void setup_lighting(void)
{
    const GLfloat dir[4] = { -0.5f, 0.7f, 1.0f, 0.0f };
    const GLfloat point[4] = { 0.8f, 0.5f, 1.5f, 1.0f };
    const GLfloat warm[4] = { 1.0f, 0.9f, 0.8f, 1.0f };
    const GLfloat cool[4] = { 0.4f, 0.5f, 0.9f, 1.0f };
    const GLfloat spec[4] = { 0.5f, 0.5f, 0.5f, 1.0f };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_POSITION, point);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glLightfv(GL_LIGHT1, GL_SPECULAR, cool);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
}

int main(int argc, char **argv)
{
    int size = 1024, frames = 5, report = 0;
    long count = 100000;
    for (int i = 1; i < argc; i++) {
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(argv[i], "--report")) {
            report = 1;
            continue;
        }
        if (val && !strcmp(argv[i], "--size")) size = atoi(val);
        else if (val && !strcmp(argv[i], "--count")) count = atol(val);
        else if (val && !strcmp(argv[i], "--frames")) frames = atoi(val);
        else {
            fprintf(stderr, "usage: %s [--size N] [--count T] [--frames F] [--report]\n",
                    argv[0]);
            return 2;
        }
        i++;
    }
    if (size < 1 || count < 0 || frames < 1 || frames > 1000) {
        fprintf(stderr, "lit_triangles: bad arguments\n");
        return 2;
    }
    rank_report rr;
    if (rank_report_init(&rr, frames) != 0) {
        fprintf(stderr, "lit_triangles: out of memory\n");
        return 1;
    }
    tri *t = malloc((size_t)(count ? count : 1) * sizeof *t);
    unsigned char *buffer = malloc((size_t)size * (size_t)size * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!t || !buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, size, size)) {
        fprintf(stderr, "lit_triangles: could not set up\n");
        return 1;
    }
    make_scene(t, count);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    setup_lighting();
    double ms[1001];
    for (int f = 0; f <= frames; f++) {
        double t0 = sample_now_ms();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (long i = 0; i < count; i++) {
            glNormal3fv(t[i].normal);
            for (int j = 0; j < 3; j++) {
                glColor3ubv(t[i].rgb[j]);
                glVertex3fv(t[i].pos[j]);
            }
        }
        glEnd();
        glFinish();
        ms[f] = sample_now_ms() - t0;
        if (f > 0)
            rank_report_frame(&rr, f - 1);
    }
    qsort(ms + 1, (size_t)frames, sizeof ms[0], sample_cmp_double);
    int rank0 = 1;
#ifdef PGL_H
    rank0 = pglRank() == 0; /* under mpirun every rank runs this; one prints */
#endif
    if (rank0)
        printf("lit_triangles %dx%d count=%ld frames=%d median_ms=%.3f\n", size, size, count,
               frames, ms[1 + frames / 2]);
    if (report)
        rank_report_print(&rr, "lit_triangles");
    else
        free(rr.stage_ms);
    OSMesaDestroyContext(ctx);
    free(buffer);
    free(t);
    return 0;
}
