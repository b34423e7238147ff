/* spin: Crockett 1994's interactive geometry viewer, in small. A lit scene (a ring of
 * coloured quads around a sphere, on a grid floor) rendered by every rank together and
 * streamed to pgl-view; the viewer turns it (drag with the left button, or the arrow
 * keys), zooms it (wheel, or + and -), pauses its turning (space), resets it (R), and
 * ends the run (Q or Escape).
 *
 *   mpirun -np 2 spin [--listen ADDR] [--size W H] [--frames N] [--still K]
 *                     [--sleep-ms MS] [--codec rle|zlib|lz4] [--ppm FILE] [--log] [--stats]
 *                     [--scene spin|field] [--hashes] [--resize K W H]
 *   pgl-view 127.0.0.1:PORT              (the port spin prints, or the one given)
 *
 * An unchanged GL + OSMesa program, plus GL/pgl.h for the stream: every rank makes the
 * same calls (replicated streams), and every rank receives the same viewer events at the
 * same frame end (pglPollEvent), so the ranks' scenes stay identical. --frames ends the
 * run after N frames (0: only Q ends it); --still K stops the turning after frame K;
 * --ppm writes rank 0's last frame; --log prints every event each rank receives, with
 * its frame; --stats prints the stream's figures at the end; --hashes prints, on rank 0,
 * "hash N H" for every frame N (H as pgl-view -v prints it: FNV-1a of the RGBA rows);
 * --resize K W H renders at W x H from frame K on (a new buffer bound with
 * OSMesaMakeCurrent: the stream, and a viewer's window, take the new size). --scene field draws, instead
 * of the lit scene, one smooth-shaded quad over the whole window whose colours change
 * every frame: nearly free to render, while every pixel of every frame changes, so the
 * stream (coding, socket, viewer) is the limit; the benchmark measures both. */
#define _POSIX_C_SOURCE 200809L /* nanosleep */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>

static const double PI = 3.14159265358979323846;

typedef struct view {
    double yaw, pitch, distance;
    int spinning;
    int dragging;
    float last_x, last_y;
} view;

static void sphere(double r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        double a0 = PI * (-0.5 + (double)i / stacks), a1 = PI * (-0.5 + (double)(i + 1) / stacks);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double b = 2 * PI * j / slices;
            glNormal3d(cos(a0) * cos(b), sin(a0), cos(a0) * sin(b));
            glVertex3d(r * cos(a0) * cos(b), r * sin(a0), r * cos(a0) * sin(b));
            glNormal3d(cos(a1) * cos(b), sin(a1), cos(a1) * sin(b));
            glVertex3d(r * cos(a1) * cos(b), r * sin(a1), r * cos(a1) * sin(b));
        }
        glEnd();
    }
}

static void ring(void)
{
    const int n = 36;
    glBegin(GL_QUADS);
    for (int i = 0; i < n; i++) {
        double a0 = 2 * PI * i / n, a1 = 2 * PI * (i + 1) / n;
        double h = (double)i / n;
        glColor3d(0.5 + 0.5 * cos(2 * PI * h), 0.5 + 0.5 * cos(2 * PI * (h - 1.0 / 3)),
                  0.5 + 0.5 * cos(2 * PI * (h - 2.0 / 3)));
        glNormal3d(cos((a0 + a1) / 2), 0, sin((a0 + a1) / 2));
        glVertex3d(2.2 * cos(a0), -0.3, 2.2 * sin(a0));
        glVertex3d(2.2 * cos(a1), -0.3, 2.2 * sin(a1));
        glVertex3d(2.2 * cos(a1), 0.3, 2.2 * sin(a1));
        glVertex3d(2.2 * cos(a0), 0.3, 2.2 * sin(a0));
    }
    glEnd();
}

static void floor_grid(void)
{
    glDisable(GL_LIGHTING);
    glColor3d(0.35, 0.4, 0.45);
    glBegin(GL_LINES);
    for (int i = -6; i <= 6; i++) {
        glVertex3d(i * 0.5, -1.2, -3);
        glVertex3d(i * 0.5, -1.2, 3);
        glVertex3d(-3, -1.2, i * 0.5);
        glVertex3d(3, -1.2, i * 0.5);
    }
    glEnd();
    glEnable(GL_LIGHTING);
}

static void draw(const view *v, int w, int h)
{
    glViewport(0, 0, w, h);
    glClearColor(0.08f, 0.1f, 0.16f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)w / h, 0.5, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(0, 0, -v->distance);
    glRotated(v->pitch, 1, 0, 0);
    glRotated(v->yaw, 0, 1, 0);
    GLfloat light[4] = {0.4f, 1.0f, 0.7f, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    floor_grid();
    glColor3d(0.85, 0.8, 0.7);
    sphere(1.0, 32, 16);
    ring();
}

/* The stream's worst case that costs little to render: frames alternate between two
 * pictures that differ at nearly every pixel, so every pixel changes every frame, and in
 * each the three channels' gradients run different ways, so neighbouring pixels seldom
 * repeat. Alternating is also the hardest test of the coders' references: a rank whose
 * reference row were stale (older than the last frame sent) would code as unchanged
 * pixels that the viewer has changed. */
static void draw_field(long f, int w, int h)
{
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const double t = f % 2 ? 5.0 : 1.0;
    static const double corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        double a = t * (1 + 0.3 * i) + 1.7 * i;
        glColor3d(0.5 + 0.5 * sin(a), 0.5 + 0.5 * sin(1.3 * a + 2), 0.5 + 0.5 * sin(0.7 * a + 4));
        glVertex2d(corner[i][0], corner[i][1]);
    }
    glEnd();
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
}

static void handle(view *v, const PGLevent *e, int *quit)
{
    switch (e->type) {
    case PGL_EVENT_KEY:
        if (e->action == 0)
            break;
        switch (e->key) {
        case 'Q': case 256 /* Escape */: *quit = 1; break;
        case ' ': v->spinning = !v->spinning; break;
        case 'R': v->yaw = 30; v->pitch = 20; v->distance = 8; break;
        case '=': case '+': case 334 /* keypad + */: v->distance *= 0.9; break;
        case '-': case 333 /* keypad - */: v->distance /= 0.9; break;
        case 262 /* right */: v->yaw += 5; break;
        case 263 /* left */: v->yaw -= 5; break;
        case 264 /* down */: v->pitch += 5; break;
        case 265 /* up */: v->pitch -= 5; break;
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
            v->yaw += 0.5 * (e->x - v->last_x);
            v->pitch -= 0.5 * (e->y - v->last_y);
            v->last_x = e->x;
            v->last_y = e->y;
        }
        break;
    case PGL_EVENT_SCROLL:
        v->distance *= pow(0.9, e->y);
        break;
    }
    if (v->distance < 3)
        v->distance = 3;
    if (v->distance > 30)
        v->distance = 30;
}

static unsigned long long image_hash(const unsigned char *rgba, int w, int h)
{
    unsigned long long v = 14695981039346656037ull;
    for (size_t i = 0; i < (size_t)w * h * 4; i++)
        v = (v ^ rgba[i]) * 1099511628211ull;
    return v;
}

static void write_ppm(const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return;
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        for (int x = 0; x < w; x++)
            fwrite(rgba + ((size_t)y * w + x) * 4, 1, 3, f);
    fclose(f);
}

int main(int argc, char **argv)
{
    int w = 640, h = 480, log = 0, stats = 0;
    long frames = 0, still = -1, sleep_ms = 0;
    const char *listen = NULL, *ppm = NULL, *codec = NULL;
    int field = 0, hashes = 0, resize_w = 0, resize_h = 0;
    long resize_at = -1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--size") && i + 2 < argc) {
            w = atoi(argv[++i]);
            h = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--listen") && i + 1 < argc) {
            listen = argv[++i];
        } else if (!strcmp(argv[i], "--frames") && i + 1 < argc) {
            frames = atol(argv[++i]);
        } else if (!strcmp(argv[i], "--still") && i + 1 < argc) {
            still = atol(argv[++i]);
        } else if (!strcmp(argv[i], "--sleep-ms") && i + 1 < argc) {
            sleep_ms = atol(argv[++i]);
        } else if (!strcmp(argv[i], "--codec") && i + 1 < argc) {
            codec = argv[++i];
        } else if (!strcmp(argv[i], "--ppm") && i + 1 < argc) {
            ppm = argv[++i];
        } else if (!strcmp(argv[i], "--scene") && i + 1 < argc &&
                   (!strcmp(argv[i + 1], "spin") || !strcmp(argv[i + 1], "field"))) {
            field = !strcmp(argv[++i], "field");
        } else if (!strcmp(argv[i], "--resize") && i + 3 < argc) {
            resize_at = atol(argv[++i]);
            resize_w = atoi(argv[++i]);
            resize_h = atoi(argv[++i]);
            if (resize_w <= 0 || resize_h <= 0)
                return 2;
        } else if (!strcmp(argv[i], "--hashes")) {
            hashes = 1;
        } else if (!strcmp(argv[i], "--log")) {
            log = 1;
        } else if (!strcmp(argv[i], "--stats")) {
            stats = 1;
        } else {
            fprintf(stderr, "spin: unknown argument %s (see the source's header)\n", argv[i]);
            return 2;
        }
    }
    if (w <= 0 || h <= 0)
        return 2;
    unsigned char *buf = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "spin: no context\n");
        return 1;
    }
    if (listen && pglListen(listen) != 0) {
        fprintf(stderr, "spin: bad --listen address %s\n", listen);
        return 2;
    }
    if (codec)
        pglStreamCodec(!strcmp(codec, "zlib") ? PGL_CODEC_ZLIB
                       : !strcmp(codec, "lz4") ? PGL_CODEC_LZ4 : PGL_CODEC_RLE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);

    view v = {30, 20, 8, 1, 0, 0, 0};
    int quit = 0;
    long f = 0;
    for (; !quit && (frames == 0 || f < frames); f++) {
        if (f == resize_at) {
            unsigned char *b = realloc(buf, (size_t)resize_w * resize_h * 4);
            if (!b || !OSMesaMakeCurrent(ctx, b, GL_UNSIGNED_BYTE, resize_w, resize_h)) {
                fprintf(stderr, "spin: cannot resize to %dx%d\n", resize_w, resize_h);
                return 1;
            }
            buf = b;
            w = resize_w;
            h = resize_h;
        }
        if (field)
            draw_field(still >= 0 && f > still ? still : f, w, h); /* --still holds it too */
        else
            draw(&v, w, h);
        glFinish(); /* the frame end: every rank, the stream goes out, events come in */
        if (hashes && pglRank() == 0)
            printf("hash %ld %016llx\n", f + 1, image_hash(buf, w, h));
        PGLevent e;
        while (pglPollEvent(&e)) {
            if (log)
                printf("rank %d frame %lu event type %d action %d key %d x %.1f y %.1f\n",
                       pglRank(), e.frame, e.type, e.action, e.key, e.x, e.y);
            handle(&v, &e, &quit);
        }
        if (log)
            fflush(stdout);
        if (v.spinning && (still < 0 || f < still))
            v.yaw += 2;
        if (sleep_ms > 0) {
            struct timespec ts = {sleep_ms / 1000, (sleep_ms % 1000) * 1000000L};
            nanosleep(&ts, NULL);
        }
    }
    if (ppm && pglRank() == 0)
        write_ppm(ppm, buf, w, h);
    if (stats && pglRank() == 0) {
        PGLstreamstats s;
        pglGetStreamStats(&s);
        printf("spin: %ld frames; stream: sent %lu (key %lu), dropped %lu, %llu bytes, "
               "last frame %llu bytes, connections %lu, rejected %lu, events %lu; last frame "
               "end: stream %.2f ms (encode %.2f ms, gather %.2f ms, send %.2f ms)\n",
               f, s.frames_sent, s.key_frames, s.frames_dropped, s.bytes_sent,
               s.last_frame_bytes, s.connections, s.rejected, s.events, 1e3 * s.frame_seconds,
               1e3 * s.encode_seconds, 1e3 * s.gather_seconds, 1e3 * s.send_seconds);
    }
    printf("spin: rank %d ended at frame %ld%s\n", pglRank(), f, quit ? " (quit from the viewer)" : "");
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
