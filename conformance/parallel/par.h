/* Helpers shared by the parallel tests: MPI start and verdict, contexts, pixel-exact
 * rectangles and the images they must give.
 *
 * The tests call MPI themselves (they are SPMD programs), so each one chooses its
 * stream mode through GL/pgl.h. Rectangles are drawn in window coordinates (glOrtho
 * over the viewport) with integer corners, flat colours and a chosen depth: their
 * coverage and colour are exact, so the expected picture can be computed here and
 * compared byte for byte, without a second renderer. */
#ifndef PAR_H
#define PAR_H

#include <mpi.h>
#include <stddef.h>
#include <stdint.h>

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/pgl.h>

extern int par_rank, par_size;

/* MPI_Init; every rank's failures are counted by par_check. */
void par_init(int *argc, char ***argv);
/* Sums the failures over MPI_COMM_WORLD, finalises MPI; the exit status. */
int par_finish(void);

/* Counts and prints a failure (with the rank) when ok is false. Returns ok. */
int par_check(int ok, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
#define CHECK(ok, ...) par_check((ok) != 0, __FILE__, __LINE__, __VA_ARGS__)

/* An RGBA context with a 24-bit depth buffer and an 8-bit stencil buffer, current on a
 * w x h buffer (y up). */
typedef struct par_ctx {
    OSMesaContext ctx;
    uint8_t *buf;
    int w, h;
} par_ctx;
void par_ctx_open(par_ctx *c, int w, int h);
void par_ctx_close(par_ctx *c);

/* Viewport and projection so that GL coordinates are window pixels. */
void par_pixel_space(int w, int h);

/* An axis-aligned rectangle [x0, x1) x [y0, y1) in one colour, at window depth
 * (1 + z) / 2 (z in [-1, 1]: smaller is nearer). */
typedef struct par_rect {
    int x0, y0, x1, y1;
    uint8_t rgb[3];
    float z;
} par_rect;
void par_draw_rect(const par_rect *r);

/* The image a serial GL gives: a w x h RGBA picture, row 0 at the bottom. */
typedef struct par_image {
    int w, h;
    uint8_t *px;
} par_image;
void par_image_init(par_image *im, int w, int h, const uint8_t rgba[4]);
void par_image_free(par_image *im);
/* Paints r where it passes a depth test against dep (w x h floats, updated) with func
 * GL_LESS or GL_LEQUAL; dep NULL paints unconditionally. */
void par_image_rect(par_image *im, float *dep, GLenum func, const par_rect *r);

/* Compares a buffer of w x h RGBA pixels with the expectation; reports the first
 * difference. Returns 1 when equal. */
int par_same_image(const uint8_t *got, const par_image *want, const char *what);

/* Colour i of a palette of distinct opaque colours (no channel is 0 or 255). */
void par_palette(int i, uint8_t rgb[3]);

/* A small deterministic generator (xorshift), for scenes and the fuzz loop. */
uint32_t par_random(uint64_t *state);

/* This process's resident set in bytes (from /proc/self/statm), 0 if unknown. */
size_t par_rss_bytes(void);

#endif
