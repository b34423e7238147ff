/* display.c: the frame end for PGL and for Mesa (see display.h).
 *
 * PGL's frame end does several jobs at once; its frame statistics split them: the
 * rendering (geometry, rasterization, exchange, fragments) and the assembly of the
 * image into rank 0's buffer count as rendering, since that is what Mesa's glFinish
 * does too; what remains of the call, measured by our own clock, is display: the frame
 * file of PGL_OUTPUT / pglOutputPattern, pglWriteFrame's PNG and the stream to the
 * viewers. The Mesa build writes its final PNG with libpng itself. */
#include "display.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <mpi.h>
#include <GL/gl.h>
#include <png.h>

/* Only PGL's gl.h defines PGL_GL_H, so a build against Mesa never looks for pgl.h. */
#ifdef PGL_GL_H
#include <GL/pgl.h>
#endif

#ifdef PGL_H

const char *plume_gl_name(void)
{
    return "PGL";
}

int plume_display_setup(const plume_display_options *o, int rank)
{
    if (o->frames && !pglOutputPattern(o->frames)) {
        if (rank == 0)
            fprintf(stderr, "plume: --frames %s: %s\n", o->frames, pglLastMessage());
        return -1;
    }
    if (o->listen && pglListen(o->listen) != 0) {
        if (rank == 0)
            fprintf(stderr, "plume: --listen %s: not an address (PORT or HOST:PORT)\n",
                    o->listen);
        return -1;
    }
    if (o->codec) {
        GLenum c = !strcmp(o->codec, "rle") ? PGL_CODEC_RLE
                 : !strcmp(o->codec, "zlib") ? PGL_CODEC_ZLIB
                 : !strcmp(o->codec, "lz4") ? PGL_CODEC_LZ4 : 0;
        if (!c) {
            if (rank == 0)
                fprintf(stderr, "plume: --codec %s: rle, zlib or lz4\n", o->codec);
            return -1;
        }
        pglStreamCodec(c);
    }
    return 0;
}

int plume_frame_end(const char *png, const unsigned char *buf, int width, int height,
                    double *render, double *display)
{
    (void)buf;
    (void)width;
    (void)height;
    double t0 = MPI_Wtime();
    int ok = 1;
    if (png)
        ok = pglWriteFrame(png) == GL_TRUE;
    else
        glFinish();
    double t = MPI_Wtime() - t0;
    PGLframestats st;
    pglGetFrameStats(&st);
    double r = st.render + st.exchange_wait + st.fragment + st.assembly;
    *render = r < t ? r : t;
    *display = t - *render;
    if (!ok && pglRank() == 0)
        fprintf(stderr, "plume: %s not written: %s\n", png, pglLastMessage());
    return ok ? 0 : -1;
}

void plume_poll_events(plume_view *v, int *quit)
{
    PGLevent e;
    while (pglPollEvent(&e)) {
        switch (e.type) {
        case PGL_EVENT_KEY:
            if (e.action == 0)
                break;
            switch (e.key) {
            case 'Q': case 256 /* Escape */: *quit = 1; break;
            case 'R': plume_view_reset(v); break;
            case '=': case '+': case 334 /* keypad + */: v->distance *= 0.9; break;
            case '-': case 333 /* keypad - */: v->distance /= 0.9; break;
            case 262 /* right */: v->yaw += 5; break;
            case 263 /* left */: v->yaw -= 5; break;
            case 264 /* down */: v->pitch += 5; break;
            case 265 /* up */: v->pitch -= 5; break;
            }
            break;
        case PGL_EVENT_BUTTON:
            if (e.key == 0) {
                v->dragging = e.action == 1;
                v->last_x = e.x;
                v->last_y = e.y;
            }
            break;
        case PGL_EVENT_MOTION:
            if (v->dragging) {
                v->yaw += 0.5 * (e.x - v->last_x);
                v->pitch -= 0.5 * (e.y - v->last_y);
                v->last_x = e.x;
                v->last_y = e.y;
            }
            break;
        case PGL_EVENT_SCROLL:
            v->distance *= pow(0.9, e.y);
            break;
        }
    }
    if (v->distance < 0.6)
        v->distance = 0.6;
    if (v->distance > 8.0)
        v->distance = 8.0;
}

#else /* Mesa */

const char *plume_gl_name(void)
{
    return "Mesa";
}

int plume_display_setup(const plume_display_options *o, int rank)
{
    if (o->frames || o->listen || o->codec) {
        if (rank == 0)
            fprintf(stderr, "plume: --frames, --listen and --codec are PGL's; this is the "
                            "Mesa build (final --png only)\n");
        return -1;
    }
    return 0;
}

/* RGBA, bottom row first (OSMesa's default), to an RGB PNG, top row first. */
static int write_png(const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    unsigned char row[3 * 8192];
    int ok = png && info && w <= 8192;
    if (ok && setjmp(png_jmpbuf(png)))
        ok = 0;
    else if (ok) {
        png_init_io(png, f);
        png_set_compression_level(png, 3);
        png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                     PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (int y = h - 1; y >= 0; y--) {
            const unsigned char *src = rgba + (size_t)y * (size_t)w * 4;
            for (int x = 0; x < w; x++)
                memcpy(row + 3 * x, src + 4 * x, 3);
            png_write_row(png, row);
        }
        png_write_end(png, NULL);
    }
    png_destroy_write_struct(&png, &info);
    return fclose(f) == 0 && ok ? 0 : -1;
}

int plume_frame_end(const char *png, const unsigned char *buf, int width, int height,
                    double *render, double *display)
{
    double t0 = MPI_Wtime();
    glFinish();
    double t1 = MPI_Wtime();
    int ok = !png || write_png(png, buf, width, height) == 0;
    *render = t1 - t0;
    *display = MPI_Wtime() - t1;
    if (!ok)
        fprintf(stderr, "plume: %s not written\n", png);
    return ok ? 0 : -1;
}

void plume_poll_events(plume_view *v, int *quit)
{
    (void)v;
    (void)quit;
}

#endif
