/* localized: a scene whose geometry is crowded into a small part of the screen, like
 * figure 5 of the PGL paper (Crockett), where most of a wing-and-body's triangles sit
 * along the leading edges and cover a few per cent of the image.
 *
 * The window shows a coarse backdrop mesh over the whole screen (the "fuselage": a few
 * thousand large triangles) and, in the bottom-left corner, a dense patch: layers of
 * finely triangulated, rippled sheets stacked in depth, Gouraud-shaded and z-buffered.
 * With the default --region 0.25 the patch covers the bottom quarter of the rows and a
 * quarter of the columns, 1/16 of the picture, and holds almost all the triangles and
 * fragments. Rows owned in contiguous strips (PGL_ROWS=strips) then put nearly all the
 * fragment work on rank 0; interleaved rows (the default) share it evenly. That contrast
 * is what samples/bench measures.
 *
 *   localized [--size N | --width W --height H] [--layers L] [--grid G] [--region F]
 *             [--frames F] [--report] [--out file.png]
 *   defaults: 1024x1024, 16 layers of a 64x64-quad sheet (131,072 triangles in the
 *             patch), region 0.25, 5 timed frames
 *
 * One source, built against Mesa's OSMesa and against PGL; every rank draws the same
 * (replicated streams). The geometry is computed, not random, so both builds draw the
 * same triangles. After one warm-up frame the timed frames each end with glFinish; rank 0
 * prints one key=value line (median_ms, maxrss_kb) and writes the last frame as a PNG.
 * --report adds every rank's memory and stage times (samples/common/rank_report.h). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <png.h>

#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif
#include "rank_report.h"
#include "sample_util.h"

/* The backdrop: BACK x BACK quads over the whole window, behind everything. */
#define BACK 24

typedef struct {
    float x, y, z;
    GLubyte rgb[3];
} vertex;

/* A sheet vertex of layer l at grid point (i, j) of a g x g grid over the patch
 * [0, region]^2 (window units, [0, 1] across). The ripple in depth makes the layers
 * interpenetrate, so the depth test has real work and the image is not one layer. */
static vertex sheet_vertex(int l, int layers, int i, int j, int g, double region)
{
    const double pi = 3.14159265358979323846;
    double u = (double)i / g, v = (double)j / g;
    /* Each layer is shifted by a fraction of a cell so layers do not share edges. */
    double shift = (double)l / layers / g;
    vertex out;
    out.x = (float)(region * (u + shift) * (1.0 - 1.0 / g));
    out.y = (float)(region * (v + 0.5 * shift) * (1.0 - 1.0 / g));
    double base = 0.1 + 0.6 * (double)l / (layers > 1 ? layers - 1 : 1);
    double ripple = 0.08 * sin(2.0 * pi * (3.0 * u + 0.37 * l)) * cos(2.0 * pi * (2.0 * v));
    out.z = (float)(base + ripple);
    out.rgb[0] = (GLubyte)(255.0 * u);
    out.rgb[1] = (GLubyte)(255.0 * v);
    out.rgb[2] = (GLubyte)(255.0 * (double)l / (layers > 1 ? layers - 1 : 1));
    return out;
}

static void emit(const vertex *v)
{
    glColor3ubv(v->rgb);
    glVertex3f(v->x, v->y, v->z);
}

static void draw_frame(int layers, int g, double region)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    /* Backdrop at the far end of the depth range, a grey checker of large triangles. */
    for (int j = 0; j < BACK; j++)
        for (int i = 0; i < BACK; i++) {
            GLubyte c = (GLubyte)(((i + j) & 1) ? 70 : 50);
            float x0 = (float)i / BACK, x1 = (float)(i + 1) / BACK;
            float y0 = (float)j / BACK, y1 = (float)(j + 1) / BACK;
            glColor3ub(c, c, (GLubyte)(c + 20));
            glVertex3f(x0, y0, 0.95f);
            glVertex3f(x1, y0, 0.95f);
            glVertex3f(x1, y1, 0.95f);
            glVertex3f(x0, y0, 0.95f);
            glVertex3f(x1, y1, 0.95f);
            glVertex3f(x0, y1, 0.95f);
        }
    for (int l = 0; l < layers; l++)
        for (int j = 0; j < g; j++)
            for (int i = 0; i < g; i++) {
                vertex a = sheet_vertex(l, layers, i, j, g, region);
                vertex b = sheet_vertex(l, layers, i + 1, j, g, region);
                vertex c = sheet_vertex(l, layers, i + 1, j + 1, g, region);
                vertex d = sheet_vertex(l, layers, i, j + 1, g, region);
                emit(&a);
                emit(&b);
                emit(&c);
                emit(&a);
                emit(&c);
                emit(&d);
            }
    glEnd();
    glFinish();
}

static int usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s [--size N | --width W --height H] [--layers L] [--grid G]\n"
            "          [--region F] [--frames F] [--report] [--out file.png]\n",
            prog);
    return 2;
}

int main(int argc, char **argv)
{
    long width = 1024, height = 1024, layers = 16, grid = 64, frames = 5;
    double region = 0.25;
    int report = 0;
    const char *out = NULL;
    for (int i = 1; i < argc; i++) {
        const char *opt = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(opt, "--report")) {
            report = 1;
            continue;
        }
        if (!val)
            return usage(argv[0]);
        char *end = NULL;
        long n = strtol(val, &end, 10);
        int numeric = *val && *end == '\0';
        if (!strcmp(opt, "--size") && numeric) width = height = n;
        else if (!strcmp(opt, "--width") && numeric) width = n;
        else if (!strcmp(opt, "--height") && numeric) height = n;
        else if (!strcmp(opt, "--layers") && numeric) layers = n;
        else if (!strcmp(opt, "--grid") && numeric) grid = n;
        else if (!strcmp(opt, "--frames") && numeric) frames = n;
        else if (!strcmp(opt, "--region")) {
            region = strtod(val, &end);
            if (!*val || *end || !(region > 0.0 && region <= 1.0))
                return usage(argv[0]);
        } else if (!strcmp(opt, "--out")) out = val;
        else return usage(argv[0]);
        i++;
    }
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384 || layers < 1 ||
        layers > 4096 || grid < 1 || grid > 4096 || frames < 1)
        return usage(argv[0]);

    double *times = malloc((size_t)frames * sizeof *times);
    GLubyte *pixels = malloc((size_t)width * (size_t)height * 4);
    rank_report rr;
    if (!times || !pixels || rank_report_init(&rr, frames) != 0) {
        fprintf(stderr, "localized: out of memory\n");
        return 1;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, (GLsizei)width,
                                   (GLsizei)height)) {
        fprintf(stderr, "localized: cannot create an OSMesa context of %ldx%ld\n", width,
                height);
        return 1;
    }
    int rank0 = 1;
#ifdef PGL_H
    rank0 = pglRank() == 0;
#endif

    glViewport(0, 0, (GLsizei)width, (GLsizei)height);
    glClearColor(0, 0, 0, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    /* Window units [0, 1]^2; depth as given (near 0, far 1): the scene is laid out in
     * screen space, which is what makes it localized at every resolution. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, 0.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    draw_frame((int)layers, (int)grid, region); /* warm-up */
    for (long f = 0; f < frames; f++) {
        double t0 = sample_now_ms();
        draw_frame((int)layers, (int)grid, region);
        times[f] = sample_now_ms() - t0;
        rank_report_frame(&rr, f);
    }
    qsort(times, (size_t)frames, sizeof *times, sample_cmp_double);
    double median = frames % 2 ? times[frames / 2]
                               : 0.5 * (times[frames / 2 - 1] + times[frames / 2]);
    int status = 0;
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "localized: GL error 0x%04x\n", (unsigned)err);
        status = 1;
    }
    if (rank0) {
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        long triangles = 2L * BACK * BACK + 2L * layers * grid * grid;
        printf("renderer=%s size=%ldx%ld triangles=%ld layers=%ld grid=%ld region=%.3f "
               "frames=%ld median_ms=%.3f min_ms=%.3f max_ms=%.3f maxrss_kb=%ld\n",
               (const char *)glGetString(GL_RENDERER), width, height, triangles, layers,
               grid, region, frames, median, times[0], times[frames - 1], ru.ru_maxrss);
        fflush(stdout);
        if (out && sample_write_png(out, pixels, (int)width, (int)height) != 0)
            status = 1;
    }
    if (report)
        rank_report_print(&rr, "localized");
    else
        free(rr.stage_ms);
    OSMesaDestroyContext(ctx);
    free(pixels);
    free(times);
    return status;
}
