/* Span texturing throughput: nanoseconds per textured pixel of pgl_tex_shade_span, for
 * the shapes a textured benchmark draws (magnified LINEAR, minified trilinear on a
 * receding plane, NEAREST; GL_REPEAT, and GL_CLAMP's float filters), on 256-texel RGBA
 * textures with full mipmap chains.
 * Built, not run as a test: `texture_bench` prints one line per shape. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "texture/sample.h"
#include "texture/shade.h"

#define SIZE 256
#define ROWS 512
#define COLS 512

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static pgl_tex_levels chain;

static void build_chain(void)
{
    uint32_t r = 1;
    for (int l = 0, w = SIZE; w >= 1; l++, w /= 2) {
        pgl_tex_image *img = &chain.level[l];
        img->width = img->height = w;
        img->format.internal = GL_RGBA8;
        img->format.base = PGL_TEX_RGBA;
        img->texels = pgl_tex_texels_new((size_t)w * (size_t)w * 4);
        for (int i = 0; i < w * w * 4; i++) {
            r = r * 1664525u + 1013904223u;
            img->texels->data[i] = (uint8_t)(r >> 24);
        }
    }
}

static const char *only;     /* argv[1]: run only the shapes whose name contains it */

static void bench_wrap(const char *name, GLenum min, GLenum mag, GLenum wrap,
                       const pgl_tex_planes *p);

static void bench(const char *name, GLenum min, GLenum mag, const pgl_tex_planes *p)
{
    bench_wrap(name, min, mag, GL_REPEAT, p);
}

static void bench_wrap(const char *name, GLenum min, GLenum mag, GLenum wrap,
                       const pgl_tex_planes *p)
{
    if (only && !strstr(name, only))
        return;
    pgl_tex_unit unit;
    memset(&unit, 0, sizeof unit);
    unit.sampler.levels = &chain;
    unit.sampler.dims = 2;
    unit.sampler.params.min_filter = min;
    unit.sampler.params.mag_filter = mag;
    unit.sampler.params.wrap_s = unit.sampler.params.wrap_t = wrap;
    unit.env_mode = GL_MODULATE;
    pgl_tex_complete(&chain, 2, min, &unit.sampler.level_count);
    static float rgba[COLS][4];
    double best = 1e30, sink = 0.0;
    for (int rep = 0; rep < 5; rep++) {
        double t0 = now();
        for (int y = 0; y < ROWS; y++) {
            for (int i = 0; i < COLS; i++)
                rgba[i][0] = rgba[i][1] = rgba[i][2] = rgba[i][3] = 1.0f;
            pgl_tex_shade_span(&unit, p, 0, y, COLS, ROWS, rgba);
            sink += rgba[y % COLS][0];
        }
        double t = now() - t0;
        best = t < best ? t : best;
    }
    printf("%-36s %6.2f ns/pixel (%g)\n", name, 1e9 * best / (ROWS * COLS), sink > 0 ? 1.0 : 0.0);
}

int main(int argc, char **argv)
{
    only = argc > 1 ? argv[1] : NULL;
    build_chain();
    pgl_tex_planes mag = {0};
    mag.sx = 0.25f / SIZE;      /* 4 pixels a texel */
    mag.ty = 0.25f / SIZE;
    mag.q0 = 1.0f;
    bench("magnified LINEAR", GL_LINEAR, GL_LINEAR, &mag);
    bench("magnified NEAREST", GL_NEAREST, GL_NEAREST, &mag);
    bench_wrap("magnified LINEAR CLAMP", GL_LINEAR, GL_LINEAR, GL_CLAMP, &mag);
    pgl_tex_planes floor = {0};
    floor.sx = 4.0f / COLS;     /* s / w and 1 / w of a receding plane */
    floor.ty = 8.0f / ROWS;
    floor.q0 = 1.0f;
    floor.qy = 1.5f / ROWS;
    bench("receding LINEAR_MIPMAP_LINEAR", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, &floor);
    bench("receding NEAREST_MIPMAP_NEAREST", GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, &floor);
    bench("receding LINEAR_MIPMAP_NEAREST", GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, &floor);
    bench_wrap("receding LINEAR_MIPMAP_LINEAR CLAMP", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_CLAMP,
               &floor);
    for (int l = 0; l < PGL_MAX_TEXTURE_LEVELS; l++)
        pgl_tex_texels_release(chain.level[l].texels);
    return 0;
}
