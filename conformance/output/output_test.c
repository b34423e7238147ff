/* Frames to files, checked against the framebuffer: PGL_OUTPUT and pglWriteFrame write
 * PNG and PPM files that decode (libpng) to exactly what glReadPixels returns, the right
 * way up, with alpha in PNG when the context has it. An unchanged GL + OSMesa program
 * (it never calls MPI), run under mpirun at 1-4 ranks with either row ownership.
 *
 *   output_test frames DIR EXT FORMAT N   PGL_OUTPUT=DIR/f%03d.EXT set by the test: N
 *                                         frames, each file checked; then pglWriteFrame
 *                                         to DIR/w.png and DIR/w.ppm, checked
 *   output_test big DIR SIZE              a SIZE x SIZE frame by pglWriteFrame, PNG and
 *                                         PPM (the parallel write of a large image)
 *   output_test bad DIR                   refused patterns and names: GL_FALSE, a reason,
 *                                         no crash; then a good write still works
 *   output_test env DIR TEXT              two frames under whatever PGL_OUTPUT the test
 *                                         set (a refused pattern, a missing directory):
 *                                         the program goes on, rank 0's stderr holds TEXT
 *                                         once, and no frame file is made
 * Exit status 0 when every check passed; rank 0 checks and reports. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"

/* A decoded file: RGBA8, top row first; alpha 255 when the file has none. */
typedef struct image {
    int width, height, has_alpha;
    unsigned char *rgba;
} image;

static int read_png(const char *path, image *out)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path)) {
        fprintf(stderr, "%s: %s\n", path, im.message);
        return -1;
    }
    out->width = (int)im.width;
    out->height = (int)im.height;
    out->has_alpha = (im.format & PNG_FORMAT_FLAG_ALPHA) != 0;
    im.format = PNG_FORMAT_RGBA;
    out->rgba = malloc(PNG_IMAGE_SIZE(im));
    if (!out->rgba || !png_image_finish_read(&im, NULL, out->rgba, 0, NULL)) {
        fprintf(stderr, "%s: %s\n", path, im.message);
        free(out->rgba);
        return -1;
    }
    return 0;
}

static int read_ppm(const char *path, image *out)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    int w = 0, h = 0, maxval = 0;
    /* The header PGL writes: "P6\n<w> <h>\n255\n". */
    if (fscanf(f, "P6 %d %d %d", &w, &h, &maxval) != 3 || maxval != 255 || fgetc(f) != '\n' ||
        w <= 0 || h <= 0) {
        fclose(f);
        return -1;
    }
    size_t n = (size_t)w * (size_t)h;
    unsigned char *rgb = malloc(n * 3);
    out->rgba = malloc(n * 4);
    int ok = rgb && out->rgba && fread(rgb, 3, n, f) == n && fgetc(f) == EOF;
    fclose(f);
    if (ok)
        for (size_t i = 0; i < n; i++) {
            memcpy(out->rgba + 4 * i, rgb + 3 * i, 3);
            out->rgba[4 * i + 3] = 255;
        }
    free(rgb);
    out->width = w;
    out->height = h;
    out->has_alpha = 0;
    if (!ok) {
        free(out->rgba);
        out->rgba = NULL;
    }
    return ok ? 0 : -1;
}

static int read_image(const char *path, image *out)
{
    size_t n = strlen(path);
    return strcmp(path + n - 4, ".png") == 0 ? read_png(path, out) : read_ppm(path, out);
}

/* Compares a file with the framebuffer as glReadPixels gives it (bottom row first). */
static void check_file(const char *path, const unsigned char *fb, int w, int h,
                       int context_alpha)
{
    image im = {0};
    if (read_image(path, &im) != 0) {
        CHECK(0, "%s does not decode", path);
        return;
    }
    int png = strcmp(path + strlen(path) - 4, ".png") == 0;
    CHECK(im.width == w && im.height == h, "%s is %dx%d, not %dx%d", path, im.width,
          im.height, w, h);
    CHECK(im.has_alpha == (png && context_alpha), "%s: alpha %d, context alpha %d", path,
          im.has_alpha, context_alpha);
    long bad = 0;
    for (int y = 0; y < h && im.width == w && im.height == h; y++)
        for (int x = 0; x < w; x++) {
            const unsigned char *a = im.rgba + 4 * ((size_t)(h - 1 - y) * w + x);
            const unsigned char *b = fb + 4 * ((size_t)y * w + x);
            int channels = im.has_alpha ? 4 : 3;
            if (memcmp(a, b, (size_t)channels) != 0 && bad++ < 3)
                fprintf(stderr, "%s: pixel (%d, %d) file %d,%d,%d,%d framebuffer %d,%d,%d,%d\n",
                        path, x, y, a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
        }
    CHECK(bad == 0, "%s: %ld pixels differ from the framebuffer", path, bad);
    free(im.rgba);
}

/* Frame i: a clear with partial alpha, a smooth triangle and an off-centre quad (so a
 * flipped or mirrored file cannot pass), alpha varying over both. */
static void draw(int i, int w, int h)
{
    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.2f, 0.3f, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    float s = 0.05f * (float)(i % 5);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glVertex3f(0.05f + s, 0.05f, 0);
    glColor4f(0, 1, 0, 0.5f);
    glVertex3f(0.95f, 0.1f + s, 0);
    glColor4f(0, 0, 1, 0.0f);
    glVertex3f(0.4f, 0.9f, 0);
    glEnd();
    glBegin(GL_QUADS);
    glColor4f(1, 1, 0, 0.75f);
    glVertex3f(0.05f, 0.7f - s, 0.5f);
    glColor4f(1, 0, 1, 0.3f);
    glVertex3f(0.3f, 0.7f - s, 0.5f);
    glVertex3f(0.3f, 0.95f, -0.5f);
    glColor4f(0, 1, 1, 1.0f);
    glVertex3f(0.05f, 0.95f, -0.5f);
    glEnd();
}

static GLenum format_of(const char *name, int *alpha, int *bpp)
{
    *alpha = 1;
    *bpp = 4;
    if (strcmp(name, "rgb") == 0) {
        *alpha = 0;
        *bpp = 3;
        return OSMESA_RGB;
    }
    if (strcmp(name, "bgra") == 0)
        return OSMESA_BGRA;
    return OSMESA_RGBA;
}

static unsigned char *read_framebuffer(int w, int h)
{
    unsigned char *fb = malloc((size_t)w * h * 4);
    if (fb) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    }
    return fb;
}

static int frames(const char *dir, const char *ext, const char *fmt, int n)
{
    const int w = 203, h = 157; /* odd sizes: rows do not divide evenly among ranks */
    int alpha, bpp;
    GLenum format = format_of(fmt, &alpha, &bpp);
    OSMesaContext ctx = OSMesaCreateContextExt(format, 24, 0, 0, NULL);
    void *buf = calloc((size_t)w * h, (size_t)bpp);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 1;
    char path[1200];
    /* Files of an earlier run go first. Every rank removes them before its first frame
     * end, and no file is written before every rank has reached that collective. */
    for (int i = 0; i <= n + 1; i++) {
        snprintf(path, sizeof path, "%s/f%03d.%s", dir, i, ext);
        remove(path);
    }
    for (int i = 0; i < n; i++) {
        draw(i, w, h);
        glFinish(); /* PGL_OUTPUT writes frame i here */
        unsigned char *fb = read_framebuffer(w, h); /* an empty frame: not written */
        snprintf(path, sizeof path, "%s/f%03d.%s", dir, i, ext);
        if (pglRank() == 0)
            check_file(path, fb, w, h, alpha);
        free(fb);
    }
    if (pglRank() == 0) {
        snprintf(path, sizeof path, "%s/f%03d.%s", dir, n, ext);
        struct stat st;
        CHECK(stat(path, &st) != 0, "%s written for a frame that drew nothing", path);
    }
    /* pglWriteFrame, both formats, on a frame of its own. */
    draw(7, w, h);
    const char *exts[2] = {"png", "ppm"};
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/w.%s", dir, exts[k]);
        GLboolean ok = pglWriteFrame(path);
        CHECK(ok == GL_TRUE, "pglWriteFrame(%s): %s", path, pglLastMessage());
        unsigned char *fb = read_framebuffer(w, h);
        if (pglRank() == 0 && ok)
            check_file(path, fb, w, h, alpha);
        free(fb);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

static int big(const char *dir, int size)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char *buf = malloc((size_t)size * size * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, size, size))
        return 1;
    draw(3, size, size);
    char path[1200];
    const char *exts[2] = {"png", "ppm"};
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/big.%s", dir, exts[k]);
        GLboolean ok = pglWriteFrame(path);
        CHECK(ok == GL_TRUE, "pglWriteFrame(%s): %s", path, pglLastMessage());
        /* The application's buffer (RGBA, row 0 at the bottom) is the framebuffer. */
        if (pglRank() == 0 && ok)
            check_file(path, buf, size, size, 1);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

static int bad(const char *dir)
{
    const int w = 64, h = 48;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    void *buf = calloc((size_t)w * h, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 1;
    static char longname[2100];
    memset(longname, 'a', 2000);
    strcpy(longname + 2000, "%d.png");
    const char *refused[] = {
        "f.png", "f%d%d.png", "f%s.png", "f%5.2d.png", "f%ld.png", "f%d.jpg", "f%d", "%",
        "f%d.png%", "f%x.png", "f%-5d.png", "f%099d.png", "f%0d.png", "f%n.png", "f%d.png.",
        "%d", "", longname,
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        pglWriteFrame(NULL); /* clears nothing, but sets a message: reset it below */
        GLboolean ok = pglOutputPattern(refused[i]);
        if (refused[i][0] == '\0') {
            CHECK(ok == GL_TRUE, "\"\" turns output off");
            continue;
        }
        CHECK(ok == GL_FALSE, "pattern %.40s accepted", refused[i]);
        CHECK(strstr(pglLastMessage(), "pglOutputPattern") != NULL, "pattern %.40s: message %s",
              refused[i], pglLastMessage());
        if (pglRank() == 0)
            printf("refused %.40s: %s\n", refused[i], pglLastMessage());
    }
    CHECK(pglOutputPattern("f%%_%05d.png") == GL_TRUE, "%%%% and %%05d accepted");
    CHECK(pglOutputPattern(NULL) == GL_TRUE, "NULL turns output off");

    char path[1200];
    draw(1, w, h);
    snprintf(path, sizeof path, "%s/no/such/dir/x.png", dir);
    CHECK(pglWriteFrame(path) == GL_FALSE, "a missing directory is refused");
    CHECK(strstr(pglLastMessage(), "cannot open") != NULL, "message: %s", pglLastMessage());
    if (pglRank() == 0)
        printf("missing directory: %s\n", pglLastMessage());
    snprintf(path, sizeof path, "%s/x.gif", dir);
    CHECK(pglWriteFrame(path) == GL_FALSE, "x.gif refused");
    CHECK(strstr(pglLastMessage(), ".png or .ppm") != NULL, "message: %s", pglLastMessage());
    CHECK(pglWriteFrame(NULL) == GL_FALSE, "NULL refused");
    CHECK(pglWriteFrame(".png") == GL_FALSE, "a bare extension refused");
    glBegin(GL_POINTS);
    CHECK(pglWriteFrame("inside.png") == GL_FALSE, "refused between glBegin and glEnd");
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION, "GL_INVALID_OPERATION inside glBegin");
    /* Nothing is broken: a good write, and a file that already exists is replaced whole
     * (a longer old file must not keep its tail). */
    snprintf(path, sizeof path, "%s/after.ppm", dir);
    FILE *f = pglRank() == 0 ? fopen(path, "wb") : NULL;
    if (f) {
        for (int i = 0; i < 100000; i++)
            fputc('x', f);
        fclose(f);
    }
    CHECK(pglWriteFrame(path) == GL_TRUE, "a good write after the bad ones: %s",
          pglLastMessage());
    unsigned char *fb = read_framebuffer(w, h);
    if (pglRank() == 0)
        check_file(path, fb, w, h, 1);
    free(fb);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

static int env_run(const char *dir, const char *expect)
{
    const int w = 32, h = 32;
    /* Rank 0's diagnostics go to a file, read back at the end. */
    char log[1200];
    snprintf(log, sizeof log, "%s/stderr.txt", dir);
    if (getenv("OMPI_COMM_WORLD_RANK") == NULL || atoi(getenv("OMPI_COMM_WORLD_RANK")) == 0)
        if (!freopen(log, "w", stderr))
            return 1;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    void *buf = calloc((size_t)w * h, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 1;
    for (int i = 0; i < 2; i++) {
        draw(i, w, h);
        glFinish();
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    if (pglRank() == 0) {
        fflush(stderr);
        FILE *f = fopen(log, "r");
        char text[8192] = "";
        size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
        text[n] = '\0';
        if (f)
            fclose(f);
        printf("rank 0 said: %s", text);
        char *first = strstr(text, expect);
        CHECK(first != NULL, "stderr lacks \"%s\"", expect);
        CHECK(!first || !strstr(first + 1, expect), "\"%s\" said more than once", expect);
        char frame0[1200];
        snprintf(frame0, sizeof frame0, "%s/f000.png", dir);
        struct stat st;
        CHECK(stat(frame0, &st) != 0, "%s was written", frame0);
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: see the comment at the top of output_test.c\n");
        return 2;
    }
    const char *mode = argv[1], *dir = argv[2];
    mkdir(dir, 0777); /* PGL creates no directories; the test makes its own */
    int rc = 2;
    if (strcmp(mode, "frames") == 0 && argc == 6)
        rc = frames(dir, argv[3], argv[4], atoi(argv[5]));
    else if (strcmp(mode, "big") == 0 && argc == 4)
        rc = big(dir, atoi(argv[3]));
    else if (strcmp(mode, "bad") == 0)
        rc = bad(dir);
    else if (strcmp(mode, "env") == 0 && argc == 4)
        rc = env_run(dir, argv[3]);
    if (rc == 0 && failures)
        rc = 1;
    if (pglRank() == 0)
        printf("%s: %s (%d failures)\n", mode, rc == 0 ? "passed" : "FAILED", failures);
    return rc;
}
