/* The accumulation buffer under partitioned streams: glAccum is cooperative (every rank
 * calls it at the same place of its stream) and each owner applies it to its rows, at its
 * place in the order of the frame (frame/segments.h).
 *
 * Every rank draws rectangles of its own (picture A), all ranks LOAD it, then draw other
 * rectangles (picture B) and RETURN inside a scissor box: rank 0's image must be A in the
 * box and B outside it, byte for byte (LOAD 1 then RETURN 1 gives a colour back exactly:
 * probe.accum). A RETURN in the next frame gives A everywhere: the buffer persists. The
 * framebuffer memory reported is 16 bytes a pixel of this rank's rows (colour, depth,
 * accumulation). A frame in which one rank's glAccum value differs is skipped by every
 * rank with GL_INVALID_OPERATION and a message naming glAccum, and leaves the image as
 * it was; the next agreeing frame renders. */
#include "par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 37, H = 29, RECTS = 3 };

/* Rectangle k of rank r in picture which (0: A, 1: B). */
static par_rect rect_of(int r, int k, int which)
{
    uint64_t s = 0x9E3779B97F4A7C15ull * (uint64_t)(r * 16 + k * 2 + which + 1);
    par_random(&s);
    par_rect q;
    q.x0 = (int)(par_random(&s) % (W - 6));
    q.y0 = (int)(par_random(&s) % (H - 6));
    q.x1 = q.x0 + 4 + (int)(par_random(&s) % 14);
    q.y1 = q.y0 + 4 + (int)(par_random(&s) % 12);
    q.x1 = q.x1 > W ? W : q.x1;
    q.y1 = q.y1 > H ? H : q.y1;
    par_palette(r * 8 + k * 2 + which, q.rgb);
    q.z = 0.0f;
    return q;
}

static const uint8_t black[4] = {0, 0, 0, 255};
static const uint8_t grey[4] = {128, 128, 128, 255};
static const int box[4] = {5, 3, 20, 17}; /* x, y, width, height */

/* The picture every rank's rectangles make. Partitioned batches of different ranks
 * interleave at the owners; each rectangle has a depth of its own under GL_LESS, so the
 * picture does not depend on that order and can be painted here in any. */
static void picture(par_image *im, int which)
{
    par_image_init(im, W, H, which ? grey : black);
    float *dep = malloc(sizeof(float) * W * H);
    for (int i = 0; i < W * H; i++)
        dep[i] = 1.0f;
    for (int r = 0; r < par_size; r++)
        for (int k = 0; k < RECTS; k++) {
            par_rect q = rect_of(r, k, which);
            q.z = -0.9f + 0.1f * (float)(r * RECTS + k) / (float)RECTS;
            par_image_rect(im, dep, GL_LESS, &q);
        }
    free(dep);
}

static void draw(int which)
{
    glClearColor(which ? 0.5f : 0.0f, which ? 0.5f : 0.0f, which ? 0.5f : 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (int k = 0; k < RECTS; k++) {
        par_rect q = rect_of(par_rank, k, which);
        q.z = -0.9f + 0.1f * (float)(par_rank * RECTS + k) / (float)RECTS;
        par_draw_rect(&q);
    }
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    par_init(&argc, &argv);
    pglStreams(PGL_PARTITIONED);
    pglBatchSize(1);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
    uint8_t *buf = calloc((size_t)W * H, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "[rank %d] cannot make a context\n", par_rank);
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    par_pixel_space(W, H);
    GLint bits = 0;
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    CHECK(bits == 16, "GL_ACCUM_RED_BITS is %d", bits);

    par_image a, b;
    picture(&a, 0);
    picture(&b, 1);
    /* The expected image of the scissored RETURN: A in the box, B outside. */
    par_image mixed;
    par_image_init(&mixed, W, H, black);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const int in = x >= box[0] && x < box[0] + box[2] && y >= box[1] && y < box[1] + box[3];
            memcpy(mixed.px + ((size_t)y * W + x) * 4, (in ? a.px : b.px) + ((size_t)y * W + x) * 4, 4);
        }

    draw(0);
    glAccum(GL_LOAD, 1.0f);
    draw(1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(box[0], box[1], box[2], box[3]);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR, "the first frame gave an error");
    if (par_rank == 0)
        par_same_image(buf, &mixed, "LOAD of A, B drawn, RETURN in a scissor box");

    PGLframestats st;
    pglGetFrameStats(&st);
    const size_t inter = (size_t)((H - par_rank + par_size - 1) / par_size);
    const size_t per = (size_t)((H + par_size - 1) / par_size);
    const size_t strip = H > par_rank * (int)per
                             ? (H - par_rank * per < per ? H - par_rank * per : per)
                             : 0;
    CHECK(st.framebuffer_bytes == W * 16 * inter || st.framebuffer_bytes == W * 16 * strip,
          "framebuffer memory %zu is not 16 bytes a pixel of this rank's rows",
          st.framebuffer_bytes);

    glAccum(GL_RETURN, 1.0f);
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR, "the second frame gave an error");
    if (par_rank == 0)
        par_same_image(buf, &a, "RETURN in the next frame");

    if (par_size > 1) {
        glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glAccum(GL_MULT, par_rank == par_size - 1 ? 0.5f : 0.25f);
        glAccum(GL_RETURN, 1.0f);
        glFinish();
        GLenum e = glGetError();
        CHECK(e == GL_INVALID_OPERATION, "disagreeing glAccum: glGetError gave 0x%x", e);
        const char *msg = pglLastMessage();
        CHECK(msg && strstr(msg, "glAccum"), "the message does not name glAccum: \"%s\"",
              msg ? msg : "(null)");
        if (par_rank == 0)
            par_same_image(buf, &a, "the skipped frame left the image");
    }

    draw(1);
    glAccum(GL_RETURN, 1.0f);
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR, "the agreeing frame after gave an error");
    if (par_rank == 0)
        par_same_image(buf, &a, "RETURN after the skipped frame: the buffer unchanged by it");

    par_image_free(&a);
    par_image_free(&b);
    par_image_free(&mixed);
    OSMesaDestroyContext(ctx);
    free(buf);
    return par_finish();
}
