/* pixel_share: how much two pictures of the same size agree, as bench.sh reports it.
 *
 *   pixel_share a.png b.png
 *   prints: identical=<percent> within2=<percent> pixels=<n>
 *
 * A pixel is identical when its R, G, B and A all match, "within2" when none differs by
 * more than 2 (the rounding freedom GL 1.1 leaves smooth shading). A sanity check on the
 * benchmark's two renderings, not a conformance test (conformance/ holds those). */
#include <stdio.h>
#include <stdlib.h>

#include <png.h>

typedef struct {
    png_uint_32 width, height;
    png_bytep rgba;
} picture;

/* Any 8- or 16-bit PNG, expanded to 8-bit RGBA so that both sides compare alike. */
static int load(const char *path, picture *pic)
{
    png_image image = {0};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path)) {
        fprintf(stderr, "%s: %s\n", path, image.message);
        return -1;
    }
    image.format = PNG_FORMAT_RGBA;
    pic->width = image.width;
    pic->height = image.height;
    pic->rgba = malloc(PNG_IMAGE_SIZE(image));
    if (!pic->rgba || !png_image_finish_read(&image, NULL, pic->rgba, 0, NULL)) {
        fprintf(stderr, "%s: %s\n", path, pic->rgba ? image.message : "out of memory");
        png_image_free(&image);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s a.png b.png\n", argv[0]);
        return 2;
    }
    picture a, b;
    if (load(argv[1], &a) || load(argv[2], &b))
        return 1;
    if (a.width != b.width || a.height != b.height) {
        fprintf(stderr, "sizes differ: %ux%u and %ux%u\n", (unsigned)a.width,
                (unsigned)a.height, (unsigned)b.width, (unsigned)b.height);
        return 1;
    }
    size_t n = (size_t)a.width * a.height, same = 0, close = 0;
    for (size_t i = 0; i < n; i++) {
        int maxdiff = 0;
        for (int k = 0; k < 4; k++) {
            int d = abs((int)a.rgba[4 * i + k] - (int)b.rgba[4 * i + k]);
            if (d > maxdiff)
                maxdiff = d;
        }
        same += maxdiff == 0;
        close += maxdiff <= 2;
    }
    printf("identical=%.3f within2=%.3f pixels=%zu\n", n ? 100.0 * (double)same / (double)n : 100.0,
           n ? 100.0 * (double)close / (double)n : 100.0, n);
    free(a.rgba);
    free(b.rgba);
    return 0;
}
