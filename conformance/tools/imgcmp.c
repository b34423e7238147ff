/* imgcmp: compares two PNG pictures of one scene, the reference (Mesa) and the candidate
 * (PGL), and decides whether they agree well enough.
 *
 *   imgcmp [options] reference.png candidate.png
 *     --name NAME          scene name for messages and output files (default "scene")
 *     --out-dir DIR        where a failure leaves NAME.diff.png and NAME.summary.txt
 *                          (default: the candidate's folder)
 *     --min-identical P    percent of pixels that must be identical        (default 100)
 *     --tolerance T        per-channel tolerance of the "within" measure   (default 2)
 *     --min-within P       percent of pixels within +-T in every channel   (default 100)
 *     --max-diff D         largest channel difference allowed anywhere     (default 255)
 *
 * The defaults are strict: every pixel identical. Scenes loosen them only where the GL
 * 1.1 specification leaves implementations freedom (their CMake call cites the rule).
 * Both pictures are compared as 8-bit RGBA, whatever the PNG colour type.
 * Exit status: 0 thresholds met, 1 not met (or sizes differ), 2 usage or I/O error.
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct image {
    int width, height;
    unsigned char *rgba; /* top row first, width * 4 bytes a row */
};

static int read_png(const char *path, struct image *img)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path)) {
        fprintf(stderr, "imgcmp: %s: %s\n", path, pi.message);
        return -1;
    }
    pi.format = PNG_FORMAT_RGBA;
    img->width = (int)pi.width;
    img->height = (int)pi.height;
    img->rgba = malloc(PNG_IMAGE_SIZE(pi));
    if (!img->rgba || !png_image_finish_read(&pi, NULL, img->rgba, 0, NULL)) {
        fprintf(stderr, "imgcmp: %s: %s\n", path, img->rgba ? pi.message : "out of memory");
        png_image_free(&pi);
        free(img->rgba);
        img->rgba = NULL;
        return -1;
    }
    return 0;
}

static int write_png(const char *path, int width, int height, const unsigned char *rgba)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = (png_uint_32)width;
    pi.height = (png_uint_32)height;
    pi.format = PNG_FORMAT_RGBA;
    if (!png_image_write_to_file(&pi, path, 0, rgba, 0, NULL)) {
        fprintf(stderr, "imgcmp: %s: %s\n", path, pi.message);
        return -1;
    }
    return 0;
}

static int channel_diff(const unsigned char *a, const unsigned char *b)
{
    int m = 0;
    for (int c = 0; c < 4; c++) {
        int d = abs((int)a[c] - (int)b[c]);
        if (d > m)
            m = d;
    }
    return m;
}

/* The difference picture: agreeing pixels as a dim grey copy of the reference, so the
 * scene stays recognisable; differing pixels bright, each channel's difference
 * amplified 32 times over a floor of 96 in red, so that a difference of 1 still shows. */
static unsigned char *make_diff(const struct image *ref, const struct image *cand)
{
    size_t n = (size_t)ref->width * (size_t)ref->height;
    unsigned char *out = malloc(n * 4);
    if (!out)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        const unsigned char *a = ref->rgba + 4 * i, *b = cand->rgba + 4 * i;
        unsigned char *o = out + 4 * i;
        if (channel_diff(a, b) == 0) {
            unsigned char grey = (unsigned char)((a[0] + a[1] + a[2]) / 12);
            o[0] = o[1] = o[2] = grey;
        } else {
            for (int c = 0; c < 3; c++) {
                int d = abs((int)a[c] - (int)b[c]) * 32 + (c == 0 ? 96 : 0);
                o[c] = (unsigned char)(d > 255 ? 255 : d);
            }
            if (a[3] != b[3])
                o[2] = 255; /* alpha-only differences show as magenta */
        }
        o[3] = 255;
    }
    return out;
}

static double parse_number(const char *opt, const char *s)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end) {
        fprintf(stderr, "imgcmp: %s wants a number, not '%s'\n", opt, s);
        exit(2);
    }
    return v;
}

int main(int argc, char **argv)
{
    const char *name = "scene", *out_dir = NULL, *paths[2] = { NULL, NULL };
    double min_identical = 100.0, min_within = 100.0;
    int tolerance = 2, max_diff = 255, npaths = 0;

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has_value = i + 1 < argc;
        if (!strcmp(a, "--name") && has_value)
            name = argv[++i];
        else if (!strcmp(a, "--out-dir") && has_value)
            out_dir = argv[++i];
        else if (!strcmp(a, "--min-identical") && has_value)
            min_identical = parse_number(a, argv[++i]);
        else if (!strcmp(a, "--min-within") && has_value)
            min_within = parse_number(a, argv[++i]);
        else if (!strcmp(a, "--tolerance") && has_value)
            tolerance = (int)parse_number(a, argv[++i]);
        else if (!strcmp(a, "--max-diff") && has_value)
            max_diff = (int)parse_number(a, argv[++i]);
        else if (a[0] != '-' && npaths < 2)
            paths[npaths++] = a;
        else {
            fprintf(stderr, "usage: imgcmp [--name N] [--out-dir D] [--min-identical P] "
                            "[--tolerance T] [--min-within P] [--max-diff D] ref.png cand.png\n");
            return 2;
        }
    }
    if (npaths != 2) {
        fprintf(stderr, "imgcmp: need a reference and a candidate picture\n");
        return 2;
    }

    /* Output files go next to the candidate unless told otherwise. */
    char dir[4096];
    if (out_dir) {
        snprintf(dir, sizeof dir, "%s", out_dir);
    } else {
        snprintf(dir, sizeof dir, "%s", paths[1]);
        char *slash = strrchr(dir, '/');
        if (slash)
            *slash = '\0';
        else
            snprintf(dir, sizeof dir, ".");
    }

    struct image ref = { 0, 0, NULL }, cand = { 0, 0, NULL };
    if (read_png(paths[0], &ref) || read_png(paths[1], &cand)) {
        free(ref.rgba);
        free(cand.rgba);
        return 2;
    }

    int w = ref.width, h = ref.height, same_size = w == cand.width && h == cand.height;
    long long identical = 0, within = 0, total = (long long)w * h;
    int worst = 0, worst_x = -1, worst_y = -1;
    int box[4] = { w, h, -1, -1 }; /* x0 y0 x1 y1 of the differing pixels, PNG rows */
    if (same_size) {
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                size_t i = ((size_t)y * w + x) * 4;
                int d = channel_diff(ref.rgba + i, cand.rgba + i);
                identical += d == 0;
                within += d <= tolerance;
                if (d > worst) {
                    worst = d;
                    worst_x = x;
                    worst_y = y;
                }
                if (d) {
                    if (x < box[0]) box[0] = x;
                    if (y < box[1]) box[1] = y;
                    if (x > box[2]) box[2] = x;
                    if (y > box[3]) box[3] = y;
                }
            }
        }
    }
    double pct_identical = same_size ? 100.0 * identical / total : 0.0;
    double pct_within = same_size ? 100.0 * within / total : 0.0;
    /* Percentages are compared on exact counts, so "100" means every pixel and a
     * rounding of 99.9996 to 100.00 in the message can never pass. */
    int pass = same_size && identical * 100.0 >= min_identical * total &&
               within * 100.0 >= min_within * total && worst <= max_diff;

    char line[1024];
    if (same_size)
        snprintf(line, sizeof line,
                 "%s: %dx%d identical %.4f%% (%lld px differ), within +-%d %.4f%%, "
                 "largest channel difference %d; wanted identical >= %g%%, within >= %g%%, "
                 "largest <= %d: %s",
                 name, w, h, pct_identical, total - identical, tolerance, pct_within, worst,
                 min_identical, min_within, max_diff, pass ? "PASS" : "FAIL");
    else
        snprintf(line, sizeof line, "%s: sizes differ, reference %dx%d, candidate %dx%d: FAIL",
                 name, w, h, cand.width, cand.height);
    printf("%s\n", line);

    int status = pass ? 0 : 1;
    if (!pass) {
        char path[4600];
        snprintf(path, sizeof path, "%s/%s.summary.txt", dir, name);
        FILE *f = fopen(path, "w");
        if (f) {
            fprintf(f, "%s\nreference: %s\ncandidate: %s\n", line, paths[0], paths[1]);
            if (same_size && worst > 0) {
                /* Coordinates are given both as PNG rows (top = 0) and as GL window y
                 * (bottom = 0), since the scenes are written in the latter. */
                fprintf(f, "differences within x %d..%d, png rows %d..%d (GL y %d..%d)\n",
                        box[0], box[2], box[1], box[3], h - 1 - box[3], h - 1 - box[1]);
                fprintf(f, "largest at x %d, png row %d (GL y %d)\n", worst_x, worst_y,
                        h - 1 - worst_y);
                fprintf(f, "first differing pixels (x, GL y: reference RGBA -> candidate RGBA):\n");
                int listed = 0;
                for (int y = h - 1; y >= 0 && listed < 40; y--) {
                    for (int x = 0; x < w && listed < 40; x++) {
                        size_t i = ((size_t)y * w + x) * 4;
                        const unsigned char *a = ref.rgba + i, *b = cand.rgba + i;
                        if (channel_diff(a, b)) {
                            fprintf(f, "  %4d %4d: %3d %3d %3d %3d -> %3d %3d %3d %3d\n", x,
                                    h - 1 - y, a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
                            listed++;
                        }
                    }
                }
            }
            fclose(f);
            printf("summary: %s\n", path);
        } else {
            perror(path);
        }
        if (same_size) {
            unsigned char *diff = make_diff(&ref, &cand);
            snprintf(path, sizeof path, "%s/%s.diff.png", dir, name);
            if (diff && write_png(path, w, h, diff) == 0)
                printf("difference image: %s\n", path);
            free(diff);
        }
    }
    free(ref.rgba);
    free(cand.rgba);
    return status;
}
