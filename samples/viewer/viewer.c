/* viewer: Crockett 1994's interactive geometry viewer (section 5.1): loads a mesh from an
 * OBJ file, draws it lit, and is turned and zoomed from pgl-view while it runs.
 *
 *   mpirun -np 2 viewer [--obj FILE.obj] [--size W H] [--frames N] [--out last.png]
 *                       [--listen [HOST:]PORT] [--arrays] [--report]
 *   pgl-view 127.0.0.1:PORT
 *   defaults: the wing-and-body mesh generated at build time, 800x640, 60 frames
 *             (with --listen: until Q from the viewer), a display list
 *
 * Partitioned streams, as Crockett 1994's PGL is used (section 4.4 and 5: SPMD, the object
 * database distributed over the processors, "operations which set global state ... must
 * be performed cooperatively"): every rank reads the file, but keeps and draws only its
 * own contiguous share of the triangles, so recording, transform and lighting each cost
 * a rank 1/p of the mesh, where replicated streams would make every rank record all of
 * it. What every rank must agree on (viewport, clear, the view, which follows from the
 * same viewer events on every rank) is computed the same everywhere from the whole
 * file's bounding box. The share is built once, into a display list (or, with --arrays,
 * kept as vertex arrays drawn each frame, with PGL's no-copy promise).
 *
 * Input from pgl-view (pglPollEvent: every rank receives the same events at the same
 * frame end): drag with the left button or the arrow keys to turn, wheel or + and - to
 * zoom, space to pause the slow turning, R to reset, Q or Escape to end the run.
 *
 * The frames are timed (frame start to glFinish, rank 0's clock; glFinish is collective)
 * and one key=value line gives the median, fastest and slowest ms per frame; --report
 * adds every rank's stage times and memory (samples/common/rank_report.h). The same
 * source builds against Mesa (viewer_mesa: one process, no stream, for comparison). */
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

#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif
#include "obj_mesh.h"
#include "rank_report.h"
#include "sample_util.h"

#ifndef VIEWER_DEFAULT_OBJ
#define VIEWER_DEFAULT_OBJ "wing.obj"
#endif

typedef struct view {
    double yaw, pitch, zoom; /* zoom: distance over the mesh's radius */
    int spinning, dragging;
    float last_x, last_y;
} view;

static const view initial_view = {-35.0, 25.0, 2.4, 1, 0, 0.0f, 0.0f};

typedef struct scene {
    double centre[3], radius;
    GLuint list;       /* the share as a display list, or 0 with --arrays */
    float *vertices;   /* the share as GL_N3F_V3F, kept with --arrays */
    size_t share;      /* triangles this rank draws */
} scene;

/* Rank r of p draws triangles [r n / p, (r + 1) n / p): contiguous, like the blocks of
 * an application's own data decomposition, and equal in count to within one. */
static int build_scene(obj_mesh *mesh, int rank, int ranks, int arrays, scene *s)
{
    float lo[3], hi[3];
    obj_mesh_bounds(mesh, lo, hi);
    double r2 = 0.0;
    for (int k = 0; k < 3; k++) {
        s->centre[k] = 0.5 * ((double)lo[k] + hi[k]);
        double h = 0.5 * ((double)hi[k] - lo[k]);
        r2 += h * h;
    }
    s->radius = sqrt(r2) > 1e-20 ? sqrt(r2) : 1.0;

    size_t n = mesh->ntris;
    size_t first = (size_t)((unsigned long long)n * (unsigned)rank / (unsigned)ranks);
    size_t last = (size_t)((unsigned long long)n * (unsigned)(rank + 1) / (unsigned)ranks);
    s->share = last - first;
    s->vertices = malloc((s->share ? s->share : 1) * 18 * sizeof(float));
    if (!s->vertices || obj_mesh_expand(mesh, first, s->share, s->vertices) != 0) {
        fprintf(stderr, "viewer: out of memory for %zu triangles\n", s->share);
        return -1;
    }
    glInterleavedArrays(GL_N3F_V3F, 0, s->vertices);
    if (arrays)
        return 0;
    /* GL copies the arrays' contents into the list at compile time (GL 1.1 5.4). */
    s->list = glGenLists(1);
    glNewList(s->list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, (GLsizei)(3 * s->share));
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    free(s->vertices);
    s->vertices = NULL;
    return 0;
}

static void setup_lighting(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    /* Meshes from files are not always consistently wound: light both sides. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    GLfloat ambient[4] = {0.18f, 0.18f, 0.2f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    GLfloat key[4] = {0.85f, 0.85f, 0.8f, 1.0f}, fill[4] = {0.25f, 0.3f, 0.4f, 1.0f};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
    glLightfv(GL_LIGHT0, GL_SPECULAR, key);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    GLfloat body[4] = {0.72f, 0.74f, 0.78f, 1.0f}, shine[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    GLfloat under[4] = {0.6f, 0.35f, 0.3f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, body);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, under);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shine);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
}

static void draw(const scene *s, const view *v, int w, int h)
{
    glViewport(0, 0, w, h);
    glClearColor(0.07f, 0.09f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    double dist = v->zoom * s->radius;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, (double)w / h, dist - 1.05 * s->radius, dist + 1.05 * s->radius);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Lights fixed to the camera: the model turns under them. */
    GLfloat key[4] = {0.4f, 0.8f, 0.6f, 0.0f}, fill[4] = {-0.6f, -0.3f, 0.4f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glTranslated(0.0, 0.0, -dist);
    glRotated(v->pitch, 1.0, 0.0, 0.0);
    glRotated(v->yaw, 0.0, 1.0, 0.0);
    glTranslated(-s->centre[0], -s->centre[1], -s->centre[2]);
    if (s->list)
        glCallList(s->list);
    else
        glDrawArrays(GL_TRIANGLES, 0, (GLsizei)(3 * s->share));
}

#ifdef PGL_H
/* GLFW key codes, as pgl-view sends them. */
enum { KEY_ESCAPE = 256, KEY_RIGHT = 262, KEY_LEFT, KEY_DOWN, KEY_UP, KEY_KP_SUBTRACT = 333,
       KEY_KP_ADD = 334 };

static void handle(view *v, const PGLevent *e, int *quit)
{
    switch (e->type) {
    case PGL_EVENT_KEY:
        if (e->action == 0) /* release */
            break;
        switch (e->key) {
        case 'Q': case KEY_ESCAPE: *quit = 1; break;
        case ' ': v->spinning = !v->spinning; break;
        case 'R': *v = initial_view; break;
        case '=': case '+': case KEY_KP_ADD: v->zoom *= 0.9; break;
        case '-': case KEY_KP_SUBTRACT: v->zoom /= 0.9; break;
        case KEY_RIGHT: v->yaw += 5.0; break;
        case KEY_LEFT: v->yaw -= 5.0; break;
        case KEY_DOWN: v->pitch += 5.0; break;
        case KEY_UP: v->pitch -= 5.0; break;
        }
        break;
    case PGL_EVENT_BUTTON:
        if (e->key == 0) {
            v->dragging = e->action == 1;
            v->last_x = e->x;
            v->last_y = e->y;
        }
        break;
    case PGL_EVENT_MOTION:
        if (v->dragging) {
            v->yaw += 0.4 * (e->x - v->last_x);
            v->pitch -= 0.4 * (e->y - v->last_y); /* image y grows upwards */
            v->last_x = e->x;
            v->last_y = e->y;
        }
        break;
    case PGL_EVENT_SCROLL:
        v->zoom *= pow(0.9, e->y);
        break;
    }
    /* Never inside the mesh's sphere (the near plane would cross it), never lost. */
    if (!(v->zoom >= 1.2))
        v->zoom = 1.2;
    if (v->zoom > 20.0)
        v->zoom = 20.0;
    if (v->pitch > 90.0)
        v->pitch = 90.0;
    if (v->pitch < -90.0)
        v->pitch = -90.0;
}
#endif

static int usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s [--obj FILE.obj] [--size W H] [--frames N] [--out last.png]\n"
            "          [--listen [HOST:]PORT] [--arrays] [--report]\n",
            prog);
    return 2;
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long n = strtol(s, &end, 10);
    if (!*s || *end || n < lo || n > hi)
        return -1;
    *out = n;
    return 0;
}

int main(int argc, char **argv)
{
    const char *obj = VIEWER_DEFAULT_OBJ, *out = NULL, *listen = NULL;
    long w = 800, h = 640, frames = -1;
    int arrays = 0, report = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = argc - i - 1;
        if (!strcmp(a, "--obj") && more >= 1) obj = argv[++i];
        else if (!strcmp(a, "--out") && more >= 1) out = argv[++i];
        else if (!strcmp(a, "--listen") && more >= 1) listen = argv[++i];
        else if (!strcmp(a, "--frames") && more >= 1) {
            if (parse_long(argv[++i], 0, 100000000, &frames) != 0)
                return usage(argv[0]);
        } else if (!strcmp(a, "--size") && more >= 2) {
            if (parse_long(argv[i + 1], 1, 16384, &w) != 0 ||
                parse_long(argv[i + 2], 1, 16384, &h) != 0)
                return usage(argv[0]);
            i += 2;
        } else if (!strcmp(a, "--arrays")) arrays = 1;
        else if (!strcmp(a, "--report")) report = 1;
        else return usage(argv[0]);
    }
    /* Default: a fixed run, or until Q when a viewer may attach. */
    if (frames < 0)
        frames = listen ? 0 : 60;
#ifndef PGL_H
    if (listen) {
        fprintf(stderr, "viewer: --listen needs the PGL build\n");
        return 2;
    }
#endif

    /* Every rank reads the file itself (the faces index the whole vertex list). A bad
     * file fails the same way on every rank, before any collective call. */
    obj_mesh mesh;
    char err[512];
    double t_load = sample_now_ms();
    if (obj_mesh_load(obj, &mesh, err, sizeof err) != 0) {
        fprintf(stderr, "viewer: %s\n", err);
        return 1;
    }
    t_load = sample_now_ms() - t_load;

    GLubyte *pixels = malloc((size_t)w * (size_t)h * 4);
    long timed = frames > 0 ? frames : 1000; /* an open-ended run times its first 1000 */
    double *times = malloc((size_t)timed * sizeof *times);
    rank_report rr;
    if (!pixels || !times || rank_report_init(&rr, timed) != 0) {
        fprintf(stderr, "viewer: out of memory\n");
        return 1;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, (GLsizei)w, (GLsizei)h)) {
        fprintf(stderr, "viewer: cannot create an OSMesa context of %ldx%ld\n", w, h);
        return 1;
    }
    int rank = 0, ranks = 1;
#ifdef PGL_H
    pglStreams(PGL_PARTITIONED);
    rank = pglRank();
    ranks = pglSize();
    if (listen && pglListen(listen) != 0) {
        fprintf(stderr, "viewer: bad --listen address %s\n", listen);
        return 2;
    }
    if (arrays)
        pglArraysStable(GL_TRUE); /* the share's arrays live until the end of the run */
#endif

    glEnable(GL_DEPTH_TEST);
    setup_lighting();
    scene s = {{0, 0, 0}, 1.0, 0, NULL, 0};
    if (build_scene(&mesh, rank, ranks, arrays, &s) != 0)
        return 1; /* the others would wait at the first frame end: end the job */
    if (rank == 0)
        printf("viewer: %s: %zu vertices, %zu normals, %zu faces, %zu triangles; "
               "%d rank(s), rank 0 draws %zu; read in %.0f ms\n",
               obj, mesh.npos, mesh.nnormal, mesh.polygons, mesh.ntris, ranks, s.share,
               t_load);
    size_t total_tris = mesh.ntris;
    obj_mesh_free(&mesh);

    view v = initial_view;
    int quit = 0, status = 0;
    long f = 0, n_timed = 0;
    for (; !quit && (frames == 0 || f < frames); f++) {
        double t0 = sample_now_ms();
        draw(&s, &v, (int)w, (int)h);
        glFinish(); /* collective: every rank; the stream goes out, events come in */
        if (n_timed < timed) {
            times[n_timed] = sample_now_ms() - t0;
            rank_report_frame(&rr, n_timed);
            n_timed++;
        }
#ifdef PGL_H
        PGLevent e;
        while (pglPollEvent(&e))
            handle(&v, &e, &quit);
#endif
        if (v.spinning)
            v.yaw += 1.5;
    }
    GLenum glerr = glGetError();
    if (glerr != GL_NO_ERROR) {
        fprintf(stderr, "viewer: GL error 0x%04x\n", (unsigned)glerr);
        status = 1;
    }
    if (rank == 0) {
        qsort(times, (size_t)n_timed, sizeof *times, sample_cmp_double);
        double median = n_timed == 0 ? 0.0
                        : n_timed % 2 ? times[n_timed / 2]
                                      : 0.5 * (times[n_timed / 2 - 1] + times[n_timed / 2]);
        printf("renderer=%s size=%ldx%ld triangles=%zu ranks=%d mode=%s frames=%ld "
               "median_ms=%.3f min_ms=%.3f max_ms=%.3f%s\n",
               (const char *)glGetString(GL_RENDERER), w, h, total_tris, ranks,
               arrays ? "arrays" : "list", f, median, n_timed ? times[0] : 0.0,
               n_timed ? times[n_timed - 1] : 0.0, quit ? " quit=viewer" : "");
        fflush(stdout);
        /* Partitioned streams: rank 0's buffer receives the image. */
        if (out && sample_write_png(out, pixels, (int)w, (int)h) != 0)
            status = 1;
    }
    rr.frames = n_timed;
    if (report && n_timed > 0)
        rank_report_print(&rr, "viewer");
    else
        free(rr.stage_ms);

    if (s.list)
        glDeleteLists(s.list, 1);
    OSMesaDestroyContext(ctx);
    free(s.vertices);
    free(times);
    free(pixels);
    return status;
}
