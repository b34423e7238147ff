/* Scene: texture images given in every format and type glTexImage takes and under the
 * pixel unpack settings (GL 1.1 sections 3.6.3-3.6.5 and 3.8.1: a texture image is
 * unpacked and converted as glDrawPixels' pixels are, then kept in the internal
 * format), and the 1D image calls; one variant per argument.
 *
 *   types   one 4 x 4 image, encoded in each of the eight formats (RED, GREEN, BLUE,
 *           ALPHA, RGB, RGBA, LUMINANCE, LUMINANCE_ALPHA) and seven types (UNSIGNED_BYTE,
 *           BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT, FLOAT): 56 quads. Signed
 *           types convert by (2c + 1) / (2^b - 1) (table 2.6), so they come out a little
 *           brighter. Alpha goes to the framebuffer's alpha, which the comparison
 *           checks (blending, issue 15, would show it over a background).
 *   unpack  GL_UNPACK_ALIGNMENT 1, 2, 4 and 8 on 3-byte texels (rows of 12 bytes and
 *           of 9 bytes, padded differently), GL_UNPACK_ROW_LENGTH, SKIP_PIXELS and
 *           SKIP_ROWS picking a window out of a larger array, GL_UNPACK_SWAP_BYTES on
 *           16- and 32-bit components, GL_UNPACK_LSB_FIRST (bitmaps only: no effect
 *           here), and the same settings for glTexSubImage2D
 *   oned    glTexImage1D, glTexSubImage1D, glCopyTexImage1D and glCopyTexSubImage1D
 *
 * GL_NEAREST magnification and GL_REPLACE: the texels are on the screen as converted,
 * and the conversion to the internal format's 8 bits is the only arithmetic. */
#include "texture_scene.h"

enum { W = 160, H = 120 };

/* The image all encodings carry: component c of texel (s, t) in [0, 1]. */
static float component(int s, int t, int c)
{
    static const float levels[4] = {0.1f, 0.4f, 0.7f, 0.95f};
    switch (c) {
    case 0: return levels[s];
    case 1: return levels[t];
    case 2: return levels[(s + t) & 3];
    default: return 1.0f - 0.6f * (float)((s ^ t) & 1);
    }
}

static int components_of(GLenum format, int first[1])
{
    switch (format) {
    case GL_RED: first[0] = 0; return 1;
    case GL_GREEN: first[0] = 1; return 1;
    case GL_BLUE: first[0] = 2; return 1;
    case GL_ALPHA: first[0] = 3; return 1;
    case GL_LUMINANCE: first[0] = 0; return 1;
    case GL_LUMINANCE_ALPHA: first[0] = -1; return 2;
    case GL_RGB: first[0] = 0; return 3;
    default: first[0] = 0; return 4;
    }
}

/* Encodes value v in [0, 1] as one component of type at p; returns its size. */
static size_t encode(GLenum type, float v, unsigned char *p)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: { GLubyte x = (GLubyte)(v * 255.0f + 0.5f); memcpy(p, &x, 1); return 1; }
    case GL_BYTE: { GLbyte x = (GLbyte)(v * 127.0f); memcpy(p, &x, 1); return 1; }
    case GL_UNSIGNED_SHORT: { GLushort x = (GLushort)(v * 65535.0f + 0.5f); memcpy(p, &x, 2); return 2; }
    case GL_SHORT: { GLshort x = (GLshort)(v * 32767.0f); memcpy(p, &x, 2); return 2; }
    case GL_UNSIGNED_INT: { GLuint x = (GLuint)((double)v * 4294967295.0 + 0.5); memcpy(p, &x, 4); return 4; }
    case GL_INT: { GLint x = (GLint)((double)v * 2147483647.0); memcpy(p, &x, 4); return 4; }
    default: { GLfloat x = v; memcpy(p, &x, 4); return 4; }
    }
}

/* The 4 x 4 image in format and type, rows packed to alignment 1. Returns the bytes
 * (static storage), *row the bytes of a row. */
static unsigned char *encoded(GLenum format, GLenum type, size_t *row)
{
    static unsigned char data[4 * 4 * 4 * 4];
    int first;
    int n = components_of(format, &first);
    unsigned char *p = data;
    for (int t = 0; t < 4; t++)
        for (int s = 0; s < 4; s++)
            for (int k = 0; k < n; k++) {
                int c = first >= 0 ? first + k : (k == 0 ? 0 : 3);
                p += encode(type, component(s, t, c), p);
            }
    *row = (size_t)(p - data) / 4;
    return data;
}

static void cell(int col, int row, int cols, int rows)
{
    float cw = (float)W / (float)cols, ch = (float)H / (float)rows;
    /* Off the half pixel: no pixel centre falls on a texel edge, where the nearest
     * texel would be a tie. */
    float x = cw * (float)col + 1.3f, y = ch * (float)row + 1.2f;
    tex_quad(x, y, x + cw - 2.0f, y + ch - 2.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
}

static void types(void)
{
    static const GLenum formats[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA,
                                     GL_LUMINANCE, GL_LUMINANCE_ALPHA};
    static const GLenum kinds[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                   GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 8; f++)
        for (int k = 0; k < 7; k++) {
            size_t row;
            unsigned char *img = encoded(formats[f], kinds[k], &row);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, formats[f], kinds[k], img);
            cell(f, k, 8, 7);
        }
}

/* A 4 x 4 RGB image of bytes with rows padded to alignment a. */
static void aligned_rgb(int a, unsigned char *out, int width)
{
    size_t row = (size_t)width * 3, padded = (row + (size_t)a - 1) / (size_t)a * (size_t)a;
    memset(out, 0xEE, padded * 4);
    for (int t = 0; t < 4; t++)
        for (int s = 0; s < width; s++)
            for (int c = 0; c < 3; c++)
                out[(size_t)t * padded + (size_t)s * 3 + (size_t)c] =
                    (unsigned char)(component(s & 3, t, c) * 255.0f);
}

static void unpack(void)
{
    static unsigned char buf[4096];
    int col = 0;
    /* Alignments on 4-wide (12-byte rows: no padding at 1, 2, 4) and on 8-byte
     * alignment (padded to 16); and a 1D-like 2-wide image (6-byte rows). */
    static const int aligns[4] = {1, 2, 4, 8};
    for (int i = 0; i < 4; i++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, aligns[i]);
        aligned_rgb(aligns[i], buf, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
        cell(col++, 0, 6, 4);
    }
    for (int i = 0; i < 2; i++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, i ? 8 : 4);
        aligned_rgb(i ? 8 : 4, buf, 2);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
        cell(col++, 0, 6, 4);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* A 4 x 4 window at (3, 2) of a 9-texel-wide RGBA array. */
    unsigned char *big = tex_image_ramps(9, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, big);
    cell(0, 1, 6, 4);
    /* The same settings for a sub-image into an 8 x 8 checker. */
    static const unsigned char c0[4] = {250, 250, 250, 255}, c1[4] = {20, 20, 20, 255};
    unsigned char *chk = tex_image_checker(8, 8, 1, c0, c1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, chk);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 5, 4, GL_RGBA, GL_UNSIGNED_BYTE, big);
    cell(1, 1, 6, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    free(chk);
    free(big);
    /* Byte swapping of 2- and 4-byte components: the arrays are built swapped. */
    static const GLenum swapped[3] = {GL_UNSIGNED_SHORT, GL_FLOAT, GL_INT};
    for (int i = 0; i < 3; i++) {
        size_t row;
        unsigned char *img = encoded(GL_RGBA, swapped[i], &row);
        size_t size = swapped[i] == GL_UNSIGNED_SHORT ? 2 : 4;
        for (size_t at = 0; at < row * 4; at += size)
            for (size_t b = 0; b < size / 2; b++) {
                unsigned char x = img[at + b];
                img[at + b] = img[at + size - 1 - b];
                img[at + size - 1 - b] = x;
            }
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, swapped[i], img);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
        cell(2 + i, 1, 6, 4);
    }
    /* LSB_FIRST concerns GL_BITMAP only. */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    size_t row;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 encoded(GL_RGBA, GL_UNSIGNED_BYTE, &row));
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    cell(5, 1, 6, 4);
    /* Internal formats from other formats: luminance from RGB keeps red (table 3.15),
     * RGB from luminance repeats it. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 encoded(GL_RGBA, GL_UNSIGNED_BYTE, &row));
    cell(0, 2, 6, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_LUMINANCE_ALPHA, GL_FLOAT,
                 encoded(GL_LUMINANCE_ALPHA, GL_FLOAT, &row));
    cell(1, 2, 6, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 4, 4, 0, GL_GREEN, GL_UNSIGNED_SHORT,
                 encoded(GL_GREEN, GL_UNSIGNED_SHORT, &row));
    cell(2, 2, 6, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 4, 4, 0, GL_RGBA, GL_SHORT,
                 encoded(GL_RGBA, GL_SHORT, &row));
    cell(3, 2, 6, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 4, 4, 0, GL_RGB, GL_BYTE,
                 encoded(GL_RGB, GL_BYTE, &row));
    cell(4, 2, 6, 4);
    /* Pixel transfer (3.6.3: scale and bias apply to texture images too) joins this
     * scene with glPixelTransfer (issue 16). */
}

static void oned(void)
{
    unsigned char strip[16 * 4];
    for (int i = 0; i < 16; i++)
        tex_put(strip + i * 4, 16 * i, 255 - 16 * i, (i & 1) * 255, 255);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    tex_filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, strip);
    cell(0, 3, 4, 4);
    unsigned char patch[5 * 4];
    for (int i = 0; i < 5; i++)
        tex_put(patch + i * 4, 255, 255, 255, 255);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    cell(1, 3, 4, 4);
    /* Something to copy: a row of coloured pixels along y = 2 ... */
    glDisable(GL_TEXTURE_1D);
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++) {
        glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1) * 0.8f + 0.1f);
        glVertex2f(40.0f + 4.0f * (float)i, 0.0f);
        glVertex2f(44.0f + 4.0f * (float)i, 0.0f);
        glVertex2f(44.0f + 4.0f * (float)i, 4.0f);
        glVertex2f(40.0f + 4.0f * (float)i, 4.0f);
    }
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glEnable(GL_TEXTURE_1D);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 40, 2, 32, 0);
    cell(2, 3, 4, 4);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 4, 40, 2, 8);
    cell(3, 3, 4, 4);
    /* The same strip as a 2D texture one texel high, and 2D sub-images for contrast. */
    glDisable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_2D);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, strip);
    cell(0, 2, 4, 4);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 0, 40, 2, 8, 1);
    cell(1, 2, 4, 4);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png types|unpack|oned\n", argv[0]);
        return 2;
    }
    tex_scene s;
    tex_scene_open(&s, W, H);
    tex_scene_pixels(&s);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    tex_env_mode(GL_REPLACE);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    if (!strcmp(argv[2], "types"))
        types();
    else if (!strcmp(argv[2], "unpack"))
        unpack();
    else if (!strcmp(argv[2], "oned"))
        oned();
    else {
        fprintf(stderr, "unknown variant %s\n", argv[2]);
        return 2;
    }
    return tex_scene_close(&s, argv[1]);
}
