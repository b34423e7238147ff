/* triangles: the random-triangle benchmark of the PGL paper (Crockett, figure 7).
 *
 * A cube filled with small isosceles right triangles, each placed and oriented at
 * random, Gouraud-shaded from random vertex colours and z-buffered: statistically a
 * uniform scene, the one Crockett 1994 uses to check its performance models. The scene is
 * drawn once to warm up and then for a number of timed frames, each ended by glFinish;
 * the median time per frame and the peak resident memory are printed, and the last
 * frame is written as a PNG. How the triangles are given (--mode):
 *   immediate  glBegin(GL_TRIANGLES), glColor3ubv, glVertex3fv (the default)
 *   arrays     one glDrawArrays(GL_TRIANGLES) over a float position array and an
 *              unsigned-byte colour array, every frame
 *   list       one display list compiled before the first frame, called every frame
 * --nocopy (PGL only) calls pglArraysStable(GL_TRUE): the arrays mode's stream then
 * references the arrays instead of copying them. --split (PGL only) turns to partitioned
 * streams, Crockett 1994's SPMD setting: rank r of p draws only its own contiguous p-th of
 * the triangles, where by default (replicated streams, an unchanged serial program)
 * every rank makes every call. --report makes every rank print its
 * peak memory, PGL's memory accounting and its stage times (samples/common/rank_report.h)
 * for samples/bench. --texture textures every triangle from one 256x256 RGBA texture
 * (GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE, levels made here by averaging 2x2 texels), with
 * texture coordinates (0, 0), (1, 0), (0, 1) at its corners: the textured variant of
 * issue 14's benchmark. --translucent gives every vertex alpha 128 (0.5 as an unsigned
 * byte) and blends with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, depth test on and depth
 * writes off: issue 15's translucent benchmark, where the order fragments reach a pixel
 * matters.
 *
 *   triangles [--size N | --width W --height H] [--count T] [--frames F]
 *             [--seed S] [--leg L] [--mode immediate|arrays|list] [--nocopy]
 *             [--split] [--report] [--texture] [--translucent] [--out file.png]
 *   defaults: 1024x1024, 100000 triangles, 5 frames, seed 1, legs 1/50 of the cube's
 *   edge, immediate, no picture
 * --leg L sets the legs to L times the edge: a few hundred triangles with L = 0.5 make
 * the fill-bound scene of the benchmark report (few large triangles, deep overdraw). 
 *
 * One source, built against Mesa's OSMesa and against PGL (samples/triangles/bench.sh
 * runs both). The scene comes from a PRNG of its own with a fixed seed, so both builds
 * and every rank draw exactly the same triangles. Under mpirun every rank runs this
 * program; rank 0 prints and writes. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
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
#include "splitmix.h"

/* The cube is [-1, 1]^3 (edge 2). The legs are 1/50 of the edge: seen from the chosen
 * view a triangle then covers some 60 pixels on average at 1024x1024 (the legs project
 * to ~16 pixels, the random orientation halves the area on average), small beside the
 * image, while 100,000 of them cover every pixel of the cube's silhouette about ten
 * times over, so the whole picture is textured noise with no gaps. */
#define CUBE_HALF 1.0
#define DEFAULT_LEG_FRACTION (1.0 / 50.0)

typedef struct {
    float pos[3][3];
    GLubyte rgb[3][3];
} triangle;

/* The scene's splitmix64 sequence (common/splitmix.h), seeded by make_scene. */
static uint64_t rng_state;

/* Uniform in [lo, hi). */
static double rng_range(double lo, double hi)
{
    return lo + (hi - lo) * sample_unit(&rng_state);
}

/* Each triangle: its right-angle corner uniform in the cube (kept one leg from the
 * faces so the whole triangle stays inside, for legs up to half the cube's half-edge), the first leg along a direction uniform on
 * the sphere, the second leg perpendicular to it at a uniform angle around it. */
static void make_scene(triangle *tris, long count, uint64_t seed, double leg_fraction)
{
    const double pi = 3.14159265358979323846;
    const double leg = 2.0 * CUBE_HALF * leg_fraction;
    /* Long legs (the fill-bound variant) would leave no room for the corner: keep it in
     * the middle half of the cube instead, and let the far ends leave the cube. */
    const double margin = leg < 0.5 * CUBE_HALF ? leg : 0.5 * CUBE_HALF;
    rng_state = seed;
    for (long i = 0; i < count; i++) {
        double p[3], u[3], a[3], b[3];
        for (int k = 0; k < 3; k++)
            p[k] = rng_range(-CUBE_HALF + margin, CUBE_HALF - margin);

        /* Archimedes: z uniform in [-1, 1] and a uniform azimuth give a uniform
         * direction. */
        double z = rng_range(-1.0, 1.0), phi = rng_range(0.0, 2.0 * pi);
        double s = sqrt(1.0 - z * z);
        u[0] = s * cos(phi);
        u[1] = s * sin(phi);
        u[2] = z;

        /* a, b: an orthonormal pair perpendicular to u, from whichever axis is least
         * aligned with u (so the cross product is never near zero). */
        double axis[3] = {0, 0, 0};
        int least = fabs(u[0]) < fabs(u[1]) ? (fabs(u[0]) < fabs(u[2]) ? 0 : 2)
                                            : (fabs(u[1]) < fabs(u[2]) ? 1 : 2);
        axis[least] = 1.0;
        a[0] = u[1] * axis[2] - u[2] * axis[1];
        a[1] = u[2] * axis[0] - u[0] * axis[2];
        a[2] = u[0] * axis[1] - u[1] * axis[0];
        double la = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        for (int k = 0; k < 3; k++)
            a[k] /= la;
        b[0] = u[1] * a[2] - u[2] * a[1];
        b[1] = u[2] * a[0] - u[0] * a[2];
        b[2] = u[0] * a[1] - u[1] * a[0];
        double theta = rng_range(0.0, 2.0 * pi);
        double c = cos(theta), sn = sin(theta);

        triangle *t = &tris[i];
        for (int k = 0; k < 3; k++) {
            double v = c * a[k] + sn * b[k];
            t->pos[0][k] = (float)p[k];
            t->pos[1][k] = (float)(p[k] + leg * u[k]);
            t->pos[2][k] = (float)(p[k] + leg * v);
        }
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                t->rgb[j][k] = (GLubyte)(sample_splitmix64(&rng_state) >> 56);
    }
}

enum mode { IMMEDIATE, ARRAYS, LIST };

/* Texture coordinates of a triangle's corners under --texture. */
static const float corner_st[3][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}};

/* --translucent: every vertex's alpha. */
enum { TRANSLUCENT_ALPHA = 128 };
static int translucent;

static void draw_immediate(const triangle *tris, long count, int textured)
{
    glBegin(GL_TRIANGLES);
    for (long i = 0; i < count; i++)
        for (int j = 0; j < 3; j++) {
            if (translucent)
                glColor4ub(tris[i].rgb[j][0], tris[i].rgb[j][1], tris[i].rgb[j][2],
                           TRANSLUCENT_ALPHA);
            else
                glColor3ubv(tris[i].rgb[j]);
            if (textured)
                glTexCoord2fv(corner_st[j]);
            glVertex3fv(tris[i].pos[j]);
        }
    glEnd();
}

/* --texture: a 256 x 256 RGBA image (rings over a checker, so every level differs) and
 * its mipmaps down to 1 x 1, each level the 2 x 2 average of the one above. */
static int load_texture(void)
{
    enum { N = 256 };
    GLubyte *img = malloc((size_t)N * N * 4), *half = malloc((size_t)N * N);
    if (!img || !half)
        return -1;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            GLubyte *t = img + ((size_t)y * N + (size_t)x) * 4;
            double r = sqrt((double)((x - N / 2) * (x - N / 2) + (y - N / 2) * (y - N / 2)));
            int ring = (int)(r / 12.0) & 1, check = ((x >> 5) ^ (y >> 5)) & 1;
            t[0] = (GLubyte)(ring ? 255 : 60);
            t[1] = (GLubyte)(check ? 230 : 90);
            t[2] = (GLubyte)(128 + (x - y) / 4);
            t[3] = 255;
        }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    for (int level = 0, n = N; n >= 1; level++, n /= 2) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        int m = n / 2;
        for (int y = 0; y < m; y++)
            for (int x = 0; x < m; x++)
                for (int c = 0; c < 4; c++) {
                    const GLubyte *a = img + ((size_t)(2 * y) * (size_t)n + (size_t)(2 * x)) * 4;
                    const GLubyte *b = a + (size_t)n * 4;
                    half[((size_t)y * (size_t)m + (size_t)x) * 4 + (size_t)c] =
                        (GLubyte)((a[c] + a[4 + c] + b[c] + b[4 + c] + 2) / 4);
                }
        memcpy(img, half, (size_t)m * (size_t)m * 4);
    }
    glEnable(GL_TEXTURE_2D);
    free(img);
    free(half);
    return 0;
}

static void draw_frame(const triangle *tris, long count, enum mode mode, GLuint list,
                       int textured)
{
    /* The depth mask governs depth clears (4.2.3): on for the clear only. */
    if (translucent)
        glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (translucent)
        glDepthMask(GL_FALSE);
    if (mode == IMMEDIATE)
        draw_immediate(tris, count, textured);
    else if (mode == ARRAYS)
        glDrawArrays(GL_TRIANGLES, 0, (GLsizei)(3 * count));
    else
        glCallList(list);
    glFinish();
}

/* The vertex arrays of the arrays mode: positions, colours (RGB, or RGBA under
 * --translucent) and texture coordinates, one per vertex. */
static int make_arrays(const triangle *tris, long count, float **pos, GLubyte **rgb,
                       float **st)
{
    const int channels = translucent ? 4 : 3;
    *pos = malloc((size_t)(count ? count : 1) * 9 * sizeof **pos);
    *rgb = malloc((size_t)(count ? count : 1) * 3 * (size_t)channels);
    *st = malloc((size_t)(count ? count : 1) * 6 * sizeof **st);
    if (!*pos || !*rgb || !*st)
        return -1;
    for (long i = 0; i < count; i++)
        for (int j = 0; j < 3; j++) {
            for (int k = 0; k < 3; k++) {
                (*pos)[(i * 3 + j) * 3 + k] = tris[i].pos[j][k];
                (*rgb)[(i * 3 + j) * channels + k] = tris[i].rgb[j][k];
            }
            if (translucent)
                (*rgb)[(i * 3 + j) * 4 + 3] = TRANSLUCENT_ALPHA;
            (*st)[(i * 3 + j) * 2] = corner_st[j][0];
            (*st)[(i * 3 + j) * 2 + 1] = corner_st[j][1];
        }
    return 0;
}

/* A leg length as a fraction of the cube's edge: (0, 2]. */
static int parse_fraction(const char *val, double *out)
{
    char *end = NULL;
    double v = strtod(val, &end);
    if (!*val || *end || !(v > 0.0 && v <= 2.0))
        return 0;
    *out = v;
    return 1;
}

static int usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s [--size N | --width W --height H] [--count T] [--frames F]\n"
            "          [--seed S] [--leg L] [--mode immediate|arrays|list] [--nocopy]\n"
            "          [--split] [--report] [--texture] [--translucent] [--out file.png]\n",
            prog);
    return 2;
}

int main(int argc, char **argv)
{
    long width = 1024, height = 1024, count = 100000, frames = 5;
    unsigned long long seed = 1;
    const char *out = NULL;
    double leg_fraction = DEFAULT_LEG_FRACTION;
    enum mode mode = IMMEDIATE;
    int nocopy = 0, report = 0, split = 0, textured = 0;
    for (int i = 1; i < argc; i++) {
        const char *opt = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(opt, "--nocopy")) {
            nocopy = 1;
            continue;
        }
        if (!strcmp(opt, "--report")) {
            report = 1;
            continue;
        }
        if (!strcmp(opt, "--split")) {
            split = 1;
            continue;
        }
        if (!strcmp(opt, "--texture")) {
            textured = 1;
            continue;
        }
        if (!strcmp(opt, "--translucent")) {
            translucent = 1;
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
        else if (!strcmp(opt, "--count") && numeric) count = n;
        else if (!strcmp(opt, "--frames") && numeric) frames = n;
        else if (!strcmp(opt, "--seed") && numeric) seed = strtoull(val, NULL, 10);
        else if (!strcmp(opt, "--leg")) {
            if (!parse_fraction(val, &leg_fraction))
                return usage(argv[0]);
        }
        else if (!strcmp(opt, "--out")) out = val;
        else if (!strcmp(opt, "--mode") && !strcmp(val, "immediate")) mode = IMMEDIATE;
        else if (!strcmp(opt, "--mode") && !strcmp(val, "arrays")) mode = ARRAYS;
        else if (!strcmp(opt, "--mode") && !strcmp(val, "list")) mode = LIST;
        else return usage(argv[0]);
        i++;
    }
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384 || count < 0 ||
        frames < 1)
        return usage(argv[0]);

    triangle *tris = malloc((size_t)(count ? count : 1) * sizeof *tris);
    double *times = malloc((size_t)frames * sizeof *times);
    GLubyte *pixels = malloc((size_t)width * (size_t)height * 4);
    rank_report rr;
    if (!tris || !times || !pixels || rank_report_init(&rr, frames) != 0) {
        fprintf(stderr, "triangles: out of memory\n");
        return 1;
    }
    make_scene(tris, count, seed, leg_fraction);

#ifdef PGL_H
    if (split)
        pglStreams(PGL_PARTITIONED);
#else
    if (split)
        fprintf(stderr, "triangles: --split needs PGL; ignored\n");
#endif
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, (GLsizei)width,
                                   (GLsizei)height)) {
        fprintf(stderr, "triangles: cannot create an OSMesa context of %ldx%ld\n", width,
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
    if (translucent) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    /* Looking at a corner region from above and to the side: three faces show, and the
     * silhouette (a hexagon) spans most of the window. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(42.0, (double)width / (double)height, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.6, 2.0, 3.4, 0, 0, 0, 0, 1, 0);

    /* The whole scene is made on every rank (the same on each); --split then draws only
     * this rank's contiguous part of it. */
    const triangle *drawn = tris;
    long drawn_count = count;
#ifdef PGL_H
    if (split) {
        long a = count * pglRank() / pglSize(), b = count * (pglRank() + 1) / pglSize();
        drawn = tris + a;
        drawn_count = b - a;
    }
#endif
    float *pos = NULL, *st = NULL;
    GLubyte *rgb = NULL;
    GLuint list = 0;
    if (textured && load_texture() != 0) {
        fprintf(stderr, "triangles: out of memory\n");
        return 1;
    }
    if (mode == ARRAYS) {
        if (make_arrays(drawn, drawn_count, &pos, &rgb, &st) != 0) {
            fprintf(stderr, "triangles: out of memory\n");
            return 1;
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(translucent ? 4 : 3, GL_UNSIGNED_BYTE, 0, rgb);
        if (textured) {
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, 0, st);
        }
    } else if (mode == LIST) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        draw_immediate(drawn, drawn_count, textured);
        glEndList();
    }
#ifdef PGL_H
    if (nocopy)
        pglArraysStable(GL_TRUE);
#else
    if (nocopy)
        fprintf(stderr, "triangles: --nocopy needs PGL; ignored\n");
#endif

    draw_frame(drawn, drawn_count, mode, list, textured); /* warm-up: first-touch of buffers, JIT */
    /* Under PGL glFinish is collective, so rank 0's clock measures the whole frame. */
    for (long f = 0; f < frames; f++) {
        double t0 = sample_now_ms();
        draw_frame(drawn, drawn_count, mode, list, textured);
        times[f] = sample_now_ms() - t0;
        rank_report_frame(&rr, f);
    }
    qsort(times, (size_t)frames, sizeof *times, sample_cmp_double);
    double median = frames % 2 ? times[frames / 2]
                               : 0.5 * (times[frames / 2 - 1] + times[frames / 2]);

    GLenum err = glGetError();
    int status = 0;
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "triangles: GL error 0x%04x\n", (unsigned)err);
        status = 1;
    }
    if (rank0) {
        /* One line, key=value, for bench.sh to pick apart. */
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        static const char *const names[] = {"immediate", "arrays", "list"};
        printf("renderer=%s size=%ldx%ld triangles=%ld leg=%g frames=%ld mode=%s nocopy=%d "
               "split=%d texture=%d translucent=%d median_ms=%.3f min_ms=%.3f max_ms=%.3f maxrss_kb=%ld\n",
               (const char *)glGetString(GL_RENDERER), width, height, count, leg_fraction, frames,
               names[mode], nocopy, split, textured, translucent, median, times[0], times[frames - 1], ru.ru_maxrss);
        if (out && sample_write_png(out, pixels, (int)width, (int)height) != 0)
            status = 1;
    }

    if (report)
        rank_report_print(&rr, "triangles");
    else
        free(rr.stage_ms);

    if (list)
        glDeleteLists(list, 1);
    OSMesaDestroyContext(ctx);
    free(pos);
    free(rgb);
    free(st);
    free(pixels);
    free(times);
    free(tris);
    return status;
}
