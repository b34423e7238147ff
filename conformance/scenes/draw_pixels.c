/* Scene: glDrawPixels (GL 1.1 sections 3.6.3, 4.3.1), one variant per argument:
 *   formats   a small gradient image in every colour format (RGBA, RGB, LUMINANCE,
 *             LUMINANCE_ALPHA, RED, GREEN, BLUE, ALPHA) and every type, under unpack
 *             settings (row length, skips, alignment, swapped bytes);
 *   zoom      one image at zoom factors 1, 2, 3.5, 0.5, negative x and y, and cut by
 *             the window's edges and the scissor;
 *   transfer  scale and bias, GL_MAP_COLOR with R_TO_R and G_TO_G, colour indices
 *             (bytes, shorts, floats) through I_TO_R ... I_TO_A;
 *   depth     depth images (floats, shorts, uints; scaled and biased) drawn under the
 *             depth test, then a quad depth-tested against them; stencil images (offset,
 *             the write mask) then quads drawn where the stencil test passes;
 *   changed   the client's bytes, the raster position, the maps and the transfer state
 *             changed after each call, and images compiled into a display list;
 *   ops       pixels through blending, the alpha test, fog and a texture.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 160, H = 120, IW = 12, IH = 9 };

static void window_coords(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Component k of pixel (i, j) of the test image in [0, 1]. */
static double value(int i, int j, int k)
{
    return (double)((i * 21 + j * 29 + k * 67) % 256) / 255.0;
}

static size_t type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    default: return 4;
    }
}

static void put(unsigned char *p, GLenum type, double v)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: *p = (GLubyte)(v * 255.0 + 0.5); break;
    case GL_BYTE: *(GLbyte *)p = (GLbyte)(v * 127.0 + 0.5); break;
    case GL_UNSIGNED_SHORT: { GLushort s = (GLushort)(v * 65535.0 + 0.5); memcpy(p, &s, 2); break; }
    case GL_SHORT: { GLshort s = (GLshort)(v * 32767.0 + 0.5); memcpy(p, &s, 2); break; }
    case GL_UNSIGNED_INT: { GLuint u = (GLuint)(v * 4294967295.0); memcpy(p, &u, 4); break; }
    case GL_INT: { GLint s = (GLint)(v * 2147483647.0); memcpy(p, &s, 4); break; }
    default: { GLfloat f = (GLfloat)v; memcpy(p, &f, 4); break; }
    }
}

static int components(GLenum format)
{
    switch (format) {
    case GL_RGBA: return 4;
    case GL_RGB: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
    }
}

/* The test image in format and type, rows of row_length groups padded to 4 bytes. */
static unsigned char *image(GLenum format, GLenum type, int row_length, int rows)
{
    const int n = components(format);
    const size_t stride = ((size_t)row_length * (size_t)n * type_size(type) + 3) / 4 * 4;
    unsigned char *p = calloc((size_t)rows, stride);
    for (int j = 0; j < rows; j++)
        for (int i = 0; i < row_length; i++)
            for (int k = 0; k < n; k++)
                put(p + (size_t)j * stride + ((size_t)i * (size_t)n + (size_t)k) * type_size(type),
                    type, value(i, j, k));
    return p;
}

static void variant_formats(void)
{
    static const GLenum formats[8] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                      GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
    static const GLenum types[7] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                    GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    window_coords();
    glClearColor(0.3f, 0.3f, 0.3f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND); /* alpha shows as a blend over grey */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int f = 0; f < 8; f++)
        for (int t = 0; t < 7; t++) {
            unsigned char *p = image(formats[f], types[t], IW + 4, IH + 2);
            glPixelStorei(GL_UNPACK_ROW_LENGTH, IW + 4);
            glPixelStorei(GL_UNPACK_SKIP_PIXELS, (f + t) % 4);
            glPixelStorei(GL_UNPACK_SKIP_ROWS, t % 3);
            glRasterPos2i(4 + t * 22, 4 + f * 14);
            glDrawPixels(IW, IH, formats[f], types[t], p);
            free(p);
        }
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    /* Swapped bytes and alignment 1 with shorts. */
    GLushort s[5 * 3];
    for (int i = 0; i < 15; i++)
        s[i] = (GLushort)(((i * 4099) & 0xff) << 8 | ((i * 77) & 0xff));
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(4 + 7 * 22, 4);
    glDrawPixels(5, 3, GL_LUMINANCE, GL_UNSIGNED_SHORT, s);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glRasterPos2i(4 + 7 * 22, 10);
    glDrawPixels(3, 5, GL_LUMINANCE, GL_UNSIGNED_SHORT, s);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void variant_zoom(void)
{
    window_coords();
    unsigned char *p = image(GL_RGBA, GL_UNSIGNED_BYTE, IW, IH);
    static const float zooms[][2] = {{1, 1}, {2, 2}, {10.0f / 3, 4.0f / 3}, {1.0f / 3, 2.0f / 3},
                                     {-1, 1}, {1, -2}, {-7.0f / 3, -4.0f / 3}, {2.0f / 3, 7.0f / 3}};
    /* Integer positions and zooms of thirds: no pixel centre falls on the boundary of
     * two source pixels, which GL 1.1 leaves open (and Mesa 22 rounds the raster
     * position to integers first, docs/differences.md). */
    static const int at[][2] = {{2, 2}, {20, 2}, {48, 2}, {96, 2},
                                {20, 40}, {30, 80}, {80, 70}, {100, 40}};
    for (int k = 0; k < 8; k++) {
        glPixelZoom(zooms[k][0], zooms[k][1]);
        glRasterPos2i(at[k][0], at[k][1]);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    }
    /* A raster position a few ulps off an integer, as the viewport mapping makes them. */
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2f(120.00001f, 89.99999f);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    /* Cut by the window's right and top edges, zoomed up. */
    glPixelZoom(4.0f, 4.0f);
    glRasterPos2i(140, 100);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    /* The scissor. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(120, 20, 20, 14);
    glPixelZoom(3.0f, 3.0f);
    glRasterPos2i(110, 10);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glDisable(GL_SCISSOR_TEST);
    free(p);
}

static void variant_transfer(void)
{
    window_coords();
    unsigned char *p = image(GL_RGBA, GL_FLOAT, IW, IH);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 2.0f);
    glPixelTransferf(GL_BLUE_BIAS, -0.5f);
    glRasterPos2i(4, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_FLOAT, p);
    /* And through the colour maps. */
    /* Maps of 256 entries: Mesa 22 resamples smaller colour maps to 256 entries in its
     * own way (docs/differences.md). */
    GLfloat ramp[256], inv[256], steps[256], same[256];
    for (int i = 0; i < 256; i++) {
        ramp[i] = (float)(i * i) / 65025.0f;
        inv[i] = 1.0f - (float)i / 255.0f;
        steps[i] = (float)(i / 64) / 3.0f;
        same[i] = (float)i / 255.0f;
    }
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, ramp);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, inv);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, steps);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, same);
    /* Red and green only: Mesa 22 maps blue and alpha wrongly (docs/differences.md). */
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE);
    glRasterPos2i(24, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_FLOAT, p);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    free(p);
    /* Colour indices through the index maps, with shift and offset. */
    GLfloat r[16], g[16], b[16], a[16];
    for (int i = 0; i < 16; i++) {
        r[i] = (float)(i & 3) / 3.0f;
        g[i] = (float)((i >> 2) & 3) / 3.0f;
        b[i] = (float)(i % 5) / 4.0f;
        a[i] = 1.0f;
    }
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, r);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 16, b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 16, a);
    GLubyte ub[IW * IH];
    GLshort sh[IW * IH];
    GLfloat fl[IW * IH];
    for (int i = 0; i < IW * IH; i++) {
        ub[i] = (GLubyte)(i * 7);
        sh[i] = (GLshort)(i * 3 - 50);
        fl[i] = (float)i * 0.75f;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(4, 30);
    glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ub);
    /* (Index shift and offset, and GL_BITMAP colour indices: Mesa 22 applies neither
     * here, docs/differences.md; api.differences draws them.) */
    glRasterPos2i(24, 30);
    glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_SHORT, sh);
    glRasterPos2i(44, 30);
    glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_FLOAT, fl);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void quad(float z, float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3f(0.0f, 0.0f, z);
    glVertex3f((float)W, 0.0f, z);
    glVertex3f((float)W, (float)H, z);
    glVertex3f(0.0f, (float)H, z);
    glEnd();
}

static void variant_depth(void)
{
    window_coords();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    /* Depth ramps, written with the raster colour: floats, shorts, uints. */
    GLfloat f[IW * IH];
    GLushort us[IW * IH];
    GLuint ui[IW * IH];
    for (int j = 0; j < IH; j++)
        for (int i = 0; i < IW; i++) {
            double d = (double)(i + j) / (double)(IW + IH - 2);
            f[j * IW + i] = (float)d;
            us[j * IW + i] = (GLushort)(d * 65535.0);
            ui[j * IW + i] = (GLuint)(d * 4294967295.0);
        }
    glColor3f(1.0f, 0.5f, 0.0f);
    glPixelZoom(3.0f, 3.0f);
    glRasterPos2i(4, 4);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    glColor3f(0.0f, 0.5f, 1.0f);
    glRasterPos2i(44, 4);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glColor3f(0.5f, 1.0f, 0.5f);
    glRasterPos2i(84, 4);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    /* Under GL_LESS, a depth image against what is there. */
    glDepthFunc(GL_LESS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(124, 4);
    glPixelZoom(2.0f, 6.0f);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    glPixelZoom(1.0f, 1.0f);
    /* A quad at depth 0.5 (z = 0 in window coordinates' ortho) where depths are larger. */
    quad(0.0f, 0.8f, 0.1f, 0.1f);

    /* Stencil images, then quads where the stencil says. */
    glDisable(GL_DEPTH_TEST);
    GLubyte s[IW * IH];
    for (int i = 0; i < IW * IH; i++)
        s[i] = (GLubyte)((i % 7) * 37);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(4, 60);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    /* (The index shift: Mesa 22 does not shift stencil indices, docs/differences.md.) */
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    glRasterPos2i(34, 60);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    /* (GL_MAP_STENCIL: Mesa 22's S_TO_S lookup is not section 3.6.3's,
     * docs/differences.md.) */
    glStencilMask(0xf0);
    glRasterPos2i(94, 60);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    glStencilMask(0xff);
    static const GLubyte bits[2 * IH] = {0xa5, 0x30, 0x5a, 0xc0, 0xff, 0x10, 0x0f, 0xf0,
                                         0x81, 0x20, 0x42, 0x40, 0x24, 0x80, 0x18, 0x10,
                                         0xe7, 0x70};
    /* (GL_STENCIL_INDEX with GL_BITMAP: Mesa 22 reports "Unsupported format/type" and
     * does not return, docs/differences.md; api.differences draws it.) */
    (void)bits;
    glPixelZoom(1.0f, 1.0f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 74, 0xff);
    quad(0.0f, 0.2f, 1.0f, 0.2f);
    glStencilFunc(GL_GREATER, 111, 0xff); /* ref > stencil */
    quad(0.0f, 0.2f, 0.2f, 1.0f);
    glDisable(GL_STENCIL_TEST);
}

static void variant_changed(void)
{
    window_coords();
    unsigned char *p = image(GL_RGB, GL_UNSIGNED_BYTE, IW, IH);
    glRasterPos2i(4, 4);
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE, p);
    memset(p, 0xff, (size_t)IW * IH * 3); /* after the call: must not show */
    glRasterPos2i(24, 4);
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE, p);
    memset(p, 0x00, (size_t)IW * IH * 3);
    free(p);
    p = image(GL_RGBA, GL_UNSIGNED_BYTE, IW, IH);
    /* The transfer state and maps of the call, changed after it. */
    GLfloat half[256], same[256];
    for (int i = 0; i < 256; i++) {
        half[i] = (float)i / 510.0f;
        same[i] = (float)i / 255.0f;
    }
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, half);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, same);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, same);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, same);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPixelZoom(2.0f, 2.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE);
    glRasterPos2i(44, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, same);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2i(100, 100);
    /* A display list: the bytes and unpack settings of the compilation, the transfer
     * state and raster position of each call. */
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glNewList(1, GL_COMPILE);
    glDrawPixels(IW - 2, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glEndList();
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    memset(p, 0x80, (size_t)IW * IH * 4);
    glRasterPos2i(4, 60);
    glCallList(1);
    glPixelTransferf(GL_GREEN_SCALE, 0.25f);
    glRasterPos2i(24, 60);
    glCallList(1);
    glPixelTransferf(GL_GREEN_SCALE, 1.0f);
    glPixelZoom(-4.0f / 3, 4.0f / 3);
    glRasterPos2i(80, 60);
    glCallList(1);
    glPixelZoom(1.0f, 1.0f);
    free(p);
}

static void variant_ops(void)
{
    window_coords();
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.2f, 0.6f);
    glVertex2i(0, 0);
    glVertex2i(W, 0);
    glColor3f(0.6f, 0.6f, 0.2f);
    glVertex2i(W, H);
    glVertex2i(0, H);
    glEnd();
    unsigned char *p = image(GL_RGBA, GL_UNSIGNED_BYTE, IW, IH);
    glPixelZoom(2.0f, 2.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(4, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glDisable(GL_BLEND);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GEQUAL, 0.5f);
    glRasterPos2i(34, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glDisable(GL_ALPHA_TEST);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glRasterPos2i(64, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* A texture: its texel at the raster texture coordinates modulates every pixel. */
    static const GLubyte texels[2 * 2 * 4] = {255, 128, 0, 255, 0, 255, 128, 255,
                                              128, 0, 255, 255, 255, 255, 255, 128};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    for (int k = 0; k < 4; k++) {
        glTexCoord2f((k & 1) ? 0.75f : 0.25f, (k & 2) ? 0.75f : 0.25f);
        glRasterPos2i(4 + 30 * k, 40);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, p);
    }
    glDisable(GL_TEXTURE_2D);
    glPixelZoom(1.0f, 1.0f);
    free(p);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png formats|zoom|transfer|depth|changed|ops\n", argv[0]);
        return 2;
    }
    const char *v = argv[2];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (!strcmp(v, "formats")) {
        variant_formats();
    } else if (!strcmp(v, "zoom")) {
        variant_zoom();
    } else if (!strcmp(v, "transfer")) {
        variant_transfer();
    } else if (!strcmp(v, "depth")) {
        variant_depth();
    } else if (!strcmp(v, "changed")) {
        variant_changed();
    } else if (!strcmp(v, "ops")) {
        variant_ops();
    } else {
        fprintf(stderr, "unknown variant %s\n", v);
        return 2;
    }
    glFinish();
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
