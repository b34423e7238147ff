/* Selection and feedback with partitioned streams (issue 16): every rank draws data of
 * its own, and glRenderMode must give every rank the merged answer in the documented
 * order (docs/parallel.md, "Selection and feedback").
 *
 *   feedback: rank r draws a few GL_TRIANGLES primitives of its own, cut into batches
 *     of pglBatchSize triangles (the argument), with a glPassThrough before each. The
 *     expectation is made by PGL itself under replicated streams, where every rank
 *     draws every rank's batches, each as a primitive of its own, in the order batch k
 *     of rank r at place k p + r: the one-rank answer for that order. Every rank's
 *     partitioned answer must equal it, value for value.
 *   selection: every rank makes the same name calls and draws its own parts of each
 *     named object at depths of its own; each object's hit must carry the least and the
 *     greatest window depth over all ranks' parts, computed here; an object no rank
 *     draws has no record. An overflow is -1 on every rank.
 *
 *   select_partitioned <batch size> */
#include "par.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 40, H = 30, FB = 8192 };

static int rank_primitives(int r)
{
    return 2 + (r * 2) % 3;
}

static int primitive_triangles(int r, int j)
{
    return 1 + (r + 2 * j) % 4;
}

/* Triangle t of primitive j of rank r, in window coordinates. */
static void triangle_vertices(int r, int j, int t, float v[3][3])
{
    const float x = (float)((r * 7 + j * 5 + t * 3) % 30), y = (float)((r * 3 + j * 11 + t) % 20);
    const float z = -0.9f + 0.1f * (float)((r + j + t) % 17);
    const float corner[3][2] = {{0, 0}, {6, 1}, {2, 7}};
    for (int k = 0; k < 3; k++) {
        v[k][0] = x + corner[k][0];
        v[k][1] = y + corner[k][1];
        v[k][2] = z;
    }
}

static void draw_triangles(int r, int j, int first, int n)
{
    glBegin(GL_TRIANGLES);
    for (int t = first; t < first + n; t++) {
        float v[3][3];
        triangle_vertices(r, j, t, v);
        glColor3f(0.1f * (float)r, 0.05f * (float)j, 0.02f * (float)t);
        for (int k = 0; k < 3; k++)
            glVertex3fv(v[k]);
    }
    glEnd();
}

/* Batch k of rank r: its primitive j and first triangle, or 0 past the last. */
static int rank_batch(int r, int k, int batch, int *j_out, int *first_out)
{
    for (int j = 0; j < rank_primitives(r); j++) {
        const int batches = (primitive_triangles(r, j) + batch - 1) / batch;
        if (k < batches) {
            *j_out = j;
            *first_out = k * batch;
            return 1;
        }
        k -= batches;
    }
    return 0;
}

/* Every rank's batches, as the merge orders them: at round k, rank 0's k-th batch,
 * then rank 1's... A pass-through goes with the first batch of each primitive. */
static void draw_reference(int batch)
{
    for (int k = 0, more = 1; more; k++) {
        more = 0;
        for (int r = 0; r < par_size; r++) {
            int j, first;
            if (!rank_batch(r, k, batch, &j, &first))
                continue;
            more = 1;
            if (first == 0)
                glPassThrough((GLfloat)(100 * r + j));
            const int n = primitive_triangles(r, j) - first;
            draw_triangles(r, j, first, n < batch ? n : batch);
        }
    }
}

static GLint feedback_pass(GLfloat *fb, int reference, int batch)
{
    glFeedbackBuffer(FB, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    if (reference) {
        draw_reference(batch);
    } else {
        for (int j = 0; j < rank_primitives(par_rank); j++) {
            glPassThrough((GLfloat)(100 * par_rank + j));
            draw_triangles(par_rank, j, 0, primitive_triangles(par_rank, j));
        }
    }
    return glRenderMode(GL_RENDER);
}

/* Whether every rank holds the same n values as rank 0. */
static int same_on_every_rank(const void *values, size_t bytes)
{
    unsigned char *root = malloc(bytes ? bytes : 1);
    memcpy(root, values, bytes);
    MPI_Bcast(root, (int)bytes, MPI_BYTE, 0, MPI_COMM_WORLD);
    int same = memcmp(root, values, bytes) == 0, all = 0;
    MPI_Allreduce(&same, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
    free(root);
    return all;
}

static void test_feedback(int batch)
{
    static GLfloat want[FB], got[FB];
    pglStreams(PGL_REPLICATED);
    const GLint n_want = feedback_pass(want, 1, batch);
    pglStreams(PGL_PARTITIONED);
    const GLint n_got = feedback_pass(got, 0, batch);
    CHECK(n_want > 0 && n_got == n_want, "feedback: %d values, the reference %d", n_got, n_want);
    if (n_got == n_want && n_got > 0)
        CHECK(memcmp(want, got, (size_t)n_got * sizeof *got) == 0,
              "feedback: the merged values are the reference's");
    CHECK(same_on_every_rank(&n_got, sizeof n_got) &&
              same_on_every_rank(got, (size_t)(n_got > 0 ? n_got : 0) * sizeof *got),
          "feedback: every rank's answer is rank 0's");

    /* Overflow: a buffer one value short on every rank. */
    glFeedbackBuffer(n_want - 1, GL_3D_COLOR, got);
    glRenderMode(GL_FEEDBACK);
    for (int j = 0; j < rank_primitives(par_rank); j++) {
        glPassThrough((GLfloat)(100 * par_rank + j));
        draw_triangles(par_rank, j, 0, primitive_triangles(par_rank, j));
    }
    CHECK(glRenderMode(GL_RENDER) == -1, "feedback one value short overflows on every rank");
    CHECK(memcmp(want, got, (size_t)(n_want - 1) * sizeof *got) == 0,
          "and the buffer holds the first values");
}

/* Window depth of object coordinate z under the identity projection. */
static float window_z(float z)
{
    return 0.5f * z + 0.5f;
}

static float part_z(int object, int r)
{
    return -0.8f + 0.05f * (float)((object * 5 + r * 3) % 31);
}

static void test_selection(void)
{
    enum { OBJECTS = 6, SB = 256 };
    GLuint sb[SB];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glSelectBuffer(SB, sb);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(9);
    for (int o = 0; o < OBJECTS; o++) {
        glPushName((GLuint)o);
        /* Object 4 is drawn by no rank; object o > 0 by rank o mod p and its neighbour. */
        const int drawn = o != 4 && (o == 0 || par_rank == o % par_size ||
                                     par_rank == (o + 1) % par_size);
        if (drawn) {
            const float z = part_z(o, par_rank);
            glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
            glBegin(GL_TRIANGLES);
            glVertex3f(-0.2f, -0.2f, z);
            glVertex3f(0.2f, -0.2f, z);
            glVertex3f(0.0f, 0.2f, z + 0.1f);
            glEnd();
        }
        glPopName();
    }
    const GLint hits = glRenderMode(GL_RENDER);
    CHECK(hits == OBJECTS - 1, "selection: %d hits, %d objects drawn", hits, OBJECTS - 1);
    int at = 0;
    for (int o = 0, h = 0; o < OBJECTS && h < hits && at + 5 <= SB; o++) {
        if (o == 4)
            continue;
        float lo = window_z(0.0f), hi = window_z(0.0f); /* the rectangles, at z 0 */
        for (int r = 0; r < par_size; r++) {
            if (!(o == 0 || r == o % par_size || r == (o + 1) % par_size))
                continue;
            const float z = part_z(o, r);
            lo = fminf(lo, window_z(z));
            hi = fmaxf(hi, window_z(z + 0.1f));
        }
        const double zmin = sb[at + 1] / 4294967295.0, zmax = sb[at + 2] / 4294967295.0;
        CHECK(sb[at] == 2 && sb[at + 3] == 9 && sb[at + 4] == (GLuint)o,
              "selection: hit %d names 9 %d (got %u names, %u %u)", h, o, sb[at], sb[at + 3],
              sb[at + 4]);
        CHECK(fabs(zmin - lo) < 1e-6 && fabs(zmax - hi) < 1e-6,
              "selection: object %d's depths %.7f .. %.7f, expected %.7f .. %.7f", o, zmin,
              zmax, (double)lo, (double)hi);
        at += 5;
        h++;
    }
    CHECK(same_on_every_rank(&hits, sizeof hits) && same_on_every_rank(sb, (size_t)at * sizeof *sb),
          "selection: every rank's records are rank 0's");
    glSelectBuffer(at - 1, sb);
    glRenderMode(GL_SELECT);
    glPushName(1);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glPushName(2);
    if (par_rank == par_size - 1)
        glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glPushName(3);
    glPushName(4);
    glPushName(5);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    const GLint small = glRenderMode(GL_RENDER);
    const GLint expect = 3 * 3 + 1 + 2 + 5 <= at - 1 ? 3 : -1;
    CHECK(small == expect, "selection into %d values: %d, expected %d", at - 1, small, expect);
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    const int batch = argc > 1 ? atoi(argv[1]) : 256;
    pglBatchSize(batch);
    par_ctx c;
    par_ctx_open(&c, W, H);
    par_pixel_space(W, H);
    test_feedback(batch);
    test_selection();
    par_ctx_close(&c);
    return par_finish();
}
