/* Scenes: the stencil idioms (GL 1.1 section 4.1.4), one per argument.
 *
 *   mask [textured]  a star is drawn into the stencil buffer only (colour mask off,
 *                    GL_REPLACE), then stripes are drawn where it is 1 (GL_EQUAL) and
 *                    other stripes where it is not (GL_NOTEQUAL), under a depth test;
 *                    "textured" textures the stripes, so that they reach the fragment
 *                    stage as pixel spans rather than interpolated ones.
 *   count            overlapping triangles counted with GL_INCR (colour off), then one
 *                    full-window quad per count k with GL_EQUAL, ref k, each its colour.
 *   cap              capping of a clipped solid: a cube cut by a user clip plane is
 *                    drawn, then its faces again with GL_INVERT into the stencil buffer
 *                    only, and the plane is filled where the count is odd: the cut
 *                    face appears where the solid is open.
 *   ops              each of the six operations on each of the three outcomes (stencil
 *                    fails, depth fails, both pass), from a known value, with INCR and
 *                    DECR at their limits and a write mask, shown by one quad per value.
 *   clear            glClear(GL_STENCIL_BUFFER_BIT) under scissor boxes and stencil
 *                    write masks, with glClearStencil values beyond 8 bits, shown so.
 * Flat colours and edges of whole or half-integer coordinates away from pixel centres:
 * every pixel is fixed by GL 1.1's rasterization rules, so the threshold is strict. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

enum { W = 128, H = 96 };

/* One full-window quad per value in values, drawn where the stencil buffer holds it,
 * in a colour of its own. */
static void show_values(const GLint *values, int n)
{
    static const float palette[][3] = {
        {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.2f, 0.4f, 1.0f}, {1.0f, 1.0f, 0.2f},
        {1.0f, 0.2f, 1.0f}, {0.2f, 1.0f, 1.0f}, {1.0f, 0.6f, 0.2f}, {0.6f, 0.2f, 1.0f},
        {0.6f, 1.0f, 0.6f}, {1.0f, 1.0f, 1.0f}, {0.5f, 0.5f, 0.5f}, {0.6f, 0.3f, 0.1f},
    };
    glPushAttrib(GL_ENABLE_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (int i = 0; i < n; i++) {
        glStencilFunc(GL_EQUAL, values[i], 0xFF);
        glColor3fv(palette[i % 12]);
        glRecti(0, 0, W, H);
    }
    glPopAttrib();
}

static void star(float cx, float cy, float r0, float r1, int points)
{
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    for (int i = 0; i <= 2 * points; i++) {
        float a = 3.14159265f * (float)i / (float)points;
        float r = i % 2 ? r1 : r0;
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}

static void stripes(float x0, float step, float z)
{
    glBegin(GL_QUADS);
    for (float x = x0; x < W; x += 2 * step) {
        glVertex3f(x, 0.0f, z);
        glVertex3f(x + step, 0.0f, z);
        glVertex3f(x + step, (float)H, z);
        glVertex3f(x, (float)H, z);
    }
    glEnd();
}

static void scene_mask(int textured)
{
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    star(64.3f, 48.2f, 44.0f, 18.0f, 5);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (textured) {
        /* One colour in every texel: the stripes become pixel spans, and no texel
         * boundary can fall differently. */
        static GLubyte texels[2 * 2 * 4];
        for (int i = 0; i < 4; i++) {
            texels[4 * i] = 200;
            texels[4 * i + 1] = 220;
            texels[4 * i + 2] = 60;
            texels[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
        glTexCoord2f(0.5f, 0.5f);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* Inside: stripes in front, through the star only; the stencil stays. */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 0.5f, 0.2f);
    stripes(0.0f, 6.0f, 0.5f);
    /* Outside: other stripes, which also count how often they were drawn there (INCR
     * on a pass), and a second coat that fails the depth test inside its first (zfail
     * DECR) and passes elsewhere. */
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_DECR, GL_INCR);
    glColor3f(0.3f, 0.8f, 1.0f);
    stripes(3.0f, 5.0f, 0.25f);
    glColor3f(0.9f, 0.9f, 0.9f);
    stripes(1.0f, 9.0f, 0.4f);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_DEPTH_TEST);
    /* Left quarter: what the stencil holds now. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, W / 4, H);
    static const GLint held[] = {0, 1, 2, 3, 4};
    show_values(held, 5);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
}

static void scene_count(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    /* Many small overlapping triangles: their order decides nothing, their count all. */
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 60; i++) {
        float x = 8.25f + (float)((i * 37) % 100), y = 6.25f + (float)((i * 53) % 70);
        glVertex2f(x, y);
        glVertex2f(x + 22.0f + (float)(i % 5), y + 3.0f);
        glVertex2f(x + 5.0f, y + 18.0f + (float)(i % 7));
    }
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    static const GLint counts[] = {1, 2, 3, 4, 5, 6, 7, 8};
    show_values(counts, 8);
    glDisable(GL_STENCIL_TEST);
}

/* The faces of the cube [-1, 1]^3, each in its colour. */
static void cube(int colored)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    static const float c[6][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.9f, 0.2f}, {0.2f, 0.3f, 0.9f},
                                  {0.9f, 0.9f, 0.2f}, {0.9f, 0.2f, 0.9f}, {0.2f, 0.9f, 0.9f}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        if (colored)
            glColor3fv(c[i]);
        for (int k = 0; k < 4; k++)
            glVertex3fv(v[f[i][k]]);
    }
    glEnd();
}

static void scene_cap(void)
{
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.5f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    /* The plane keeps x + 0.5 y + 0.3 z <= 0.2, in the cube's own coordinates. */
    const GLdouble plane[4] = {-1.0, -0.5, -0.3, 0.2};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    cube(1); /* both sides of every face: no culling, so the inside shows where cut */
    /* Parity of the faces behind each pixel of the plane: odd inside the solid. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    cube(0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_CLIP_PLANE0);
    /* The cap: the plane itself, a large quad in it, where the low bit is set. */
    glStencilFunc(GL_EQUAL, 1, 0x01);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 0.85f, 0.6f);
    glBegin(GL_QUADS);
    /* Points of x + 0.5 y + 0.3 z = 0.2 spanning far beyond the cube. */
    glVertex3f(0.2f - 0.5f * -4.0f - 0.3f * -4.0f, -4.0f, -4.0f);
    glVertex3f(0.2f - 0.5f * 4.0f - 0.3f * -4.0f, 4.0f, -4.0f);
    glVertex3f(0.2f - 0.5f * 4.0f - 0.3f * 4.0f, 4.0f, 4.0f);
    glVertex3f(0.2f - 0.5f * -4.0f - 0.3f * 4.0f, -4.0f, 4.0f);
    glEnd();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
}

static void scene_ops(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    static const GLenum ops[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT};
    /* Rows of 6 cells (one per operation): outcome fail, zfail, zpass from 0x81; zpass
     * from 0xff and from 0; zpass from 0x81 through write mask 0x0f. */
    static const struct { int outcome; GLint base; GLuint mask; } rows[] = {
        {0, 0x81, 0xFF}, {1, 0x81, 0xFF}, {2, 0x81, 0xFF},
        {2, 0xFF, 0xFF}, {2, 0x00, 0xFF}, {2, 0x81, 0x0F},
    };
    const int cw = W / 6, ch = H / 6;
    glEnable(GL_SCISSOR_TEST);
    for (int r = 0; r < 6; r++)
        for (int k = 0; k < 6; k++) {
            glScissor(k * cw, r * ch, cw, ch);
            glStencilMask(0xFF);
            glClearStencil(rows[r].base);
            glClear(GL_STENCIL_BUFFER_BIT);
        }
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (int r = 0; r < 6; r++)
        for (int k = 0; k < 6; k++) {
            const GLenum op = ops[k];
            glStencilMask(rows[r].mask);
            if (rows[r].outcome == 0) {
                glStencilFunc(GL_LESS, 0x90, 0xFF); /* 0x90 < 0x81 fails */
                glStencilOp(op, GL_KEEP, GL_KEEP);
            } else {
                glStencilFunc(GL_NOTEQUAL, 0x33, 0xFF); /* no cell holds 0x33 yet */
                glStencilOp(GL_KEEP, rows[r].outcome == 1 ? op : GL_KEEP,
                            rows[r].outcome == 2 ? op : GL_KEEP);
            }
            const float z = rows[r].outcome == 1 ? 0.6f : 0.2f; /* window depth vs 0.5 */
            glColor3f(0.15f * (float)k, 0.1f * (float)r, 0.3f);
            glBegin(GL_QUADS);
            glVertex3f((float)(k * cw) + 2.5f, (float)(r * ch) + 2.5f, z);
            glVertex3f((float)(k * cw + cw) - 2.5f, (float)(r * ch) + 2.5f, z);
            glVertex3f((float)(k * cw + cw) - 2.5f, (float)(r * ch + ch) - 2.5f, z);
            glVertex3f((float)(k * cw) + 2.5f, (float)(r * ch + ch) - 2.5f, z);
            glEnd();
        }
    glStencilMask(0xFF);
    glDisable(GL_DEPTH_TEST);
    /* Every value the cells can hold, the right half of each cell. */
    static const GLint held[] = {0x81, 0x00, 0x33, 0x82, 0x80, 0x7E, 0xFF, 0xFE, 0x01,
                                 0x83, 0x8E, 0x8C};
    glEnable(GL_SCISSOR_TEST);
    for (int k = 0; k < 6; k++) {
        glScissor(k * cw + cw / 2, 0, cw - cw / 2, H);
        show_values(held, 12);
    }
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
}

static void scene_clear(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0x101); /* 8 bits of it: 1 */
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    static const struct { int box[4]; GLint value; GLuint mask; } clears[] = {
        {{10, 10, 50, 40}, 0x06, 0xFF}, {{40, 30, 60, 50}, 0xF2, 0x0F}, /* keeps 0x0_ high */
        {{-20, 60, 70, 80}, 0x3FC, 0xFC}, {{90, 5, 60, 30}, 0x08, 0x00}, /* masked off */
        {{100, 40, 20, 0}, 0x04, 0xFF},                                 /* empty box */
        {{70, 20, 30, 70}, 0x05, 0x07},
    };
    for (size_t i = 0; i < sizeof clears / sizeof clears[0]; i++) {
        glScissor(clears[i].box[0], clears[i].box[1], clears[i].box[2], clears[i].box[3]);
        glStencilMask(clears[i].mask);
        glClearStencil(clears[i].value);
        glClear(GL_STENCIL_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    static const GLint held[] = {0x01, 0x06, 0x02, 0x05, 0xFC, 0xFD, 0x04, 0x07, 0xFE, 0x00};
    show_values(held, 10);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s out.png mask|count|cap|ops|clear [textured]\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, 0.0, -1.0); /* z = depth */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    const char *which = argv[2];
    if (strcmp(which, "mask") == 0)
        scene_mask(argc > 3 && strcmp(argv[3], "textured") == 0);
    else if (strcmp(which, "count") == 0)
        scene_count();
    else if (strcmp(which, "cap") == 0)
        scene_cap();
    else if (strcmp(which, "ops") == 0)
        scene_ops();
    else
        scene_clear();
    glFinish();
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        fprintf(stderr, "GL error 0x%04x\n", error);
    int status = scene_png_write_rgba(argv[1], W, H, buffer, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return status || error != GL_NO_ERROR ? 1 : 0;
}
