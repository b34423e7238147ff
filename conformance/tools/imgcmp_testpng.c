/* imgcmp_testpng: writes a test picture for imgcmp's own test.
 *
 *   imgcmp_testpng out.png width height [delta count]
 *
 * The picture is a colour gradient; with delta and count, that many pixels spread over
 * the picture have delta added to their green channel (clamped), the kind of damage a
 * rasterization difference leaves.
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    if (argc != 4 && argc != 6) {
        fprintf(stderr, "usage: imgcmp_testpng out.png width height [delta count]\n");
        return 2;
    }
    int w = atoi(argv[2]), h = atoi(argv[3]);
    int delta = argc == 6 ? atoi(argv[4]) : 0, count = argc == 6 ? atoi(argv[5]) : 0;
    if (w < 1 || h < 1)
        return 2;
    unsigned char *px = malloc((size_t)w * h * 4);
    if (!px)
        return 2;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned char *p = px + ((size_t)y * w + x) * 4;
            p[0] = (unsigned char)(x * 255 / (w > 1 ? w - 1 : 1));
            p[1] = (unsigned char)(y * 255 / (h > 1 ? h - 1 : 1));
            p[2] = 128;
            p[3] = 255;
        }
    for (int i = 0; i < count; i++) {
        size_t at = ((size_t)i * 7919u) % ((size_t)w * h); /* spread, deterministic */
        int g = px[at * 4 + 1] + delta;
        px[at * 4 + 1] = (unsigned char)(g < 0 ? 0 : g > 255 ? 255 : g);
    }
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = (png_uint_32)w;
    pi.height = (png_uint_32)h;
    pi.format = PNG_FORMAT_RGBA;
    int ok = png_image_write_to_file(&pi, argv[1], 0, px, 0, NULL);
    free(px);
    return ok ? 0 : 2;
}
