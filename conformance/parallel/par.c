/* Helpers shared by the parallel tests (see par.h). */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include "par.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int par_rank, par_size = 1;
static int failures;

void par_init(int *argc, char ***argv)
{
    MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &par_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &par_size);
}

int par_finish(void)
{
    int total = 0;
    MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    if (par_rank == 0)
        printf("%s: %d failure(s) over %d rank(s)\n", total ? "FAIL" : "PASS", total,
               par_size);
    MPI_Finalize();
    return total ? 1 : 0;
}

int par_check(int ok, const char *file, int line, const char *fmt, ...)
{
    if (ok)
        return 1;
    failures++;
    fprintf(stderr, "[rank %d] %s:%d: ", par_rank, file, line);
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return 0;
}

void par_ctx_open(par_ctx *c, int w, int h)
{
    c->w = w;
    c->h = h;
    /* A stencil buffer too, so that disagreeing stencil state can be shown. */
    c->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    c->buf = calloc((size_t)w * (size_t)h, 4);
    if (!c->ctx || !c->buf || !OSMesaMakeCurrent(c->ctx, c->buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "[rank %d] cannot make a %dx%d context\n", par_rank, w, h);
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    OSMesaPixelStore(OSMESA_Y_UP, 1);
}

void par_ctx_close(par_ctx *c)
{
    OSMesaDestroyContext(c->ctx);
    free(c->buf);
    memset(c, 0, sizeof *c);
}

void par_pixel_space(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void par_draw_rect(const par_rect *r)
{
    glColor3ub(r->rgb[0], r->rgb[1], r->rgb[2]);
    /* glOrtho(..., -1, 1) looks down -z: eye z = -z is normalized z = z, window depth
     * (1 + z) / 2. */
    float ez = -r->z;
    glBegin(GL_QUADS);
    glVertex3f((float)r->x0, (float)r->y0, ez);
    glVertex3f((float)r->x1, (float)r->y0, ez);
    glVertex3f((float)r->x1, (float)r->y1, ez);
    glVertex3f((float)r->x0, (float)r->y1, ez);
    glEnd();
}

void par_image_init(par_image *im, int w, int h, const uint8_t rgba[4])
{
    im->w = w;
    im->h = h;
    im->px = malloc((size_t)w * (size_t)h * 4);
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
        memcpy(im->px + 4 * i, rgba, 4);
}

void par_image_free(par_image *im)
{
    free(im->px);
    im->px = NULL;
}

void par_image_rect(par_image *im, float *dep, GLenum func, const par_rect *r)
{
    const float d = (1.0f + r->z) * 0.5f;
    for (int y = r->y0 < 0 ? 0 : r->y0; y < r->y1 && y < im->h; y++)
        for (int x = r->x0 < 0 ? 0 : r->x0; x < r->x1 && x < im->w; x++) {
            size_t i = (size_t)y * (size_t)im->w + (size_t)x;
            if (dep) {
                int pass = func == GL_LEQUAL ? d <= dep[i] : d < dep[i];
                if (!pass)
                    continue;
                dep[i] = d;
            }
            memcpy(im->px + 4 * i, r->rgb, 3);
            im->px[4 * i + 3] = 255;
        }
}

int par_same_image(const uint8_t *got, const par_image *want, const char *what)
{
    for (int y = 0; y < want->h; y++)
        for (int x = 0; x < want->w; x++) {
            size_t i = 4 * ((size_t)y * (size_t)want->w + (size_t)x);
            if (memcmp(got + i, want->px + i, 4) != 0) {
                par_check(0, __FILE__, __LINE__,
                          "%s: pixel (%d, %d) is %d %d %d %d, expected %d %d %d %d", what, x,
                          y, got[i], got[i + 1], got[i + 2], got[i + 3], want->px[i],
                          want->px[i + 1], want->px[i + 2], want->px[i + 3]);
                return 0;
            }
        }
    return 1;
}

void par_palette(int i, uint8_t rgb[3])
{
    /* Steps coprime with 254 keep 255 colours apart in every channel's cycle. */
    rgb[0] = (uint8_t)(1 + (i * 37) % 253);
    rgb[1] = (uint8_t)(1 + (i * 91 + 17) % 253);
    rgb[2] = (uint8_t)(1 + (i * 53 + 101) % 253);
}

uint32_t par_random(uint64_t *s)
{
    uint64_t x = *s;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    *s = x;
    return (uint32_t)(x >> 16);
}

size_t par_rss_bytes(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long size = 0, resident = 0;
    if (!f)
        return 0;
    if (fscanf(f, "%lu %lu", &size, &resident) != 2)
        resident = 0;
    fclose(f);
    return (size_t)resident * (size_t)sysconf(_SC_PAGESIZE);
}
