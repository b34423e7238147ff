/* gears: the classic lit GL 1.x demo of three meshing gears, written for PGL.
 *
 * Each gear is built once into a display list: front and back faces as quad strips
 * between the hub hole and the toothed outline, the outline's side walls flat-shaded
 * (one normal per wall), the hub hole smooth-shaded. Every frame turns the gears a few
 * degrees (the big one drives the two small ones, which turn twice as fast the other
 * way and keep meshing: see gear_phase), calls the three lists under the modelview
 * stack, and ends with glFinish. One positional light, per-gear materials, depth test,
 * back faces culled.
 *
 *   gears [--size N | --width W --height H] [--frames F] [--step DEGREES]
 *         [--teeth T] [--out last.png] [--every PREFIX] [--report]
 *   defaults: 640x480, 60 frames, 2 degrees a frame, 20 teeth on the big gear
 *
 * The frames are timed after one warm-up frame; one key=value line gives the median,
 * fastest and slowest ms per frame (median_ms is what samples/bench reads); --report
 * adds every rank's stage times and memory (samples/common/rank_report.h). --out writes
 * the last frame, --every writes each frame as PREFIX0000.png, PREFIX0001.png, ...;
 * --teeth scales the tooth count (and so the triangle count) of all three gears.
 *
 * One source, built against Mesa's OSMesa (gears_mesa) and against PGL (gears_pgl).
 * Under mpirun every rank runs the same calls (replicated streams); rank 0 prints and
 * writes. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <png.h>

/* Only PGL's gl.h defines PGL_GL_H, so a build against Mesa never looks for pgl.h. */
#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif
#include "rank_report.h"
#include "sample_util.h"

static const double PI = 3.14159265358979323846;

typedef struct gear {
    double hole, radius, width, depth; /* radius is the pitch radius */
    int teeth;
    float colour[4];
    double x, y;  /* centre */
    double ratio; /* turns per turn of the driving gear, signed */
    double phase; /* degrees at drive angle 0 */
    GLuint list;
} gear;

/* The outline, 4 points a tooth at equal angle steps: root, tip, tip, root. So a tooth
 * spans fractions 0..3/4 of its period (centre 3/8) and the gap between two teeth is
 * centred at 7/8. */
static void outline_point(const gear *g, int k, double *x, double *y)
{
    double a = 2.0 * PI * k / (4.0 * g->teeth);
    int on_tip = (k % 4) == 1 || (k % 4) == 2;
    double r = g->radius + (on_tip ? 0.5 : -0.5) * g->depth;
    *x = r * cos(a);
    *y = r * sin(a);
}

/* One flat face (z = +w/2 facing +z, or z = -w/2 facing -z) between the hole and the
 * outline: a quad strip pairing hole point k with outline point k. */
static void gear_face(const gear *g, double z, int front)
{
    int n = 4 * g->teeth;
    glNormal3d(0.0, 0.0, front ? 1.0 : -1.0);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; i++) {
        int k = front ? i % n : (n - i) % n;
        double a = 2.0 * PI * k / n, ox, oy;
        outline_point(g, k, &ox, &oy);
        glVertex3d(g->hole * cos(a), g->hole * sin(a), z);
        glVertex3d(ox, oy, z);
    }
    glEnd();
}

static void compile_gear(gear *g)
{
    int n = 4 * g->teeth;
    double hw = 0.5 * g->width;
    g->list = glGenLists(1);
    glNewList(g->list, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, g->colour);

    glShadeModel(GL_FLAT);
    gear_face(g, hw, 1);
    gear_face(g, -hw, 0);

    /* The outline's walls: each segment k -> k+1 a quad, its normal perpendicular to
     * the segment in the gear's plane, pointing out. */
    glBegin(GL_QUADS);
    for (int k = 0; k < n; k++) {
        double x0, y0, x1, y1;
        outline_point(g, k, &x0, &y0);
        outline_point(g, (k + 1) % n, &x1, &y1);
        double dx = x1 - x0, dy = y1 - y0, len = sqrt(dx * dx + dy * dy);
        glNormal3d(dy / len, -dx / len, 0.0);
        glVertex3d(x0, y0, -hw);
        glVertex3d(x1, y1, -hw);
        glVertex3d(x1, y1, hw);
        glVertex3d(x0, y0, hw);
    }
    glEnd();

    /* The hub hole: normals towards the axis, smooth, seen from inside. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; i++) {
        double a = 2.0 * PI * (i % n) / n, c = cos(a), s = sin(a);
        glNormal3d(-c, -s, 0.0);
        glVertex3d(g->hole * c, g->hole * s, -hw);
        glVertex3d(g->hole * c, g->hole * s, hw);
    }
    glEnd();
    glEndList();
}

/* Where gear g must start so that it meshes with the driver d along the line of
 * centres. At the contact point the fraction of a tooth period showing on each gear,
 * f_d + f_g, stays constant as they turn (the driven gear turns ratio = -T_d/T_g times
 * the driver's angle, and its period is T_d/T_g times larger): a tooth centre (3/8) on
 * the driver must face a gap centre (7/8) on g, so the sum is 5/4, i.e. 1/4 mod 1. */
static void gear_phase(gear *g, const gear *d)
{
    double phi = atan2(g->y - d->y, g->x - d->x) * 180.0 / PI;
    double pd = 360.0 / d->teeth, pg = 360.0 / g->teeth;
    double fd = fmod(phi - d->phase, pd) / pd;
    g->phase = phi + 180.0 - pg * (0.25 - fd);
}

/* The three gears: one big driver and two half-size gears on either side of it, their
 * centres one pitch radius apart plus a little play. All share one tooth pitch. */
static void make_gears(gear g[3], int teeth, double centre[2])
{
    double depth = 0.7 * 20.0 / teeth; /* tooth size follows the pitch */
    g[0] = (gear){1.0, 4.0, 1.0, depth, teeth, {0.8f, 0.1f, 0.0f, 1.0f}, -3.0, -2.0, 1.0, 0, 0};
    g[1] = (gear){0.5, 2.0, 2.0, depth, teeth / 2, {0.0f, 0.8f, 0.2f, 1.0f}, 0, 0, 0, 0, 0};
    g[2] = (gear){1.3, 2.0, 0.5, depth, teeth / 2, {0.2f, 0.2f, 1.0f, 1.0f}, 0, 0, 0, 0, 0};
    const double gap = g[0].radius + g[1].radius + 0.1, dir[2] = {0.0, 105.0};
    for (int i = 1; i < 3; i++) {
        double a = dir[i - 1] * PI / 180.0;
        g[i].x = g[0].x + gap * cos(a);
        g[i].y = g[0].y + gap * sin(a);
        g[i].ratio = -(double)g[0].teeth / g[i].teeth;
        gear_phase(&g[i], &g[0]);
    }
    /* The middle of the three gears' box, so that the picture is centred on them. */
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    for (int i = 0; i < 3; i++) {
        double r = g[i].radius + 0.5 * g[i].depth, c[2] = {g[i].x, g[i].y};
        for (int k = 0; k < 2; k++) {
            lo[k] = c[k] - r < lo[k] ? c[k] - r : lo[k];
            hi[k] = c[k] + r > hi[k] ? c[k] + r : hi[k];
        }
    }
    for (int k = 0; k < 2; k++)
        centre[k] = 0.5 * (lo[k] + hi[k]);
    for (int i = 0; i < 3; i++)
        compile_gear(&g[i]);
}

static void draw_frame(const gear g[3], const double centre[2], double angle)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotated(20.0, 1.0, 0.0, 0.0);
    glRotated(30.0, 0.0, 1.0, 0.0);
    glTranslated(-centre[0], -centre[1], 0.0);
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslated(g[i].x, g[i].y, 0.0);
        glRotated(g[i].phase + g[i].ratio * angle, 0.0, 0.0, 1.0);
        glCallList(g[i].list);
        glPopMatrix();
    }
    glPopMatrix();
    glFinish();
}

static int usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s [--size N | --width W --height H] [--frames F] [--step DEGREES]\n"
            "          [--teeth T] [--out last.png] [--every PREFIX] [--report]\n",
            prog);
    return 2;
}

int main(int argc, char **argv)
{
    long width = 640, height = 480, frames = 60, teeth = 20;
    double step = 2.0;
    const char *out = NULL, *every = NULL;
    int report = 0;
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
        int integer = *val && *end == '\0';
        double d = strtod(val, &end);
        int real = *val && *end == '\0' && isfinite(d);
        if (!strcmp(opt, "--size") && integer) width = height = n;
        else if (!strcmp(opt, "--width") && integer) width = n;
        else if (!strcmp(opt, "--height") && integer) height = n;
        else if (!strcmp(opt, "--frames") && integer) frames = n;
        else if (!strcmp(opt, "--teeth") && integer) teeth = n;
        else if (!strcmp(opt, "--step") && real) step = d;
        else if (!strcmp(opt, "--out")) out = val;
        else if (!strcmp(opt, "--every")) every = val;
        else return usage(argv[0]);
        i++;
    }
    /* Even tooth counts only: the small gears have half as many. */
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384 || frames < 1 ||
        frames > 1000000 || teeth < 4 || teeth > 2000 || teeth % 2 ||
        (every && strlen(every) > 4000))
        return usage(argv[0]);

    GLubyte *pixels = malloc((size_t)width * (size_t)height * 4);
    double *times = malloc((size_t)frames * sizeof *times);
    char *name = every ? malloc(strlen(every) + 32) : NULL;
    rank_report rr;
    if (!pixels || !times || (every && !name) || rank_report_init(&rr, frames) != 0) {
        fprintf(stderr, "gears: out of memory\n");
        return 1;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, (GLsizei)width,
                                   (GLsizei)height)) {
        fprintf(stderr, "gears: cannot create an OSMesa context of %ldx%ld\n", width, height);
        return 1;
    }
    int rank0 = 1;
#ifdef PGL_H
    rank0 = pglRank() == 0;
#endif

    glViewport(0, 0, (GLsizei)width, (GLsizei)height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double aspect = (double)width / (double)height;
    glFrustum(-aspect, aspect, -1.0, 1.0, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(0.0, 0.0, -40.0);
    GLfloat light[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);

    gear g[3];
    double centre[2];
    make_gears(g, (int)teeth, centre);

    int status = 0;
    double angle = 0.0;
    draw_frame(g, centre, angle); /* warm-up: first touch of buffers, Mesa's JIT */
    for (long f = 0; f < frames; f++) {
        angle += step;
        double t0 = sample_now_ms();
        draw_frame(g, centre, angle);
        times[f] = sample_now_ms() - t0;
        rank_report_frame(&rr, f);
        if (every && rank0) {
            snprintf(name, strlen(every) + 32, "%s%04ld.png", every, f);
            if (sample_write_png(name, pixels, (int)width, (int)height) != 0)
                status = 1;
        }
    }
    qsort(times, (size_t)frames, sizeof *times, sample_cmp_double);
    double median = frames % 2 ? times[frames / 2]
                               : 0.5 * (times[frames / 2 - 1] + times[frames / 2]);

    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "gears: GL error 0x%04x\n", (unsigned)err);
        status = 1;
    }
    if (rank0) {
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        printf("renderer=%s size=%ldx%ld teeth=%ld frames=%ld median_ms=%.3f min_ms=%.3f "
               "max_ms=%.3f maxrss_kb=%ld\n",
               (const char *)glGetString(GL_RENDERER), width, height, teeth, frames, median,
               times[0], times[frames - 1], ru.ru_maxrss);
        fflush(stdout);
        if (out && sample_write_png(out, pixels, (int)width, (int)height) != 0)
            status = 1;
    }
    if (report)
        rank_report_print(&rr, "gears");
    else
        free(rr.stage_ms);

    for (int i = 0; i < 3; i++)
        glDeleteLists(g[i].list, 1);
    OSMesaDestroyContext(ctx);
    free(name);
    free(times);
    free(pixels);
    return status;
}
