/* Scene: glReadPixels formats, types and pack parameters (GL 1.1 sections 4.3.2, 3.6).
 *
 * Renders a 40 x 24 test card of flat-coloured 4 x 4 blocks (colours and depths that
 * need no interpolation), then reads it back many ways. Every result is laid out as a
 * band of the output picture, 64 pixels wide, from the top:
 *   - GL_RGBA / GL_UNSIGNED_BYTE, the whole card
 *   - GL_RGBA / GL_FLOAT: each value must be exactly c / 255, shown as round(255 v)
 *   - GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE (R + G + B, clamped) and
 *     GL_LUMINANCE_ALPHA as bytes, a sub-rectangle each, shown grey
 *   - GL_DEPTH_COMPONENT as GL_FLOAT and GL_UNSIGNED_BYTE (depths 0.25, 0.625, 0.875,
 *     chosen so that rounding to 8 bits never sits on a tie)
 *   - raw bytes of reads through pack state: GL_RGB with GL_PACK_ALIGNMENT 1, 2, 4, 8
 *     at an odd width; GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS and GL_PACK_SKIP_ROWS
 *     together; GL_UNSIGNED_SHORT with and without GL_PACK_SWAP_BYTES. Each destination
 *     was pre-filled with a pattern, so bytes the read must not write are checked too.
 * Raw bytes are shown one byte a pixel, grey, 64 a row. Reads stay inside the window:
 * GL 1.1 leaves pixels outside it undefined.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 40, H = 24, OUT_W = 64, OUT_H_MAX = 512 };

/* The output picture, filled band by band from the top. */
static unsigned char out[OUT_H_MAX][OUT_W][4];
static int out_rows;

static void put(int x, int y, const unsigned char rgba[4])
{
    if (x < OUT_W && out_rows + y < OUT_H_MAX)
        memcpy(out[out_rows + y][x], rgba, 4);
}

/* A band of w x h pixels of n components each; rows run bottom-up as GL returns them,
 * so the band is flipped to look like the card. */
static void band_pixels(const unsigned char *px, int w, int h, int n)
{
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const unsigned char *p = px + ((size_t)(h - 1 - y) * w + x) * n;
            unsigned char c[4] = { p[0], n > 2 ? p[1] : p[0], n > 2 ? p[2] : p[0],
                                   n == 4 ? p[3] : n == 2 ? p[1] : 255 };
            put(x, y, c);
        }
    out_rows += h + 1; /* one empty row between bands */
}

static void band_floats(const float *v, int w, int h, int n)
{
    unsigned char *bytes = malloc((size_t)w * h * n);
    for (size_t i = 0; i < (size_t)w * h * n; i++) {
        float f = v[i] < 0 ? 0 : v[i] > 1 ? 1 : v[i];
        bytes[i] = (unsigned char)(f * 255.0f + 0.5f);
    }
    band_pixels(bytes, w, h, n);
    free(bytes);
}

static void band_raw(const unsigned char *bytes, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        unsigned char c[4] = { bytes[i], bytes[i], bytes[i], 255 };
        put((int)(i % OUT_W), (int)(i / OUT_W), c);
    }
    out_rows += (int)((n + OUT_W - 1) / OUT_W) + 1;
}

static void prefill(unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        p[i] = (unsigned char)(0xA0 + (i % 5) * 7);
}

static void test_card(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, 0.0, -1.0); /* z 0..1 becomes depth 0..1 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    static const float depth[3] = { 0.25f, 0.625f, 0.875f };
    for (int by = 0; by < H / 4; by++)
        for (int bx = 0; bx < W / 4; bx++) {
            int k = by * 10 + bx;
            glColor4ub((GLubyte)(k * 37), (GLubyte)(255 - k * 11), (GLubyte)(k * 73 + 5),
                       (GLubyte)(k * 29 + 100));
            float z = depth[k % 3];
            glBegin(GL_QUADS);
            glVertex3f(bx * 4.0f, by * 4.0f, z);
            glVertex3f(bx * 4.0f + 4, by * 4.0f, z);
            glVertex3f(bx * 4.0f + 4, by * 4.0f + 4, z);
            glVertex3f(bx * 4.0f, by * 4.0f + 4, z);
            glEnd();
        }
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.png\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    test_card();

    static unsigned char bytes[8192];
    static float floats[W * H * 4];

    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
    band_pixels(bytes, W, H, 4);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, floats);
    band_floats(floats, W, H, 4);

    static const GLenum single[6] = { GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,
                                      GL_LUMINANCE_ALPHA };
    for (int i = 0; i < 6; i++) {
        glReadPixels(2, 3, 30, 9, single[i], GL_UNSIGNED_BYTE, bytes);
        band_pixels(bytes, 30, 9, single[i] == GL_LUMINANCE_ALPHA ? 2 : 1);
    }
    glReadPixels(5, 1, 33, 7, GL_LUMINANCE, GL_FLOAT, floats);
    band_floats(floats, 33, 7, 1);

    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, floats);
    band_floats(floats, W, H, 1);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, bytes);
    band_pixels(bytes, W, H, 1);

    /* Alignment: rows of 13 RGB pixels = 39 bytes, padded to 1, 2, 4 or 8. */
    for (int align = 1; align <= 8; align *= 2) {
        glPixelStorei(GL_PACK_ALIGNMENT, align);
        prefill(bytes, 400);
        glReadPixels(7, 5, 13, 6, GL_RGB, GL_UNSIGNED_BYTE, bytes);
        band_raw(bytes, 400);
    }

    /* Row length, skipped pixels and rows: a 9 x 5 read into a 20-pixel-wide image,
     * starting 3 pixels in and 2 rows up. */
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 20);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    prefill(bytes, 20 * 4 * 8);
    glReadPixels(11, 9, 9, 5, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
    band_raw(bytes, 20 * 4 * 8);
    prefill(bytes, 20 * 3 * 8);
    glReadPixels(11, 9, 9, 5, GL_BLUE, GL_UNSIGNED_BYTE, bytes);
    band_raw(bytes, 20 * 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);

    /* 16-bit components, in both byte orders. */
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    for (int swap = 0; swap < 2; swap++) {
        glPixelStorei(GL_PACK_SWAP_BYTES, swap ? GL_TRUE : GL_FALSE);
        prefill(bytes, 256);
        glReadPixels(1, 2, 7, 3, GL_RGB, GL_UNSIGNED_SHORT, bytes);
        band_raw(bytes, 7 * 3 * 3 * 2 + 16);
    }
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glFinish();

    int status = scene_png_write_rgba(argv[1], OUT_W, out_rows, &out[0][0][0], OUT_W * 4, 0);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
