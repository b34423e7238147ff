/* Unit tests of the pure parts of frame output: PGL_OUTPUT patterns (output/pattern.c)
 * and the PNG made of independently compressed runs (output/png_encode.c), assembled in
 * memory the way ranks assemble it in a file, with every split of the rows into runs the
 * parallel writer can make, and decoded by libpng. No MPI. */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/pattern.h"
#include "output/png_encode.h"

#include "check.h"

static void test_patterns(void)
{
    static const struct { const char *pattern, *name7; int format; } good[] = {
        {"frames/f%05d.png", "frames/f00007.png", PGL_FORMAT_PNG},
        {"f%d.PPM", "f7.PPM", PGL_FORMAT_PPM},
        {"%3d.png", "  7.png", PGL_FORMAT_PNG},
        {"a%%b%02d%%.ppm", "a%b07%.ppm", PGL_FORMAT_PPM},
        {"/tmp/x/%020d.png", "/tmp/x/00000000000000000007.png", PGL_FORMAT_PNG},
    };
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        pgl_pattern p;
        char why[256], name[2048];
        int rc = pgl_pattern_parse(good[i].pattern, &p, why, sizeof why);
        CHECK(rc == 0, "%s refused: %s", good[i].pattern, why);
        if (rc != 0)
            continue;
        CHECK((int)p.format == good[i].format, "%s: format %d", good[i].pattern, (int)p.format);
        CHECK(pgl_pattern_format(&p, 7, name, sizeof name) == 0 &&
                  strcmp(name, good[i].name7) == 0,
              "%s: frame 7 is %s", good[i].pattern, name);
    }
    static const char *bad[] = {
        "", "f.png", "f%d%d.png", "f%s.png", "f%5.2d.png", "f%ld.png", "f%d.jpg", "f%d", "%",
        "f%d.png%", "f%x.png", "f%-5d.png", "f%021d.png", "f%100d.png", "f%0d.png", "f%n.png",
        "f%d.png.", "f%i.png", "f% d.png", "f%+d.png", "f%*d.png", "png%d",
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        pgl_pattern p;
        char why[256] = "";
        CHECK(pgl_pattern_parse(bad[i], &p, why, sizeof why) != 0, "%s accepted", bad[i]);
        CHECK(why[0] != '\0', "%s: no reason", bad[i]);
    }
    char longer[1100];
    memset(longer, 'a', sizeof longer);
    memcpy(longer + sizeof longer - 8, "%d.png", 7);
    pgl_pattern p;
    char why[256];
    CHECK(pgl_pattern_parse(longer, &p, why, sizeof why) != 0, "a 1099-byte pattern accepted");
    CHECK(pgl_pattern_parse(NULL, &p, why, sizeof why) != 0, "NULL accepted");
    /* A name that does not fit its buffer is an error, not a cut name. */
    pgl_pattern_parse("f%05d.png", &p, why, sizeof why);
    char small[8];
    CHECK(pgl_pattern_format(&p, 1, small, sizeof small) != 0, "an overlong name fitted");
    CHECK(pgl_format_of_name("a.png") == PGL_FORMAT_PNG && pgl_format_of_name("B.PpM") ==
              PGL_FORMAT_PPM && pgl_format_of_name(".png") == PGL_FORMAT_NONE &&
              pgl_format_of_name("d/.ppm") == PGL_FORMAT_NONE &&
              pgl_format_of_name("a.jpg") == PGL_FORMAT_NONE,
          "formats of names");
}

/* An image with flat areas, gradients and noise, RGBA8 top row first. */
static unsigned char *make_image(int w, int h, unsigned seed)
{
    unsigned char *im = malloc((size_t)w * h * 4);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned char *px = im + 4 * ((size_t)y * w + x);
            seed = seed * 1103515245u + 12345u;
            if (x < w / 3) {
                px[0] = 10; px[1] = 20; px[2] = 30; px[3] = 255;
            } else if (x < 2 * w / 3) {
                px[0] = (unsigned char)x; px[1] = (unsigned char)y;
                px[2] = (unsigned char)(x + y); px[3] = (unsigned char)(x * 3);
            } else {
                for (int k = 0; k < 4; k++)
                    px[k] = (unsigned char)(seed >> (8 * k));
            }
        }
    return im;
}

/* Encodes im as runs of the given lengths, as ranks would, into one PNG in memory. */
static unsigned char *encode(const unsigned char *im, int w, int h, int channels,
                             const int *runs, int nruns, size_t *bytes)
{
    size_t max_rows = 0;
    for (int r = 0; r < nruns; r++)
        if ((size_t)runs[r] > max_rows)
            max_rows = (size_t)runs[r];
    pgl_png_encoder *e = pgl_png_encoder_create((uint32_t)w, channels, max_rows, 6);
    size_t cap = PGL_PNG_HEAD_BYTES + PGL_PNG_TAIL_BYTES +
                 (size_t)nruns * (pgl_png_encoder_bound(e) + PGL_PNG_CHUNK_OVERHEAD + 2);
    unsigned char *out = malloc(cap);
    pgl_png_head(out, (uint32_t)w, (uint32_t)h, channels == 4);
    size_t at = PGL_PNG_HEAD_BYTES;
    uint32_t adler = PGL_PNG_ADLER_INIT;
    const unsigned char **rows = malloc(max_rows * sizeof *rows);
    int y = 0;
    for (int r = 0; r < nruns; r++) {
        for (int i = 0; i < runs[r]; i++)
            rows[i] = im + 4 * (size_t)(y + i) * (size_t)w;
        size_t prefix = r == 0 ? PGL_PNG_ZLIB_HEADER_BYTES : 0;
        if (prefix)
            pgl_png_zlib_header(out + at + 8);
        uint32_t a;
        uint64_t len;
        size_t z = pgl_png_encode_run(e, rows, (size_t)runs[r], out + at + 8 + prefix, &a, &len);
        CHECK(z > 0, "run %d did not encode", r);
        at += pgl_png_frame_chunk(out + at, "IDAT", prefix + z);
        adler = pgl_png_adler_combine(adler, a, len);
        y += runs[r];
    }
    pgl_png_tail(out + at, adler);
    at += PGL_PNG_TAIL_BYTES;
    *bytes = at;
    free(rows);
    pgl_png_encoder_destroy(e);
    return out;
}

static void check_decode(const unsigned char *png, size_t bytes, const unsigned char *im,
                         int w, int h, int channels, const char *what)
{
    png_image d;
    memset(&d, 0, sizeof d);
    d.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&d, png, bytes)) {
        CHECK(0, "%s: %s", what, d.message);
        return;
    }
    CHECK((int)d.width == w && (int)d.height == h, "%s: size", what);
    CHECK(((d.format & PNG_FORMAT_FLAG_ALPHA) != 0) == (channels == 4), "%s: alpha", what);
    d.format = PNG_FORMAT_RGBA;
    unsigned char *got = malloc(PNG_IMAGE_SIZE(d));
    if (!png_image_finish_read(&d, NULL, got, 0, NULL)) {
        CHECK(0, "%s: %s", what, d.message);
        free(got);
        return;
    }
    long bad = 0;
    for (size_t i = 0; i < (size_t)w * h; i++)
        if (memcmp(got + 4 * i, im + 4 * i, 3) != 0 ||
            (channels == 4 ? got[4 * i + 3] != im[4 * i + 3] : got[4 * i + 3] != 255))
            bad++;
    CHECK(bad == 0, "%s: %ld pixels differ", what, bad);
    free(got);
}

static void test_png_runs(void)
{
    const int w = 97, h = 61;
    unsigned char *im = make_image(w, h, 1);
    /* One run; runs of one row; the parallel writer's K-row runs with a short last one;
     * uneven runs. */
    int one[1] = {61}, singles[61], k7[9] = {7, 7, 7, 7, 7, 7, 7, 7, 5}, uneven[4] = {1, 30, 2, 28};
    for (int i = 0; i < 61; i++)
        singles[i] = 1;
    struct { const int *runs; int n; const char *what; } splits[] = {
        {one, 1, "one run"}, {singles, 61, "runs of one row"}, {k7, 9, "runs of 7"},
        {uneven, 4, "uneven runs"},
    };
    for (int c = 3; c <= 4; c++)
        for (size_t s = 0; s < sizeof splits / sizeof splits[0]; s++) {
            size_t bytes;
            unsigned char *png = encode(im, w, h, c, splits[s].runs, splits[s].n, &bytes);
            char what[64];
            snprintf(what, sizeof what, "%s, %d channels", splits[s].what, c);
            check_decode(png, bytes, im, w, h, c, what);
            free(png);
        }
    free(im);
}

int main(void)
{
    test_patterns();
    test_png_runs();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    else
        printf("output units: all passed\n");
    return failures != 0;
}
