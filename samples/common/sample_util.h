/* sample_util.h: what every sample program needs besides GL: a monotonic clock in
 * milliseconds, the median of a set of frame times, and an OSMesa RGBA buffer written
 * as a PNG.
 *
 * Header-only (static functions) for the same reason as rank_report.h: each sample is
 * one source built twice, against PGL and against Mesa, with nothing else to link.
 * The PNG writer needs libpng (png.h), which every sample links. */
#ifndef SAMPLES_SAMPLE_UTIL_H
#define SAMPLES_SAMPLE_UTIL_H

#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

/* Milliseconds on a monotonic clock (needs _POSIX_C_SOURCE >= 199309L). */
static inline double sample_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* qsort order of doubles, ascending. */
static inline int sample_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Sorts v[0..n) in place and returns its median (0 for n = 0). */
static inline double sample_median(double *v, long n)
{
    if (n <= 0)
        return 0.0;
    qsort(v, (size_t)n, sizeof *v, sample_cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Writes a width x height RGBA8 buffer as an RGBA PNG. OSMesa's row 0 is the bottom of
 * the picture (OSMESA_Y_UP) and a PNG starts at the top, so rows go out last first.
 * Returns 0, or -1 after saying why on stderr. */
static inline int sample_write_png(const char *path, const unsigned char *rgba, int width,
                                   int height)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return -1;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        fprintf(stderr, "%s: PNG encoding failed\n", path);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = height - 1; y >= 0; y--)
        png_write_row(png, (png_const_bytep)(rgba + (size_t)y * (size_t)width * 4));
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return fclose(f) == 0 ? 0 : -1;
}

#endif
