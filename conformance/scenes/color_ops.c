/* Scene: the colour operations of GL 1.1 chapter 4 (issue 15), one variant each:
 *   blend        every pair of a GL 1.1 source factor (table 4.1, GL_SRC_ALPHA_SATURATE
 *                included) and destination factor (table 4.2) in a 9 x 8 grid of cells,
 *                flat colours over a flat destination whose alpha varies by cell, so
 *                DST_ALPHA and SATURATE matter: exact 8-bit arithmetic, strict;
 *   translucent  many small overlapping translucent triangles in one frame, smooth and
 *                textured (alpha in the texture, GL_MODULATE), depth test on and depth
 *                writes off: the result depends on the order fragments reach a pixel;
 *   alpha_test   each of the eight comparisons as a cut-out of a texture whose alpha
 *                steps over the reference (no texel equals it), and of flat quads;
 *   logic_op     the sixteen logic ops on flat colours, and GL_LOGIC_OP (which is
 *                GL_INDEX_LOGIC_OP: no effect in RGBA) on one more cell;
 *   draw_none    glDrawBuffer(GL_NONE): no colour written or cleared, depth still
 *                written; then GL_BACK, which an OSMesa context draws into its one
 *                buffer as Mesa does;
 *   rgb_dst_alpha  factors reading destination alpha in an OSMESA_RGB context, where it
 *                is 1 (section 4.1.6). Mesa 22 cannot be the reference there (its RGB
 *                buffers come out sheared, see scenes.cmake), so its picture is made by
 *                rgba_dst_alpha_ref: an RGBA context whose alpha is cleared to 1 and
 *                kept there by the colour mask, which GL says must look the same. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 192, H = 160 };

static void cell_rect(int col, int row, int cols, int rows, float inset)
{
    const float cw = 2.0f / (float)cols, ch = 2.0f / (float)rows;
    const float x0 = -1.0f + cw * (float)col, y0 = -1.0f + ch * (float)row;
    glRectf(x0 + cw * inset, y0 + ch * inset, x0 + cw * (1.0f - inset), y0 + ch * (1.0f - inset));
}

static void blend_scene(void)
{
    static const GLenum src[] = {GL_ZERO, GL_ONE, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
                                 GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                 GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE};
    static const GLenum dst[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
                                 GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                 GL_ONE_MINUS_DST_ALPHA};
    for (int i = 0; i < 9; i++)
        for (int j = 0; j < 8; j++) {
            glDisable(GL_BLEND);
            glColor4ub((GLubyte)(40 + 23 * i), (GLubyte)(200 - 17 * j), (GLubyte)(90 + 11 * (i + j)),
                       (GLubyte)(30 + 26 * j));
            cell_rect(i, j, 9, 8, 0.0f);
            glEnable(GL_BLEND);
            glBlendFunc(src[i], dst[j]);
            glColor4ub((GLubyte)(220 - 9 * j), (GLubyte)(60 + 13 * i), 170, (GLubyte)(150 + 7 * i - 5 * j));
            cell_rect(i, j, 9, 8, 0.15f);
            /* A second layer, so that the result of one blend is the next one's
             * destination. */
            glColor4ub(90, 180, (GLubyte)(20 + 19 * j), (GLubyte)(60 + 20 * i));
            cell_rect(i, j, 9, 8, 0.3f);
        }
}

static GLuint make_texture(const GLubyte alphas[4])
{
    GLubyte t[8 * 8 * 4];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            GLubyte *p = t + (y * 8 + x) * 4;
            p[0] = (GLubyte)(255 - 30 * x);
            p[1] = (GLubyte)(30 * y);
            p[2] = (GLubyte)(((x + y) & 1) ? 230 : 60);
            p[3] = alphas[((x >> 1) + (y >> 1)) & 3];
        }
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    return name;
}

static float frand(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (float)((*s >> 8) & 0xffff) / 65535.0f;
}

static void translucent_scene(void)
{
    static const GLubyte alphas[4] = {40, 100, 170, 230};
    make_texture(alphas);
    glEnable(GL_DEPTH_TEST);
    /* An opaque floor at the back, written to depth, so that some triangles fail. */
    glColor3f(0.2f, 0.3f, 0.35f);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, 0.2f);
    glVertex3f(1.0f, -1.0f, -0.4f);
    glVertex3f(1.0f, 1.0f, -0.4f);
    glVertex3f(-1.0f, 1.0f, 0.2f);
    glEnd();
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    unsigned seed = 7;
    for (int k = 0; k < 400; k++) {
        const int textured = (k % 3) == 2;
        if (textured)
            glEnable(GL_TEXTURE_2D);
        else
            glDisable(GL_TEXTURE_2D);
        if (k == 200) /* a change of factors halfway: order matters to both */
            glBlendFunc(GL_SRC_ALPHA, GL_ONE);
        const float cx = frand(&seed) * 2.0f - 1.0f, cy = frand(&seed) * 2.0f - 1.0f;
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < 3; v++) {
            glColor4f(frand(&seed), frand(&seed), frand(&seed), 0.2f + 0.6f * frand(&seed));
            glTexCoord2f(frand(&seed) * 2.0f, frand(&seed) * 2.0f);
            glVertex3f(cx + 0.25f * (frand(&seed) - 0.5f), cy + 0.25f * (frand(&seed) - 0.5f),
                       frand(&seed) * 1.6f - 0.8f);
        }
        glEnd();
    }
    glDepthMask(GL_TRUE);
}

static void alpha_test_scene(void)
{
    static const GLubyte alphas[4] = {0, 100, 127, 128};
    static const GLubyte alphas_hi[4] = {128, 200, 255, 64};
    GLuint lo = make_texture(alphas), hi = make_texture(alphas_hi);
    glEnable(GL_ALPHA_TEST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int f = 0; f < 8; f++) {
        glAlphaFunc(GL_NEVER + (GLenum)f, 0.5f);
        glEnable(GL_TEXTURE_2D);
        for (int r = 0; r < 2; r++) {
            glBindTexture(GL_TEXTURE_2D, r ? hi : lo);
            const float x0 = -1.0f + 0.25f * (float)f, y0 = r ? 0.0f : -1.0f;
            glBegin(GL_QUADS);
            glTexCoord2f(0.0f, 0.0f); glVertex2f(x0, y0);
            glTexCoord2f(1.0f, 0.0f); glVertex2f(x0 + 0.25f, y0);
            glTexCoord2f(1.0f, 1.0f); glVertex2f(x0 + 0.25f, y0 + 0.6f);
            glTexCoord2f(0.0f, 1.0f); glVertex2f(x0, y0 + 0.6f);
            glEnd();
        }
        glDisable(GL_TEXTURE_2D);
        /* Flat alphas below, at and above nothing: 0.25 and 0.75 against 0.5. */
        glColor4f(0.9f, 0.8f, 0.1f, 0.25f);
        glRectf(-1.0f + 0.25f * (float)f, -0.4f, -0.875f + 0.25f * (float)f, 0.0f);
        glColor4f(0.1f, 0.7f, 0.9f, 0.75f);
        glRectf(-0.875f + 0.25f * (float)f, -0.4f, -0.75f + 0.25f * (float)f, 0.0f);
        glColor4f(0.8f, 0.2f, 0.6f, 0.5f);
        glRectf(-1.0f + 0.25f * (float)f, 0.6f, -0.75f + 0.25f * (float)f, 1.0f);
    }
    glDisable(GL_ALPHA_TEST);
}

static void logic_op_scene(void)
{
    for (int op = 0; op < 17; op++) {
        const int col = op % 6, row = op / 6;
        glDisable(GL_COLOR_LOGIC_OP);
        glColor4ub((GLubyte)(0x5a + 9 * op), 0xc3, (GLubyte)(0x0f + 13 * op), 0x99);
        cell_rect(col, row, 6, 3, 0.0f);
        if (op < 16) {
            glEnable(GL_COLOR_LOGIC_OP);
            glLogicOp(GL_CLEAR + (GLenum)op);
        } else {
            glEnable(GL_LOGIC_OP);
            glLogicOp(GL_XOR);
        }
        glColor4ub(0x3c, (GLubyte)(0xa5 - 7 * op), 0xf0, 0x66);
        cell_rect(col, row, 6, 3, 0.2f);
        /* Blending is on too: the logic op replaces it (4.1.7). */
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        glColor4ub(0x81, 0x18, (GLubyte)(0x42 + 5 * op), 0xff);
        cell_rect(col, row, 6, 3, 0.35f);
        glDisable(GL_BLEND);
        glDisable(GL_LOGIC_OP);
    }
    glDisable(GL_COLOR_LOGIC_OP);
}

/* Destination alpha factors over a background whose alpha would be 0.3 if it were kept. */
static void dst_alpha_scene(void)
{
    static const GLenum src[] = {GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE,
                                 GL_SRC_ALPHA};
    static const GLenum dst[] = {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA, GL_ONE, GL_DST_ALPHA};
    glEnable(GL_BLEND);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 2; j++) {
            glBlendFunc(src[i], dst[i]);
            glColor4ub((GLubyte)(200 - 40 * i), (GLubyte)(90 + 50 * j), 160, (GLubyte)(70 + 60 * j));
            cell_rect(i, j, 4, 2, 0.1f);
            glColor4ub(40, 220, (GLubyte)(30 + 50 * i), 200);
            cell_rect(i, j, 4, 2, 0.3f);
        }
}

static void draw_none_scene(void)
{
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.1f, 0.1f);
    glRectf(-0.8f, -0.8f, 0.2f, 0.2f);
    glDrawBuffer(GL_NONE);
    glColor3f(0.1f, 0.9f, 0.1f);
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.5f, -0.5f);
    glVertex3f(0.7f, -0.5f, -0.5f);
    glVertex3f(0.7f, 0.7f, -0.5f);
    glVertex3f(-0.5f, 0.7f, -0.5f);
    glEnd();
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_BACK);
    glColor3f(0.1f, 0.2f, 0.9f);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, -0.2f);
    glVertex3f(1.0f, -1.0f, -0.2f);
    glVertex3f(1.0f, 0.3f, -0.2f);
    glVertex3f(-1.0f, 0.3f, -0.2f);
    glEnd();
    glDrawBuffer(GL_FRONT);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png blend|translucent|alpha_test|logic_op|draw_none|rgb_dst_alpha\n",
                argv[0]);
        return 2;
    }
    const char *v = argv[2];
    const int rgb = !strcmp(v, "rgb_dst_alpha"), rgba_ref = !strcmp(v, "rgba_dst_alpha_ref");
    OSMesaContext ctx = OSMesaCreateContextExt(rgb ? OSMESA_RGB : OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.15f, 0.2f, rgba_ref ? 1.0f : 0.4f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (rgba_ref)
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    if (!strcmp(v, "blend"))
        blend_scene();
    else if (!strcmp(v, "translucent"))
        translucent_scene();
    else if (!strcmp(v, "alpha_test"))
        alpha_test_scene();
    else if (!strcmp(v, "logic_op"))
        logic_op_scene();
    else if (!strcmp(v, "draw_none"))
        draw_none_scene();
    else if (rgb || rgba_ref)
        dst_alpha_scene();
    else {
        fprintf(stderr, "unknown variant %s\n", v);
        return 2;
    }
    glFinish();
    if (rgb) /* 3 bytes a pixel, to RGBA with alpha 255 in place (from the last pixel) */
        for (int p = W * H - 1; p >= 0; p--) {
            unsigned char px[3] = {buffer[3 * p], buffer[3 * p + 1], buffer[3 * p + 2]};
            memcpy(buffer + 4 * p, px, 3);
            buffer[4 * p + 3] = 255;
        }
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status ? 1 : 0;
}
