/* What the texture scenes (texture_*.c) share: the context and the saved picture, and
 * the few test images they texture with.
 *
 * Each scene is still an ordinary OSMesa program; this header only keeps the setup
 * and the image generators in one place. Everything is static inline so that a scene
 * that uses only part of it builds warning-free. Images are RGBA bytes, row 0 the
 * lowest t, as glTexImage2D takes them with the default unpack settings (alignment 4
 * is met by 4-byte texels). */
#ifndef TEXTURE_SCENE_H
#define TEXTURE_SCENE_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_png.h"

typedef struct tex_scene {
    OSMesaContext ctx;
    unsigned char *buffer;
    int w, h;
} tex_scene;

/* An RGBA context with a 24-bit depth buffer on a w x h buffer; exits on failure. */
static inline void tex_scene_open(tex_scene *s, int w, int h)
{
    s->w = w;
    s->h = h;
    s->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    s->buffer = malloc((size_t)w * (size_t)h * 4);
    if (!s->ctx || !s->buffer || !OSMesaMakeCurrent(s->ctx, s->buffer, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "could not set up an OSMesa context\n");
        exit(1);
    }
}

/* Finishes the frame, reports any GL error (a scene makes none), writes the PNG and
 * releases the context. Returns the exit status. */
static inline int tex_scene_close(tex_scene *s, const char *path)
{
    glFinish();
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        fprintf(stderr, "GL error 0x%04x in the scene\n", (unsigned)error);
    int status = scene_png_write_rgba(path, s->w, s->h, s->buffer, (size_t)s->w * 4, 1);
    OSMesaDestroyContext(s->ctx);
    free(s->buffer);
    return status || error != GL_NO_ERROR ? 1 : 0;
}

/* Perspective over the whole window, identity modelview. */
static inline void tex_scene_perspective(const tex_scene *s, double fovy)
{
    glViewport(0, 0, s->w, s->h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, (double)s->w / s->h, 0.5, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* GL coordinates are window pixels. */
static inline void tex_scene_pixels(const tex_scene *s)
{
    glViewport(0, 0, s->w, s->h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, s->w, 0.0, s->h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static inline void tex_put(unsigned char *texel, int r, int g, int b, int a)
{
    texel[0] = (unsigned char)r;
    texel[1] = (unsigned char)g;
    texel[2] = (unsigned char)b;
    texel[3] = (unsigned char)a;
}

/* A w x h image in which every texel differs from its neighbours in every channel:
 * red rises with s, green with t, blue alternates in a checker, alpha falls along the
 * diagonal. Magnified, each texel is a visibly distinct square (NEAREST) or the ramps
 * blend (LINEAR); every component carries information for the base formats. */
static inline unsigned char *tex_image_ramps(int w, int h)
{
    unsigned char *img = malloc((size_t)w * (size_t)h * 4);
    if (!img)
        exit(1);
    for (int t = 0; t < h; t++)
        for (int s = 0; s < w; s++) {
            int r = 30 + (225 * s) / (w > 1 ? w - 1 : 1);
            int g = 20 + (235 * t) / (h > 1 ? h - 1 : 1);
            int b = ((s + t) & 1) ? 230 : 40;
            int a = 255 - (200 * (s + t)) / (w + h > 2 ? w + h - 2 : 1);
            tex_put(img + ((size_t)t * (size_t)w + (size_t)s) * 4, r, g, b, a);
        }
    return img;
}

/* A w x h checker of cells of cell x cell texels in two colours. */
static inline unsigned char *tex_image_checker(int w, int h, int cell, const unsigned char c0[4],
                                               const unsigned char c1[4])
{
    unsigned char *img = malloc((size_t)w * (size_t)h * 4);
    if (!img)
        exit(1);
    for (int t = 0; t < h; t++)
        for (int s = 0; s < w; s++)
            memcpy(img + ((size_t)t * (size_t)w + (size_t)s) * 4,
                   ((s / cell + t / cell) & 1) ? c1 : c0, 4);
    return img;
}

/* Colour of mipmap level k in the scenes that must show which level was sampled: far
 * apart from each other so that a wrong level is obvious. */
static inline void tex_level_colour(int k, unsigned char rgba[4])
{
    static const unsigned char colours[][4] = {
        {230, 40, 40, 255}, {40, 200, 40, 255}, {50, 60, 230, 255}, {230, 220, 40, 255},
        {220, 40, 220, 255}, {40, 220, 220, 255}, {250, 250, 250, 255}, {120, 60, 20, 255},
        {20, 20, 20, 255},
    };
    memcpy(rgba, colours[k % 9], 4);
}

/* Specifies the complete mipmap chain of a size x size 2D texture, level k a checker of
 * level k's colour and a darker copy of it, so that NEAREST and LINEAR within a level
 * differ too. */
static inline void tex_levels_coloured(int size)
{
    for (int k = 0, n = size; n >= 1; k++, n /= 2) {
        unsigned char c0[4], c1[4];
        tex_level_colour(k, c0);
        for (int i = 0; i < 3; i++)
            c1[i] = (unsigned char)(c0[i] / 2);
        c1[3] = 255;
        unsigned char *img = tex_image_checker(n, n, n >= 4 ? n / 4 : 1, c0, c1);
        glTexImage2D(GL_TEXTURE_2D, k, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        free(img);
    }
}

static inline void tex_filters(GLenum target, GLenum min_filter, GLenum mag_filter)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)min_filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)mag_filter);
}

static inline void tex_wraps(GLenum target, GLenum wrap_s, GLenum wrap_t)
{
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)wrap_s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)wrap_t);
}

static inline void tex_env_mode(GLenum mode)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
}

/* A quad [x0, x1] x [y0, y1] at depth z with texture coordinates [s0, s1] x [t0, t1]. */
static inline void tex_quad(float x0, float y0, float x1, float y1, float z, float s0, float t0,
                            float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex3f(x0, y0, z);
    glTexCoord2f(s1, t0);
    glVertex3f(x1, y0, z);
    glTexCoord2f(s1, t1);
    glVertex3f(x1, y1, z);
    glTexCoord2f(s0, t1);
    glVertex3f(x0, y1, z);
    glEnd();
}

/* A receding floor: y = height, z from near to far, x in [-half, half], texture
 * coordinates repeating reps times across and reps * depth / (2 * half) along, cut into
 * strips so that clipping has little to do. */
static inline void tex_floor(float height, float half, float near_z, float far_z, float reps)
{
    const int strips = 8;
    float along = reps * (near_z - far_z) / (2.0f * half);
    glBegin(GL_QUADS);
    for (int i = 0; i < strips; i++) {
        float z0 = near_z + (far_z - near_z) * (float)i / (float)strips;
        float z1 = near_z + (far_z - near_z) * (float)(i + 1) / (float)strips;
        float t0 = along * (float)i / (float)strips, t1 = along * (float)(i + 1) / (float)strips;
        glTexCoord2f(0.0f, t0);
        glVertex3f(-half, height, z0);
        glTexCoord2f(reps, t0);
        glVertex3f(half, height, z0);
        glTexCoord2f(reps, t1);
        glVertex3f(half, height, z1);
        glTexCoord2f(0.0f, t1);
        glVertex3f(-half, height, z1);
    }
    glEnd();
}

#endif
